# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# m03 -- a casino floor: slot banks, table pits, pillars and four cameras round the cage.
# The player slips out of the staff vestibule (south-west) and must reach the cashier's cage in
# the north-east corner, entered through its two-cell service window in the west wall. The floor
# holds banks of slot machines (south-west), a pit of six card tables (middle north) circled by
# the pit boss at half speed, roulette tables and pillars (east), and the open floor between. A
# floor walker paces the slot aisle east and back, a security guard walks the east aisle north and
# south at full speed. Four ceiling cameras watch: a dome over the middle of the floor turning
# full circle and back, one in the north-west and one in the south-east corner sweeping the floor,
# and one beside the cage window sweeping its approach. Tests reading several cameras at once,
# using tables and pillars as cover from a circling guard and timing the last dash to the window.
# Target to the north-east. Fair: every enemy can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  35 ########################################################
#  34 #C...........................................#.........#
#  33 #...........................##..............C#.........#
#  32 #...........................##...............#.........#
#  31 #.................g..........................#...#.G...#
#  30 #.......................................##.......#.....#
#  29 #....................###...###...###....##.......#.....#
#  28 #...........##.......###...###...###.........#.........#
#  27 #...........##...............................#.........#
#  26 #............................................###########
#  25 #....................###...###...###...................#
#  24 #....................###...###...###...................#
#  23 #....##...................................g............#
#  22 #....##................................................#
#  21 #..............................................###.....#
#  20 #..............................................###.....#
#  19 #...........##.................................###.....#
#  18 #...........##.........................................#
#  17 #...........................C..........................#
#  16 #...................................##.................#
#  15 #.....................##............##.................#
#  14 #.....................##.......................###.....#
#  13 #..............................................###.....#
#  12 #..............................................###.....#
#  11 #........g.............................................#
#  10 #......................................................#
#   9 #..........#...#...#...#...#...#.......................#
#   8 #..........#...#...#...#...#...#.......................#
#   7 #..........#...#...#...#...#...#....##.............##..#
#   6 ########...#...#...#...#...#...#....##.............##..#
#   5 #......#...............................................#
#   4 #......#...#...#...#...#...#...#.......................#
#   3 #..........#...#...#...#...#...#.......................#
#   2 #.S....#...#...#...#...#...#...#.......................#
#   1 #......#..............................................C#
#   0 ########################################################
#     01234567890123456789012345678901234567890123456789012345
version: 1
name: m03-casino-floor
size: [56, 36]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [51.5, 31.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 56, 1]
  - rect: [0, 1, 1, 35]
  - rect: [7, 1, 1, 2]
  - rect: [55, 1, 1, 35]
  - rect: [11, 2, 1, 3]
  - rect: [15, 2, 1, 3]
  - rect: [19, 2, 1, 3]
  - rect: [23, 2, 1, 3]
  - rect: [27, 2, 1, 3]
  - rect: [31, 2, 1, 3]
  - rect: [7, 4, 1, 3]
  - rect: [1, 6, 7, 1]
  - rect: [11, 6, 1, 4]
  - rect: [15, 6, 1, 4]
  - rect: [19, 6, 1, 4]
  - rect: [23, 6, 1, 4]
  - rect: [27, 6, 1, 4]
  - rect: [31, 6, 1, 4]
  - rect: [36, 6, 2, 2]
  - rect: [51, 6, 2, 2]
  - rect: [47, 12, 3, 3]
  - rect: [22, 14, 2, 2]
  - rect: [36, 15, 2, 2]
  - rect: [12, 18, 2, 2]
  - rect: [47, 19, 3, 3]
  - rect: [5, 22, 2, 2]
  - rect: [21, 24, 3, 2]
  - rect: [27, 24, 3, 2]
  - rect: [33, 24, 3, 2]
  - rect: [45, 26, 11, 1]
  - rect: [12, 27, 2, 2]
  - rect: [45, 27, 1, 2]
  - rect: [21, 28, 3, 2]
  - rect: [27, 28, 3, 2]
  - rect: [33, 28, 3, 2]
  - rect: [40, 29, 2, 2]
  - rect: [49, 29, 1, 3]
  - rect: [45, 31, 1, 5]
  - rect: [28, 32, 2, 2]
  - rect: [1, 35, 55, 1]
cameras:
  # the dome over the middle of the floor, full circle and back: 120 steps
  - at: [28.5, 17.5]
    range: 8
    fov: 60
    sweep: {from: 0, to: 360, period: 120}
  # the north-west corner, sweeping the floor: 80 steps
  - at: [1.5, 34.5]
    range: 10
    fov: 50
    sweep: {from: 270, to: 360, period: 80}
  # the south-east corner, sweeping the floor: 80 steps
  - at: [54.5, 1.5]
    range: 10
    fov: 50
    sweep: {from: 90, to: 180, period: 80}
  # beside the cage window, sweeping its approach: 60 steps
  - at: [44.5, 33.5]
    range: 9
    fov: 50
    sweep: {from: 200, to: 290, period: 60}
guards:
  # the pit boss, round the card tables clockwise at half speed: 60 cells at 0.5, 120 steps
  - path: [[18.5, 31.5], [38.5, 31.5], [38.5, 21.5], [18.5, 21.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # the floor walker, the slot aisle east and back at half speed: 30 cells each way at 0.5, 120
  #   steps
  - path: [[9.5, 11.5], [39.5, 11.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # security, the east aisle north and back at full speed: 20 cells each way at 1.0, 40 steps
  - path: [[42.5, 23.5], [42.5, 3.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
