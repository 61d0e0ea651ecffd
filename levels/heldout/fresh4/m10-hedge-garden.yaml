# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# m10 -- a walled garden: a hedged parterre round a fountain, a terrace and the summerhouse.
# The player slips in at the garden gate (south-west corner) and must reach the summerhouse in the
# north-east corner. Gravel paths run round the inside of the garden wall (south, west and east)
# and a terrace runs along the north wall; inside them a clipped hedge encloses the parterre, with
# two gaps in each side, and in the parterre four L-shaped beds stand round an octagonal fountain.
# A gardener circles the fountain at half speed; a groundskeeper walks the east path and the east
# half of the south path and back at full speed; a camera on the terrace sweeps it and the north
# hedge. The summerhouse has two doors, one off the terrace (west) and one off the east path
# (south). Tests using hedges and beds as cover from a circling guard, waiting at a hedge gap for
# a fast patrol to pass and choosing between the swept terrace and the patrolled east path. Target
# to the north-east. Fair: every enemy can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  35 ##################################################
#  34 #.............##..................##........#....#
#  33 #.............##........C.........##........#....#
#  32 #.............................................G..#
#  31 #...........................................#....#
#  30 #...........................................#....#
#  29 #....####.###############.####################.###
#  28 #....#.....................................#.....#
#  27 #....#.....................................#..g..#
#  26 #....#.....................................#.....#
#  25 #....#...#######..................#######..#.....#
#  24 #....#...#######..................#######..#.....#
#  23 #........##...................g........##........#
#  22 #....#...##............................##..#.#...#
#  21 #....#...##...........#######..........##..#.#...#
#  20 #....#...##..........#########.........##..#.....#
#  19 #....#...............#########.............#.....#
#  18 #....#...............#########.............#.....#
#  17 #....#...............#########.............#.....#
#  16 #....#...............#########.............#.....#
#  15 #....#................#######..............#...###
#  14 #....#...##............................##..#...###
#  13 #....#...##............................##..#.....#
#  12 #....#...##............................##..#.....#
#  11 #........##............................##........#
#  10 #....#...#######..................#######..#.....#
#   9 #....#...#######..................#######..#.....#
#   8 #....#.....................................#.....#
#   7 #....#.....................................#.....#
#   6 #....#.....................................#.....#
#   5 #....#######.########################.######.....#
#   4 #................................................#
#   3 ###..............................................#
#   2 #................................................#
#   1 #.S...................##................##.......#
#   0 ##################################################
#     01234567890123456789012345678901234567890123456789
version: 1
name: m10-hedge-garden
size: [50, 36]
horizon: 1000
start: {at: [2.5, 1.5], heading: east}
goal: {at: [46.5, 32.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 50, 1]
  - rect: [0, 1, 1, 35]
  - rect: [22, 1, 2, 1]
  - rect: [40, 1, 2, 1]
  - rect: [49, 1, 1, 35]
  - rect: [1, 3, 2, 1]
  - rect: [5, 5, 7, 1]
  - rect: [13, 5, 24, 1]
  - rect: [38, 5, 6, 1]
  - rect: [5, 6, 1, 5]
  - rect: [43, 6, 1, 5]
  - rect: [9, 9, 7, 2]
  - rect: [34, 9, 7, 2]
  - rect: [9, 11, 2, 4]
  - rect: [39, 11, 2, 4]
  - rect: [5, 12, 1, 11]
  - rect: [43, 12, 1, 11]
  - rect: [47, 14, 3, 2]
  - rect: [22, 15, 7, 7]
  - rect: [21, 16, 9, 5]
  - rect: [9, 20, 2, 6]
  - rect: [39, 20, 2, 6]
  - rect: [45, 21, 1, 2]
  - rect: [5, 24, 1, 6]
  - rect: [11, 24, 5, 2]
  - rect: [34, 24, 7, 2]
  - rect: [43, 24, 1, 6]
  - rect: [6, 29, 3, 1]
  - rect: [10, 29, 15, 1]
  - rect: [26, 29, 20, 1]
  - rect: [47, 29, 3, 1]
  - rect: [44, 30, 1, 2]
  - rect: [14, 33, 2, 3]
  - rect: [34, 33, 2, 3]
  - rect: [44, 33, 1, 3]
  - rect: [1, 35, 49, 1]
cameras:
  # the terrace, sweeping it and the north hedge: 60 steps
  - at: [24.5, 33.5]
    range: 10
    fov: 50
    sweep: {from: 200, to: 340, period: 60}
guards:
  # the gardener, round the fountain anticlockwise at half speed: 40 cells at 0.5, 80 steps
  - path: [[30.5, 23.5], [20.5, 23.5], [20.5, 13.5], [30.5, 13.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # the groundskeeper, down the east path, west along the south path and back, at full speed: 40
  #   cells each way at 1.0, 80 steps
  - path: [[46.5, 27.5], [46.5, 2.5], [31.5, 2.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
