# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# p07 -- a stadium on a non-match night: the concourse, the stand, the executive box.
# The player slips in at a turnstile booth (south-west) and must reach the cup in the executive box at
# the top of the stand (north-east). Along the concourse stand five food stalls; two stewards walk it
# at full speed, one on the south side and one on the north side, each the length of the concourse and
# back, so a steward often comes up from behind. Three vomitories lead north into the stand, whose
# rows of seats can be crossed only at staggered stairs, so the climb zigzags. A steward walks the
# second walkway and another the fourth, each at full speed and turning back at the end, and a camera
# at the east end of the first walkway and one of the third sweep along them. At the top a camera
# sweeps the upper walkway from its west end toward the executive box door. Tests long walkways where
# a guard turns back, crossings that need waiting for a gap, and a fast guard arriving from behind.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  39 ############################################################
#  38 #..............................................#...........#
#  37 #..............................................#...........#
#  36 #..............................................#.......G...#
#  35 #..........................................................#
#  34 #C.............................................#...###.....#
#  33 #..............................................#...........#
#  32 #..............................................#...........#
#  31 #..............................................#...........#
#  30 ##########.###################.###################.#########
#  29 #..........................................................#
#  28 #..........................................................#
#  27 #..........................................................#
#  26 ####################.###################.###################
#  25 #..........................................................#
#  24 #.......................................................g..#
#  23 #..........................................................#
#  22 ##########.###################.###################.#########
#  21 #..........................................................#
#  20 #C.........................................................#
#  19 #..........................................................#
#  18 ####################.###################.###################
#  17 #..........................................................#
#  16 #...g......................................................#
#  15 #..........................................................#
#  14 ##########.###################.###################.#########
#  13 #..........................................................#
#  12 #.........................................................C#
#  11 #..........................................................#
#  10 ##############..##################..##################..####
#   9 ##############..##################..##################..####
#   8 #..........................................................#
#   7 #........................................................g.#
#   6 #.........####......####......####......####......####.....#
#   5 #.........####......####......####......####......####.....#
#   4 ######.....................................................#
#   3 #....#g....................................................#
#   2 #.S........................................................#
#   1 #....#.....................................................#
#   0 ############################################################
#     012345678901234567890123456789012345678901234567890123456789
version: 1
name: p07-stadium-concourse
size: [60, 40]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [55.5, 36.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 60, 1]
  - rect: [0, 1, 1, 39]
  - rect: [5, 1, 1, 1]
  - rect: [59, 1, 1, 39]
  - rect: [5, 3, 1, 2]
  - rect: [1, 4, 4, 1]
  - rect: [10, 5, 4, 2]
  - rect: [20, 5, 4, 2]
  - rect: [30, 5, 4, 2]
  - rect: [40, 5, 4, 2]
  - rect: [50, 5, 4, 2]
  - rect: [1, 9, 13, 2]
  - rect: [16, 9, 18, 2]
  - rect: [36, 9, 18, 2]
  - rect: [56, 9, 3, 2]
  - rect: [1, 14, 9, 1]
  - rect: [11, 14, 19, 1]
  - rect: [31, 14, 19, 1]
  - rect: [51, 14, 8, 1]
  - rect: [1, 18, 19, 1]
  - rect: [21, 18, 19, 1]
  - rect: [41, 18, 18, 1]
  - rect: [1, 22, 9, 1]
  - rect: [11, 22, 19, 1]
  - rect: [31, 22, 19, 1]
  - rect: [51, 22, 8, 1]
  - rect: [1, 26, 19, 1]
  - rect: [21, 26, 19, 1]
  - rect: [41, 26, 18, 1]
  - rect: [1, 30, 9, 1]
  - rect: [11, 30, 19, 1]
  - rect: [31, 30, 19, 1]
  - rect: [51, 30, 8, 1]
  - rect: [47, 31, 1, 4]
  - rect: [51, 34, 3, 1]
  - rect: [47, 36, 1, 4]
  - rect: [1, 39, 46, 1]
  - rect: [48, 39, 11, 1]
cameras:
  # the first walkway, from its east end: 48 steps
  - at: [58.5, 12.5]
    range: 24
    fov: 12
    sweep: {from: 170, to: 190, period: 48}
  # the third walkway, from its west end: 48 steps
  - at: [1.5, 20.5]
    range: 24
    fov: 12
    sweep: {from: -10, to: 10, period: 48}
  # the upper walkway, from its west end: 96 steps
  - at: [1.5, 34.5]
    range: 22
    fov: 30
    sweep: {from: -25, to: 25, period: 96}
guards:
  # a steward, the south side of the concourse: 48 cells each way at 1, 96 steps
  - path: [[6.5, 3.5], [54.5, 3.5]]
    speed: 1
    mode: pingpong
    range: 6
    fov: 90
  # a steward, the north side of the concourse: 48 cells each way at 1, 96 steps
  - path: [[57.5, 7.5], [9.5, 7.5]]
    speed: 1
    mode: pingpong
    range: 6
    fov: 90
  # a steward, the second walkway: 48 cells each way at 1, 96 steps
  - path: [[4.5, 16.5], [52.5, 16.5]]
    speed: 1
    mode: pingpong
    range: 6
    fov: 90
  # a steward, the fourth walkway: 48 cells each way at 1, 96 steps
  - path: [[56.5, 24.5], [8.5, 24.5]]
    speed: 1
    mode: pingpong
    range: 6
    fov: 90
expect:
  solvable: true
