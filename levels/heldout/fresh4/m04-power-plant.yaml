# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# m04 -- a power plant: three turbines, a fast patrol, a pipe gallery and the control room.
# The player comes in by the west airlock and must reach the control room in the north-east corner
# of the turbine hall (one two-cell door in its south wall, a camera in the room's far corner
# sweeping the door). Three turbine sets fill the middle of the hall east to west, with three-cell
# gaps between them; an engineer circles the middle turbine at half speed and a fast patrol runs
# the north aisle end to end at full speed, so the player must wait behind the cooling pumps
# (north) or the condensers (south) for it to pass. A camera on the east wall sweeps the north
# aisle. The detour is the pipe gallery under the floor: a ladder from the airlock down, a long
# two-cell gallery walked back and forth by a maintenance worker at half speed with five one-cell
# recesses to step into, and a shaft up into the hall's east end. Tests waiting for a fast guard
# to pass, slipping round a circling one and weighing the gallery detour. Target to the
# north-east. Fair: every enemy can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  31 ######################################################
#  30 #.......................................#............#
#  29 #.......................................#C...........#
#  28 #.....###.....###.....###.....###.......#.....##.G...#
#  27 #.....###.....###.....###.....###.......#.....##.....#
#  26 #.....###.....###.....###.....###.......#............#
#  25 #.......................................####..########
#  24 #....................................................#
#  23 #....................................................#
#  22 #..........................................g........C#
#  21 #....................................................#
#  20 #....................................................#
#  19 #.....############...############...############.....#
#  18 #.....############...############...############.....#
#  17 #.....############...############...############.....#
#  16 #.....############...############...############.....#
#  15 #....................................................#
#  14 #####..............g.................................#
#  13 #...#................................................#
#  12 #...#................................................#
#  11 #.S.......###.............###...........###..........#
#  10 #...#.....###.............###...........###..........#
#   9 #...#................................................#
#   8 ##.##................................................#
#   7 ##.###############################################.###
#   6 ##.###############################################.###
#   5 ##.###############################################.###
#   4 ##.###############################################.###
#   3 ##.#######.#######.#######.#######.#######.#######.###
#   2 #....................................................#
#   1 #....g...............................................#
#   0 ######################################################
#     012345678901234567890123456789012345678901234567890123
version: 1
name: m04-power-plant
size: [54, 32]
horizon: 1000
start: {at: [2.5, 11.5], heading: east}
goal: {at: [49.5, 28.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 54, 1]
  - rect: [0, 1, 1, 31]
  - rect: [53, 1, 1, 31]
  - rect: [1, 3, 1, 6]
  - rect: [3, 3, 7, 5]
  - rect: [11, 3, 7, 5]
  - rect: [19, 3, 7, 5]
  - rect: [27, 3, 7, 5]
  - rect: [35, 3, 7, 5]
  - rect: [43, 3, 7, 5]
  - rect: [51, 3, 3, 5]
  - rect: [10, 4, 40, 4]
  - rect: [3, 8, 2, 1]
  - rect: [4, 9, 1, 2]
  - rect: [10, 10, 3, 2]
  - rect: [26, 10, 3, 2]
  - rect: [40, 10, 3, 2]
  - rect: [4, 12, 1, 3]
  - rect: [1, 14, 4, 1]
  - rect: [6, 16, 12, 4]
  - rect: [21, 16, 12, 4]
  - rect: [36, 16, 12, 4]
  - rect: [40, 25, 1, 7]
  - rect: [41, 25, 3, 1]
  - rect: [46, 25, 8, 1]
  - rect: [6, 26, 3, 3]
  - rect: [14, 26, 3, 3]
  - rect: [22, 26, 3, 3]
  - rect: [30, 26, 3, 3]
  - rect: [46, 27, 2, 2]
  - rect: [1, 31, 53, 1]
cameras:
  # the east wall of the hall, sweeping the north aisle: 80 steps
  - at: [52.5, 22.5]
    range: 9
    fov: 40
    sweep: {from: 130, to: 230, period: 80}
  # the control room's north-west corner, sweeping its door: 40 steps
  - at: [41.5, 29.5]
    range: 8
    fov: 60
    sweep: {from: 270, to: 340, period: 40}
guards:
  # the fast patrol, the north aisle east and back at full speed: 40 cells each way at 1.0, 80
  #   steps
  - path: [[43.5, 22.5], [3.5, 22.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # the engineer, round the middle turbine anticlockwise at half speed: 40 cells at 0.5, 80 steps
  - path: [[19.5, 14.5], [33.5, 14.5], [33.5, 20.5], [19.5, 20.5]]
    speed: 0.5
    mode: loop
    range: 4
    fov: 90
  # the maintenance worker, the pipe gallery east and back at half speed: 40 cells each way at
  #   0.5, 160 steps
  - path: [[5.5, 1.5], [45.5, 1.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
