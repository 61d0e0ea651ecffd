# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh2 2 -- an L-shaped corridor two cells wide under three turning cameras.
# A service corridor two cells wide runs east from the start room (west) and turns north at its
# far end to the target's room. Two cameras in shallow bays, one in the north wall and one in the
# south wall, swing their narrow cones across the corridor below them; a third camera stands in
# the outer corner of the bend and swings between looking back down the east-west leg and up the
# north-south leg. Their periods differ (40, 60 and 48 steps), so each has to be timed on its own:
# wait outside a cone's reach until it swings away, cross, and at the bend go round the corner
# while the corner camera looks back down the leg behind you, then get far enough up the north leg
# before it turns north again. Tests timing passages under rotating cameras. Target to the
# north-east. Fair: every cone is visible from a cell it cannot reach.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  23 ########################################
#  22 ########################################
#  21 ##########################..........####
#  20 ##########################.....G....####
#  19 ##########################..........####
#  18 ##########################..........####
#  17 ##############################..########
#  16 ##############################..########
#  15 ##############################..########
#  14 ##############################..########
#  13 ##############################..########
#  12 ##############################..########
#  11 ##############################..########
#  10 ##############################..########
#   9 ##############################..########
#   8 ##############################..########
#   7 ##############################..########
#   6 ##############################..########
#   5 #...#####.C.##################..########
#   4 #...............................########
#   3 #.S............................C########
#   2 #...###############.C.##################
#   1 ########################################
#   0 ########################################
#     0123456789012345678901234567890123456789
version: 1
name: g02-camera-gauntlet
size: [40, 24]
horizon: 1000
start: {at: [2.5, 3.5], heading: east}
goal: {at: [31.5, 20.5], radius: 1}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 40, 2]
  - rect: [0, 2, 1, 22]
  - rect: [4, 2, 15, 1]
  - rect: [22, 2, 18, 1]
  - rect: [32, 3, 8, 15]
  - rect: [4, 5, 5, 19]
  - rect: [12, 5, 18, 13]
  - rect: [1, 6, 3, 18]
  - rect: [9, 6, 3, 18]
  - rect: [12, 18, 14, 6]
  - rect: [36, 18, 4, 6]
  - rect: [26, 22, 10, 2]
cameras:
  # in the north bay, swinging its cone across the corridor from south-west to south-east
  - at: [10.5, 5.5]
    range: 6
    fov: 40
    sweep: {from: 200, to: 340, period: 40}
  # in the south bay, swinging across the corridor from north-west to north-east
  - at: [20.5, 2.5]
    range: 6
    fov: 40
    sweep: {from: 160, to: 20, period: 60}
  # in the outer corner of the bend, swinging from down the east-west leg (west) to up the
  # north-south leg (north)
  - at: [31.5, 3.5]
    range: 10
    fov: 30
    sweep: {from: 180, to: 90, period: 48}
expect:
  solvable: true
