# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# k07 -- a mansion: a ballroom with pillars, a staircase hall and a library.
# The player starts in the foyer (south-west) and must reach the desk in the north-west corner of
# the library. The only way is east through the ballroom (eight pillars, a guard circling it
# between the pillars and the walls), north through its door into the staircase hall (the grand
# staircase fills its middle, a camera in the south-west corner, beside the library door, sweeps
# the hall) and west through the library door, where a guard paces the east aisle and the shelves
# make a serpentine. Tests hiding behind pillars from a circling guard, crossing a swept hall
# round a big obstacle and working along shelves. Target to the north-west. Fair: every enemy can
# be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  35 ##################################################
#  34 #......................#.........................#
#  33 #.G....................#.........................#
#  32 #......................#.........................#
#  31 ################.......#....................####.#
#  30 #......................#.........................#
#  29 #......................#.....#############.......#
#  28 #..###############.....#.....#############.......#
#  27 #......................#.....#############.......#
#  26 #......................#......############.......#
#  25 ################.......#.....#############.......#
#  24 #......................#.....#############.......#
#  23 #......................#.....#############.......#
#  22 #..###############...............................#
#  21 #................................................#
#  20 #...................g..#.........................#
#  19 #......................#C........................#
#  18 ######################################..##########
#  17 #..............#.................................#
#  16 #..............#.................................#
#  15 #..............#.................................#
#  14 #...###........#.................................#
#  13 #..............#....##.....##.....##.....##......#
#  12 #.........##...#....##.....##.....##.....##......#
#  11 #.........##...#.................................#
#  10 #..............#.................................#
#   9 #..............#.................................#
#   8 #..............#.................................#
#   7 #..............#....##.....##.....##.....##......#
#   6 #...##..............##.....##.....##.....##......#
#   5 #...##...........................................#
#   4 #..............#.................................#
#   3 #..............#..g..............................#
#   2 #..S...........#.................................#
#   1 #..............#.................................#
#   0 ##################################################
#     01234567890123456789012345678901234567890123456789
version: 1
name: k07-mansion
size: [50, 36]
horizon: 1000
start: {at: [3.5, 2.5], heading: east}
goal: {at: [2.5, 33.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 50, 1]
  - rect: [0, 1, 1, 35]
  - rect: [15, 1, 1, 4]
  - rect: [49, 1, 1, 35]
  - rect: [4, 5, 2, 2]
  - rect: [20, 6, 2, 2]
  - rect: [27, 6, 2, 2]
  - rect: [34, 6, 2, 2]
  - rect: [41, 6, 2, 2]
  - rect: [15, 7, 1, 12]
  - rect: [10, 11, 2, 2]
  - rect: [20, 12, 2, 2]
  - rect: [27, 12, 2, 2]
  - rect: [34, 12, 2, 2]
  - rect: [41, 12, 2, 2]
  - rect: [4, 14, 3, 1]
  - rect: [1, 18, 14, 1]
  - rect: [16, 18, 22, 1]
  - rect: [40, 18, 9, 1]
  - rect: [23, 19, 1, 2]
  - rect: [3, 22, 15, 1]
  - rect: [23, 23, 1, 13]
  - rect: [29, 23, 13, 3]
  - rect: [1, 25, 15, 1]
  - rect: [30, 26, 12, 4]
  - rect: [29, 27, 1, 3]
  - rect: [3, 28, 15, 1]
  - rect: [1, 31, 15, 1]
  - rect: [44, 31, 4, 1]
  - rect: [1, 35, 22, 1]
  - rect: [24, 35, 25, 1]
cameras:
  # the stair hall's south-west corner, beside the library door, sweeping the hall: 52 steps
  - at: [24.5, 19.5]
    range: 10
    fov: 50
    sweep: {from: 0, to: 90, period: 52}
guards:
  # round the ballroom between the pillars and the walls, clockwise: 78 cells at 0.5, 156 steps
  - path: [[18.5, 3.5], [18.5, 15.5], [45.5, 15.5], [45.5, 3.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # the library's east aisle, north and south at half speed: 13 cells each way, 52 steps
  - path: [[20.5, 20.5], [20.5, 33.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
