# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh2 4 -- a switchback corridor where full-speed guards come up from behind.
# A corridor two cells wide climbs the map in four long legs joined by U-bends: east, west, east,
# west; the player starts at the foot of the first leg and the target's room opens off the end of
# the last one. Two guards lap the whole route at full speed (as fast as the player), half a lap
# apart, in the same direction as the player: off the end of the last leg they drop back down a
# one-cell return shaft to the foot of the first leg, behind the start, which a static camera at
# the shaft's head watches from end to end so the shaft is no shortcut. The first guard is in the
# shaft at the start, coming down. A guard that follows at the player's speed never gains on a
# straight, but every turn costs the player a step and none costs the guard, so it closes in at
# each bend. Eleven niches one cell deep in the corridor walls are the only cover: step into one,
# let the guard run past, and follow it. Tests watching behind you and letting a fast patrol
# overtake. Target to the north-west. Deliberately unfair to a first-time player: the guards
# arrive from behind, unseen until they are close.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  27 ########################################
#  26 ########################################
#  25 ####........############################
#  24 ####....G...############################
#  23 ####........############################
#  22 #####..#####################.###########
#  21 ##C.................................####
#  20 ##..................................####
#  19 ##.#################.#############..####
#  18 ##.###############################..####
#  17 ##.###############################..####
#  16 ##.#######.#############.#########..####
#  15 ##.##.......g.......................####
#  14 ##.##...............................####
#  13 ##.##..#########.#######################
#  12 ##.##..#################################
#  11 ##.##..#################################
#  10 ##.##..#####.###############.###########
#   9 ##g##...............................####
#   8 ##.##...............................####
#   7 ##.#################.#############..####
#   6 ##.###############################..####
#   5 ##.###############################..####
#   4 ##.###############.###############..####
#   3 ##..................................####
#   2 ##....S.............................####
#   1 ############.############.##############
#   0 ########################################
#     0123456789012345678901234567890123456789
version: 1
name: g04-switchback-chase
size: [40, 28]
horizon: 1000
start: {at: [6.5, 2.5], heading: east}
goal: {at: [8.5, 24.5], radius: 1}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 40, 1]
  - rect: [0, 1, 12, 1]
  - rect: [13, 1, 12, 1]
  - rect: [26, 1, 14, 1]
  - rect: [0, 2, 2, 26]
  - rect: [36, 2, 4, 26]
  - rect: [3, 4, 15, 4]
  - rect: [19, 4, 15, 3]
  - rect: [18, 5, 1, 3]
  - rect: [19, 7, 1, 1]
  - rect: [21, 7, 13, 1]
  - rect: [3, 8, 2, 12]
  - rect: [7, 10, 5, 4]
  - rect: [13, 10, 15, 3]
  - rect: [29, 10, 7, 4]
  - rect: [12, 11, 1, 3]
  - rect: [28, 11, 1, 3]
  - rect: [13, 13, 3, 1]
  - rect: [17, 13, 11, 1]
  - rect: [5, 16, 5, 4]
  - rect: [11, 16, 13, 3]
  - rect: [25, 16, 9, 4]
  - rect: [10, 17, 1, 3]
  - rect: [24, 17, 1, 3]
  - rect: [11, 19, 9, 1]
  - rect: [21, 19, 3, 1]
  - rect: [2, 22, 3, 1]
  - rect: [7, 22, 21, 1]
  - rect: [29, 22, 7, 6]
  - rect: [2, 23, 2, 5]
  - rect: [12, 23, 17, 5]
  - rect: [4, 26, 8, 2]
cameras:
  # static, at the head of the return shaft, looking down its whole length (south)
  - at: [2.5, 21.5]
    range: 20
    fov: 10
    heading: 270
guards:
  # the route and the return shaft at full speed, starting in the shaft coming down: 156 cells,
  # 156 steps
  - path: [[2.5, 9.5], [2.5, 3.5], [34.5, 3.5], [34.5, 9.5], [6.5, 9.5], [6.5, 15.5], [34.5, 15.5], [34.5, 21.5], [2.5, 21.5]]
    speed: 1
    mode: loop
    range: 4
    fov: 90
  # the same loop half a lap (78 steps) ahead, starting on the third leg
  - path: [[12.5, 15.5], [34.5, 15.5], [34.5, 21.5], [2.5, 21.5], [2.5, 3.5], [34.5, 3.5], [34.5, 9.5], [6.5, 9.5], [6.5, 15.5]]
    speed: 1
    mode: loop
    range: 4
    fov: 90
expect:
  solvable: true
