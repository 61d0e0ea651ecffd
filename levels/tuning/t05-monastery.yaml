# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# t05-monastery -- a monastery cloister: two monks walking the ring opposite ways, side chapels, the chapter house.
# The player starts in the gate lodge (south-west) and must reach the chapter house (north), whose only
# door opens off the north walk of the cloister. The cloister walk is a ring three cells wide round a
# walled garth; a monk walks it clockwise at half speed and the sacristan anticlockwise at full speed,
# so one of them often comes up from behind. Small side chapels (one- and two-cell alcoves) in the
# outer wall are the only cover. Tests waiting in pockets for two circling guards going opposite ways
# and picking the gap to cross to the door.
# Enemies repeat with a common period of 152 steps.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  31 ################################################
#  30 ################################################
#  29 ##############....................##############
#  28 ##############.....#........#..G..##############
#  27 ##############....................##############
#  26 ########################.#######################
#  25 #################.######.######.################
#  24 ###########..........................###########
#  23 ###########........................g.###########
#  22 ###########..........................###########
#  21 ###########...####################...###########
#  20 ###########...####################...###########
#  19 #########.....####################...###########
#  18 ###########...####################.....#########
#  17 ###########...####################...###########
#  16 ###########...####################...###########
#  15 ###########...####################...###########
#  14 ###########...####################...###########
#  13 ###########...####################...###########
#  12 #########.....####################...###########
#  11 ###########...####################.....#########
#  10 ###########...####################...###########
#   9 ###########..........................###########
#   8 ###########.g........................###########
#   7 ###########..........................###########
#   6 ############.#######.########.##################
#   5 ############.#######.########.##################
#   4 ##.......###.###################################
#   3 ##.......###.###################################
#   2 ##.S.........###################################
#   1 ##.......#######################################
#   0 ################################################
#     012345678901234567890123456789012345678901234567
version: 1
name: t05-monastery
size: [48, 32]
horizon: 1000
start: {at: [3.5, 2.5], heading: east}
goal: {at: [31.5, 28.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 48, 1]
  - rect: [0, 1, 2, 4]
  - rect: [9, 1, 39, 1]
  - rect: [13, 2, 35, 3]
  - rect: [9, 3, 3, 2]
  - rect: [0, 5, 12, 2]
  - rect: [13, 5, 7, 2]
  - rect: [21, 5, 8, 2]
  - rect: [30, 5, 18, 2]
  - rect: [0, 7, 11, 5]
  - rect: [37, 7, 11, 4]
  - rect: [14, 10, 20, 12]
  - rect: [39, 11, 9, 1]
  - rect: [0, 12, 9, 1]
  - rect: [37, 12, 11, 6]
  - rect: [0, 13, 11, 6]
  - rect: [39, 18, 9, 1]
  - rect: [0, 19, 9, 1]
  - rect: [37, 19, 11, 6]
  - rect: [0, 20, 11, 5]
  - rect: [0, 25, 17, 1]
  - rect: [18, 25, 6, 1]
  - rect: [25, 25, 6, 1]
  - rect: [32, 25, 16, 1]
  - rect: [0, 26, 24, 1]
  - rect: [25, 26, 23, 1]
  - rect: [0, 27, 14, 3]
  - rect: [34, 27, 14, 3]
  - rect: [19, 28, 1, 1]
  - rect: [28, 28, 1, 1]
  - rect: [0, 30, 48, 2]
guards:
  # a monk, round the cloister walk clockwise at half speed (152 steps)
  - path: [[12.5, 8.5], [12.5, 23.5], [35.5, 23.5], [35.5, 8.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # the sacristan, round the walk anticlockwise at full speed (76 steps)
  - path: [[35.5, 23.5], [12.5, 23.5], [12.5, 8.5], [35.5, 8.5]]
    speed: 1.0
    mode: loop
    range: 5
    fov: 90
expect:
  solvable: true
