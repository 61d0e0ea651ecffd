# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# n04 -- an embassy at night: motor court, courtyard, chancery lobby and the ambassador's office.
# The player starts in the kitchen yard (south-west) and must reach the ambassador's office at the
# east end of the chancery (north-east). The kitchen yard has two doors: north into the service lane
# along the west wall, where a patrol walks north and back south at full speed, and east into the
# motor court, where the gate sentry stands in the gatehouse facing north over two parked cars. The
# formal courtyard between the motor court and the chancery is entered by two gaps in the motor
# court's north wall or by a side gate from the service lane; eight planters and two flagpoles are
# its cover, a marine walks round it anticlockwise at full speed and two cameras on the chancery's
# facade sweep it from its north corners. The chancery's door in the middle of the facade opens into
# the lobby, where a guard walks east and back west at half speed among eight pillars; the lobby's
# west door opens off the service lane and its east door into the office. The office also has a
# garden door, reached through the east garden, where a dog handler walks clockwise round the olive
# trees at quarter speed under a camera over that door sweeping north, west and south. Tests the
# fixed cone of a stationary guard, crossing an open courtyard between two sweeping cameras and a
# fast looping guard, a fast patrol in a lane and three ways into the office. Target to the north-
# east. Meant to be fair: every enemy can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  33 ########################################################
#  32 #........#...................................#.........#
#  31 #........#.....#.....#...........#.....#.....#.........#
#  30 #........#...................................#.....G...#
#  29 #...........g..........................................#
#  28 #........#...................................#..####...#
#  27 #........#.....#.....#...........#.....#.....#.........#
#  26 #........#...................................#.........#
#  25 #........##################.######################.#####
#  24 #........#C.................................C.#........#
#  23 #........#...............#....#...............#.......C#
#  22 #........#....................................#..#.....#
#  21 #........#....................................#........#
#  20 #........#....................................#........#
#  19 #........#......###....###.....###...###......#.....#..#
#  18 #........#......###....###.....###...###......#........#
#  17 #........#....................................#........#
#  16 #.............................................#........#
#  15 #........#....................................#........#
#  14 #........#......###....###.....###...###......#........#
#  13 #........#......###....###.....###...###......#........#
#  12 #........#....................................#..#.....#
#  11 #........#....................................#........#
#  10 #........#...g................................#........#
#   9 #........#....................................#.....#..#
#   8 #...g....#####..##############..###############........#
#   7 ####.#####....................................#........#
#   6 #........#....................................#........#
#   5 #........#....................................#..#.....#
#   4 #........#...####.................####.................#
#   3 #............####.................####........#........#
#   2 #.S......#....................................#g.......#
#   1 #........#..............g.....................#........#
#   0 ########################################################
#     01234567890123456789012345678901234567890123456789012345
version: 1
name: n04-embassy-courtyard
size: [56, 34]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [51.5, 30.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 56, 1]
  - rect: [0, 1, 1, 33]
  - rect: [9, 1, 1, 2]
  - rect: [46, 1, 1, 3]
  - rect: [55, 1, 1, 33]
  - rect: [13, 3, 4, 2]
  - rect: [34, 3, 4, 2]
  - rect: [9, 4, 1, 12]
  - rect: [46, 5, 1, 21]
  - rect: [49, 5, 1, 1]
  - rect: [1, 7, 3, 1]
  - rect: [5, 7, 4, 1]
  - rect: [10, 8, 4, 1]
  - rect: [16, 8, 14, 1]
  - rect: [32, 8, 14, 1]
  - rect: [52, 9, 1, 1]
  - rect: [49, 12, 1, 1]
  - rect: [16, 13, 3, 2]
  - rect: [23, 13, 3, 2]
  - rect: [31, 13, 3, 2]
  - rect: [37, 13, 3, 2]
  - rect: [9, 17, 1, 12]
  - rect: [16, 18, 3, 2]
  - rect: [23, 18, 3, 2]
  - rect: [31, 18, 3, 2]
  - rect: [37, 18, 3, 2]
  - rect: [52, 19, 1, 1]
  - rect: [49, 22, 1, 1]
  - rect: [25, 23, 1, 1]
  - rect: [30, 23, 1, 1]
  - rect: [10, 25, 17, 1]
  - rect: [28, 25, 18, 1]
  - rect: [47, 25, 3, 1]
  - rect: [51, 25, 4, 1]
  - rect: [45, 26, 1, 3]
  - rect: [15, 27, 1, 1]
  - rect: [21, 27, 1, 1]
  - rect: [33, 27, 1, 1]
  - rect: [39, 27, 1, 1]
  - rect: [48, 28, 4, 1]
  - rect: [9, 30, 1, 4]
  - rect: [45, 30, 1, 4]
  - rect: [15, 31, 1, 1]
  - rect: [21, 31, 1, 1]
  - rect: [33, 31, 1, 1]
  - rect: [39, 31, 1, 1]
  - rect: [1, 33, 8, 1]
  - rect: [10, 33, 35, 1]
  - rect: [46, 33, 9, 1]
cameras:
  # on the chancery facade, west corner, sweeping the courtyard: 60 steps
  - at: [10.5, 24.5]
    range: 10
    fov: 50
    sweep: {from: 270, to: 360, period: 60}
  # on the chancery facade, east corner, sweeping the courtyard: 40 steps
  - at: [44.5, 24.5]
    range: 10
    fov: 50
    sweep: {from: 270, to: 180, period: 40}
  # over the office's garden door, sweeping the garden north, west and south: 60 steps
  - at: [54.5, 23.5]
    range: 7
    fov: 50
    sweep: {from: 90, to: 270, period: 60}
guards:
  # the gate sentry, in the gatehouse, facing the motor court
  - path: [[24.5, 1.5]]
    heading: 90
    range: 5
    fov: 90
  # a marine, round the courtyard anticlockwise at full speed: 80 cells at 1.0, 80 steps
  - path: [[13.5, 10.5], [41.5, 10.5], [41.5, 22.5], [13.5, 22.5]]
    speed: 1.0
    mode: loop
    range: 5
    fov: 90
  # the lobby guard, the chancery lobby east and back west at half speed: 30 cells each way at 0.5,
  #   120 steps
  - path: [[12.5, 29.5], [42.5, 29.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # a patrol, the service lane north and back south at full speed: 24 cells each way at 1.0, 48
  #   steps
  - path: [[4.5, 8.5], [4.5, 32.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # a dog handler, round the garden clockwise at quarter speed: 40 cells at 0.25, 160 steps
  - path: [[47.5, 2.5], [47.5, 16.5], [53.5, 16.5], [53.5, 2.5]]
    speed: 0.25
    mode: loop
    range: 5
    fov: 90
expect:
  solvable: true
