# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# q01 -- a submarine pen at night: two flooded basins with a pier between them, a gantry over
# their north ends and a road along their south ends. The player starts in the crew locker room
# (south-west) and must reach the torpedo store behind the east wall (north-east). The basins can
# only be passed round their ends: along the south road, where the pier sentry walks down to the
# road and back at full speed, or over the gantry, where a walker goes the whole length and back at
# full speed under a sweeping camera. The east quay has its own half-speed sentry. The store has two
# doors, one from the east quay and one from the pump room (where a mechanic circles the pump), and a
# camera in its corner sweeping over both. Tests crossing the end of a fast patrol (wait for the
# sentry to turn back up the pier), hiding behind cradles and crates, and timing a watched goal room.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  35 ########################################################
#  34 #.......................#....C...............#.........#
#  33 #.......................#....................#.......C.#
#  32 #..g.........................................#.........#
#  31 #...........#.......................#........#.........#
#  30 #...........#.......................#........#....G....#
#  29 #.............######..........######.........#.........#
#  28 #.............######..........######.........#..#...#..#
#  27 #.............######..........######.........#..#...#..#
#  26 #...##........######..........######.........#..#...#..#
#  25 #...##........######..........######............#...#..#
#  24 #.............######..........######.........#..#...#..#
#  23 #.............######..........######.##......#..#...#..#
#  22 #.............######..........######.##......#.........#
#  21 #........##...######.##.......######.........#.........#
#  20 #........##...######.##.......######.........#.........#
#  19 #.............######..........######.........#####.#####
#  18 #.............######..........######.........#.........#
#  17 #.............######..........######......##.#.........#
#  16 #.............######..........######......##.#.........#
#  15 #...##........######.......##.######.........#.........#
#  14 #...##........######.......##.######.........#.........#
#  13 #.............######..........######.........#.........#
#  12 #.............######..........######.........#.........#
#  11 #.............######..........######.##......#.........#
#  10 #.............######.##.......######.##......#...###...#
#   9 ##.#######....######.##.......######.........#...###...#
#   8 #........#....######..........######.........#...###...#
#   7 #........#....######..........######.........#.........#
#   6 #..####..#....######..........######.........#.g.......#
#   5 #........#...................................#.........#
#   4 #........#..............g...............g..............#
#   3 #..####..#...................................#.........#
#   2 #........#...................................#.........#
#   1 #..S.....#...................................#.........#
#   0 ########################################################
#     01234567890123456789012345678901234567890123456789012345
version: 1
name: q01-submarine-pen
size: [56, 36]
horizon: 1000
start: {at: [3.5, 1.5], heading: north}
goal: {at: [50.5, 30.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 56, 1]
  - rect: [0, 1, 1, 8]
  - rect: [9, 1, 1, 8]
  - rect: [45, 1, 1, 3]
  - rect: [55, 1, 1, 18]
  - rect: [3, 3, 4, 1]
  - rect: [45, 5, 1, 14]
  - rect: [3, 6, 4, 1]
  - rect: [14, 6, 6, 24]
  - rect: [30, 6, 6, 24]
  - rect: [49, 8, 3, 3]
  - rect: [0, 9, 2, 1]
  - rect: [3, 9, 7, 1]
  - rect: [21, 9, 2, 2]
  - rect: [0, 10, 1, 25]
  - rect: [37, 10, 2, 2]
  - rect: [4, 14, 2, 2]
  - rect: [27, 14, 2, 2]
  - rect: [42, 16, 2, 2]
  - rect: [45, 19, 5, 1]
  - rect: [51, 19, 5, 1]
  - rect: [9, 20, 2, 2]
  - rect: [21, 20, 2, 2]
  - rect: [45, 20, 1, 5]
  - rect: [55, 20, 1, 15]
  - rect: [37, 22, 2, 2]
  - rect: [48, 23, 1, 6]
  - rect: [52, 23, 1, 6]
  - rect: [4, 25, 2, 2]
  - rect: [45, 26, 1, 9]
  - rect: [12, 30, 1, 2]
  - rect: [36, 30, 1, 2]
  - rect: [24, 33, 1, 2]
  - rect: [0, 35, 56, 1]
cameras:
  # the torpedo store, from its north-east corner, over both doors: 64 steps
  - at: [53.5, 33.5]
    range: 9
    fov: 50
    sweep: {from: 180, to: 270, period: 64}
  # the gantry, looking down over the walkway, west and back: 96 steps
  - at: [29.5, 34.5]
    range: 7
    fov: 60
    sweep: {from: 200, to: 340, period: 96}
guards:
  # the pier sentry, up and down the central pier at full speed: 24 cells each way, 48 steps
  - path: [[24.5, 4.5], [24.5, 28.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # the east-quay sentry at half speed: 24 cells each way, 96 steps
  - path: [[40.5, 4.5], [40.5, 28.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # the gantry walker, along the whole gantry at full speed: 40 cells each way, 80 steps
  - path: [[3.5, 32.5], [43.5, 32.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # the pump-room mechanic, round the pump at half speed: 24 cells, 48 steps
  - path: [[47.5, 6.5], [53.5, 6.5], [53.5, 12.5], [47.5, 12.5]]
    speed: 0.5
    mode: loop
    range: 4
    fov: 90
expect:
  solvable: true
