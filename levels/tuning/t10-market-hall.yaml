# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# t10-market-hall -- a covered market hall: stall rows, cross aisles walked at two speeds, the market office.
# The player starts in the loading bay (south-west) and must reach the market office (north-east).
# Three rows of stall blocks with two-cell gaps make cross aisles three cells wide. A porter walks the
# first cross aisle at full speed, an inspector the second at half speed, and a trader walks the third
# gap column north and back; the office door is watched by a camera inside the office. Tests crossings
# that need waiting for a gap between guards of different speeds, and a camera over a doorway.
# Enemies repeat with a common period of 160 steps.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  27 ##############################################
#  26 #.............................#.............C#
#  25 #.............................#.....###...G..#
#  24 #............................................#
#  23 #.............................################
#  22 #............................................#
#  21 #............................................#
#  20 #............................................#
#  19 #...######..######..######..######..######...#
#  18 #...######..######..######..######..######...#
#  17 #...######..######..######..######..######...#
#  16 #............................................#
#  15 #.........................................g..#
#  14 #............................................#
#  13 #...######..######..######..######..######...#
#  12 #...######..######..######..######..######...#
#  11 #...######..######..######..######..######...#
#  10 #............................................#
#   9 #.g..........................................#
#   8 #............................................#
#   7 #...######..######..######..######..######...#
#   6 #...######..######..######..######..######...#
#   5 #...######..######..######..######..######...#
#   4 #####........................................#
#   3 #...#........................................#
#   2 #.........................g..................#
#   1 #S..#........................................#
#   0 ##############################################
#     0123456789012345678901234567890123456789012345
version: 1
name: t10-market-hall
size: [46, 28]
horizon: 1000
start: {at: [1.5, 1.5], heading: east}
goal: {at: [42.5, 25.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 46, 1]
  - rect: [0, 1, 1, 3]
  - rect: [4, 1, 1, 1]
  - rect: [45, 1, 1, 22]
  - rect: [4, 3, 1, 1]
  - rect: [0, 4, 5, 1]
  - rect: [0, 5, 1, 22]
  - rect: [4, 5, 6, 3]
  - rect: [12, 5, 6, 3]
  - rect: [20, 5, 6, 3]
  - rect: [28, 5, 6, 3]
  - rect: [36, 5, 6, 3]
  - rect: [4, 11, 6, 3]
  - rect: [12, 11, 6, 3]
  - rect: [20, 11, 6, 3]
  - rect: [28, 11, 6, 3]
  - rect: [36, 11, 6, 3]
  - rect: [4, 17, 6, 3]
  - rect: [12, 17, 6, 3]
  - rect: [20, 17, 6, 3]
  - rect: [28, 17, 6, 3]
  - rect: [36, 17, 6, 3]
  - rect: [30, 23, 16, 1]
  - rect: [45, 24, 1, 3]
  - rect: [30, 25, 1, 2]
  - rect: [36, 25, 3, 1]
  - rect: [0, 27, 46, 1]
cameras:
  # office camera in the north-east corner, sweeping over the door: 40 steps
  - at: [44.5, 26.5]
    range: 9
    fov: 50
    sweep: {from: 180, to: 250, period: 40}
guards:
  # a porter, the first cross aisle east and back at full speed (80 steps)
  - path: [[2.5, 9.5], [42.5, 9.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # an inspector, the second cross aisle west and back at half speed (160 steps)
  - path: [[42.5, 15.5], [2.5, 15.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # a trader, the third gap column north and back at half speed (80 steps)
  - path: [[26.5, 2.5], [26.5, 22.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
