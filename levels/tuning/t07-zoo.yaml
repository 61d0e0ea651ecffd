# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# t07-zoo -- a zoo: enclosures in a grid of paths, keepers on rounds, the reptile house.
# The player starts at the ticket office (south-east) and must reach the reptile house (north-west).
# Twelve walled enclosures stand in a grid of three-wide paths. A keeper drives the main east-west
# avenue at full speed, a second keeper walks round the central enclosures at half speed, a third
# round the east enclosure, and a warden walks the central north-south path at full speed. A camera
# by the reptile-house gate sweeps the gate and the west path. Tests choosing routes through a grid of
# paths, crossings that need waiting for a gap between two fast guards, and a camera over a doorway.
# Enemies repeat with a common period of 192 steps.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  35 ########################################################
#  34 #......................................................#
#  33 ####...................................................#
#  32 #...##########.........................................#
#  31 #...##########...##########...##########...##########..#
#  30 #.G.##########...##########...##########...##########..#
#  29 #...##########...##########...##########...##########..#
#  28 #...##########...##########...##########...##########..#
#  27 #...##########...##########...##########...##########..#
#  26 ##.###########...##########...##########...##########..#
#  25 #....C.................................................#
#  24 #......................................................#
#  23 #......................................................#
#  22 #...##########...##########...##########...##########..#
#  21 #...##########...##########...##########...##########..#
#  20 #...##########...##########...##########...##########..#
#  19 #...##########...##########...##########...##########..#
#  18 #...##########...##########...##########...##########..#
#  17 #...##########...##########...##########...##########..#
#  16 #...##########...##########...##########...##########..#
#  15 #...##########...##########...##########...##########..#
#  14 #......................................................#
#  13 #..g...........g.........................g.............#
#  12 #......................................................#
#  11 #...##########...##########...##########...##########..#
#  10 #...##########...##########...##########...##########..#
#   9 #...##########...##########...##########...##########..#
#   8 #...##########...##########...##########...##########..#
#   7 #...##########...##########...##########...##########..#
#   6 #...##########...##########...##########...##########..#
#   5 #...##########...##########...##########...##########..#
#   4 #...##########...##########...##########...##########..#
#   3 #.............................................#........#
#   2 #...........................g.................#........#
#   1 #.............................................#.S......#
#   0 ########################################################
#     01234567890123456789012345678901234567890123456789012345
version: 1
name: t07-zoo
size: [56, 36]
horizon: 1000
start: {at: [48.5, 1.5], heading: east}
goal: {at: [2.5, 30.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 56, 1]
  - rect: [0, 1, 1, 25]
  - rect: [46, 1, 1, 3]
  - rect: [55, 1, 1, 34]
  - rect: [4, 4, 10, 8]
  - rect: [17, 4, 10, 8]
  - rect: [30, 4, 10, 8]
  - rect: [43, 4, 10, 8]
  - rect: [4, 15, 10, 8]
  - rect: [17, 15, 10, 8]
  - rect: [30, 15, 10, 8]
  - rect: [43, 15, 10, 8]
  - rect: [0, 26, 2, 1]
  - rect: [3, 26, 11, 1]
  - rect: [17, 26, 10, 6]
  - rect: [30, 26, 10, 6]
  - rect: [43, 26, 10, 6]
  - rect: [0, 27, 1, 6]
  - rect: [4, 27, 10, 6]
  - rect: [0, 33, 4, 1]
  - rect: [0, 34, 1, 1]
  - rect: [0, 35, 56, 1]
cameras:
  # camera by the reptile-house gate, sweeping north to west over the gate: 48 steps
  - at: [5.5, 25.5]
    range: 7
    fov: 60
    sweep: {from: 90, to: 200, period: 48}
guards:
  # a keeper on a buggy, the main avenue east and back at full speed (96 steps)
  - path: [[3.5, 13.5], [51.5, 13.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # a keeper, round the central enclosures at half speed (96 steps)
  - path: [[15.5, 13.5], [28.5, 13.5], [28.5, 24.5], [15.5, 24.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # a keeper, round the east enclosure at half speed (96 steps)
  - path: [[41.5, 13.5], [41.5, 24.5], [54.5, 24.5], [54.5, 13.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # a warden, the central north-south path and back at full speed (64 steps)
  - path: [[28.5, 2.5], [28.5, 34.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
