# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh2 8 -- a long gallery swept by two full-speed guards: wait in the alcoves.
# A gallery two cells wide and 52 long between the start room (west) and the target's room (east).
# Two guards run back and forth at full speed, as fast as the player, each along one half of it
# (their beats overlap by three cells in the middle), seeing four cells ahead across both lanes;
# the west one starts at the middle coming west, the east one at the middle going east. A guard
# cannot be outrun or passed in the open, and once it turns at an end of its beat it follows the
# player at the player's own speed, closing in at every turn. Nine alcoves (seven one cell deep,
# two two deep) in both walls are the only cover, spread unevenly along the gallery: the player
# has to wait in an alcove every time a guard comes by, move on behind it, and judge whether the
# next alcove can be reached before that guard comes back or the other one arrives. Tests waiting
# in alcoves over a long level. Target to the east. Fair: the gallery is straight, so each guard
# is seen coming from far away.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  17 ############################################################
#  16 ############################################################
#  15 ############################################################
#  14 ############################################################
#  13 ############################################################
#  12 ############################################################
#  11 ####################.###################################...#
#  10 #...######.#########.##########.############.#######.###...#
#   9 #............................g...........................G.#
#   8 #.S............................g...........................#
#   7 #...###########.##########.###########.##########.######...#
#   6 ######################################.#################...#
#   5 ############################################################
#   4 ############################################################
#   3 ############################################################
#   2 ############################################################
#   1 ############################################################
#   0 ############################################################
#     012345678901234567890123456789012345678901234567890123456789
version: 1
name: g08-long-gallery
size: [60, 18]
horizon: 1000
start: {at: [2.5, 8.5], heading: east}
goal: {at: [57.5, 9.5], radius: 1}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 60, 6]
  - rect: [0, 6, 38, 1]
  - rect: [39, 6, 17, 1]
  - rect: [59, 6, 1, 12]
  - rect: [0, 7, 1, 11]
  - rect: [4, 7, 11, 1]
  - rect: [16, 7, 10, 1]
  - rect: [27, 7, 11, 1]
  - rect: [39, 7, 10, 1]
  - rect: [50, 7, 6, 1]
  - rect: [4, 10, 6, 8]
  - rect: [11, 10, 9, 8]
  - rect: [21, 10, 10, 8]
  - rect: [32, 10, 12, 8]
  - rect: [45, 10, 7, 8]
  - rect: [53, 10, 3, 8]
  - rect: [1, 11, 3, 7]
  - rect: [10, 11, 1, 7]
  - rect: [31, 11, 1, 7]
  - rect: [44, 11, 1, 7]
  - rect: [52, 11, 1, 7]
  - rect: [20, 12, 1, 6]
  - rect: [56, 12, 3, 6]
guards:
  # the west half in the south lane at full speed, from its east end: 26 cells, pingpong, 52 steps
  - path: [[31.5, 8.5], [5.5, 8.5]]
    speed: 1
    mode: pingpong
    range: 4
    fov: 90
  # the east half in the north lane at full speed, from its west end (overlapping the first
  # guard's beat by three cells): 26 cells, pingpong, 52 steps
  - path: [[29.5, 9.5], [55.5, 9.5]]
    speed: 1
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
