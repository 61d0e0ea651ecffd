# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh2 6 -- an open courtyard with crates, crossed by five patrols.
# A walled courtyard 48 x 32 scattered with twenty crates and stacks (1 x 3 up to 3 x 2). The
# player starts in the south-west corner; the target is in a loading bay in the north-east corner,
# a recess behind a wall stub that opens to the west. Five guards patrol: one runs back and forth
# at full speed across the whole yard from west to east along the middle, another at full speed
# across the west half further north, one walks north-south across the west part of the yard, in
# front of the start, one walks back and forth from south to north through the centre, so the
# lines cross, and one round a rectangle in the north-east quarter in front of the loading bay.
# Nothing but the crates blocks sight, and the guards see seven cells, so the way across is from
# crate to crate: wait in the lee of a stack for a patrol to pass and cross its line behind it.
# Tests using cover in the open and crossing patrol lines. Target to the north-east. Fair: the
# whole yard can be watched from cover.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  33 ##################################################
#  32 #................................................#
#  31 #.....................................##.........#
#  30 #..........##.........................##...#..G..#
#  29 #..........##..............................#.....#
#  28 #..........................................#####.#
#  27 #................###.............................#
#  26 #................###............##...............#
#  25 #.........g.................................##...#
#  24 #..................................###......##...#
#  23 #.......##...............##........###...........#
#  22 #.......##...............##......................#
#  21 #........................##......................#
#  20 #...g............................................#
#  19 #.............................g..................#
#  18 #............###.................................#
#  17 #............###............#....................#
#  16 #...........................#....................#
#  15 #....##.....................#....##.........##...#
#  14 #....##............##............##.........##...#
#  13 #....##............##............................#
#  12 #................................................#
#  11 #.............................................g..#
#  10 #................................................#
#   9 #................................................#
#   8 #...........###.............###..................#
#   7 #...........###.............###.......##.........#
#   6 #.....................................##.........#
#   5 #.....##...............g..............##.........#
#   4 #.....##.........##..............................#
#   3 #................##.......##.....................#
#   2 #.S.......................##.....................#
#   1 #................................................#
#   0 ##################################################
#     01234567890123456789012345678901234567890123456789
version: 1
name: g06-crate-courtyard
size: [50, 34]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [46.5, 30.5], radius: 1}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 50, 1]
  - rect: [0, 1, 1, 33]
  - rect: [49, 1, 1, 33]
  - rect: [26, 2, 2, 2]
  - rect: [17, 3, 2, 2]
  - rect: [6, 4, 2, 2]
  - rect: [38, 5, 2, 3]
  - rect: [12, 7, 3, 2]
  - rect: [28, 7, 3, 2]
  - rect: [5, 13, 2, 3]
  - rect: [19, 13, 2, 2]
  - rect: [33, 14, 2, 2]
  - rect: [44, 14, 2, 2]
  - rect: [28, 15, 1, 3]
  - rect: [13, 17, 3, 2]
  - rect: [25, 21, 2, 3]
  - rect: [8, 22, 2, 2]
  - rect: [35, 23, 3, 2]
  - rect: [44, 24, 2, 2]
  - rect: [17, 26, 3, 2]
  - rect: [32, 26, 2, 1]
  - rect: [43, 28, 5, 1]
  - rect: [11, 29, 2, 2]
  - rect: [43, 29, 1, 2]
  - rect: [38, 30, 2, 2]
  - rect: [1, 33, 48, 1]
guards:
  # west-east across the middle of the yard at full speed, from the east wall: 44 cells, pingpong
  # at 1.0, 88 steps
  - path: [[46.5, 11.5], [2.5, 11.5]]
    speed: 1
    mode: pingpong
    range: 7
    fov: 90
  # west-east across the north-west half at full speed, from the west: 22 cells, pingpong at 1.0,
  # 44 steps
  - path: [[4.5, 20.5], [26.5, 20.5]]
    speed: 1
    mode: pingpong
    range: 7
    fov: 90
  # north-south across the west part of the yard, from the north: 22 cells, pingpong at 0.5, 88
  # steps
  - path: [[10.5, 25.5], [10.5, 3.5]]
    speed: 0.5
    mode: pingpong
    range: 7
    fov: 90
  # south-north through the centre: 22 cells, pingpong at 0.5, 88 steps
  - path: [[23.5, 5.5], [23.5, 27.5]]
    speed: 0.5
    mode: pingpong
    range: 7
    fov: 90
  # clockwise round the north-east quarter in front of the loading bay: 44 cells, 88 steps
  - path: [[30.5, 19.5], [30.5, 29.5], [42.5, 29.5], [42.5, 19.5]]
    speed: 0.5
    mode: loop
    range: 7
    fov: 90
expect:
  solvable: true
