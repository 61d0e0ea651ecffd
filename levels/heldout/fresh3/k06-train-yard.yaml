# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# k06 -- a train yard: long lanes between rows of wagons.
# Five lanes run east-west between four rows of wagons (two cells deep); a one-cell coupling gap
# between wagons is the only way from one lane to the next, and the gaps of neighbouring rows are
# staggered. Three guards walk the middle lanes end to end (two at full speed, starting from
# opposite ends, one at half speed); a camera on a signal gantry sweeps the north lane near the
# target. Tests crossing lanes through gaps between patrols, waiting in a gap (it is only seen
# from straight ahead or close by) and moving along a lane behind a guard. Start in the south-
# west, target in the north-east. Fair: every enemy can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  29 ########################################################
#  28 #.......................................C..............#
#  27 #....................................................G.#
#  26 #......................................................#
#  25 #######.###########.##########.############.############
#  24 #######.###########.##########.############.############
#  23 #......................................................#
#  22 #......................................................#
#  21 #..g...................................................#
#  20 #......................................................#
#  19 ###########.############.###########.###########.#######
#  18 ###########.############.###########.###########.#######
#  17 #......................................................#
#  16 #......................................................#
#  15 #...................................................g..#
#  14 #......................................................#
#  13 #####.##########.##########.############.##########.####
#  12 #####.##########.##########.############.##########.####
#  11 #......................................................#
#  10 #......................................................#
#   9 #.g....................................................#
#   8 #......................................................#
#   7 #########.##########.############.###########.##########
#   6 #########.##########.############.###########.##########
#   5 #......................................................#
#   4 #......................................................#
#   3 #......................................................#
#   2 #.S....................................................#
#   1 #......................................................#
#   0 ########################################################
#     01234567890123456789012345678901234567890123456789012345
version: 1
name: k06-train-yard
size: [56, 30]
horizon: 1000
start: {at: [2.5, 2.5], heading: north}
goal: {at: [53.5, 27.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 56, 1]
  - rect: [0, 1, 1, 29]
  - rect: [55, 1, 1, 29]
  - rect: [1, 6, 8, 2]
  - rect: [10, 6, 10, 2]
  - rect: [21, 6, 12, 2]
  - rect: [34, 6, 11, 2]
  - rect: [46, 6, 9, 2]
  - rect: [1, 12, 4, 2]
  - rect: [6, 12, 10, 2]
  - rect: [17, 12, 10, 2]
  - rect: [28, 12, 12, 2]
  - rect: [41, 12, 10, 2]
  - rect: [52, 12, 3, 2]
  - rect: [1, 18, 10, 2]
  - rect: [12, 18, 12, 2]
  - rect: [25, 18, 11, 2]
  - rect: [37, 18, 11, 2]
  - rect: [49, 18, 6, 2]
  - rect: [1, 24, 6, 2]
  - rect: [8, 24, 11, 2]
  - rect: [20, 24, 10, 2]
  - rect: [31, 24, 12, 2]
  - rect: [44, 24, 11, 2]
  - rect: [1, 29, 54, 1]
cameras:
  # a signal gantry over the north lane, sweeping down across it: 50 steps
  - at: [40.5, 28.5]
    range: 7
    fov: 60
    sweep: {from: 200, to: 340, period: 50}
guards:
  # lane 2 (y 8..11) at full speed: 50 cells each way, 100 steps
  - path: [[2.5, 9.5], [52.5, 9.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # lane 3 (y 14..17) at full speed, from the east end: 100 steps
  - path: [[52.5, 15.5], [2.5, 15.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # lane 4 (y 20..23) at half speed: 50 cells each way, 200 steps
  - path: [[3.5, 21.5], [53.5, 21.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
