# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# n09 -- a travelling fair after closing: midway, carousel, ghost train and the cash caravan.
# The player starts in the generator caravan (south-west) and must reach the cash caravan in the
# north-east. The south of the fair holds the bumper-car rink (two entrances; an attendant walks
# clockwise round the cars at quarter speed) and the ghost train, a winding track two wide, in at
# its west end and out at its north-east corner. A row of stalls with three gaps separates them from
# the midway, which a barker walks east and back west at full speed and a camera at its east end
# watches, turning a little either way. A second row of stalls with five gaps opens onto the north:
# the carousel, round which its operator walks anticlockwise at half speed, the ferris wheel with
# its queue rails, and the cash caravan, with a south door and a west door. A camera on the
# caravan's south-west corner sweeps west to south over the way to both doors, and the cashier's
# minder walks between the wheel and the caravan north and back south at half speed. Tests choosing
# stall gaps and timing a run across a midway past a fast guard and a long camera, a detour through
# a winding track, and reaching a door between a pacing guard and a sweep. Target to the north-east.
# Meant to be fair: every enemy can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  33 ######################################################
#  32 #..........................................#.........#
#  31 #..........................................#.........#
#  30 #......................####................#......G..#
#  29 #.............................#######................#
#  28 #..........#####..............#######......#..###.#..#
#  27 #.........#######.............#######......#......#..#
#  26 #.........#######.............#######......#.........#
#  25 #.........#######.............#######......#####.#####
#  24 #.........#######.............#######.....C..........#
#  23 #.........#######.........#...#######................#
#  22 #..........#####..........#..........................#
#  21 #.........................#..........................#
#  20 #.......g.................#..........................#
#  19 #......................................g.............#
#  18 #####.##########..##########.##########..#########.###
#  17 #####.##########..##########.##########..#########.###
#  16 #####.##########..##########.##########..#########.###
#  15 #....................................................#
#  14 #..g.................................................#
#  13 #...................................................C#
#  12 #....................................................#
#  11 ########.#################.##################.########
#  10 ########.#################.##################.########
#   9 ########.#################.##################.########
#   8 #.........###############...#################..#######
#   7 #.........#.............#...##.......###.......#######
#   6 #.........#.........#.......##.......###.......#######
#   5 #######...#...#.#.......#...##..###..###..############
#   4 #.....#.................#.......###..###..############
#   3 #.....#...#.......#.....#.......###.......############
#   2 #.S.......#.g...........#...#######.......############
#   1 #.....#...###############...##########################
#   0 ######################################################
#     012345678901234567890123456789012345678901234567890123
version: 1
name: n09-fairground
size: [54, 34]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [50.5, 30.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 54, 1]
  - rect: [0, 1, 1, 33]
  - rect: [6, 1, 1, 1]
  - rect: [10, 1, 15, 1]
  - rect: [28, 1, 26, 1]
  - rect: [10, 2, 1, 2]
  - rect: [24, 2, 1, 4]
  - rect: [28, 2, 7, 1]
  - rect: [42, 2, 12, 4]
  - rect: [6, 3, 1, 3]
  - rect: [18, 3, 1, 1]
  - rect: [32, 3, 3, 3]
  - rect: [37, 4, 3, 8]
  - rect: [1, 5, 5, 1]
  - rect: [10, 5, 1, 7]
  - rect: [14, 5, 1, 1]
  - rect: [16, 5, 1, 1]
  - rect: [28, 5, 2, 7]
  - rect: [20, 6, 1, 1]
  - rect: [47, 6, 7, 6]
  - rect: [24, 7, 1, 5]
  - rect: [11, 8, 13, 4]
  - rect: [30, 8, 7, 4]
  - rect: [40, 8, 5, 4]
  - rect: [1, 9, 7, 3]
  - rect: [9, 9, 1, 3]
  - rect: [25, 9, 1, 3]
  - rect: [27, 9, 1, 3]
  - rect: [46, 9, 1, 3]
  - rect: [53, 12, 1, 22]
  - rect: [1, 16, 4, 3]
  - rect: [6, 16, 10, 3]
  - rect: [18, 16, 10, 3]
  - rect: [29, 16, 10, 3]
  - rect: [41, 16, 9, 3]
  - rect: [51, 16, 2, 3]
  - rect: [26, 20, 1, 4]
  - rect: [11, 22, 5, 7]
  - rect: [10, 23, 1, 5]
  - rect: [16, 23, 1, 5]
  - rect: [30, 23, 7, 7]
  - rect: [43, 25, 5, 1]
  - rect: [49, 25, 4, 1]
  - rect: [43, 26, 1, 3]
  - rect: [50, 27, 1, 2]
  - rect: [46, 28, 3, 1]
  - rect: [23, 30, 4, 1]
  - rect: [43, 30, 1, 4]
  - rect: [1, 33, 42, 1]
  - rect: [44, 33, 9, 1]
cameras:
  # on the cash caravan's south-west corner, sweeping west to south: 40 steps
  - at: [42.5, 24.5]
    range: 8
    fov: 60
    sweep: {from: 180, to: 270, period: 40}
  # at the midway's east end, looking west along it, turning a little either way: 60 steps
  - at: [52.5, 13.5]
    range: 12
    fov: 40
    sweep: {from: 160, to: 200, period: 60}
guards:
  # a barker, the midway east and back west at full speed: 48 cells each way at 1.0, 96 steps
  - path: [[3.5, 14.5], [51.5, 14.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # the carousel operator, round the carousel anticlockwise at half speed: 40 cells at 0.5, 80 steps
  - path: [[8.5, 20.5], [18.5, 20.5], [18.5, 30.5], [8.5, 30.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # the cashier's minder, between the ferris wheel and the caravan north and back south at half
  #   speed: 12 cells each way at 0.5, 48 steps
  - path: [[39.5, 19.5], [39.5, 31.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # a rink attendant, round the bumper cars clockwise at quarter speed: 30 cells at 0.25, 120 steps
  - path: [[12.5, 2.5], [12.5, 7.5], [22.5, 7.5], [22.5, 2.5]]
    speed: 0.25
    mode: loop
    range: 5
    fov: 90
expect:
  solvable: true
