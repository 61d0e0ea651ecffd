# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# m06 -- a canal quarter: flood-walled canals, five bridges and a warehouse across the water.
# The player starts in a boathouse on the south quay (south-west) and must reach the warehouse
# yard in the north-east, across the main canal (east to west through the middle) and its branch
# (north from it, between the two north districts). The canals run between high flood walls, so
# nothing is seen across the water; they are crossed only by the bridges: three over the main
# canal (two wide in the west, a one-cell footbridge in the middle, two wide in the east) and two
# over the branch (two wide, and a one-cell footbridge at the north end). A guard runs the south
# quay back and forth at full speed; a camera at the north end of the east bridge, the short way,
# sweeps down it and across the quay before it. The long way goes over a west bridge into the
# north-west district, where a guard circles a block of houses at half speed, and over the branch,
# where a second guard paces the two-wide bridge and a camera sweeps the way to the north
# footbridge; a third guard walks the warehouse yard. Tests timing a fast quay guard, choosing a
# bridge and weighing a watched short crossing against a patrolled detour. Target to the
# north-east. Fair: every enemy can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  31 ########################################################
#  30 #.................................C.####...............#
#  29 #..........................######......................#
#  28 #..######.....#######......######...####...######...G..#
#  27 #..######.....#######......######...####...######......#
#  26 #..######.....#######......######...####...######......#
#  25 #..######.....#######..............................##..#
#  24 #.............#######.....................g........##..#
#  23 #.............#######...............####...............#
#  22 #..######.....#######...............####...............#
#  21 #..######..................######...####...........g...#
#  20 #..######...g..............######...####...............#
#  19 #..######..................######...####..##...........#
#  18 #...................................####..##...........#
#  17 #...................................####.......C.......#
#  16 ########..##############.#####################..########
#  15 ########..##############.#####################..########
#  14 ########..##############.#####################..########
#  13 ########..##############.#####################..########
#  12 ########..##############.#####################..########
#  11 #......................................................#
#  10 #...g..................................................#
#   9 #......................................................#
#   8 #................#...............#.....................#
#   7 #......................................................#
#   6 #......................................................#
#   5 ######....######....#######....#####....######....####.#
#   4 #....#....######....#######....#####....######....####.#
#   3 #.........######....#######....#####....######....####.#
#   2 #.S..#....######....#######....#####....######....####.#
#   1 #....#..............#######.............######.........#
#   0 ########################################################
#     01234567890123456789012345678901234567890123456789012345
version: 1
name: m06-canal-bridges
size: [56, 32]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [52.5, 28.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 56, 1]
  - rect: [0, 1, 1, 31]
  - rect: [5, 1, 1, 2]
  - rect: [20, 1, 7, 5]
  - rect: [40, 1, 6, 5]
  - rect: [55, 1, 1, 31]
  - rect: [10, 2, 6, 4]
  - rect: [31, 2, 5, 4]
  - rect: [50, 2, 4, 4]
  - rect: [5, 4, 1, 2]
  - rect: [1, 5, 5, 1]
  - rect: [17, 8, 1, 1]
  - rect: [33, 8, 1, 1]
  - rect: [1, 12, 7, 5]
  - rect: [10, 12, 14, 5]
  - rect: [25, 12, 21, 5]
  - rect: [48, 12, 8, 5]
  - rect: [36, 17, 4, 7]
  - rect: [42, 18, 2, 2]
  - rect: [3, 19, 6, 4]
  - rect: [27, 19, 6, 3]
  - rect: [14, 22, 7, 7]
  - rect: [51, 24, 2, 2]
  - rect: [3, 25, 6, 4]
  - rect: [27, 26, 6, 4]
  - rect: [36, 26, 4, 3]
  - rect: [43, 26, 6, 3]
  - rect: [36, 30, 4, 2]
  - rect: [1, 31, 55, 1]
cameras:
  # the north end of the east bridge, sweeping down it and the quay before it: 60 steps
  - at: [47.5, 17.5]
    range: 9
    fov: 50
    sweep: {from: 200, to: 340, period: 60}
  # the west end of the north footbridge, sweeping the way to it: 60 steps
  - at: [34.5, 30.5]
    range: 8
    fov: 50
    sweep: {from: 180, to: 270, period: 60}
guards:
  # the south quay, east and back at full speed: 40 cells each way at 1.0, 80 steps
  - path: [[4.5, 10.5], [44.5, 10.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # round the house block of the north-west district, clockwise at half speed: 40 cells at 0.5, 80
  #   steps
  - path: [[12.5, 20.5], [12.5, 30.5], [22.5, 30.5], [22.5, 20.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # across the branch bridge and back at half speed: 10 cells each way at 0.5, 40 steps
  - path: [[42.5, 24.5], [32.5, 24.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
  # the warehouse yard, west and back east at half speed: 10 cells each way at 0.5, 40 steps
  - path: [[51.5, 21.5], [41.5, 21.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
