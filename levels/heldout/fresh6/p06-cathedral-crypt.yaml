# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# p06 -- a cathedral crypt: a forest of pillars, ossuary niches, the reliquary.
# The player comes down the stair into the north-west corner and must reach the relic on the altar
# of the reliquary, a walled chapel in the south-east corner with one door in its north wall. The crypt
# is a grid of square pillars with aisles four cells wide; the north and south walls have niches two
# cells deep. A sexton walks the north aisle, under the niches, east and back west at full speed; one
# monk circles a ring of pillars anticlockwise at full speed, another circles a ring further south
# clockwise at half speed, and a camera in the north-east corner sweeps the crypt diagonally. Tests a
# pillared gallery with two guards circling in opposite directions at different speeds, hiding in
# niches from a guard who walks the wall, and reaching a one-door room.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  31 ################################################
#  30 #S.#############################################
#  29 #..#######.#####.#####.#####.#####.#####.#######
#  28 #..#######.#####.#####.#####.#####.#####.#######
#  27 #.............................................C#
#  26 #........g.....................................#
#  25 #.....##....##....##....##....##....##....##...#
#  24 #.....##....##....##....##....##....##....##...#
#  23 #..............................................#
#  22 #..............................................#
#  21 #..............................................#
#  20 #..............................................#
#  19 #.....##....##....##....##....##....##....##...#
#  18 #.....##....##....##....##....##....##....##...#
#  17 #..............................................#
#  16 #..............................................#
#  15 #..............................................#
#  14 #..............................................#
#  13 #.....##....##....##....##....##....##....##...#
#  12 #.....##....##....##....##....##....##....##...#
#  11 #..............................................#
#  10 #........g............................####.#####
#   9 #.....................................#.......##
#   8 #.....................................#.....G.##
#   7 #.....##....##....##....##....##....###.......##
#   6 #.....##....##....##....##....##....###....#..##
#   5 #.....................................#....#..##
#   4 #..............g......................#.......##
#   3 #.....................................##########
#   2 #######.#####.#####.#####.#####.################
#   1 #######.#####.#####.#####.#####.################
#   0 ################################################
#     012345678901234567890123456789012345678901234567
version: 1
name: p06-cathedral-crypt
size: [48, 32]
horizon: 1000
start: {at: [1.5, 30.5], heading: south}
goal: {at: [44.5, 8.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 48, 1]
  - rect: [0, 1, 7, 2]
  - rect: [8, 1, 5, 2]
  - rect: [14, 1, 5, 2]
  - rect: [20, 1, 5, 2]
  - rect: [26, 1, 5, 2]
  - rect: [32, 1, 16, 2]
  - rect: [0, 3, 1, 29]
  - rect: [38, 3, 10, 1]
  - rect: [38, 4, 1, 7]
  - rect: [46, 4, 2, 7]
  - rect: [43, 5, 1, 2]
  - rect: [6, 6, 2, 2]
  - rect: [12, 6, 2, 2]
  - rect: [18, 6, 2, 2]
  - rect: [24, 6, 2, 2]
  - rect: [30, 6, 2, 2]
  - rect: [36, 6, 2, 2]
  - rect: [39, 10, 3, 1]
  - rect: [43, 10, 3, 1]
  - rect: [47, 11, 1, 21]
  - rect: [6, 12, 2, 2]
  - rect: [12, 12, 2, 2]
  - rect: [18, 12, 2, 2]
  - rect: [24, 12, 2, 2]
  - rect: [30, 12, 2, 2]
  - rect: [36, 12, 2, 2]
  - rect: [42, 12, 2, 2]
  - rect: [6, 18, 2, 2]
  - rect: [12, 18, 2, 2]
  - rect: [18, 18, 2, 2]
  - rect: [24, 18, 2, 2]
  - rect: [30, 18, 2, 2]
  - rect: [36, 18, 2, 2]
  - rect: [42, 18, 2, 2]
  - rect: [6, 24, 2, 2]
  - rect: [12, 24, 2, 2]
  - rect: [18, 24, 2, 2]
  - rect: [24, 24, 2, 2]
  - rect: [30, 24, 2, 2]
  - rect: [36, 24, 2, 2]
  - rect: [42, 24, 2, 2]
  - rect: [3, 28, 7, 4]
  - rect: [11, 28, 5, 4]
  - rect: [17, 28, 5, 4]
  - rect: [23, 28, 5, 4]
  - rect: [29, 28, 5, 4]
  - rect: [35, 28, 5, 4]
  - rect: [41, 28, 6, 4]
  - rect: [10, 30, 1, 2]
  - rect: [16, 30, 1, 2]
  - rect: [22, 30, 1, 2]
  - rect: [28, 30, 1, 2]
  - rect: [34, 30, 1, 2]
  - rect: [40, 30, 1, 2]
  - rect: [1, 31, 2, 1]
cameras:
  # the north-east corner, sweeping west to south and back: 96 steps
  - at: [46.5, 27.5]
    range: 16
    fov: 36
    sweep: {from: 180, to: 270, period: 96}
guards:
  # the sexton, the north aisle east and back west at full speed: 32 cells each way at 1, 64 steps
  - path: [[9.5, 26.5], [41.5, 26.5]]
    speed: 1
    mode: pingpong
    range: 5
    fov: 90
  # a monk, round the inner pillars anticlockwise at full speed: 72 cells at 1, 72 steps
  - path: [[9.5, 10.5], [33.5, 10.5], [33.5, 22.5], [9.5, 22.5]]
    speed: 1
    mode: loop
    range: 5
    fov: 90
  # a monk, round the southern pillars clockwise at half speed: 48 cells at 0.5, 96 steps
  - path: [[15.5, 4.5], [15.5, 16.5], [27.5, 16.5], [27.5, 4.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
expect:
  solvable: true
