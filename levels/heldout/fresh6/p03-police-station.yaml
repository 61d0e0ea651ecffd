# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# p03 -- a police station at night: offices either side of one long corridor, the evidence room.
# The player starts in the south-west office and must reach the evidence locker in the north-east
# evidence room. A long corridor two cells wide runs east-west between a row of south offices and a
# row of north offices; each office opens onto it and onto its neighbours by side doors. The desk
# sergeant walks the whole corridor east and back west at full speed, turning back at each end, and a
# camera at the east end sweeps along it. In the north offices a detective walks from office to
# office through the side doors at half speed, east and back west; the evidence room opens onto the
# corridor and, by a side door, onto the last north office. A camera in the evidence room sweeps it.
# Tests sneaking through rooms and doors, crossing a corridor between a fast guard who turns back and
# a sweeping camera, and following a slow guard through a row of offices.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  27 ############################################
#  26 #.........#.......#.......#.......#........#
#  25 #.........#.......#.......#.......#......G.#
#  24 #.........#.......#.......#..###..#........#
#  23 #.........#..###..#.......#.......#....##..#
#  22 #.###.....#.......#.......#.......#........#
#  21 #.###.....#.......#.......#.......#........#
#  20 #..g...................................##..#
#  19 #.........#.......#.......#.......#....##..#
#  18 #.........#.......#..##...#.......#........#
#  17 #.........#.......#..##...#.......#........#
#  16 #.........#.......#.......#.......#.......C#
#  15 ######.#######.#######.#######.#######.#####
#  14 #.........................................C#
#  13 #.g........................................#
#  12 ####.#######.#######.#######.########.######
#  11 #.......#.......#.......#.......#...#......#
#  10 #.......#.......#.......#.......#...#......#
#   9 #.......#.......#.......#.......#...#......#
#   8 #.......#.......#.......#.......#...#......#
#   7 #.......#.......#.......#.......#..........#
#   6 #..........................................#
#   5 #.......#.......#.......#.......#..........#
#   4 #.......#.......#.......#.......#.######...#
#   3 #.......#.......#.......#.......#..........#
#   2 #.S.....#.......#.......#.......#..........#
#   1 #.......#.......#.......#.......#..........#
#   0 ############################################
#     01234567890123456789012345678901234567890123
version: 1
name: p03-police-station
size: [44, 28]
horizon: 1000
start: {at: [2.5, 2.5], heading: north}
goal: {at: [41.5, 25.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 44, 1]
  - rect: [0, 1, 1, 27]
  - rect: [8, 1, 1, 5]
  - rect: [16, 1, 1, 5]
  - rect: [24, 1, 1, 5]
  - rect: [32, 1, 1, 5]
  - rect: [43, 1, 1, 27]
  - rect: [34, 4, 6, 1]
  - rect: [8, 7, 1, 6]
  - rect: [16, 7, 1, 6]
  - rect: [24, 7, 1, 6]
  - rect: [32, 7, 1, 6]
  - rect: [36, 8, 1, 5]
  - rect: [1, 12, 3, 1]
  - rect: [5, 12, 3, 1]
  - rect: [9, 12, 3, 1]
  - rect: [13, 12, 3, 1]
  - rect: [17, 12, 3, 1]
  - rect: [21, 12, 3, 1]
  - rect: [25, 12, 3, 1]
  - rect: [29, 12, 3, 1]
  - rect: [33, 12, 3, 1]
  - rect: [38, 12, 5, 1]
  - rect: [1, 15, 5, 1]
  - rect: [7, 15, 7, 1]
  - rect: [15, 15, 7, 1]
  - rect: [23, 15, 7, 1]
  - rect: [31, 15, 7, 1]
  - rect: [39, 15, 4, 1]
  - rect: [10, 16, 1, 4]
  - rect: [18, 16, 1, 4]
  - rect: [26, 16, 1, 4]
  - rect: [34, 16, 1, 4]
  - rect: [21, 17, 2, 2]
  - rect: [39, 19, 2, 2]
  - rect: [2, 21, 3, 2]
  - rect: [10, 21, 1, 7]
  - rect: [18, 21, 1, 7]
  - rect: [26, 21, 1, 7]
  - rect: [34, 21, 1, 7]
  - rect: [13, 23, 3, 1]
  - rect: [39, 23, 2, 1]
  - rect: [29, 24, 3, 1]
  - rect: [1, 27, 9, 1]
  - rect: [11, 27, 7, 1]
  - rect: [19, 27, 7, 1]
  - rect: [27, 27, 7, 1]
  - rect: [35, 27, 8, 1]
cameras:
  # the corridor, from its east end, sweeping along it: 60 steps
  - at: [42.5, 14.5]
    range: 12
    fov: 40
    sweep: {from: 150, to: 210, period: 60}
  # the evidence room, from its south-east corner: 80 steps
  - at: [42.5, 16.5]
    range: 7
    fov: 60
    sweep: {from: 90, to: 180, period: 80}
guards:
  # the desk sergeant, the corridor east and back west at full speed: 40 cells each way at 1, 80 steps
  - path: [[2.5, 13.5], [42.5, 13.5]]
    speed: 1
    mode: pingpong
    range: 6
    fov: 90
  # a detective, the north offices east and back west at half speed: 30 cells each way at 0.5, 120 steps
  - path: [[3.5, 20.5], [33.5, 20.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
