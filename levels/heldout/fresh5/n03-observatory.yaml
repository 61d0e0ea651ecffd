# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# n03 -- a mountain observatory: the dome, its turning telescope and the control room.
# The player starts in the cloakroom (south-west) and must reach the east end of the control room,
# north of the dome. The entrance hall runs along the south with four display cases, and an
# astronomer walks it east and back west at half speed; from it a vestibule leads north to the
# dome's south door and passages lead to the plate library (west) and the workshop (east). The dome
# is an octagon. The telescope on its pier in the middle is a long-range camera turning full circle
# and back every 160 steps; four pier legs and four consoles, one on each axis, cast fixed shadows
# (the consoles hide the four doors from it), and the dome keeper walks a square round the pier
# anticlockwise at half speed. The library, where the librarian walks round the plate shelves at
# quarter speed, and the workshop, where a technician walks round the benches at quarter speed, lead
# to the dome's west and east doors; the library also has a door into the control room's west end, a
# way round the dome. In the control room the night observer walks along the monitor desks east and
# back west at half speed. Tests moving ahead of or behind a slowly turning camera in a round room,
# using fixed shadows, timing a square loop and choosing between the dome and the library. Target to
# the north-east. Meant to be fair: every enemy can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  39 ####################################################
#  38 ##############........................##############
#  37 ##############........................##############
#  36 ##############........#............G..##############
#  35 ##############...###..#...............##############
#  34 ##############........................##############
#  33 ############...g......................##############
#  32 ############..........................##############
#  31 ############..###########.##########################
#  30 #............############.############.............#
#  29 #............############.############.............#
#  28 #............############.############.............#
#  27 #..########..########.........########....######...#
#  26 #............#######...........#######.............#
#  25 #............######.............######.............#
#  24 #............#####...............#####.............#
#  23 #..####.###..####........#........####.............#
#  22 #............####.................####.............#
#  21 #............####......#...#......####....##..##...#
#  20 #............####.................####....##..##...#
#  19 #....................#...C...#............##..##...#
#  18 #............####.................####....##..##...#
#  17 #..###.####..####......#...#......####....##..##...#
#  16 #............####.................####.............#
#  15 #............####........#........####.............#
#  14 #............#####...............#####.g...........#
#  13 #..########..######g............######.............#
#  12 #............#######...........#######.............#
#  11 #............########.........########....######...#
#  10 #g...........############.############.............#
#   9 ###########.#############.##############.###########
#   8 ###########.############...#############.###########
#   7 ###########.############...#############.###########
#   6 ##########................................##########
#   5 #.......##g...............................##########
#   4 #.......##................................##########
#   3 #.............##....##.......##....##.....##########
#   2 #.S.....##....##....##.......##....##.....##########
#   1 #.......##................................##########
#   0 ####################################################
#     0123456789012345678901234567890123456789012345678901
version: 1
name: n03-observatory
size: [52, 40]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [35.5, 36.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 52, 1]
  - rect: [0, 1, 1, 39]
  - rect: [8, 1, 2, 2]
  - rect: [42, 1, 10, 9]
  - rect: [14, 2, 2, 2]
  - rect: [20, 2, 2, 2]
  - rect: [29, 2, 2, 2]
  - rect: [35, 2, 2, 2]
  - rect: [8, 4, 2, 6]
  - rect: [1, 6, 7, 4]
  - rect: [10, 7, 1, 3]
  - rect: [12, 7, 12, 3]
  - rect: [27, 7, 13, 3]
  - rect: [41, 7, 1, 3]
  - rect: [24, 9, 1, 2]
  - rect: [26, 9, 1, 2]
  - rect: [13, 10, 11, 1]
  - rect: [27, 10, 11, 1]
  - rect: [51, 10, 1, 30]
  - rect: [13, 11, 8, 1]
  - rect: [30, 11, 8, 1]
  - rect: [42, 11, 6, 1]
  - rect: [13, 12, 7, 1]
  - rect: [31, 12, 7, 1]
  - rect: [3, 13, 8, 1]
  - rect: [13, 13, 6, 1]
  - rect: [32, 13, 6, 1]
  - rect: [13, 14, 5, 1]
  - rect: [33, 14, 5, 1]
  - rect: [13, 15, 4, 4]
  - rect: [25, 15, 1, 1]
  - rect: [34, 15, 4, 4]
  - rect: [3, 17, 3, 1]
  - rect: [7, 17, 4, 1]
  - rect: [23, 17, 1, 1]
  - rect: [27, 17, 1, 1]
  - rect: [42, 17, 2, 5]
  - rect: [46, 17, 2, 5]
  - rect: [21, 19, 1, 1]
  - rect: [29, 19, 1, 1]
  - rect: [13, 20, 4, 11]
  - rect: [34, 20, 4, 12]
  - rect: [23, 21, 1, 1]
  - rect: [27, 21, 1, 1]
  - rect: [3, 23, 4, 1]
  - rect: [8, 23, 3, 1]
  - rect: [25, 23, 1, 1]
  - rect: [17, 24, 1, 8]
  - rect: [33, 24, 1, 8]
  - rect: [18, 25, 1, 7]
  - rect: [32, 25, 1, 7]
  - rect: [19, 26, 1, 6]
  - rect: [31, 26, 1, 6]
  - rect: [3, 27, 8, 1]
  - rect: [20, 27, 1, 5]
  - rect: [30, 27, 1, 5]
  - rect: [42, 27, 6, 1]
  - rect: [21, 28, 4, 4]
  - rect: [26, 28, 4, 4]
  - rect: [1, 31, 11, 9]
  - rect: [14, 31, 3, 1]
  - rect: [38, 31, 13, 9]
  - rect: [12, 34, 2, 6]
  - rect: [17, 35, 3, 1]
  - rect: [22, 35, 1, 2]
  - rect: [14, 39, 24, 1]
cameras:
  # the telescope on its pier, turning full circle and back: 160 steps
  - at: [25.5, 19.5]
    range: 10
    fov: 70
    sweep: {from: 0, to: 360, period: 160}
guards:
  # an astronomer, the entrance hall east and back west at half speed: 30 cells each way at 0.5, 120
  #   steps
  - path: [[10.5, 5.5], [40.5, 5.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # the librarian, round the plate shelves anticlockwise at quarter speed: 60 cells at 0.25, 240
  #   steps
  - path: [[1.5, 10.5], [11.5, 10.5], [11.5, 30.5], [1.5, 30.5]]
    speed: 0.25
    mode: loop
    range: 5
    fov: 90
  # a technician, round the workbenches clockwise at quarter speed: 40 cells at 0.25, 160 steps
  - path: [[39.5, 14.5], [39.5, 24.5], [49.5, 24.5], [49.5, 14.5]]
    speed: 0.25
    mode: loop
    range: 5
    fov: 90
  # the dome keeper, round the telescope anticlockwise at half speed: 48 cells at 0.5, 96 steps
  - path: [[19.5, 13.5], [31.5, 13.5], [31.5, 25.5], [19.5, 25.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # the night observer, along the monitor desks east and back west at half speed: 20 cells each way
  #   at 0.5, 80 steps
  - path: [[15.5, 33.5], [35.5, 33.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
