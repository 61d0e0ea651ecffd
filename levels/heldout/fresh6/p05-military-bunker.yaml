# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# p05 -- a military bunker: barracks, ventilation duct, long top corridor, motor pool, ops and command.
# The player starts in the barracks (south-west) and must reach the launch console in the command room
# (north-east). Two ways out of the barracks: north up a one-cell ventilation duct, patrolled by a
# maintenance drone at half speed, whose side pockets (two cells deep) are the only hiding places, to
# the long top corridor, where a sentry walks its whole length at full speed and turns back at each
# end, under a camera at the east end sweeping along it; or east into the motor pool, lapped at full
# speed by a patrol among parked vehicles under a camera in its north-west corner, then north through
# the ops room, where an officer circles the map table at half speed, to the command room's side door.
# The command room has a camera of its own. Tests ducking into duct pockets, a long corridor where a
# guard turns back, a full-speed lap arriving from behind, and a guarded room with two doors.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  35 ########################################################
#  34 ########################################################
#  33 ########################################################
#  32 #.....................................................C#
#  31 #.g....................................................#
#  30 #####.############.###########.#################.#######
#  29 #####.#######..........#................#..............#
#  28 #####.#######..........#................#..............#
#  27 #####.#######..........#................#...........G..#
#  26 #####.#######..#...#...#................#..............#
#  25 #####.#######..#...#...#....######......#.........#....#
#  24 #####...#####..#...#...#....######................#....#
#  23 #####.#######..#...#...#....######......#.........#....#
#  22 #####.#######..#...#...#....######......#...###........#
#  21 #####.#######..#...#...#................#...###........#
#  20 #####.#######..........#..g.............#..............#
#  19 ###...#######..........#................#............C.#
#  18 #####.#########################.########################
#  17 #####.#######C.........................................#
#  16 #####.#######...###....................................#
#  15 #####.#######..........................................#
#  14 #####...#####..........................................#
#  13 #####.#######..........................................#
#  12 #####.#######...........##...................###.......#
#  11 #####.#######...........##...................###.......#
#  10 #####g#######.................#####....................#
#   9 #####.######..................#####....................#
#   8 #..........#..................#####.....###............#
#   7 #..........#........####................###............#
#   6 #..........#........####................###............#
#   5 #..........#............................###............#
#   4 #......................................................#
#   3 #..........#...........................................#
#   2 #.S........#..g........................................#
#   1 #..........#...........................................#
#   0 ########################################################
#     01234567890123456789012345678901234567890123456789012345
version: 1
name: p05-military-bunker
size: [56, 36]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [52.5, 27.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 56, 1]
  - rect: [0, 1, 1, 35]
  - rect: [11, 1, 1, 3]
  - rect: [55, 1, 1, 35]
  - rect: [11, 5, 1, 26]
  - rect: [40, 5, 3, 4]
  - rect: [20, 6, 4, 2]
  - rect: [30, 8, 5, 3]
  - rect: [1, 9, 4, 10]
  - rect: [6, 9, 5, 5]
  - rect: [12, 10, 1, 21]
  - rect: [24, 11, 2, 2]
  - rect: [45, 11, 3, 2]
  - rect: [8, 14, 3, 17]
  - rect: [6, 15, 2, 9]
  - rect: [16, 16, 3, 1]
  - rect: [13, 18, 18, 1]
  - rect: [32, 18, 23, 1]
  - rect: [1, 19, 2, 12]
  - rect: [23, 19, 1, 12]
  - rect: [40, 19, 1, 5]
  - rect: [3, 20, 2, 11]
  - rect: [15, 21, 1, 6]
  - rect: [19, 21, 1, 6]
  - rect: [44, 21, 3, 2]
  - rect: [28, 22, 6, 4]
  - rect: [50, 23, 1, 3]
  - rect: [6, 25, 2, 6]
  - rect: [40, 25, 1, 6]
  - rect: [13, 30, 5, 1]
  - rect: [19, 30, 4, 1]
  - rect: [24, 30, 6, 1]
  - rect: [31, 30, 9, 1]
  - rect: [41, 30, 7, 1]
  - rect: [49, 30, 6, 1]
  - rect: [1, 33, 54, 3]
cameras:
  # the top corridor, from its east end, sweeping along it: 96 steps
  - at: [54.5, 32.5]
    range: 18
    fov: 20
    sweep: {from: 165, to: 195, period: 96}
  # the command room, from its south-east corner: 48 steps
  - at: [53.5, 19.5]
    range: 9
    fov: 60
    sweep: {from: 90, to: 180, period: 48}
  # the motor pool, from its north-west corner: 96 steps
  - at: [13.5, 17.5]
    range: 12
    fov: 40
    sweep: {from: 270, to: 360, period: 96}
guards:
  # the corridor sentry, east and back west at full speed: 48 cells each way at 1, 96 steps
  - path: [[2.5, 31.5], [50.5, 31.5]]
    speed: 1
    mode: pingpong
    range: 6
    fov: 90
  # the maintenance drone in the duct, at half speed: 18 cells each way at 0.5, 72 steps
  - path: [[5.5, 10.5], [5.5, 28.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
  # the duty officer, round the map table at half speed: 32 cells at 0.5, 64 steps
  - path: [[26.5, 20.5], [35.5, 20.5], [35.5, 27.5], [26.5, 27.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # the motor-pool patrol, at full speed: 96 cells at 1, 96 steps
  - path: [[14.5, 2.5], [50.5, 2.5], [50.5, 14.5], [14.5, 14.5]]
    speed: 1
    mode: loop
    range: 5
    fov: 90
expect:
  solvable: true
