# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# m08 -- a data centre hall: five rack rows, full-circle cameras and the core-switch cage.
# The player comes in through the loading vestibule (south-west) and must reach the core-switch
# cage in the north-east corner, entered through a one-cell door in its west side. Five double
# rows of racks run east to west across the hall, split by a two-wide cross aisle in the middle
# and each with one more one-cell gap of its own at a different place; open aisles three wide run
# between them and round the walls. Three ceiling cameras turn full circle and back, each at its
# own period (80, 60 and 120 steps): two over the cross aisle and one over the north aisle before
# the cage. A technician walks a long loop round the middle of the hall at half speed, an engineer
# pushes a trolley along the middle aisle at a quarter speed and a security guard runs the south
# aisle back and forth at full speed. Tests reading turning cameras from behind racks, using the
# row gaps as a way north that avoids the watched cross aisle and timing the door of the cage.
# Target to the north-east. Fair: every enemy can be seen before it can see the player, though the
# technician comes out from behind the cage close to its door.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  33 ##################################################
#  32 #..........................................#.....#
#  31 #.............................................G..#
#  30 #...................................C......#...###
#  29 #..........................................#######
#  28 #................................................#
#  27 #................................................#
#  26 #.......##########.#####..#################......#
#  25 #.......##########.#####..#################......#
#  24 #................................................#
#  23 #.......................C........................#
#  22 #................................................#
#  21 #.......################..############.####......#
#  20 #.......################..############.####......#
#  19 ###..............................................#
#  18 ###.....................................g........#
#  17 ###............................................###
#  16 ###.....####.###########..#################....###
#  15 ###.....####.###########..#################....###
#  14 ###............................................###
#  13 #.......................C......................###
#  12 #..............................................###
#  11 #.......################..#########.#######......#
#  10 #.......################..#########.#######......#
#   9 #................................................#
#   8 #............................................g...#
#   7 #................................................#
#   6 #.......#######.########..#################......#
#   5 #####...#######.########..#################......#
#   4 #...#............................................#
#   3 #...#.........................................g..#
#   2 #.S..............................................#
#   1 #...#............................................#
#   0 ##################################################
#     01234567890123456789012345678901234567890123456789
version: 1
name: m08-server-room
size: [50, 34]
horizon: 1000
start: {at: [2.5, 2.5], heading: north}
goal: {at: [46.5, 31.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 50, 1]
  - rect: [0, 1, 1, 33]
  - rect: [4, 1, 1, 1]
  - rect: [49, 1, 1, 33]
  - rect: [4, 3, 1, 3]
  - rect: [1, 5, 4, 1]
  - rect: [8, 5, 7, 2]
  - rect: [16, 5, 8, 2]
  - rect: [26, 5, 17, 2]
  - rect: [8, 10, 16, 2]
  - rect: [26, 10, 9, 2]
  - rect: [36, 10, 7, 2]
  - rect: [47, 12, 3, 6]
  - rect: [1, 14, 2, 6]
  - rect: [8, 15, 4, 2]
  - rect: [13, 15, 11, 2]
  - rect: [26, 15, 17, 2]
  - rect: [8, 20, 16, 2]
  - rect: [26, 20, 12, 2]
  - rect: [39, 20, 4, 2]
  - rect: [8, 25, 10, 2]
  - rect: [19, 25, 5, 2]
  - rect: [26, 25, 17, 2]
  - rect: [43, 29, 7, 1]
  - rect: [43, 30, 1, 1]
  - rect: [47, 30, 3, 1]
  - rect: [43, 32, 1, 2]
  - rect: [1, 33, 49, 1]
cameras:
  # over the cross aisle, south, full circle and back: 80 steps
  - at: [24.5, 13.5]
    range: 6
    fov: 60
    sweep: {from: 0, to: 360, period: 80}
  # over the cross aisle, north, full circle and back: 60 steps
  - at: [24.5, 23.5]
    range: 6
    fov: 60
    sweep: {from: 0, to: 360, period: 60}
  # over the north aisle before the cage, full circle and back: 120 steps
  - at: [36.5, 30.5]
    range: 7
    fov: 60
    sweep: {from: 360, to: 0, period: 120}
guards:
  # the technician, round the middle of the hall anticlockwise at half speed: 120 cells at 0.5,
  #   240 steps
  - path: [[45.5, 8.5], [45.5, 28.5], [5.5, 28.5], [5.5, 8.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # an engineer with a trolley, the middle aisle west and back east at quarter speed: 30 cells
  #   each way at 0.25, 240 steps
  - path: [[40.5, 18.5], [10.5, 18.5]]
    speed: 0.25
    mode: pingpong
    range: 4
    fov: 90
  # security, the south aisle west and back east at full speed: 40 cells each way at 1.0, 80 steps
  - path: [[46.5, 3.5], [6.5, 3.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
