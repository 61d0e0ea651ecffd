# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# k10 -- an archive: a maze of shelves, a camera at the crossing.
# Two main aisles (east-west y 13..14, north-south x 18..19) cross in the middle; each quarter is
# a block of shelves with one or two openings onto them. The player starts in the south-west block
# and must reach the far corner of the north-east block. Inside the blocks the shelves make
# serpentines with stubs; the south-east block is a dead end. A camera at the crossing turns full
# circle and back, an archivist walks the east-west main aisle, another walks the second lane of
# the target block. Tests finding the way through shelves, crossing the main aisle between the
# archivist and the camera and working along a guarded lane. Target to the north-east. Fair: every
# enemy can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  27 ######################################
#  26 #................#..#................#
#  25 #.....#..........#..#..............G.#
#  24 #.....#.............##############...#
#  23 #.....#..........#..#................#
#  22 #................#..#................#
#  21 #..###############..#..###############
#  20 #................#..#................#
#  19 #................#..#g...............#
#  18 ##############...#..##############...#
#  17 #................#..#......#.........#
#  16 #................#...................#
#  15 ##########.#######..##########.#######
#  14 #..................C.................#
#  13 #g...................................#
#  12 ###.##############..##################
#  11 #................#..#................#
#  10 #..........#........#................#
#   9 ##############...#..#.#############..#
#   8 #................#..#.......#........#
#   7 #................#..#.......#........#
#   6 #..###############..#.......#........#
#   5 #................#..#.#############..#
#   4 #.......#........#..#................#
#   3 ##############...#...................#
#   2 #................#..#................#
#   1 #S...............#..#................#
#   0 ######################################
#     01234567890123456789012345678901234567
version: 1
name: k10-archive-maze
size: [38, 28]
horizon: 1000
start: {at: [1.5, 1.5], heading: east}
goal: {at: [35.5, 25.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 38, 1]
  - rect: [0, 1, 1, 27]
  - rect: [17, 1, 1, 9]
  - rect: [20, 1, 1, 2]
  - rect: [37, 1, 1, 27]
  - rect: [1, 3, 13, 1]
  - rect: [8, 4, 1, 1]
  - rect: [20, 4, 1, 9]
  - rect: [22, 5, 13, 1]
  - rect: [3, 6, 14, 1]
  - rect: [28, 6, 1, 4]
  - rect: [1, 9, 13, 1]
  - rect: [22, 9, 6, 1]
  - rect: [29, 9, 6, 1]
  - rect: [11, 10, 1, 1]
  - rect: [17, 11, 1, 2]
  - rect: [1, 12, 2, 1]
  - rect: [4, 12, 13, 1]
  - rect: [21, 12, 16, 1]
  - rect: [1, 15, 9, 1]
  - rect: [11, 15, 7, 1]
  - rect: [20, 15, 10, 1]
  - rect: [31, 15, 6, 1]
  - rect: [17, 16, 1, 8]
  - rect: [20, 17, 1, 11]
  - rect: [27, 17, 1, 2]
  - rect: [1, 18, 13, 1]
  - rect: [21, 18, 6, 1]
  - rect: [28, 18, 6, 1]
  - rect: [3, 21, 14, 1]
  - rect: [23, 21, 14, 1]
  - rect: [6, 23, 1, 3]
  - rect: [21, 24, 13, 1]
  - rect: [17, 25, 1, 3]
  - rect: [1, 27, 16, 1]
  - rect: [18, 27, 2, 1]
  - rect: [21, 27, 16, 1]
cameras:
  # at the crossing of the two main aisles, turning full circle and back: 70 steps
  - at: [19.5, 14.5]
    range: 7
    fov: 45
    sweep: {from: 0, to: 360, period: 70}
guards:
  # the archivist on the east-west main aisle at half speed: 35 cells each way, 140 steps
  - path: [[1.5, 13.5], [36.5, 13.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
  # a second archivist in the target block, along its second lane: 14 cells each way, 56 steps
  - path: [[21.5, 19.5], [35.5, 19.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
