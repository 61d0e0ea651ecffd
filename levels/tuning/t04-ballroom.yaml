# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# t04-ballroom -- a ballroom: a ring of columns, two guards circling the other way round, the stage.
# The player starts in the cloakroom (south) and must reach the stage door (north, behind the stage).
# The ballroom floor has a ring of ten columns; a footman walks round outside the ring clockwise at
# half speed and a security man round inside it anticlockwise at full speed. A camera over the main
# doors looks into the room and sweeps; the stage blocks the middle of the north wall with passages
# at either end. Tests pillared cover against two circling guards going opposite ways and reading a
# camera before entering.
# Enemies repeat with a common period of 720 steps.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  29 ############################################
#  28 #....................G.....................#
#  27 ########.##########################.########
#  26 #.............################.............#
#  25 #.............################.............#
#  24 #.............################.............#
#  23 #..........................................#
#  22 #..........................................#
#  21 #.........#.....#.....#.....#....#.........#
#  20 #..........................................#
#  19 #..........................................#
#  18 #..........................................#
#  17 #..........................................#
#  16 #.........#......................#.........#
#  15 #.........#......................#.........#
#  14 #..........................................#
#  13 #..........................................#
#  12 #............g.............................#
#  11 #..........................................#
#  10 #.........#.....#.....#.....#....#.........#
#   9 #..........................................#
#   8 #..........................................#
#   7 #...C..g...................................#
#   6 #..........................................#
#   5 ##########.#############.########.##########
#   4 #..............#............#..............#
#   3 #..............#............#..............#
#   2 #..............#.S..........#..............#
#   1 #..............#............#..............#
#   0 ############################################
#     01234567890123456789012345678901234567890123
version: 1
name: t04-ballroom
size: [44, 30]
horizon: 1000
start: {at: [17.5, 2.5], heading: east}
goal: {at: [21.5, 28.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 44, 1]
  - rect: [0, 1, 1, 4]
  - rect: [15, 1, 1, 4]
  - rect: [28, 1, 1, 4]
  - rect: [43, 1, 1, 4]
  - rect: [0, 5, 10, 1]
  - rect: [11, 5, 13, 1]
  - rect: [25, 5, 8, 1]
  - rect: [34, 5, 10, 1]
  - rect: [0, 6, 1, 21]
  - rect: [43, 6, 1, 21]
  - rect: [10, 10, 1, 1]
  - rect: [16, 10, 1, 1]
  - rect: [22, 10, 1, 1]
  - rect: [28, 10, 1, 1]
  - rect: [33, 10, 1, 1]
  - rect: [10, 15, 1, 2]
  - rect: [33, 15, 1, 2]
  - rect: [10, 21, 1, 1]
  - rect: [16, 21, 1, 1]
  - rect: [22, 21, 1, 1]
  - rect: [28, 21, 1, 1]
  - rect: [33, 21, 1, 1]
  - rect: [14, 24, 16, 3]
  - rect: [0, 27, 8, 1]
  - rect: [9, 27, 26, 1]
  - rect: [36, 27, 8, 1]
  - rect: [0, 28, 1, 1]
  - rect: [43, 28, 1, 1]
  - rect: [0, 29, 44, 1]
cameras:
  # camera over the west doors, sweeping east to north: 48 steps
  - at: [4.5, 7.5]
    range: 8
    fov: 60
    sweep: {from: 0, to: 90, period: 48}
guards:
  # a footman, outside the column ring clockwise at half speed (180 steps)
  - path: [[7.5, 7.5], [7.5, 23.5], [36.5, 23.5], [36.5, 7.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # a security man, inside the ring anticlockwise at full speed (48 steps)
  - path: [[13.5, 12.5], [30.5, 12.5], [30.5, 19.5], [13.5, 19.5]]
    speed: 1.0
    mode: loop
    range: 5
    fov: 90
expect:
  solvable: true
