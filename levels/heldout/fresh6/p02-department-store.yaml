# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# p02 -- a department store after closing: stockroom, shop floor, staff corridor, jewellery room.
# The player starts in the stockroom (south-west) and must reach the safe in the jewellery room in the
# north-east. The shop floor has six double rows of shelves, split by a wide cross aisle. A floorwalker
# laps the shop floor round the shelves anticlockwise at full speed, and a second guard walks the cross
# aisle east and back west at half speed, under a camera at its west end that sweeps along the aisle.
# Behind the north wall a staff corridor, entered by three gaps, runs east to the jewellery room's
# back door; a camera at its west end sweeps along it. Inside the jewellery room a camera in the
# north-west corner, by the back door, sweeps the room round the display cases. Tests crossing a patrolled aisle between
# shelves, dodging a full-speed lap that comes from behind, a long swept corridor, and a swept room.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  33 ##################################################
#  32 #.......................................#C.......#
#  31 #..........C.....................................#
#  30 #.......................................#.....G..#
#  29 #.......................................#........#
#  28 #..........##.###########.###########.###..##....#
#  27 #.......................................#..##....#
#  26 #......##...............................#........#
#  25 #......##...............................#.....#..#
#  24 #..............#...#...#...#...#...#....#........#
#  23 #..............#...#...#...#...#...#....#..##....#
#  22 #..............#...#...#...#...#...#....#..##....#
#  21 #..####........#...#...#...#...#...#.............#
#  20 #..####........#...#...#...#...#...#....#........#
#  19 #..####........#...#...#...#...#...#....#........#
#  18 #..............#...#...#...#...#...#....#........#
#  17 #............C..........................##########
#  16 #.......................................##########
#  15 #............g..........................##########
#  14 #..####.................................##########
#  13 #..####.................................##########
#  12 #..####........#...#...#...#...#...#....##########
#  11 #..............#...#...#...#...#...#....##########
#  10 #..............#...#...#...#...#...#....##########
#   9 #..............#...#...#...#...#...#....##########
#   8 #..............#...#...#...#...#...#....##########
#   7 ###########....#...#...#...#...#...#....##########
#   6 #.........#....#...#...#...#...#...#....##########
#   5 #.........#....#...#...#...#...#...#....##########
#   4 #.........#....#...#...#...#...#...#....##########
#   3 #.......................................##########
#   2 #..S......#.g...........................##########
#   1 #.........#.............................##########
#   0 ##################################################
#     01234567890123456789012345678901234567890123456789
version: 1
name: p02-department-store
size: [50, 34]
horizon: 1000
start: {at: [3.5, 2.5], heading: east}
goal: {at: [46.5, 30.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 50, 1]
  - rect: [0, 1, 1, 33]
  - rect: [10, 1, 1, 2]
  - rect: [40, 1, 10, 17]
  - rect: [10, 4, 1, 4]
  - rect: [15, 4, 1, 9]
  - rect: [19, 4, 1, 9]
  - rect: [23, 4, 1, 9]
  - rect: [27, 4, 1, 9]
  - rect: [31, 4, 1, 9]
  - rect: [35, 4, 1, 9]
  - rect: [1, 7, 9, 1]
  - rect: [3, 12, 4, 3]
  - rect: [15, 18, 1, 7]
  - rect: [19, 18, 1, 7]
  - rect: [23, 18, 1, 7]
  - rect: [27, 18, 1, 7]
  - rect: [31, 18, 1, 7]
  - rect: [35, 18, 1, 7]
  - rect: [40, 18, 1, 3]
  - rect: [49, 18, 1, 16]
  - rect: [3, 19, 4, 3]
  - rect: [40, 22, 1, 9]
  - rect: [43, 22, 2, 2]
  - rect: [7, 25, 2, 2]
  - rect: [46, 25, 1, 1]
  - rect: [43, 27, 2, 2]
  - rect: [11, 28, 2, 1]
  - rect: [14, 28, 11, 1]
  - rect: [26, 28, 11, 1]
  - rect: [38, 28, 2, 1]
  - rect: [40, 32, 1, 2]
  - rect: [1, 33, 39, 1]
  - rect: [41, 33, 8, 1]
cameras:
  # the cross aisle, from its west end, sweeping along it: 50 steps
  - at: [13.5, 17.5]
    range: 12
    fov: 30
    sweep: {from: -40, to: 40, period: 50}
  # the staff corridor, from its west end, sweeping along it: 100 steps
  - at: [11.5, 31.5]
    range: 16
    fov: 24
    sweep: {from: -15, to: 15, period: 100}
  # the jewellery room, from its north-west corner, south to east and back: 50 steps
  - at: [41.5, 32.5]
    range: 14
    fov: 50
    sweep: {from: 270, to: 360, period: 50}
guards:
  # the floorwalker, round the shop floor at full speed: 100 cells at 1, 100 steps
  - path: [[12.5, 2.5], [38.5, 2.5], [38.5, 26.5], [12.5, 26.5]]
    speed: 1
    mode: loop
    range: 5
    fov: 90
  # a guard on the cross aisle, east and back west at half speed: 25 cells each way at 0.5, 100 steps
  - path: [[13.5, 15.5], [38.5, 15.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
