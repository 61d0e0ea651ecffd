# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# t12-bathhouse -- a Roman bathhouse: a colonnaded pool, two attendants circling, the caldarium.
# The player starts in the changing room (south-west) and must reach the caldarium (north-east). The
# cold pool in the middle of the hall is walled off, with a colonnade of single columns round it; one
# attendant walks round outside the colonnade at half speed and another round the pool edge at full
# speed. The north wall has two doors: the west one into the tepidarium, the east one straight into the
# caldarium, where a stoker paces at full speed. Tests columns as cover from two circling guards of
# different speeds and choosing between a long safe way and a short watched door.
# Enemies repeat with a common period of 840 steps.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  23 ####################################
#  22 #...................#..............#
#  21 #................................G.#
#  20 #...................#.g............#
#  19 #...................#..............#
#  18 ############.#################.#####
#  17 ########...........................#
#  16 ########...........................#
#  15 ########.....#...#...#..#..........#
#  14 ########...........................#
#  13 ########...#.############.#........#
#  12 ########.....############..........#
#  11 ########.....############..........#
#  10 ########...#.############.#........#
#   9 ########.....############..........#
#   8 ########.....############..........#
#   7 ########...#.############.#........#
#   6 ########....g......................#
#   5 #............#...#...#..#..........#
#   4 #......#..g........................#
#   3 #......#...........................#
#   2 #.S....#...........................#
#   1 #......#...........................#
#   0 ####################################
#     012345678901234567890123456789012345
version: 1
name: t12-bathhouse
size: [36, 24]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [33.5, 21.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 36, 1]
  - rect: [0, 1, 1, 5]
  - rect: [7, 1, 1, 4]
  - rect: [35, 1, 1, 17]
  - rect: [13, 5, 1, 1]
  - rect: [17, 5, 1, 1]
  - rect: [21, 5, 1, 1]
  - rect: [24, 5, 1, 1]
  - rect: [0, 6, 8, 12]
  - rect: [11, 7, 1, 1]
  - rect: [13, 7, 12, 7]
  - rect: [26, 7, 1, 1]
  - rect: [11, 10, 1, 1]
  - rect: [26, 10, 1, 1]
  - rect: [11, 13, 1, 1]
  - rect: [26, 13, 1, 1]
  - rect: [13, 15, 1, 1]
  - rect: [17, 15, 1, 1]
  - rect: [21, 15, 1, 1]
  - rect: [24, 15, 1, 1]
  - rect: [0, 18, 12, 1]
  - rect: [13, 18, 17, 1]
  - rect: [31, 18, 5, 1]
  - rect: [0, 19, 1, 4]
  - rect: [20, 19, 1, 2]
  - rect: [35, 19, 1, 4]
  - rect: [20, 22, 1, 1]
  - rect: [0, 23, 36, 1]
guards:
  # an attendant, round outside the colonnade at half speed (120 steps)
  - path: [[10.5, 4.5], [28.5, 4.5], [28.5, 16.5], [10.5, 16.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # a second attendant, round the pool edge at full speed (42 steps)
  - path: [[12.5, 6.5], [12.5, 14.5], [25.5, 14.5], [25.5, 6.5]]
    speed: 1.0
    mode: loop
    range: 5
    fov: 90
  # a stoker, pacing the caldarium at full speed (24 steps)
  - path: [[22.5, 20.5], [34.5, 20.5]]
    speed: 1.0
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
