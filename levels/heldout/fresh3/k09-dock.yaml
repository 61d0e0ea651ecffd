# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# k09 -- a dock: crates and containers on the quay, the target on a boat.
# A quay (south) with container stacks and crates, open water (walls) to the north, a jetty three
# cells wide running out into it and a boat moored east of the jetty, reached by a one-cell
# gangway. The target is at the boat's bow, east of its cabin. Three guards at different speeds:
# one runs round the container stacks at full speed, one strolls along the quay edge at a quarter
# speed, one paces the boat's deck at half speed; a camera on a crane pole at the jetty's base
# sweeps the jetty. Tests using containers as cover against a fast patrol, passing a slow one and
# timing the gangway. Start in the south-west, target to the north-east. Fair: every enemy can be
# seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  33 ######################################################
#  32 ######################################################
#  31 ######################################################
#  30 ########################...###########################
#  29 ########################...###...............#########
#  28 ########################...###.g.............#########
#  27 ########################...###....####.......#########
#  26 ########################..........####.....G.#########
#  25 ########################...###....####.......#########
#  24 ########################...###...............#########
#  23 ########################...###########################
#  22 ########################...###########################
#  21 ########################...###########################
#  20 ########################...###########################
#  19 #..........................C.........................#
#  18 #.............g......................................#
#  17 #...................##........#......................#
#  16 #....................................................#
#  15 #....................................................#
#  14 #....................................##..............#
#  13 #....##..............................##..............#
#  12 #...........#####...##...######......##........#.....#
#  11 #...........#####...##...######......##..............#
#  10 #...................##...............................#
#   9 #...#...............##...............................#
#   8 #..........######...##............######.............#
#   7 #..........######...##............######........##...#
#   6 #...............................................##...#
#   5 #....................................................#
#   4 #.......g............................................#
#   3 #....................................................#
#   2 #..............##............###.........##..........#
#   1 #S.......................................##..........#
#   0 ######################################################
#     012345678901234567890123456789012345678901234567890123
version: 1
name: k09-dock
size: [54, 34]
horizon: 1000
start: {at: [1.5, 1.5], heading: north}
goal: {at: [43.5, 26.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 54, 1]
  - rect: [0, 1, 1, 33]
  - rect: [41, 1, 2, 2]
  - rect: [53, 1, 1, 33]
  - rect: [15, 2, 2, 1]
  - rect: [29, 2, 3, 1]
  - rect: [48, 6, 2, 2]
  - rect: [11, 7, 6, 2]
  - rect: [20, 7, 2, 6]
  - rect: [34, 7, 6, 2]
  - rect: [4, 9, 1, 1]
  - rect: [12, 11, 5, 2]
  - rect: [25, 11, 6, 2]
  - rect: [37, 11, 2, 4]
  - rect: [47, 12, 1, 1]
  - rect: [5, 13, 2, 1]
  - rect: [20, 17, 2, 1]
  - rect: [30, 17, 1, 1]
  - rect: [1, 20, 23, 14]
  - rect: [27, 20, 26, 4]
  - rect: [27, 24, 3, 2]
  - rect: [45, 24, 8, 10]
  - rect: [34, 25, 4, 3]
  - rect: [27, 27, 3, 7]
  - rect: [30, 30, 15, 4]
  - rect: [24, 31, 3, 3]
cameras:
  # a crane pole at the jetty's base, sweeping the jetty and the quay edge: 64 steps
  - at: [27.5, 19.5]
    range: 7
    fov: 50
    sweep: {from: 90, to: 180, period: 64}
guards:
  # round the container stacks at full speed, anticlockwise: 96 cells, 96 steps
  - path: [[8.5, 4.5], [44.5, 4.5], [44.5, 16.5], [8.5, 16.5]]
    speed: 1.0
    mode: loop
    range: 5
    fov: 90
  # the quay edge at a quarter speed: 24 cells each way, 192 steps
  - path: [[14.5, 18.5], [38.5, 18.5]]
    speed: 0.25
    mode: pingpong
    range: 4
    fov: 90
  # on the boat's deck, fore and aft at half speed: 12 cells each way, 48 steps
  - path: [[31.5, 28.5], [43.5, 28.5]]
    speed: 0.5
    mode: pingpong
    range: 3
    fov: 90
expect:
  solvable: true
