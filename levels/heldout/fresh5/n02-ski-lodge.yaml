# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# n02 -- a ski lodge after hours: boot room, fireside hall, snowy terrace and the manager's office.
# The player starts in the boot room (south-west), among three rows of ski lockers, and must reach
# the manager's office in the north-east. The boot room has two doors: north into the fireside hall
# and east onto the snowy terrace. In the hall the night host walks a wide loop anticlockwise at
# full speed, past the boot-room door and the stair-hall door in the east wall; the fireplace inside
# his loop and four sofas along the walls are the cover. The stair hall beyond has a camera in its
# middle turning full circle and back, and a door into the office. The long way round goes out over
# the terrace, where the ski patrol walks east and back west at full speed among snow drifts and ski
# racks under a floodlight camera sweeping from over the dining-room door, then through the dining
# room, where a waiter walks clockwise round the tables at half speed, to the office's south door.
# Tests keeping clear of a full-speed guard lapping a hall (wait inside his loop behind the
# fireplace, or follow him), timing a turning camera in a small room between two doors, and a detour
# past a fast patrol and a sweep. Target to the north-east. Meant to be fair: every enemy can be
# seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  31 ####################################################
#  30 #............................#.......#.............#
#  29 #............................#.......#.............#
#  28 #............................#.......#.........G...#
#  27 #...#...................#....#.....................#
#  26 #...#...................#........C...#.............#
#  25 #...#...................#....#.......#....####...#.#
#  24 #............................#.......#...........#.#
#  23 #...........######...........#.......#...........#.#
#  22 #...........######...........#.......#.............#
#  21 #...........######...........###############.#######
#  20 #...........######...........#.....................#
#  19 #...........######...........#.....................#
#  18 #...........######...........#.....................#
#  17 #............................#...##...##...##......#
#  16 #...#...................#....#.....................#
#  15 #...#...................#....#.....................#
#  14 #...#...................#....#.....................#
#  13 #............................#...##...##...##......#
#  12 #............................#.....................#
#  11 #....g.......................#.g...................#
#  10 #...........############################.###########
#   9 #####.#######...........................C..........#
#   8 #...........#......................................#
#   7 #..#..#..#..#.........###........##..........###...#
#   6 #..#..#..#..#......................................#
#   5 #..#..#..#..#g.....................................#
#   4 #..#..#..#..#......................................#
#   3 #..#..#..#......##.........##.........##...........#
#   2 #...........#...##.........##.........##...........#
#   1 #S..........#......................................#
#   0 ####################################################
#     0123456789012345678901234567890123456789012345678901
version: 1
name: n02-ski-lodge
size: [52, 32]
horizon: 1000
start: {at: [1.5, 1.5], heading: north}
goal: {at: [47.5, 28.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 52, 1]
  - rect: [0, 1, 1, 31]
  - rect: [12, 1, 1, 2]
  - rect: [51, 1, 1, 31]
  - rect: [16, 2, 2, 2]
  - rect: [27, 2, 2, 2]
  - rect: [38, 2, 2, 2]
  - rect: [3, 3, 1, 5]
  - rect: [6, 3, 1, 5]
  - rect: [9, 3, 1, 5]
  - rect: [12, 4, 1, 7]
  - rect: [22, 7, 3, 1]
  - rect: [33, 7, 2, 1]
  - rect: [45, 7, 3, 1]
  - rect: [1, 9, 4, 1]
  - rect: [6, 9, 6, 1]
  - rect: [13, 10, 27, 1]
  - rect: [41, 10, 10, 1]
  - rect: [29, 11, 1, 15]
  - rect: [33, 13, 2, 1]
  - rect: [38, 13, 2, 1]
  - rect: [43, 13, 2, 1]
  - rect: [4, 14, 1, 3]
  - rect: [24, 14, 1, 3]
  - rect: [33, 17, 2, 1]
  - rect: [38, 17, 2, 1]
  - rect: [43, 17, 2, 1]
  - rect: [12, 18, 6, 6]
  - rect: [30, 21, 14, 1]
  - rect: [45, 21, 6, 1]
  - rect: [37, 22, 1, 5]
  - rect: [49, 23, 1, 3]
  - rect: [4, 25, 1, 3]
  - rect: [24, 25, 1, 3]
  - rect: [42, 25, 4, 1]
  - rect: [29, 27, 1, 5]
  - rect: [37, 28, 1, 4]
  - rect: [1, 31, 28, 1]
  - rect: [30, 31, 7, 1]
  - rect: [38, 31, 13, 1]
cameras:
  # a floodlight camera over the terrace door, sweeping the terrace west and back: 96 steps
  - at: [40.5, 9.5]
    range: 9
    fov: 50
    sweep: {from: 190, to: 350, period: 96}
  # the stair hall, over its west door, full circle and back: 48 steps
  - at: [33.5, 26.5]
    range: 5
    fov: 60
    sweep: {from: 0, to: 360, period: 48}
guards:
  # the night host, round the hall anticlockwise at full speed: 72 cells at 1.0, 72 steps
  - path: [[5.5, 11.5], [23.5, 11.5], [23.5, 29.5], [5.5, 29.5]]
    speed: 1.0
    mode: loop
    range: 5
    fov: 90
  # the ski patrol, the terrace east and back west at full speed: 36 cells each way at 1.0, 72 steps
  - path: [[13.5, 5.5], [49.5, 5.5]]
    speed: 1.0
    mode: pingpong
    range: 6
    fov: 90
  # a waiter laying tables, round the dining room clockwise at half speed: 48 cells at 0.5, 96 steps
  - path: [[31.5, 11.5], [31.5, 19.5], [47.5, 19.5], [47.5, 11.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
expect:
  solvable: true
