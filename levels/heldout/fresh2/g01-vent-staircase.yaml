# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh2 1 -- a one-cell vent climbing like a staircase, one guard walking it.
# A ventilation duct one cell wide climbs from the intake room (south-west, the start) to the
# plenum room (north-east, the target) in eight short flights: east, north, east, north, and so
# on. A guard walks most of it back and forth at walking pace, from just outside the intake to the
# last landing. In a one-cell duct the guard's cone fills the width, and the flights are short, so
# it appears round a corner only a few cells away. It starts at the top, coming down. Seven side
# pockets (six one cell deep, one two deep) are the only cover, and two flights have none: the
# player must climb towards the guard, duck into a pocket while it passes, follow it, and be in
# one of the pockets when it turns back at an end. Tests hiding in pockets in a duct and choosing
# which pocket to wait in. Target to the north-east. Fair: the guard is met head-on, coming down
# the duct towards the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  23 ####################################
#  22 ###########################.......##
#  21 ###########################....G..##
#  20 ###########################.......##
#  19 #############################.######
#  18 #############################.######
#  17 #######################....g..######
#  16 #######################.##.#########
#  15 #######################.############
#  14 #######################..###########
#  13 #####################.#.############
#  12 ################........############
#  11 ################.#.#################
#  10 ################.###################
#   9 #############.##.###################
#   8 #############.##.###################
#   7 ##########.......###################
#   6 ##########.#########################
#   5 #########..#########################
#   4 ##########.#########################
#   3 #...######.#########################
#   2 #.S........#########################
#   1 #...####.###########################
#   0 ####################################
#     012345678901234567890123456789012345
version: 1
name: g01-vent-staircase
size: [36, 24]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [31.5, 21.5], radius: 1}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 36, 1]
  - rect: [0, 1, 1, 23]
  - rect: [4, 1, 4, 1]
  - rect: [9, 1, 27, 1]
  - rect: [11, 2, 25, 5]
  - rect: [4, 3, 6, 2]
  - rect: [1, 4, 3, 20]
  - rect: [4, 5, 5, 19]
  - rect: [9, 6, 1, 18]
  - rect: [17, 7, 19, 4]
  - rect: [10, 8, 3, 16]
  - rect: [14, 8, 2, 16]
  - rect: [13, 10, 1, 14]
  - rect: [17, 11, 1, 1]
  - rect: [19, 11, 17, 1]
  - rect: [24, 12, 12, 2]
  - rect: [16, 13, 5, 11]
  - rect: [22, 13, 1, 11]
  - rect: [21, 14, 1, 10]
  - rect: [25, 14, 11, 2]
  - rect: [24, 15, 1, 2]
  - rect: [25, 16, 1, 1]
  - rect: [27, 16, 9, 1]
  - rect: [30, 17, 6, 3]
  - rect: [23, 18, 6, 2]
  - rect: [23, 20, 4, 4]
  - rect: [34, 20, 2, 4]
  - rect: [27, 23, 7, 1]
guards:
  # from the last landing (its first waypoint, coming down towards the player) to just outside the
  # intake: 35 cells, pingpong at 0.5, 140 steps
  - path: [[27.5, 17.5], [23.5, 17.5], [23.5, 12.5], [16.5, 12.5], [16.5, 7.5], [10.5, 7.5], [10.5, 2.5], [7.5, 2.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
