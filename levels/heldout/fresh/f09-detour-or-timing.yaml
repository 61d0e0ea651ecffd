# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh 9 -- a short way that needs timing and a long way round that is safe.
# Two rooms, start (west) and target (east), joined by a straight corridor two cells wide, and by
# a long unguarded passage north from the start's room, east along the top of the map and down
# into the target's room (about 70 steps against about 45). A guard walks the corridor back and
# forth at full speed and a camera in a niche in its south wall sweeps across it; three pockets
# off the corridor give cover. The short way is faster only for a player who follows the guard,
# hides in a pocket as it turns and slips past the camera; the long way is slower and safe. Tests
# choosing between a risky short cut and a safe detour. Target to the east. Fair: the corridor
# can be watched from the start's room.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  29 ##################################################
#  28 ##################################################
#  27 ##################################################
#  26 ##..............................................##
#  25 ##..............................................##
#  24 ##..##########################################..##
#  23 ##..##########################################..##
#  22 ##..##########################################..##
#  21 ##..##########################################..##
#  20 ##..##########################################..##
#  19 ##..##########################################..##
#  18 #.....######################################.....#
#  17 #.....######.#########################.#####.....#
#  16 #.....######.#########################.#####.....#
#  15 #................................................#
#  14 #.S.......g....................................G.#
#  13 #.....###################C#####.############.....#
#  12 #.....#########################.############.....#
#  11 #.....######################################.....#
#  10 ##################################################
#   9 ##################################################
#   8 ##################################################
#   7 ##################################################
#   6 ##################################################
#   5 ##################################################
#   4 ##################################################
#   3 ##################################################
#   2 ##################################################
#   1 ##################################################
#   0 ##################################################
#     01234567890123456789012345678901234567890123456789
version: 1
name: f09-detour-or-timing
size: [50, 30]
horizon: 1000
start: {at: [2.5, 14.5], heading: east}
goal: {at: [47.5, 14.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 50, 11]
  - rect: [0, 11, 1, 19]
  - rect: [6, 11, 38, 1]
  - rect: [49, 11, 1, 19]
  - rect: [6, 12, 25, 1]
  - rect: [32, 12, 12, 2]
  - rect: [6, 13, 19, 1]
  - rect: [26, 13, 5, 1]
  - rect: [6, 16, 6, 9]
  - rect: [13, 16, 25, 9]
  - rect: [39, 16, 5, 9]
  - rect: [12, 18, 1, 7]
  - rect: [38, 18, 1, 7]
  - rect: [1, 19, 1, 11]
  - rect: [4, 19, 2, 6]
  - rect: [44, 19, 2, 6]
  - rect: [48, 19, 1, 11]
  - rect: [2, 27, 46, 3]
cameras:
  # in a niche in the corridor's south wall, sweeping across it
  - at: [25.5, 13.5]
    range: 6
    fov: 40
    sweep: {from: 30, to: 150, period: 60}
guards:
  # the corridor at full speed: 30 cells each way, 60 steps
  - path: [[10.5, 14.5], [40.5, 14.5]]
    speed: 1.0
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
