# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# k02 -- a parking garage: rows of cars, two crossing aisles and a ramp.
# Four rows of parked cars (2 x 4 blocks with a one-cell gap between neighbours) either side of a
# wide east-west aisle; a five-wide north-south aisle crosses it in the middle. A guard runs the
# east-west aisle at full speed and a second walks the north-south aisle at half speed, so the
# crossing is watched from two sides. The target is on the upper deck in the north-east, reached
# only by the ramp: a two-wide gap in the enclosure, a corridor east and a turn north, with a
# camera at the top sweeping the deck. Tests slipping between cars, crossing two aisles between
# patrols and timing the ramp chokepoint. Start in the south-west, target to the north-east. Fair:
# every enemy can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  29 ##############################################
#  28 #...................................#........#
#  27 #..##.##.##.##.##.##.....##.##.##...#C.......#
#  26 #..##.##.##.##.##.##.....##.##.##...#........#
#  25 #..##.##.##.##.##.##.....##.##.##...#........#
#  24 #..##.##.##.##.##.##.....##.##.##...#...G....#
#  23 #...................................#........#
#  22 #...................................#........#
#  21 #..##.##.##.##.##.##.....##.##.##...#######..#
#  20 #..##.##.##.##.##.##.....##.##.##............#
#  19 #..##.##.##.##.##.##.....##.##.##............#
#  18 #..##.##.##.##.##.##.....##.##.##...##########
#  17 #............................................#
#  16 #............................................#
#  15 #............................................#
#  14 #.g..........................................#
#  13 #............................................#
#  12 #............................................#
#  11 #..##.##.##.##.##.##.....##.##.##.##.##.##...#
#  10 #..##.##.##.##.##.##.....##.##.##.##.##.##...#
#   9 #..##.##.##.##.##.##.....##.##.##.##.##.##...#
#   8 #..##.##.##.##.##.##.....##.##.##.##.##.##...#
#   7 #............................................#
#   6 #............................................#
#   5 #..##.##.##.##.##.##.....##.##.##.##.##.##...#
#   4 #..##.##.##.##.##.##.....##.##.##.##.##.##...#
#   3 #..##.##.##.##.##.##.....##.##.##.##.##.##...#
#   2 #..##.##.##.##.##.##.....##.##.##.##.##.##...#
#   1 #S....................g......................#
#   0 ##############################################
#     0123456789012345678901234567890123456789012345
version: 1
name: k02-parking-garage
size: [46, 30]
horizon: 1000
start: {at: [1.5, 1.5], heading: north}
goal: {at: [40.5, 24.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 46, 1]
  - rect: [0, 1, 1, 29]
  - rect: [45, 1, 1, 29]
  - rect: [3, 2, 2, 4]
  - rect: [6, 2, 2, 4]
  - rect: [9, 2, 2, 4]
  - rect: [12, 2, 2, 4]
  - rect: [15, 2, 2, 4]
  - rect: [18, 2, 2, 4]
  - rect: [25, 2, 2, 4]
  - rect: [28, 2, 2, 4]
  - rect: [31, 2, 2, 4]
  - rect: [34, 2, 2, 4]
  - rect: [37, 2, 2, 4]
  - rect: [40, 2, 2, 4]
  - rect: [3, 8, 2, 4]
  - rect: [6, 8, 2, 4]
  - rect: [9, 8, 2, 4]
  - rect: [12, 8, 2, 4]
  - rect: [15, 8, 2, 4]
  - rect: [18, 8, 2, 4]
  - rect: [25, 8, 2, 4]
  - rect: [28, 8, 2, 4]
  - rect: [31, 8, 2, 4]
  - rect: [34, 8, 2, 4]
  - rect: [37, 8, 2, 4]
  - rect: [40, 8, 2, 4]
  - rect: [3, 18, 2, 4]
  - rect: [6, 18, 2, 4]
  - rect: [9, 18, 2, 4]
  - rect: [12, 18, 2, 4]
  - rect: [15, 18, 2, 4]
  - rect: [18, 18, 2, 4]
  - rect: [25, 18, 2, 4]
  - rect: [28, 18, 2, 4]
  - rect: [31, 18, 2, 4]
  - rect: [36, 18, 9, 1]
  - rect: [36, 21, 7, 1]
  - rect: [36, 22, 1, 8]
  - rect: [3, 24, 2, 4]
  - rect: [6, 24, 2, 4]
  - rect: [9, 24, 2, 4]
  - rect: [12, 24, 2, 4]
  - rect: [15, 24, 2, 4]
  - rect: [18, 24, 2, 4]
  - rect: [25, 24, 2, 4]
  - rect: [28, 24, 2, 4]
  - rect: [31, 24, 2, 4]
  - rect: [1, 29, 35, 1]
  - rect: [37, 29, 8, 1]
cameras:
  # at the top of the ramp, sweeping the upper deck and the ramp's last turn: 50 steps
  - at: [37.5, 27.5]
    range: 8
    fov: 60
    sweep: {from: 270, to: 360, period: 50}
guards:
  # the east-west aisle at full speed: 40 cells each way, 80 steps
  - path: [[2.5, 14.5], [42.5, 14.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # the north-south aisle at half speed: 25 cells each way, 100 steps
  - path: [[22.5, 1.5], [22.5, 26.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
