# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# n01 -- a botanical glasshouse: propagation benches, a palm house and the orchid room.
# The player starts in the potting shed (south-west) and must reach the orchid room in the north-
# east corner. The propagation house, south of the central walk, has two long bench rows with one-
# cell gaps (two in the south row, three in the north one); a propagator walks round the north row
# anticlockwise at half speed, and the south aisle, behind the south row, is out of his sight. The
# propagation house opens onto the central walk by a one-cell door in the west and a two-wide door
# in the east. The walk, three wide, runs the width of the glasshouse, and the groundskeeper walks
# it east and back west at full speed; the boiler yard off its east end is a place to let him pass.
# North of the walk, the palm house has a long raised bed and five palms, a palm keeper walking
# clockwise round the bed at half speed and a misting-gantry camera east of the bed turning full
# circle and back over the way to the orchid room's west door. The orchid room's second door, off
# the walk's east end, is swept by a camera in the room's south-east corner. Tests using bench rows
# and their gaps as cover from a looping guard, crossing an open walk between the passes of a fast
# guard, reading a full-circle camera and choosing between two doors. Target to the north-east.
# Meant to be fair: every enemy can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  29 ####################################################
#  28 #.....................................#............#
#  27 #.....................................#............#
#  26 #..............................#......#.........G..#
#  25 #...#......###############............#..#.........#
#  24 #..........###############...............#..####...#
#  23 #..........###############.......C....#..#.........#
#  22 #..........###############.........#..#..#.........#
#  21 #..........###############............#..#..####...#
#  20 #..........###############............#..#.........#
#  19 #...#..........................#......#............#
#  18 #.....................................#..........C.#
#  17 #.......g.............................#######.######
#  16 ####################..###########.#####............#
#  15 #..................................................#
#  14 #...g..............................................#
#  13 #..................................................#
#  12 ############.###########################..#........#
#  11 ########..................................#........#
#  10 ########..................................#........#
#   9 ########..................................#........#
#   8 ########..#####.##########.#########.###..#........#
#   7 ########..#####.##########.#########.###..#........#
#   6 ########..................................######...#
#   5 #......#.g................................#........#
#   4 #......#..##########.##########.########..#........#
#   3 #..S......##########.##########.########..#........#
#   2 #......#..................................#........#
#   1 #......#..................................#........#
#   0 ####################################################
#     0123456789012345678901234567890123456789012345678901
version: 1
name: n01-greenhouse
size: [52, 30]
horizon: 1000
start: {at: [3.5, 3.5], heading: east}
goal: {at: [48.5, 26.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 52, 1]
  - rect: [0, 1, 1, 29]
  - rect: [7, 1, 1, 2]
  - rect: [42, 1, 1, 12]
  - rect: [51, 1, 1, 29]
  - rect: [10, 3, 10, 2]
  - rect: [21, 3, 10, 2]
  - rect: [32, 3, 8, 2]
  - rect: [7, 4, 1, 9]
  - rect: [1, 6, 6, 7]
  - rect: [43, 6, 5, 1]
  - rect: [10, 7, 5, 2]
  - rect: [16, 7, 10, 2]
  - rect: [27, 7, 9, 2]
  - rect: [37, 7, 3, 2]
  - rect: [8, 12, 4, 1]
  - rect: [13, 12, 27, 1]
  - rect: [1, 16, 19, 1]
  - rect: [22, 16, 11, 1]
  - rect: [34, 16, 5, 1]
  - rect: [38, 17, 7, 1]
  - rect: [46, 17, 5, 1]
  - rect: [38, 18, 1, 6]
  - rect: [4, 19, 1, 1]
  - rect: [31, 19, 1, 1]
  - rect: [11, 20, 15, 6]
  - rect: [41, 20, 1, 6]
  - rect: [44, 21, 4, 1]
  - rect: [35, 22, 1, 1]
  - rect: [44, 24, 4, 1]
  - rect: [4, 25, 1, 1]
  - rect: [38, 25, 1, 5]
  - rect: [31, 26, 1, 1]
  - rect: [1, 29, 37, 1]
  - rect: [39, 29, 12, 1]
cameras:
  # misting gantry in the palm house, full circle and back: 60 steps
  - at: [33.5, 23.5]
    range: 6
    fov: 60
    sweep: {from: 0, to: 360, period: 60}
  # orchid room, over the south door, sweeping the room: 40 steps
  - at: [49.5, 18.5]
    range: 8
    fov: 50
    sweep: {from: 90, to: 180, period: 40}
guards:
  # a propagator, round the north bench row anticlockwise at half speed: 70 cells at 0.5, 140 steps
  - path: [[9.5, 5.5], [40.5, 5.5], [40.5, 9.5], [9.5, 9.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # the groundskeeper, the central walk east and back west at full speed: 42 cells each way at 1.0,
  #   84 steps
  - path: [[4.5, 14.5], [46.5, 14.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # the palm keeper, round the big bed clockwise at half speed: 60 cells at 0.5, 120 steps
  - path: [[8.5, 17.5], [8.5, 27.5], [28.5, 27.5], [28.5, 17.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
expect:
  solvable: true
