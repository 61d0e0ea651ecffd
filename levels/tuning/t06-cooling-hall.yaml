# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# t06-cooling-hall -- a data-centre cooling hall: an underfloor duct with side pockets, rack rows above.
# The player starts in the plant room (south-west) and must reach the cooling control room (north-west
# corner of the hall). The only way up is the underfloor duct, one cell wide, with one-cell side pockets;
# an inspection drone crawls it east and back at half speed. At its east end the duct climbs a riser
# into the hall, where a camera sweeps the riser head and a technician walks the south aisle at full
# speed; two rack rows with gaps lead north-west. Tests hiding in duct pockets from a guard in a
# one-cell duct, timing a camera over a doorway and a fast guard on a long aisle.
# Enemies repeat with a common period of 640 steps.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  29 ##################################################
#  28 #.......#........................................#
#  27 #.G.....#........................................#
#  26 #...##...........................................#
#  25 #.......#........................................#
#  24 #########........................................#
#  23 #................................................#
#  22 #.....############.###########.###########.......#
#  21 #.....############.###########.###########.......#
#  20 #................................................#
#  19 #.........g......................................#
#  18 #................................................#
#  17 #.....######.###########.###########.#####.......#
#  16 #.....######.###########.###########.#####.......#
#  15 #..............................................C.#
#  14 #...g............................................#
#  13 #................................................#
#  12 #############################################.####
#  11 #############################################.####
#  10 #############################################.####
#   9 #############################################.####
#   8 #############################################.####
#   7 #############################################..###
#   6 #############################################.####
#   5 #############################################.####
#   4 #.....######.#######.#######.#######.########.####
#   3 #........g....................................####
#   2 #.S...##########.#######.#######.#######.#########
#   1 #.....############################################
#   0 ##################################################
#     01234567890123456789012345678901234567890123456789
version: 1
name: t06-cooling-hall
size: [50, 30]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [2.5, 27.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 50, 1]
  - rect: [0, 1, 1, 4]
  - rect: [6, 1, 44, 1]
  - rect: [6, 2, 10, 1]
  - rect: [17, 2, 7, 1]
  - rect: [25, 2, 7, 1]
  - rect: [33, 2, 7, 1]
  - rect: [41, 2, 9, 1]
  - rect: [46, 3, 4, 4]
  - rect: [6, 4, 6, 1]
  - rect: [13, 4, 7, 1]
  - rect: [21, 4, 7, 1]
  - rect: [29, 4, 7, 1]
  - rect: [37, 4, 8, 1]
  - rect: [0, 5, 45, 8]
  - rect: [47, 7, 3, 1]
  - rect: [46, 8, 4, 5]
  - rect: [0, 13, 1, 11]
  - rect: [49, 13, 1, 16]
  - rect: [6, 16, 6, 2]
  - rect: [13, 16, 11, 2]
  - rect: [25, 16, 11, 2]
  - rect: [37, 16, 5, 2]
  - rect: [6, 21, 12, 2]
  - rect: [19, 21, 11, 2]
  - rect: [31, 21, 11, 2]
  - rect: [0, 24, 9, 1]
  - rect: [0, 25, 1, 4]
  - rect: [8, 25, 1, 1]
  - rect: [4, 26, 2, 1]
  - rect: [8, 27, 1, 2]
  - rect: [0, 29, 50, 1]
cameras:
  # camera over the riser head, sweeping west to south: 64 steps
  - at: [47.5, 15.5]
    range: 7
    fov: 60
    sweep: {from: 180, to: 270, period: 64}
guards:
  # an inspection drone, along the duct east and back at half speed (128 steps)
  - path: [[9.5, 3.5], [41.5, 3.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # a technician, the south aisle east and back at full speed (80 steps)
  - path: [[4.5, 14.5], [44.5, 14.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # a second technician, the cold aisle between the racks at half speed (128 steps)
  - path: [[10.5, 19.5], [42.5, 19.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
