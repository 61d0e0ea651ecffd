# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh 2 -- a corridor three cells wide swept by three cameras.
# The player starts at the west end of a straight corridor and must reach a room off its far
# (east) end, through a doorway in the north wall. A camera on the north wall sweeps down and
# across the west part, a camera on the south wall sweeps up and across the middle, and a long,
# narrow camera at the east end swings along the corridor and across the doorway. Alcoves (two
# north, one south) give cover between the sweeps. Tests timing passages past sweeping cones
# and waiting in alcoves. Target to the north-east. Fair: every camera is in plain view down
# the corridor.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  15 ############################################
#  14 ############################################
#  13 ##################################........##
#  12 ##################################......G.##
#  11 ##################################........##
#  10 ################..##############.#........##
#   9 ################..##############.####..#####
#   8 #...........C..............................#
#   7 #S........................................C#
#   6 #.......................C..................#
#   5 #############################..#############
#   4 #############################..#############
#   3 ############################################
#   2 ############################################
#   1 ############################################
#   0 ############################################
#     01234567890123456789012345678901234567890123
version: 1
name: f02-three-camera-corridor
size: [44, 16]
horizon: 1000
start: {at: [1.5, 7.5], heading: east}
goal: {at: [40.5, 12.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 44, 4]
  - rect: [0, 4, 29, 2]
  - rect: [31, 4, 13, 2]
  - rect: [0, 6, 1, 10]
  - rect: [43, 6, 1, 10]
  - rect: [1, 9, 15, 7]
  - rect: [18, 9, 14, 7]
  - rect: [33, 9, 4, 1]
  - rect: [39, 9, 4, 1]
  - rect: [33, 10, 1, 6]
  - rect: [42, 10, 1, 6]
  - rect: [16, 11, 2, 5]
  - rect: [32, 11, 1, 5]
  - rect: [34, 14, 8, 2]
cameras:
  # on the north wall, sweeping down and across the west part
  - at: [12.5, 8.5]
    range: 6
    fov: 40
    sweep: {from: 200, to: 340, period: 60}
  # on the south wall, sweeping up and across the middle
  - at: [24.5, 6.5]
    range: 6
    fov: 40
    sweep: {from: 20, to: 160, period: 80}
  # at the east end, swinging along the corridor and across the doorway
  - at: [42.5, 7.5]
    range: 12
    fov: 24
    sweep: {from: 150, to: 210, period: 48}
expect:
  solvable: true
