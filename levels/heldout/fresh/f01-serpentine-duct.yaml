# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh 1 -- a serpentine service duct, one cell wide, and one guard walking nearly all of it.
# The duct runs south from the start (north-west), east, north, east, south and east again into
# the target's room (south-east): three long north-south legs joined at the ends. A guard walks
# it back and forth at walking pace from the middle of the first leg to the room's doorway; in a
# one-cell duct its cone fills the width, so it cannot be passed in the open. Seven side pockets,
# one and two cells deep, on both sides and on the connectors, are the only cover: the player
# walks towards the guard, steps into a pocket as it comes, waits while it passes, and follows
# it. Tests hiding in pockets in a duct. Target to the south-east. Fair: the guard comes into
# view down a straight leg.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  19 ##################################
#  18 #################.################
#  17 ##S#########...........###########
#  16 ##.#########.#########.###########
#  15 ##.#########.#########.###########
#  14 ##.#########.#########.###########
#  13 ##.#########...#######.###########
#  12 ##.#########.#########.###########
#  11 ##..########.#########.###########
#  10 ##.#########.#########.###########
#   9 ##g#########.#########...#########
#   8 ##.#########.#########.###########
#   7 ##.#######...#########.###########
#   6 ##.#########.#########.#####....##
#   5 ##.#########.#######...#####....##
#   4 ##.#########.#########.#####..G.##
#   3 ##.#########.#########.#####....##
#   2 ##...........#########..........##
#   1 #######.##########################
#   0 ##################################
#     0123456789012345678901234567890123
version: 1
name: f01-serpentine-duct
size: [34, 20]
horizon: 1000
start: {at: [2.5, 17.5], heading: south}
goal: {at: [30.5, 4.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 34, 1]
  - rect: [0, 1, 7, 1]
  - rect: [8, 1, 26, 1]
  - rect: [0, 2, 2, 18]
  - rect: [13, 2, 9, 3]
  - rect: [32, 2, 2, 18]
  - rect: [3, 3, 9, 4]
  - rect: [23, 3, 5, 6]
  - rect: [13, 5, 7, 8]
  - rect: [20, 6, 2, 11]
  - rect: [3, 7, 7, 4]
  - rect: [28, 7, 4, 13]
  - rect: [10, 8, 2, 12]
  - rect: [25, 9, 3, 11]
  - rect: [23, 10, 2, 10]
  - rect: [4, 11, 6, 9]
  - rect: [3, 12, 1, 8]
  - rect: [15, 13, 5, 4]
  - rect: [13, 14, 2, 3]
  - rect: [2, 18, 1, 2]
  - rect: [12, 18, 5, 2]
  - rect: [18, 18, 5, 2]
  - rect: [17, 19, 1, 1]
guards:
  # from the middle of the first leg to the room's doorway: 61 cells, pingpong at 0.5, 244 steps
  - path: [[2.5, 9.5], [2.5, 2.5], [12.5, 2.5], [12.5, 17.5], [22.5, 17.5], [22.5, 2.5], [26.5, 2.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
