# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh 10 -- the guard behind the door: a corridor, the only way, past a side room's door.
# A corridor two cells wide runs east from the start and turns north at its end into the target's
# room. Halfway along, a door in its north wall leads into a side room where a guard walks up
# and down; every cycle it comes out through the door, turns west, towards the approaching
# player, walks six cells along the corridor and goes back in. From the corridor the guard cannot
# be seen coming until it is in the doorway, and there is nowhere to hide between the start and
# the door: the player must pass the door while the guard is deep in the room. Tests a threat
# that appears without warning on the only path. Target to the north-east. Deliberately unfair
# to a first-time player: the guard is hidden behind the door and steps out onto the only path
# facing the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  19 ####################################
#  18 ####################################
#  17 ############################.......#
#  16 #############..........#####..G....#
#  15 #############.....g....#####.......#
#  14 #############..........#####.......#
#  13 #############..........#####.......#
#  12 #############..........##########..#
#  11 #############..........##########..#
#  10 #############..........##########..#
#   9 #############..........##########..#
#   8 #############..........##########..#
#   7 #############..........##########..#
#   6 #################..##############..#
#   5 #################..##############..#
#   4 #..................................#
#   3 #S.................................#
#   2 ####################################
#   1 ####################################
#   0 ####################################
#     012345678901234567890123456789012345
version: 1
name: f10-guard-behind-door
size: [36, 20]
horizon: 1000
start: {at: [1.5, 3.5], heading: east}
goal: {at: [30.5, 16.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 36, 3]
  - rect: [0, 3, 1, 17]
  - rect: [35, 3, 1, 17]
  - rect: [1, 5, 16, 2]
  - rect: [19, 5, 14, 2]
  - rect: [1, 7, 12, 13]
  - rect: [23, 7, 10, 6]
  - rect: [23, 13, 5, 7]
  - rect: [13, 17, 10, 3]
  - rect: [28, 18, 7, 2]
guards:
  # from the back of the side room out through the door and west along the corridor:
  # 17 cells each way at walking pace, 68 steps
  - path: [[18.5, 15.5], [18.5, 4.5], [12.5, 4.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
