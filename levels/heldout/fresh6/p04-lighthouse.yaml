# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# p04 -- a lighthouse on a rock: boathouse, lamp tower, rocks, the keeper's cottage.
# The player lands in the boathouse (south-west) and must reach the logbook in the keeper's cottage
# (north-east). In the middle stands the lamp tower; its lamp (a camera with a long narrow beam) turns
# full circle and back, and shines out only through the four windows of the lamp room, so four beams
# sweep the rock. The keeper walks round the tower at half speed, and a watchman walks the jetty along
# the south shore east and back west. The rocks cast the only shadows. Tests timing beams that sweep
# across open ground, and moving from shadow to shadow while a guard circles the middle.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  21 ################################
#  20 #......................#.......#
#  19 #......................#....G..#
#  18 #...#..........##....#.#.......#
#  17 #...#................#.#..##...#
#  16 #.......##.....................#
#  15 #......................#.......#
#  14 #......................#.......#
#  13 #...........###.###....#########
#  12 #..##.......#.....#............#
#  11 #..##.......#.....#............#
#  10 #........#.....C........#......#
#   9 #........#..#.....#.....#......#
#   8 #...........#.....#.....#......#
#   7 #...........###.###............#
#   6 ########...................##..#
#   5 #......#..g................##..#
#   4 #...................###........#
#   3 #......#.......................#
#   2 #.S....#..g....................#
#   1 #......#.......................#
#   0 ################################
#     01234567890123456789012345678901
version: 1
name: p04-lighthouse
size: [32, 22]
horizon: 1000
start: {at: [2.5, 2.5], heading: north}
goal: {at: [28.5, 19.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 32, 1]
  - rect: [0, 1, 1, 21]
  - rect: [7, 1, 1, 3]
  - rect: [31, 1, 1, 21]
  - rect: [20, 4, 3, 1]
  - rect: [7, 5, 1, 2]
  - rect: [27, 5, 2, 2]
  - rect: [1, 6, 6, 1]
  - rect: [12, 7, 3, 1]
  - rect: [16, 7, 3, 1]
  - rect: [12, 8, 1, 2]
  - rect: [18, 8, 1, 2]
  - rect: [24, 8, 1, 3]
  - rect: [9, 9, 1, 2]
  - rect: [3, 11, 2, 2]
  - rect: [12, 11, 1, 3]
  - rect: [18, 11, 1, 3]
  - rect: [13, 13, 2, 1]
  - rect: [16, 13, 2, 1]
  - rect: [23, 13, 8, 1]
  - rect: [23, 14, 1, 2]
  - rect: [8, 16, 2, 1]
  - rect: [4, 17, 1, 2]
  - rect: [21, 17, 1, 2]
  - rect: [23, 17, 1, 5]
  - rect: [26, 17, 2, 1]
  - rect: [15, 18, 2, 1]
  - rect: [1, 21, 22, 1]
  - rect: [24, 21, 7, 1]
cameras:
  # the lamp, full circle and back, seen only through the windows: 96 steps
  - at: [15.5, 10.5]
    range: 16
    fov: 30
    sweep: {from: 0, to: 360, period: 96}
guards:
  # the keeper, round the tower at half speed: 40 cells at 0.5, 80 steps
  - path: [[10.5, 5.5], [20.5, 5.5], [20.5, 15.5], [10.5, 15.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # the watchman on the jetty, east and back west: 18 cells each way at 0.75, 48 steps
  - path: [[10.5, 2.5], [28.5, 2.5]]
    speed: 0.75
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
