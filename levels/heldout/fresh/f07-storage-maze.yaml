# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh 7 -- a storage hall: rows of shelves, aisles two wide, gaps in the rows, two guards.
# Six rows of shelves run east-west with gaps two cells wide at different places, and short cross
# shelves cut some aisles into dead ends, so the way from the south-west corner to the north-east
# corner zigzags like a maze. A guard walks the middle aisle back and forth; a second walks the
# east half of the second aisle from the top. The top aisle is cut by a cross shelf, so the last
# stretch must go through that guard's aisle and up the gap at x 34..35. Tests finding a way
# through a maze while timing two patrols. Target to the north-east. Deliberately unfair to a
# first-time player: the second guard is hidden behind the shelf row, round the corner of the gap
# at x 30..31 by which the natural route enters its aisle.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  23 ########################################
#  22 #...........................#..........#
#  21 #...........................#.........G#
#  20 #...........................#..........#
#  19 ##..##############..##############..####
#  18 #.....#................................#
#  17 #.....#................g...............#
#  16 ##########..##################..########
#  15 #...............#......................#
#  14 #...............#......................#
#  13 ####..################..############..##
#  12 #......................................#
#  11 #.........g............................#
#  10 ##############..############..##########
#   9 #.........................#............#
#   8 #.........................#............#
#   7 ##..################..##############..##
#   6 #...........#..........................#
#   5 #...........#..........................#
#   4 ########..####################..########
#   3 #......................................#
#   2 #......................................#
#   1 #S.....................................#
#   0 ########################################
#     0123456789012345678901234567890123456789
version: 1
name: f07-storage-maze
size: [40, 24]
horizon: 1000
start: {at: [1.5, 1.5], heading: east}
goal: {at: [38.5, 21.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 40, 1]
  - rect: [0, 1, 1, 23]
  - rect: [39, 1, 1, 23]
  - rect: [1, 4, 7, 1]
  - rect: [10, 4, 20, 1]
  - rect: [32, 4, 7, 1]
  - rect: [12, 5, 1, 3]
  - rect: [1, 7, 1, 1]
  - rect: [4, 7, 8, 1]
  - rect: [13, 7, 7, 1]
  - rect: [22, 7, 14, 1]
  - rect: [38, 7, 1, 1]
  - rect: [26, 8, 1, 3]
  - rect: [1, 10, 13, 1]
  - rect: [16, 10, 10, 1]
  - rect: [27, 10, 1, 1]
  - rect: [30, 10, 9, 1]
  - rect: [1, 13, 3, 1]
  - rect: [6, 13, 16, 1]
  - rect: [24, 13, 12, 1]
  - rect: [38, 13, 1, 1]
  - rect: [16, 14, 1, 3]
  - rect: [1, 16, 9, 1]
  - rect: [12, 16, 4, 1]
  - rect: [17, 16, 13, 1]
  - rect: [32, 16, 7, 1]
  - rect: [6, 17, 1, 3]
  - rect: [1, 19, 1, 1]
  - rect: [4, 19, 2, 1]
  - rect: [7, 19, 11, 1]
  - rect: [20, 19, 14, 1]
  - rect: [36, 19, 3, 1]
  - rect: [28, 20, 1, 4]
  - rect: [1, 23, 27, 1]
  - rect: [29, 23, 10, 1]
guards:
  # the middle aisle: 20 cells each way at walking pace, 80 steps
  - path: [[10.5, 11.5], [30.5, 11.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
  # the east half of the second aisle from the top: 15 cells each way, 60 steps
  - path: [[23.5, 17.5], [38.5, 17.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 100
expect:
  solvable: true
