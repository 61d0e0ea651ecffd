# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# k05 -- a prison block: cells along a gallery, a guard walking it both ways.
# Seven cells on each side of a gallery three cells wide, each with a one-cell door onto the
# gallery and a bunk. The player starts in the west-most south cell and must reach the guard room
# at the east end of the north side, whose door is next to the east camera. A guard walks the
# whole gallery back and forth; cameras at both ends sweep across it. Empty cells are hiding
# places: step in beside the door and wait while the guard passes. Tests moving door to door
# behind a two-way patrol and timing the last door against the end camera. Target to the north-
# east. Fair: every enemy can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  19 ########################################
#  18 #..###..###..###..###..###..###..###...#
#  17 #....#....#....#....#....#....#....#...#
#  16 #....#....#....#....#....#....#....#.G.#
#  15 #....#....#....#....#....#....#....#...#
#  14 #....#....#....#....#....#....#....#...#
#  13 #....#....#....#....#....#....#....#...#
#  12 ##.####.####.####.####.####.####.###.###
#  11 #......................................#
#  10 #C.g..................................C#
#   9 #......................................#
#   8 ###.####.####.####.####.####.####.###.##
#   7 #....#....#....#....#....#....#....#...#
#   6 #....#....#....#....#....#....#....#...#
#   5 #....#....#....#....#....#....#....#...#
#   4 #....#....#....#....#....#....#....#...#
#   3 #.S..#....#....#....#....#....#....#...#
#   2 #....#....#....#....#....#....#....#...#
#   1 ###..###..###..###..###..###..###..#...#
#   0 ########################################
#     0123456789012345678901234567890123456789
version: 1
name: k05-prison-block
size: [40, 20]
horizon: 1000
start: {at: [2.5, 3.5], heading: north}
goal: {at: [37.5, 16.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 40, 1]
  - rect: [0, 1, 3, 1]
  - rect: [5, 1, 3, 1]
  - rect: [10, 1, 3, 1]
  - rect: [15, 1, 3, 1]
  - rect: [20, 1, 3, 1]
  - rect: [25, 1, 3, 1]
  - rect: [30, 1, 3, 1]
  - rect: [35, 1, 1, 8]
  - rect: [39, 1, 1, 19]
  - rect: [0, 2, 1, 18]
  - rect: [5, 2, 1, 7]
  - rect: [10, 2, 1, 7]
  - rect: [15, 2, 1, 7]
  - rect: [20, 2, 1, 7]
  - rect: [25, 2, 1, 7]
  - rect: [30, 2, 1, 7]
  - rect: [1, 8, 2, 1]
  - rect: [4, 8, 1, 1]
  - rect: [6, 8, 2, 1]
  - rect: [9, 8, 1, 1]
  - rect: [11, 8, 2, 1]
  - rect: [14, 8, 1, 1]
  - rect: [16, 8, 2, 1]
  - rect: [19, 8, 1, 1]
  - rect: [21, 8, 2, 1]
  - rect: [24, 8, 1, 1]
  - rect: [26, 8, 2, 1]
  - rect: [29, 8, 1, 1]
  - rect: [31, 8, 2, 1]
  - rect: [34, 8, 1, 1]
  - rect: [36, 8, 1, 1]
  - rect: [38, 8, 1, 1]
  - rect: [1, 12, 1, 1]
  - rect: [3, 12, 4, 1]
  - rect: [8, 12, 4, 1]
  - rect: [13, 12, 4, 1]
  - rect: [18, 12, 4, 1]
  - rect: [23, 12, 4, 1]
  - rect: [28, 12, 4, 1]
  - rect: [33, 12, 3, 1]
  - rect: [37, 12, 2, 1]
  - rect: [5, 13, 1, 7]
  - rect: [10, 13, 1, 7]
  - rect: [15, 13, 1, 7]
  - rect: [20, 13, 1, 7]
  - rect: [25, 13, 1, 7]
  - rect: [30, 13, 1, 7]
  - rect: [35, 13, 1, 7]
  - rect: [3, 18, 2, 2]
  - rect: [8, 18, 2, 2]
  - rect: [13, 18, 2, 2]
  - rect: [18, 18, 2, 2]
  - rect: [23, 18, 2, 2]
  - rect: [28, 18, 2, 2]
  - rect: [33, 18, 2, 2]
  - rect: [1, 19, 2, 1]
  - rect: [6, 19, 2, 1]
  - rect: [11, 19, 2, 1]
  - rect: [16, 19, 2, 1]
  - rect: [21, 19, 2, 1]
  - rect: [26, 19, 2, 1]
  - rect: [31, 19, 2, 1]
  - rect: [36, 19, 3, 1]
cameras:
  # the west end of the gallery, sweeping across it: 44 steps
  - at: [1.5, 10.5]
    range: 6
    fov: 60
    sweep: {from: -60, to: 60, period: 44}
  # the east end of the gallery, sweeping across it and the last doors: 66 steps
  - at: [38.5, 10.5]
    range: 6
    fov: 60
    sweep: {from: 120, to: 240, period: 66}
guards:
  # the gallery, walked both ways at half speed: 33 cells each way, 132 steps
  - path: [[3.5, 10.5], [36.5, 10.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
