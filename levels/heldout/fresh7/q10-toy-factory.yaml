# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# q10 -- a toy factory before Christmas, night shift: three conveyor lines run north-south across
# the floor, each with two crossings. The player starts in the locker room (north-west) and must
# reach the foreman's office (south-east). The first lane is walked end to end and back by a packer
# at full speed, the second by one at half speed, and the floor manager circles the south end of the
# east lane, passing the office door, at full speed. Cameras sweep the east lane from its north end
# and the south aisle from under the first conveyor, and one inside the office sweeps over its door.
# Tests crossings that need waiting for a gap, a full-speed guard coming up a lane from behind, and
# a watched goal room.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  37 ##############################################
#  36 #......#.....................................#
#  35 #.S....#..................C..................#
#  34 #......#.....................................#
#  33 #.####.#..............g......................#
#  32 #......#..#.......#.......#..................#
#  31 #......#..#.......#.......#..................#
#  30 ####.###..#.......#.......#...###............#
#  29 #.........#.......#.......#...###............#
#  28 #.........###.....#.....###..................#
#  27 #.........###.....#.....###..................#
#  26 #.........#.......#.......#..................#
#  25 #.........#.......#.......#............###...#
#  24 #.........#.......#.......#............###...#
#  23 #............................................#
#  22 #............................................#
#  21 #.........#.......#.......#..................#
#  20 #.........#.......#.......#...###............#
#  19 #.####....#.......#.......#...###............#
#  18 #.####....###.....###.....#..................#
#  17 #.........###.....###.....#..................#
#  16 #.........#.......###.....#.............###..#
#  15 #.........#.......#.......#.............###..#
#  14 #.........#.......#.......#..................#
#  13 #............................................#
#  12 #............................................#
#  11 #.........#.......#.......#..................#
#  10 #.........#.......#.......#...###............#
#   9 #.........#.......#.......#...###....#########
#   8 #.........###.....#.......#..........#......C#
#   7 #.........###.....###.....#..........#.......#
#   6 #.........#.......###.....#..........#....G..#
#   5 #.........#.......#.......#.............#....#
#   4 #.........#.......#.......#..........#..#....#
#   3 #.............g.............g........#..#....#
#   2 #.........C..........................#..#....#
#   1 #....................................#.......#
#   0 ##############################################
#     0123456789012345678901234567890123456789012345
version: 1
name: q10-toy-factory
size: [46, 38]
horizon: 1000
start: {at: [2.5, 35.5], heading: south}
goal: {at: [42.5, 6.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 46, 1]
  - rect: [0, 1, 1, 29]
  - rect: [37, 1, 1, 4]
  - rect: [45, 1, 1, 8]
  - rect: [40, 2, 1, 4]
  - rect: [10, 4, 1, 3]
  - rect: [18, 4, 1, 2]
  - rect: [26, 4, 1, 8]
  - rect: [18, 6, 3, 2]
  - rect: [37, 6, 1, 3]
  - rect: [10, 7, 3, 2]
  - rect: [18, 8, 1, 4]
  - rect: [10, 9, 1, 3]
  - rect: [30, 9, 3, 2]
  - rect: [37, 9, 9, 1]
  - rect: [45, 10, 1, 27]
  - rect: [10, 14, 1, 3]
  - rect: [18, 14, 1, 2]
  - rect: [26, 14, 1, 8]
  - rect: [40, 15, 3, 2]
  - rect: [18, 16, 3, 3]
  - rect: [10, 17, 3, 2]
  - rect: [2, 18, 4, 2]
  - rect: [10, 19, 1, 3]
  - rect: [18, 19, 1, 3]
  - rect: [30, 19, 3, 2]
  - rect: [10, 24, 1, 3]
  - rect: [18, 24, 1, 9]
  - rect: [26, 24, 1, 3]
  - rect: [39, 24, 3, 2]
  - rect: [10, 27, 3, 2]
  - rect: [24, 27, 3, 2]
  - rect: [10, 29, 1, 4]
  - rect: [26, 29, 1, 4]
  - rect: [30, 29, 3, 2]
  - rect: [0, 30, 4, 1]
  - rect: [5, 30, 3, 1]
  - rect: [0, 31, 1, 6]
  - rect: [7, 31, 1, 6]
  - rect: [2, 33, 4, 1]
  - rect: [0, 37, 46, 1]
cameras:
  # over the end of the third conveyor, down the east lane, left and right: 60 steps
  - at: [26.5, 35.5]
    range: 9
    fov: 30
    sweep: {from: 240, to: 300, period: 60}
  # under the first conveyor, over the south aisle and the first lane: 60 steps
  - at: [10.5, 2.5]
    range: 8
    fov: 40
    sweep: {from: 20, to: 90, period: 60}
  # the foreman's office, from its north-east corner over the door: 48 steps
  - at: [44.5, 8.5]
    range: 6
    fov: 50
    sweep: {from: 180, to: 270, period: 48}
guards:
  # the first-lane packer, up and down at full speed: 30 cells each way, 60 steps
  - path: [[14.5, 3.5], [14.5, 33.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # the second-lane packer at half speed: 24 cells each way, 96 steps
  - path: [[22.5, 33.5], [22.5, 9.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # the floor manager, round the south end of the east lane, past the office door, at full speed: 40 cells, 40 steps
  - path: [[28.5, 3.5], [35.5, 3.5], [35.5, 16.5], [28.5, 16.5]]
    speed: 1.0
    mode: loop
    range: 5
    fov: 90
expect:
  solvable: true
