# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh 5 -- an office floor: four offices round a cross of hallways, with doors.
# Two hallways two cells wide cross in the middle; an office fills each quarter, the south-west
# one split in two. The player starts in the west half of the south-west office and must reach
# the east end of the north-east office, whose desks fill its middle. A guard walks the east-west
# hallway back and forth at full speed; a camera at the crossing turns full circle and back; a
# static camera at the north end of the north-south hallway looks down it; a guard circles the
# desks in the north-east office. Every office has two doors, so there are several ways: through
# the south-east office and the hallway door of the target office, or through the north-west
# office and the north-south hallway. Tests choosing doors and timing crossings. Target to the
# north-east. Fair: every enemy can be seen from a door before stepping through it.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  27 ########################################
#  26 #.................#C.#.................#
#  25 #.................#....g...............#
#  24 #.................#....................#
#  23 #.................#..#...#########.....#
#  22 #....................#...#########.....#
#  21 #....................#...#########...G.#
#  20 #.................#..#...#########.....#
#  19 #.................#..#...#########.....#
#  18 #.................#..#.................#
#  17 #.................#..#.................#
#  16 #.................#..#.................#
#  15 ######..###########..######..###########
#  14 #...................C..................#
#  13 #.g....................................#
#  12 ####..######..#####..############..#####
#  11 #........#........#..#.................#
#  10 #........#........#..#.................#
#   9 #.................#..#.................#
#   8 #.................#....................#
#   7 #........#........#....................#
#   6 #........#........#..#.................#
#   5 #........#...........#.................#
#   4 #........#...........#.................#
#   3 #........#........#..#.................#
#   2 #......S.#........#..#.................#
#   1 #........#........#..#.................#
#   0 ########################################
#     0123456789012345678901234567890123456789
version: 1
name: f05-office-floor
size: [40, 28]
horizon: 1000
start: {at: [7.5, 2.5], heading: east}
goal: {at: [37.5, 21.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 40, 1]
  - rect: [0, 1, 1, 27]
  - rect: [9, 1, 1, 7]
  - rect: [18, 1, 1, 3]
  - rect: [21, 1, 1, 6]
  - rect: [39, 1, 1, 27]
  - rect: [18, 6, 1, 7]
  - rect: [21, 9, 1, 4]
  - rect: [9, 10, 1, 3]
  - rect: [1, 12, 3, 1]
  - rect: [6, 12, 3, 1]
  - rect: [10, 12, 2, 1]
  - rect: [14, 12, 4, 1]
  - rect: [22, 12, 11, 1]
  - rect: [35, 12, 4, 1]
  - rect: [1, 15, 5, 1]
  - rect: [8, 15, 11, 1]
  - rect: [21, 15, 6, 1]
  - rect: [29, 15, 10, 1]
  - rect: [18, 16, 1, 5]
  - rect: [21, 16, 1, 8]
  - rect: [25, 19, 9, 5]
  - rect: [18, 23, 1, 5]
  - rect: [21, 26, 1, 2]
  - rect: [1, 27, 17, 1]
  - rect: [19, 27, 2, 1]
  - rect: [22, 27, 17, 1]
cameras:
  # at the crossing, turning full circle and back
  - at: [20.5, 14.5]
    range: 8
    fov: 40
    sweep: {from: 0, to: 360, period: 80}
  # the north end of the north-south hallway, looking down it
  - at: [19.5, 26.5]
    range: 8
    fov: 30
    heading: 270
guards:
  # the east-west hallway at full speed: 30 cells each way, 60 steps
  - path: [[2.5, 13.5], [32.5, 13.5]]
    speed: 1.0
    mode: pingpong
    range: 4
    fov: 90
  # round the desks in the north-east office, clockwise: 40 cells, 80 steps
  - path: [[23.5, 25.5], [35.5, 25.5], [35.5, 17.5], [23.5, 17.5]]
    speed: 0.5
    range: 4
    fov: 90
expect:
  solvable: true
