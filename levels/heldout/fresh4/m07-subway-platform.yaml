# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# m07 -- a subway station: concourse, ticket gates, two stairways and a platform with a train in.
# The player leaves the staff room (south-west of the concourse) and must reach the maintenance
# door into the tunnel at the east end of the platform, two levels up in this plan: through one of
# the five one-cell ticket gates in the barrier line, along the mezzanine and up the west or the
# middle stairway onto the platform. A station attendant walks the concourse back and forth at
# full speed and a camera on the mezzanine wall sweeps the gates; on the platform a transit
# officer walks a loop round the row of pillars at half speed, and a camera at the east end sweeps
# the platform towards the stairs. A train stands at the platform's north edge; its three open
# doors are one-cell pockets to step into. Tests picking a gate between a fast guard and a camera,
# choosing a stairway and working along pillars and train doors behind a looping guard. Target to
# the north-east. Fair: every enemy can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  27 ######################################################
#  26 ######################################################
#  25 ######################################################
#  24 ######################################################
#  23 ##########.###############.###############.###########
#  22 #....................................................#
#  21 #...............................................g..C.#
#  20 #....................................................#
#  19 #...........##......##......##......##......##.......#
#  18 #...........##......##......##......##......##......G#
#  17 #....................................................#
#  16 #....................................................#
#  15 #................................................##..#
#  14 #................................................##..#
#  13 #.......##......##......##..............##.......##..#
#  12 ######...#####################...#####################
#  11 ###........................C.........................#
#  10 ###..................................................#
#   9 ###..................................................#
#   8 ##############.#####.#####.#####.#####.###############
#   7 #....................................................#
#   6 #....................................................#
#   5 ######..........................................g....#
#   4 #....#...............................................#
#   3 #...........................................#####....#
#   2 #.S..#......................................#####....#
#   1 #....#......######..........######...................#
#   0 ######################################################
#     012345678901234567890123456789012345678901234567890123
version: 1
name: m07-subway-platform
size: [54, 28]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [52.5, 18.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 54, 1]
  - rect: [0, 1, 1, 27]
  - rect: [5, 1, 1, 2]
  - rect: [12, 1, 6, 1]
  - rect: [28, 1, 6, 1]
  - rect: [53, 1, 1, 27]
  - rect: [44, 2, 5, 2]
  - rect: [5, 4, 1, 2]
  - rect: [1, 5, 5, 1]
  - rect: [1, 8, 13, 1]
  - rect: [15, 8, 5, 1]
  - rect: [21, 8, 5, 1]
  - rect: [27, 8, 5, 1]
  - rect: [33, 8, 5, 1]
  - rect: [39, 8, 15, 1]
  - rect: [1, 9, 2, 4]
  - rect: [3, 12, 3, 1]
  - rect: [9, 12, 21, 1]
  - rect: [33, 12, 21, 1]
  - rect: [8, 13, 2, 1]
  - rect: [16, 13, 2, 1]
  - rect: [24, 13, 2, 1]
  - rect: [40, 13, 2, 1]
  - rect: [49, 13, 2, 3]
  - rect: [12, 18, 2, 2]
  - rect: [20, 18, 2, 2]
  - rect: [28, 18, 2, 2]
  - rect: [36, 18, 2, 2]
  - rect: [44, 18, 2, 2]
  - rect: [1, 23, 9, 5]
  - rect: [11, 23, 15, 5]
  - rect: [27, 23, 15, 5]
  - rect: [43, 23, 11, 5]
  - rect: [10, 24, 44, 4]
cameras:
  # the mezzanine wall above the gates, sweeping down through them: 40 steps
  - at: [27.5, 11.5]
    range: 7
    fov: 60
    sweep: {from: 200, to: 340, period: 40}
  # the east end of the platform, sweeping it towards the stairs: 50 steps
  - at: [51.5, 21.5]
    range: 10
    fov: 40
    sweep: {from: 160, to: 230, period: 50}
guards:
  # the station attendant, the concourse west and back east at full speed: 40 cells each way at
  #   1.0, 80 steps
  - path: [[48.5, 5.5], [8.5, 5.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # the transit officer, round the pillars anticlockwise at half speed: 100 cells at 0.5, 200
  #   steps
  - path: [[48.5, 21.5], [4.5, 21.5], [4.5, 15.5], [48.5, 15.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
expect:
  solvable: true
