# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# p08 -- a pharmacy distribution warehouse at night: racking, packing benches, the drugs cage.
# The player starts in the night office (north-west) and must reach the controlled-drugs safe in the
# locked cage in the north-east corner, whose one door faces west. Four long rows of racking fill the
# south of the floor, with one cross gap through the middle two. A forklift laps the racking
# anticlockwise at full speed and a picker walks the middle aisle east and back west at half speed;
# a camera on the goods-in side sweeps the aisle ends. North of the racking a supervisor walks along
# the packing benches east and back west at full speed, and a camera inside the cage sweeps it.
# Tests waiting in a rack aisle for a full-speed lap to pass, timing a slow guard in a long aisle,
# and slipping through a swept cage door.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  29 ##############################################
#  28 #.....#.........##....................#....GC#
#  27 #.S...#...............................#..#...#
#  26 #.....#.............####..............#..#...#
#  25 #.....#...g...........................#......#
#  24 #.....#.....###.............###..............#
#  23 #.....#.....###.............###.......#......#
#  22 ###.###...............................#..##..#
#  21 #.....................................#......#
#  20 #.....................................########
#  19 #............................................#
#  18 #............................................#
#  17 #.......#############################........#
#  16 #............................................#
#  15 #............................................#
#  14 #............................................#
#  13 #.......##############.##############........#
#  12 #............................................#
#  11 #.......g..............................C.....#
#  10 #............................................#
#   9 #.......##############.##############......###
#   8 #..........................................###
#   7 #............................................#
#   6 #............................................#
#   5 #.......#############################........#
#   4 #.......................................##...#
#   3 #.....g.................................##...#
#   2 #.......................................##...#
#   1 #............................................#
#   0 ##############################################
#     0123456789012345678901234567890123456789012345
version: 1
name: p08-pharmacy-warehouse
size: [46, 30]
horizon: 1000
start: {at: [2.5, 27.5], heading: south}
goal: {at: [43.5, 28.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 46, 1]
  - rect: [0, 1, 1, 29]
  - rect: [45, 1, 1, 29]
  - rect: [40, 2, 2, 3]
  - rect: [8, 5, 29, 1]
  - rect: [43, 8, 2, 2]
  - rect: [8, 9, 14, 1]
  - rect: [23, 9, 14, 1]
  - rect: [8, 13, 14, 1]
  - rect: [23, 13, 14, 1]
  - rect: [8, 17, 29, 1]
  - rect: [38, 20, 7, 1]
  - rect: [38, 21, 1, 3]
  - rect: [1, 22, 2, 1]
  - rect: [4, 22, 3, 1]
  - rect: [41, 22, 2, 1]
  - rect: [6, 23, 1, 7]
  - rect: [12, 23, 3, 2]
  - rect: [28, 23, 3, 2]
  - rect: [38, 25, 1, 5]
  - rect: [20, 26, 4, 1]
  - rect: [41, 26, 1, 2]
  - rect: [16, 28, 2, 2]
  - rect: [1, 29, 5, 1]
  - rect: [7, 29, 9, 1]
  - rect: [18, 29, 20, 1]
  - rect: [39, 29, 6, 1]
cameras:
  # the aisle ends, from the goods-in side: 48 steps
  - at: [39.5, 11.5]
    range: 14
    fov: 40
    sweep: {from: 150, to: 210, period: 48}
  # inside the cage, from its north-east corner: 48 steps
  - at: [44.5, 28.5]
    range: 8
    fov: 60
    sweep: {from: 180, to: 270, period: 48}
guards:
  # the forklift, round the racking at full speed: 96 cells at 1, 96 steps
  - path: [[6.5, 3.5], [38.5, 3.5], [38.5, 19.5], [6.5, 19.5]]
    speed: 1
    mode: loop
    range: 5
    fov: 90
  # a picker, the middle aisle east and back west at half speed: 24 cells each way at 0.5, 96 steps
  - path: [[8.5, 11.5], [32.5, 11.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # the supervisor, along the packing benches at full speed: 24 cells each way at 1, 48 steps
  - path: [[10.5, 25.5], [34.5, 25.5]]
    speed: 1
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
