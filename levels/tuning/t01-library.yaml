# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# t01-library -- a lending library: stacks, a librarian on the south aisle, a reading room.
# The player starts in the foyer (south-west) and must reach the rare-books desk in the reading room
# (north-east). The foyer door opens onto the south aisle, where the librarian walks east and back at
# full speed; three shelf rows with one-cell gaps separate the aisles, and a shelver walks the middle
# aisle back and forth at half speed. The reading room (tables as cover) has two doors in its south wall,
# an attendant circling the first table block and a camera in its north-east corner sweeping over the
# east door. Tests following a fast guard out of a door, slipping through shelf gaps between passes,
# and timing a camera over a doorway.
# Enemies repeat with a common period of 192 steps.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  23 ########################################
#  22 #########..............................#
#  21 #########...........................GC.#
#  20 #########...####...####...####.........#
#  19 #########...####...####...####.........#
#  18 #########..............................#
#  17 #########...####...####...####.........#
#  16 #########...####...####...####.........#
#  15 #########.g............................#
#  14 #########..............................#
#  13 ######################.############.####
#  12 #########..............................#
#  11 #########..............................#
#  10 ###########.#######.########.#######.###
#   9 #########..............................#
#   8 #########.g............................#
#   7 ###############.########.######.#####.##
#   6 #########..............................#
#   5 #.S.....#..............................#
#   4 #.......####.#######.######.######.#####
#   3 #.......#..............................#
#   2 #.......#...g..........................#
#   1 #......................................#
#   0 ########################################
#     0123456789012345678901234567890123456789
version: 1
name: t01-library
size: [40, 24]
horizon: 1000
start: {at: [2.5, 5.5], heading: east}
goal: {at: [36.5, 21.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 40, 1]
  - rect: [0, 1, 1, 5]
  - rect: [39, 1, 1, 3]
  - rect: [8, 2, 1, 2]
  - rect: [8, 4, 4, 1]
  - rect: [13, 4, 7, 1]
  - rect: [21, 4, 6, 1]
  - rect: [28, 4, 6, 1]
  - rect: [35, 4, 5, 1]
  - rect: [8, 5, 1, 1]
  - rect: [39, 5, 1, 2]
  - rect: [0, 6, 9, 1]
  - rect: [0, 7, 15, 1]
  - rect: [16, 7, 8, 1]
  - rect: [25, 7, 6, 1]
  - rect: [32, 7, 5, 1]
  - rect: [38, 7, 2, 1]
  - rect: [0, 8, 9, 2]
  - rect: [39, 8, 1, 2]
  - rect: [0, 10, 11, 1]
  - rect: [12, 10, 7, 1]
  - rect: [20, 10, 8, 1]
  - rect: [29, 10, 7, 1]
  - rect: [37, 10, 3, 1]
  - rect: [0, 11, 9, 2]
  - rect: [39, 11, 1, 2]
  - rect: [0, 13, 22, 1]
  - rect: [23, 13, 12, 1]
  - rect: [36, 13, 4, 1]
  - rect: [0, 14, 9, 9]
  - rect: [39, 14, 1, 9]
  - rect: [12, 16, 4, 2]
  - rect: [19, 16, 4, 2]
  - rect: [26, 16, 4, 2]
  - rect: [12, 19, 4, 2]
  - rect: [19, 19, 4, 2]
  - rect: [26, 19, 4, 2]
  - rect: [0, 23, 40, 1]
cameras:
  # reading-room camera, sweeping south-west over the east door: 64 steps
  - at: [37.5, 21.5]
    range: 9
    fov: 50
    sweep: {from: 200, to: 280, period: 64}
guards:
  # the librarian, south aisle east and back at full speed (48 steps)
  - path: [[12.5, 2.5], [36.5, 2.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # a shelver, middle aisle east and back at half speed (96 steps)
  - path: [[10.5, 8.5], [34.5, 8.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # the attendant, round the south table row at half speed (96 steps)
  - path: [[10.5, 15.5], [31.5, 15.5], [31.5, 18.5], [10.5, 18.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
expect:
  solvable: true
