# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# t09-mine -- a mine: a one-cell haulage drift with refuge holes, a fast ore cart, a pillared stope.
# The player starts in the lamp room (south-west) and must reach the hoist room (north-west). The haulage
# drift is one cell wide with refuge holes in both walls; an ore cart runs it east and back at full speed,
# so it comes up from behind. A one-cell shaft with one pocket climbs from its east end to the stope, a
# room-and-pillar working where the shift boss circles the pillars at half speed. From the stope a raise
# leads to the upper drift, also one cell wide with refuges, walked by a fireman at half speed, which
# ends at the hoist room. Tests refuge pockets against a fast guard from behind in a one-cell tunnel,
# pillared cover against a circling guard, and a second duct with a slow guard.
# Enemies repeat with a common period of 480 steps.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  29 ########################################
#  28 #......#################################
#  27 #.G....#################################
#  26 #......#################################
#  25 #......#################################
#  24 ####.###.#####.#####.###################
#  23 ####.g............................######
#  22 ###########.#####.#######.##############
#  21 ####################...................#
#  20 ####################...................#
#  19 ####################...................#
#  18 ####################...##...##...##....#
#  17 ####################...##...##...##....#
#  16 ####################.g.................#
#  15 ####################...................#
#  14 ####################################.###
#  13 ####################################.###
#  12 ####################################.###
#  11 ####################################.###
#  10 ####################################.###
#   9 ####################################..##
#   8 ####################################.###
#   7 ####################################.###
#   6 ####################################.###
#   5 ##########.######.######.######.####.###
#   4 #.....g..............................###
#   3 #....#########.######.######.###########
#   2 #....###################################
#   1 #.S..###################################
#   0 ########################################
#     0123456789012345678901234567890123456789
version: 1
name: t09-mine
size: [40, 30]
horizon: 1000
start: {at: [2.5, 1.5], heading: east}
goal: {at: [2.5, 27.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 40, 1]
  - rect: [0, 1, 1, 4]
  - rect: [5, 1, 35, 2]
  - rect: [5, 3, 9, 1]
  - rect: [15, 3, 6, 1]
  - rect: [22, 3, 6, 1]
  - rect: [29, 3, 11, 1]
  - rect: [37, 4, 3, 5]
  - rect: [0, 5, 10, 1]
  - rect: [11, 5, 6, 1]
  - rect: [18, 5, 6, 1]
  - rect: [25, 5, 6, 1]
  - rect: [32, 5, 4, 1]
  - rect: [0, 6, 36, 9]
  - rect: [38, 9, 2, 1]
  - rect: [37, 10, 3, 5]
  - rect: [0, 15, 20, 7]
  - rect: [39, 15, 1, 7]
  - rect: [23, 17, 2, 2]
  - rect: [28, 17, 2, 2]
  - rect: [33, 17, 2, 2]
  - rect: [0, 22, 11, 1]
  - rect: [12, 22, 5, 1]
  - rect: [18, 22, 7, 1]
  - rect: [26, 22, 14, 1]
  - rect: [0, 23, 4, 2]
  - rect: [34, 23, 6, 1]
  - rect: [5, 24, 3, 1]
  - rect: [9, 24, 5, 1]
  - rect: [15, 24, 5, 1]
  - rect: [21, 24, 19, 1]
  - rect: [0, 25, 1, 4]
  - rect: [7, 25, 33, 4]
  - rect: [0, 29, 40, 1]
guards:
  # an ore cart, along the haulage drift east and back at full speed (60 steps)
  - path: [[6.5, 4.5], [36.5, 4.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # the shift boss, round the stope pillars at half speed (80 steps)
  - path: [[21.5, 16.5], [37.5, 16.5], [37.5, 20.5], [21.5, 20.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # a fireman, along the upper drift and back at half speed (96 steps)
  - path: [[5.5, 23.5], [29.5, 23.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
