# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh 8 -- an open hall with no cover: the only move is to wait for the gap.
# A bare hall (22 x 18) between a pocket in the west wall, where the player starts, and a pocket
# in the east wall holding the target. A camera in the middle of the hall turns full circle and
# back, starting from the west; two guards walk north-south across the hall at full speed, half a
# cycle apart. Nothing in the hall blocks sight and there is no cover in it, so the skill is to
# wait at the back of the pocket (out of the camera's range) and leave at the right moment, then
# cross with hardly a pause, swinging round the turning cone and between the guards' lanes.
# Tests patience and reading a cycle before moving. Target to the east. Fair: the whole hall can
# be watched from the pocket.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  19 ##############################
#  18 ####......................####
#  17 ####...............g......####
#  16 ####......................####
#  15 ####......................####
#  14 ####......................####
#  13 ####......................####
#  12 ####......................####
#  11 ####......................####
#  10 ####......................####
#   9 #S............C.............G#
#   8 ####......................####
#   7 ####......................####
#   6 ####......................####
#   5 ####......................####
#   4 ####......................####
#   3 ####......................####
#   2 ####......................####
#   1 ####.....g................####
#   0 ##############################
#     012345678901234567890123456789
version: 1
name: f08-waiting-hall
size: [30, 20]
horizon: 1000
start: {at: [1.5, 9.5], heading: east}
goal: {at: [28.5, 9.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 30, 1]
  - rect: [0, 1, 4, 8]
  - rect: [26, 1, 4, 8]
  - rect: [0, 9, 1, 11]
  - rect: [29, 9, 1, 11]
  - rect: [1, 10, 3, 10]
  - rect: [26, 10, 3, 10]
  - rect: [4, 19, 22, 1]
cameras:
  # the middle of the hall, turning full circle and back from west; the back of the start's pocket is
  # out of its range
  - at: [14.5, 9.5]
    range: 11.5
    fov: 60
    sweep: {from: 180, to: 540, period: 120}
guards:
  # north-south lanes across the hall at full speed: 16 cells each way, 32 steps
  - path: [[9.5, 1.5], [9.5, 17.5]]
    speed: 1.0
    mode: pingpong
    range: 4
    fov: 90
  - path: [[19.5, 17.5], [19.5, 1.5]]
    speed: 1.0
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
