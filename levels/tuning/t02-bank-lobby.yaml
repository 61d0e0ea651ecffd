# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# t02-bank-lobby -- a bank lobby: pillared hall, a fast guard on rounds, the teller counter, the vault.
# The player starts in the street vestibule (south-west) and must reach the vault (north-west). The
# lobby has six pillars; a guard walks round them clockwise at full speed, so he comes up behind a
# player hiding at a pillar. The counter across the lobby has one flap, at its east end; behind it a
# clerk walks the teller line back and forth at half speed, and a ceiling camera sweeps the teller area.
# The vault door is at the west end of the teller area. Tests circling pillars away from a fast guard,
# timing a single gap in a counter and crossing a swept back office.
# Enemies repeat with a common period of 480 steps.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  21 ####################################
#  20 #.....#.............C..............#
#  19 #.G...#............................#
#  18 #..................................#
#  17 #.....#............................#
#  16 #.....#...###...###...###..........#
#  15 #.....#............................#
#  14 #.....#.g..........................#
#  13 #.....#............................#
#  12 ###############################.####
#  11 #######............................#
#  10 #######............................#
#   9 #######............................#
#   8 #######.....##.....##.....##.......#
#   7 #######.....##.....##.....##.......#
#   6 #######............................#
#   5 #.....#.....##.....##.....##.......#
#   4 #...........##.....##.....##.......#
#   3 #.....#............................#
#   2 #.S...#..g.........................#
#   1 #.....#............................#
#   0 ####################################
#     012345678901234567890123456789012345
version: 1
name: t02-bank-lobby
size: [36, 22]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [2.5, 19.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 36, 1]
  - rect: [0, 1, 1, 5]
  - rect: [6, 1, 1, 3]
  - rect: [35, 1, 1, 11]
  - rect: [12, 4, 2, 2]
  - rect: [19, 4, 2, 2]
  - rect: [26, 4, 2, 2]
  - rect: [6, 5, 1, 1]
  - rect: [0, 6, 7, 6]
  - rect: [12, 7, 2, 2]
  - rect: [19, 7, 2, 2]
  - rect: [26, 7, 2, 2]
  - rect: [0, 12, 31, 1]
  - rect: [32, 12, 4, 1]
  - rect: [0, 13, 1, 8]
  - rect: [6, 13, 1, 5]
  - rect: [35, 13, 1, 8]
  - rect: [10, 16, 3, 1]
  - rect: [16, 16, 3, 1]
  - rect: [22, 16, 3, 1]
  - rect: [6, 19, 1, 2]
  - rect: [0, 21, 36, 1]
cameras:
  # teller-area camera on the north wall, sweeping west to east: 40 steps
  - at: [20.5, 20.5]
    range: 7
    fov: 70
    sweep: {from: 200, to: 340, period: 40}
guards:
  # the lobby guard, round the pillars clockwise at full speed (60 steps)
  - path: [[9.5, 2.5], [9.5, 10.5], [31.5, 10.5], [31.5, 2.5]]
    speed: 1.0
    mode: loop
    range: 5
    fov: 90
  # a clerk, along the teller line and back at half speed (96 steps)
  - path: [[8.5, 14.5], [32.5, 14.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
