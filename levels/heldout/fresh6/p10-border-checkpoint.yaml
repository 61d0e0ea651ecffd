# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# p10 -- a border checkpoint at night: four lanes between booth islands, the impound office.
# The player starts in the customs shed (south-west) and must reach the seized papers in the impound
# office (north-east), whose one door faces west. Between them run four vehicle lanes north-south,
# separated by narrow booth islands that can be crossed only at a few gaps, staggered from island to
# island. A guard paces each lane at a different speed (full, three quarters, full, half), looking up
# and down it; a camera on the office roof sweeps the last lane. Standing in an island gap is safe;
# stepping into a lane needs a gap in that lane's patrol. Tests crossings that need waiting for a gap,
# several times in a row, against guards of different speeds.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  23 ####################################
#  22 #...........................#......#
#  21 #...........................#....G.#
#  20 #..........#...#.g.#.g.#....#......#
#  19 #..............#...#...#....#..##..#
#  18 #......##..#.......#........#..##..#
#  17 #......##..#...#...#...#....#......#
#  16 #..........#...#...#...#...........#
#  15 #..........#...#.......#....#......#
#  14 #..........#...#...#...#....#......#
#  13 #..###.....#...#...#...#....########
#  12 #..###.............#.......C.......#
#  11 #..........#...#...#...#...........#
#  10 #..........#...#...#...#......#....#
#   9 #..........#...#.......#......#..###
#   8 #..........#...#...#...#.........###
#   7 #..........#...#...#...#.........###
#   6 #..........#.......#...............#
#   5 ######.....#...#...#...#......##...#
#   4 #....#.........#...#...#......##...#
#   3 #..........#...#...#...#......##...#
#   2 #.S..#.......g...........g.........#
#   1 #....#.............................#
#   0 ####################################
#     012345678901234567890123456789012345
version: 1
name: p10-border-checkpoint
size: [36, 24]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [33.5, 21.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 36, 1]
  - rect: [0, 1, 1, 23]
  - rect: [5, 1, 1, 2]
  - rect: [35, 1, 1, 23]
  - rect: [11, 3, 1, 1]
  - rect: [15, 3, 1, 3]
  - rect: [19, 3, 1, 6]
  - rect: [23, 3, 1, 3]
  - rect: [30, 3, 2, 3]
  - rect: [5, 4, 1, 2]
  - rect: [1, 5, 4, 1]
  - rect: [11, 5, 1, 7]
  - rect: [15, 7, 1, 5]
  - rect: [23, 7, 1, 5]
  - rect: [33, 7, 2, 3]
  - rect: [30, 9, 1, 2]
  - rect: [19, 10, 1, 5]
  - rect: [3, 12, 3, 2]
  - rect: [11, 13, 1, 6]
  - rect: [15, 13, 1, 5]
  - rect: [23, 13, 1, 5]
  - rect: [28, 13, 7, 1]
  - rect: [28, 14, 1, 2]
  - rect: [19, 16, 1, 5]
  - rect: [7, 17, 2, 2]
  - rect: [28, 17, 1, 7]
  - rect: [31, 18, 2, 2]
  - rect: [15, 19, 1, 2]
  - rect: [23, 19, 1, 2]
  - rect: [11, 20, 1, 1]
  - rect: [1, 23, 27, 1]
  - rect: [29, 23, 6, 1]
cameras:
  # on the office corner, sweeping the last lane: 48 steps
  - at: [27.5, 12.5]
    range: 12
    fov: 30
    sweep: {from: 180, to: 270, period: 48}
guards:
  # lane one: 18 cells each way at 1, 36 steps
  - path: [[13.5, 2.5], [13.5, 20.5]]
    speed: 1
    mode: pingpong
    range: 6
    fov: 90
  # lane two: 18 cells each way at 0.75, 48 steps
  - path: [[17.5, 20.5], [17.5, 2.5]]
    speed: 0.75
    mode: pingpong
    range: 6
    fov: 90
  # lane three: 18 cells each way at 1, 36 steps
  - path: [[21.5, 20.5], [21.5, 2.5]]
    speed: 1
    mode: pingpong
    range: 6
    fov: 90
  # lane four: 18 cells each way at 0.5, 72 steps
  - path: [[25.5, 2.5], [25.5, 20.5]]
    speed: 0.5
    mode: pingpong
    range: 6
    fov: 90
expect:
  solvable: true
