# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# t08-harbour-fort -- a harbour fort: a long rampart passage where the sentry turns back, the parade ground, the governor.
# The player starts at the sally port (south-west) and must reach the governor's room (north-west).
# The sea rampart is a passage two cells wide along the south wall with embrasures (pockets) in its
# north side; a sentry walks it east and back at half speed, turning back well short of the ends.
# The passage climbs at its east end to the parade ground, where a patrol circles the powder magazine
# at full speed and a camera on the east gate sweeps. The barracks range north of the parade ground
# has three doors; the governor's room is at its west end. Tests a long corridor with a guard that
# turns back, pockets, a fast circling guard and a swept gate.
# Enemies repeat with a common period of 480 steps.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  33 ##################################################
#  32 ##################################################
#  31 ##........##........####........####........######
#  30 ##.G......##........####........####........######
#  29 ##....##..##........####........####........######
#  28 ##........#####.###########.###########.##########
#  27 ##.............................................###
#  26 ##..g..........................................###
#  25 ##############.############.#############.########
#  24 ##############.############.#############.########
#  23 ##########......................................##
#  22 ##########....................................C.##
#  21 ##########....##................................##
#  20 ##########....##................................##
#  19 ##########..........##########..................##
#  18 ##########..........##########..................##
#  17 ##########..........##########..................##
#  16 ##########..........##########........##........##
#  15 ##########............................##........##
#  14 ##########........g.............................##
#  13 ##########......................................##
#  12 ##########......................................##
#  11 ##############################################..##
#  10 ##############################################..##
#   9 ##############################################..##
#   8 ##############################################..##
#   7 ##############################################..##
#   6 ##############################################..##
#   5 ##############################################..##
#   4 #....#######.#######.#######.#######.#########..##
#   3 #.S..#######.#######.#######.#######.#########..##
#   2 #................................................#
#   1 #....#...g.......................................#
#   0 ##################################################
#     01234567890123456789012345678901234567890123456789
version: 1
name: t08-harbour-fort
size: [50, 34]
horizon: 1000
start: {at: [2.5, 3.5], heading: east}
goal: {at: [3.5, 30.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 50, 1]
  - rect: [0, 1, 1, 4]
  - rect: [5, 1, 1, 1]
  - rect: [49, 1, 1, 2]
  - rect: [5, 3, 7, 2]
  - rect: [13, 3, 7, 2]
  - rect: [21, 3, 7, 2]
  - rect: [29, 3, 7, 2]
  - rect: [37, 3, 9, 2]
  - rect: [48, 3, 2, 21]
  - rect: [0, 5, 46, 7]
  - rect: [0, 12, 10, 12]
  - rect: [38, 15, 2, 2]
  - rect: [20, 16, 10, 4]
  - rect: [14, 20, 2, 2]
  - rect: [0, 24, 14, 2]
  - rect: [15, 24, 12, 2]
  - rect: [28, 24, 13, 2]
  - rect: [42, 24, 8, 2]
  - rect: [0, 26, 2, 6]
  - rect: [47, 26, 3, 2]
  - rect: [10, 28, 5, 1]
  - rect: [16, 28, 11, 1]
  - rect: [28, 28, 11, 1]
  - rect: [40, 28, 10, 1]
  - rect: [6, 29, 2, 1]
  - rect: [10, 29, 2, 3]
  - rect: [20, 29, 4, 3]
  - rect: [32, 29, 4, 3]
  - rect: [44, 29, 6, 3]
  - rect: [0, 32, 50, 2]
cameras:
  # camera on the east gate, sweeping west to south: 60 steps
  - at: [46.5, 22.5]
    range: 8
    fov: 60
    sweep: {from: 180, to: 270, period: 60}
guards:
  # the sentry, along the rampart east and back at half speed, turning short of the ends (120 steps)
  - path: [[9.5, 1.5], [39.5, 1.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # a patrol, round the powder magazine at full speed (40 steps)
  - path: [[18.5, 14.5], [31.5, 14.5], [31.5, 21.5], [18.5, 21.5]]
    speed: 1.0
    mode: loop
    range: 5
    fov: 90
  # a corporal, the barracks corridor west and back at half speed (160 steps)
  - path: [[4.5, 26.5], [44.5, 26.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
