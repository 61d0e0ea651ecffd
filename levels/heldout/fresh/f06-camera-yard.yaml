# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh 6 -- a yard with four static cameras and two patrols, and a building in its north-east
# corner.
# An open yard with crates and containers scattered across it. The player enters at the south-west
# gate and must reach the back of the building in the north-east corner through its south door.
# Four static cameras cover fixed wedges: from the north-west and south-east corners across the
# yard, from the north wall down, and from the building's corner across the approach to its door.
# A guard circles the middle of the yard at walking pace and a second walks back and forth along
# the building's front. The static wedges are a map to learn, the patrols a clock to watch.
# Tests threading fixed cones and timing patrols in open ground. Target to the north-east. Fair:
# every camera and guard is in the open.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  31 ################################################
#  30 #C......................C...........#..........#
#  29 #...................................#..........#
#  28 #...................................#......G...#
#  27 #...........................###.....#..........#
#  26 #.....###...................###.....#..........#
#  25 #.....###...........................#..........#
#  24 #...................................####..######
#  23 #...........####.....##............C...........#
#  22 #...........####.....##.......g................#
#  21 #....................##........................#
#  20 #..............................................#
#  19 #..............................................#
#  18 #..............................................#
#  17 #..............................................#
#  16 #..............................................#
#  15 #...............##...........###...............#
#  14 #...............##...........###...............#
#  13 #...............##...........###...............#
#  12 #...............##.............................#
#  11 #..............................................#
#  10 #..............................................#
#   9 #....g..................................##.....#
#   8 #.......................................##.....#
#   7 #.......................................##.....#
#   6 #.......###.............................##.....#
#   5 #.......###....................................#
#   4 #.......................####...................#
#   3 #.......................####...................#
#   2 #..............................................#
#   1 #S............................................C#
#   0 ################################################
#     012345678901234567890123456789012345678901234567
version: 1
name: f06-camera-yard
size: [48, 32]
horizon: 1000
start: {at: [1.5, 1.5], heading: north}
goal: {at: [43.5, 28.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 48, 1]
  - rect: [0, 1, 1, 31]
  - rect: [47, 1, 1, 31]
  - rect: [24, 3, 4, 2]
  - rect: [8, 5, 3, 2]
  - rect: [40, 6, 2, 4]
  - rect: [16, 12, 2, 4]
  - rect: [29, 13, 3, 3]
  - rect: [21, 21, 2, 3]
  - rect: [12, 22, 4, 2]
  - rect: [36, 24, 4, 1]
  - rect: [42, 24, 5, 1]
  - rect: [6, 25, 3, 2]
  - rect: [36, 25, 1, 7]
  - rect: [28, 26, 3, 2]
  - rect: [1, 31, 35, 1]
  - rect: [37, 31, 10, 1]
cameras:
  # north-west corner, looking south-east across the yard
  - at: [1.5, 30.5]
    range: 16
    fov: 30
    heading: -40
  # south-east corner, looking north-west
  - at: [46.5, 1.5]
    range: 16
    fov: 30
    heading: 140
  # the middle of the north wall, looking down
  - at: [24.5, 30.5]
    range: 10
    fov: 40
    heading: 270
  # the building's south-west corner, looking across the approach to its door
  - at: [35.5, 23.5]
    range: 8
    fov: 50
    heading: 210
guards:
  # round the middle of the yard, anticlockwise: 80 cells, 160 steps
  - path: [[5.5, 9.5], [35.5, 9.5], [35.5, 19.5], [5.5, 19.5]]
    speed: 0.5
    range: 4
    fov: 90
  # along the building's front: 15 cells each way, 60 steps
  - path: [[30.5, 22.5], [45.5, 22.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
