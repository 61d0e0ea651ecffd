# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# k04 -- a bank vault approach: a swept corridor and a guard at the vault door.
# A corridor three cells wide leads east to an antechamber in front of the vault door. Three
# cameras on the corridor walls (north, south, north) sweep across it, each with a short range, at
# periods 40, 48 and 40 (the third one the other way round); two-deep alcoves in both walls
# between them are out of every camera's reach. In the antechamber a guard walks north and south
# along the vault wall; the vault door is a single cell in its middle. Tests timing passages under
# sweeping cameras, waiting in alcoves and slipping behind a pacing guard. Target to the east.
# Fair: every enemy can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  17 ##################################################
#  16 ##################################################
#  15 ##################################################
#  14 ##################################################
#  13 ######################################........####
#  12 ######################################........####
#  11 #####..##################..###########........####
#  10 #####..##################..###########........#..#
#   9 #.........C...................C...............#..#
#   8 #S.............................................G.#
#   7 #...................C.........................#..#
#   6 ##############..##################..##........#..#
#   5 ##############..##################..##........####
#   4 ######################################.....g..####
#   3 ######################################........####
#   2 ##################################################
#   1 ##################################################
#   0 ##################################################
#     01234567890123456789012345678901234567890123456789
version: 1
name: k04-vault-approach
size: [50, 18]
horizon: 1000
start: {at: [1.5, 8.5], heading: east}
goal: {at: [47.5, 8.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 50, 3]
  - rect: [0, 3, 38, 2]
  - rect: [46, 3, 4, 3]
  - rect: [0, 5, 14, 2]
  - rect: [16, 5, 18, 2]
  - rect: [36, 5, 2, 2]
  - rect: [46, 6, 1, 2]
  - rect: [49, 6, 1, 12]
  - rect: [0, 7, 1, 11]
  - rect: [46, 9, 1, 9]
  - rect: [1, 10, 4, 8]
  - rect: [7, 10, 18, 8]
  - rect: [27, 10, 11, 8]
  - rect: [47, 11, 2, 7]
  - rect: [5, 12, 2, 6]
  - rect: [25, 12, 2, 6]
  - rect: [38, 14, 8, 4]
cameras:
  # north wall, over the first stretch, sweeping down and across: 40 steps
  - at: [10.5, 9.5]
    range: 5
    fov: 36
    sweep: {from: 200, to: 340, period: 40}
  # south wall, the middle stretch, sweeping up and across: 48 steps
  - at: [20.5, 7.5]
    range: 5
    fov: 36
    sweep: {from: 20, to: 160, period: 48}
  # north wall near the antechamber, sweeping down and across: 40 steps
  - at: [30.5, 9.5]
    range: 5
    fov: 36
    sweep: {from: 340, to: 200, period: 40}
guards:
  # at the vault door, walking the antechamber's east side north and south: 8 cells each way at
  # 0.5, 32 steps
  - path: [[43.5, 4.5], [43.5, 12.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 100
expect:
  solvable: true
