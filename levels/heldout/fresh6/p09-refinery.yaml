# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# p09 -- an oil refinery at night: tank farm, the site road, process units, the sampling lab.
# The player starts in the control hut (south-west) and leaves by a pipe trench one cell wide with two
# side pockets; the goal is the sample case in the lab in the north-east, whose one door faces west.
# South of the road is the tank farm, where a tank inspector circles the middle tank at half speed.
# Across the whole site runs a road four cells wide with a tanker truck in each lane driving its
# length and back at full speed, in opposite directions; it must be crossed between them. North of
# the road, pipe racks and a process unit give cover; an operator circles the process unit at half
# speed, and by the flare stack a camera turns full circle and back. Tests crossing a road between two
# fast patrols, a trench with side pockets, a turning camera among cover, and a one-door room.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  37 ######################################################
#  36 #............................................#.......#
#  35 #............................................#.....G.#
#  34 #............................................#...##..#
#  33 #.........##....######.......................#.......#
#  32 #.........##..............##..############...........#
#  31 #.........##..............##.................#.......#
#  30 #.........##.............C...................#.......#
#  29 #............................................#########
#  28 #....................................................#
#  27 #....................................................#
#  26 #.......##############...............................#
#  25 #...............................########.............#
#  24 #...............................########.............#
#  23 #...............................########.............#
#  22 #.......####.#############.###.......................#
#  21 #.............................g......................#
#  20 #....................................................#
#  19 #....................................................#
#  18 #...................................................g#
#  17 #g...................................................#
#  16 #....................................................#
#  15 #....................................................#
#  14 #.#.#................................................#
#  13 #.#.#.......###......................................#
#  12 #...#.......###.........................#####........#
#  11 #.#.#.......###.........................#####........#
#  10 #.#.....................................#####........#
#   9 #.#.#...................................#####........#
#   8 #.#.#.....#####.....#####.....#####.....#####........#
#   7 #.#.#.....#####.....#####.....#####..................#
#   6 #.#.#.....#####.....#####.....#####..................#
#   5 ###.####..#####.....#####.....#####..................#
#   4 #......#..#####.....#####.....#####...........####...#
#   3 #......#......................................####...#
#   2 #..S...#..........g...........................####...#
#   1 #......#.............................................#
#   0 ######################################################
#     012345678901234567890123456789012345678901234567890123
version: 1
name: p09-refinery
size: [54, 38]
horizon: 1000
start: {at: [3.5, 2.5], heading: north}
goal: {at: [51.5, 35.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 54, 1]
  - rect: [0, 1, 1, 37]
  - rect: [7, 1, 1, 5]
  - rect: [53, 1, 1, 37]
  - rect: [46, 2, 4, 3]
  - rect: [10, 4, 5, 5]
  - rect: [20, 4, 5, 5]
  - rect: [30, 4, 5, 5]
  - rect: [1, 5, 2, 1]
  - rect: [4, 5, 3, 1]
  - rect: [2, 6, 1, 6]
  - rect: [4, 6, 1, 4]
  - rect: [40, 8, 5, 5]
  - rect: [4, 11, 1, 4]
  - rect: [12, 11, 3, 3]
  - rect: [2, 13, 1, 2]
  - rect: [8, 22, 4, 1]
  - rect: [13, 22, 13, 1]
  - rect: [27, 22, 3, 1]
  - rect: [32, 23, 8, 3]
  - rect: [8, 26, 14, 1]
  - rect: [45, 29, 8, 1]
  - rect: [10, 30, 2, 4]
  - rect: [45, 30, 1, 2]
  - rect: [26, 31, 2, 2]
  - rect: [30, 32, 12, 1]
  - rect: [16, 33, 6, 1]
  - rect: [45, 33, 1, 5]
  - rect: [49, 34, 2, 1]
  - rect: [1, 37, 44, 1]
  - rect: [46, 37, 7, 1]
cameras:
  # by the flare stack, full circle and back: 96 steps
  - at: [25.5, 30.5]
    range: 12
    fov: 30
    sweep: {from: 0, to: 360, period: 96}
guards:
  # a tanker, the south lane west to east and back: 48 cells each way at 1, 96 steps
  - path: [[1.5, 17.5], [49.5, 17.5]]
    speed: 1
    mode: pingpong
    range: 6
    fov: 90
  # a tanker, the north lane east to west and back: 48 cells each way at 1, 96 steps
  - path: [[52.5, 18.5], [4.5, 18.5]]
    speed: 1
    mode: pingpong
    range: 6
    fov: 90
  # the tank inspector, round the middle tank at half speed: 32 cells at 0.5, 64 steps
  - path: [[18.5, 2.5], [26.5, 2.5], [26.5, 10.5], [18.5, 10.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # an operator, round the process unit at half speed: 40 cells at 0.5, 80 steps
  - path: [[30.5, 21.5], [41.5, 21.5], [41.5, 30.5], [30.5, 30.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
expect:
  solvable: true
