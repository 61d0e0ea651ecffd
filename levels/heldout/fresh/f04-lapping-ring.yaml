# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh 4 -- a ring corridor lapped by a fast guard that comes up from behind.
# A ring three cells wide round a solid block; the target's room opens off the ring's north-east
# corner. The player starts in the south lane facing east. A guard laps the ring's inner line
# anticlockwise at full speed (80 steps a lap): it starts in the west lane, round the corner
# behind the player, so a player who goes east and then has to wait is overtaken from behind. The
# wait is forced by a camera in the north-east corner that swings between looking down the east
# lane and along the north lane; a slow guard walks the outer line clockwise, so the other way
# round meets it. Niches two deep in the block, one on each side, are the cover. Tests watching
# behind you and hiding from a patrol that laps. Target to the north-east. Deliberately unfair to
# a first-time player: the fast guard is hidden round the corner behind the start and arrives
# from behind.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  20 ##################################
#  19 #g.........................C#....#
#  18 #.g..............................#
#  17 #...........................#..G.#
#  16 #...############.########...#....#
#  15 #...############.########...#....#
#  14 #...#####################...#....#
#  13 #...#####################...#....#
#  12 #...#####################...######
#  11 #...#####################...######
#  10 #...#####################...######
#   9 #...###################.....######
#   8 #.....###################...######
#   7 #...#####################...######
#   6 #...#####################...######
#   5 #...########.############...######
#   4 #...########.############...######
#   3 #...........................######
#   2 #...........................######
#   1 #.......S...................######
#   0 ##################################
#     0123456789012345678901234567890123
version: 1
name: f04-lapping-ring
size: [34, 21]
horizon: 1000
start: {at: [8.5, 1.5], heading: east}
goal: {at: [31.5, 17.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 34, 1]
  - rect: [0, 1, 1, 20]
  - rect: [28, 1, 6, 12]
  - rect: [4, 4, 8, 4]
  - rect: [13, 4, 12, 5]
  - rect: [12, 6, 1, 11]
  - rect: [6, 8, 6, 9]
  - rect: [4, 9, 2, 8]
  - rect: [13, 9, 10, 6]
  - rect: [23, 10, 2, 7]
  - rect: [28, 13, 1, 5]
  - rect: [33, 13, 1, 8]
  - rect: [13, 15, 3, 2]
  - rect: [17, 15, 6, 2]
  - rect: [28, 19, 1, 2]
  - rect: [1, 20, 27, 1]
  - rect: [29, 20, 4, 1]
cameras:
  # the ring's north-east corner, swinging from the north lane (west) to the east lane (south)
  - at: [27.5, 19.5]
    range: 14
    fov: 24
    sweep: {from: 180, to: 270, period: 80}
guards:
  # the inner line anticlockwise at full speed: 80 cells, 80 steps; starts in the west lane
  - path: [[2.5, 18.5], [2.5, 2.5], [26.5, 2.5], [26.5, 18.5]]
    speed: 1.0
    range: 4
    fov: 90
  # the outer line clockwise at walking pace: 88 cells, 176 steps
  - path: [[1.5, 19.5], [27.5, 19.5], [27.5, 1.5], [1.5, 1.5]]
    speed: 0.5
    range: 4
    fov: 90
expect:
  solvable: true
