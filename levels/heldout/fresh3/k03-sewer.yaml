# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# k03 -- a sewer: one-cell tunnels, junctions and a fast patrol.
# A grid of one-cell tunnels in solid rock: the start is in the south-west corner of an outer
# tunnel system (south of y 8), the target in the north-east corner of the ring region above it;
# every way up passes a corner or a side of the inner ring. Dead-end side pockets one to three
# cells deep branch off the tunnels. A guard runs round the inner ring (x 11..29, y 8..20) at full
# speed, once clockwise and then back anticlockwise; a second walks the south outfall tunnel back
# and forth at half speed and a third runs the middle tunnel across the ring at full speed. In a
# one-cell tunnel a guard sees everything ahead, so the player must duck into a junction or a
# pocket and let it pass. Tests hiding in side tunnels and reading a fast loop. Fair: the
# junctions let the player look along a tunnel before entering it.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  23 ####################################
#  22 ####################################
#  21 ####################################
#  20 ###########......................G##
#  19 ###########.###.####.###.####.###.##
#  18 ###########.###.####.###.####.###.##
#  17 ###########.########.########.###.##
#  16 ###########.####.###.########.#.#.##
#  15 ###########.####.###.########.#.#.##
#  14 ###########..................g....##
#  13 ###########.########.####.###.######
#  12 ###########.########.####.###.######
#  11 #######.###.########.########.######
#  10 #######.###.###.####.###.####.######
#   9 #######.###.###.####.###.####.######
#   8 ##.........g..................######
#   7 ##.########.#################.######
#   6 ##.########.#################.######
#   5 ##.########.#################...#.##
#   4 ##.###.####.#################.###.##
#   3 ##.###.####.#################.###.##
#   2 ##S........g......................##
#   1 ####################################
#   0 ####################################
#     012345678901234567890123456789012345
version: 1
name: k03-sewer
size: [36, 24]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [33.5, 20.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 36, 2]
  - rect: [0, 2, 2, 22]
  - rect: [34, 2, 2, 22]
  - rect: [3, 3, 3, 5]
  - rect: [7, 3, 4, 5]
  - rect: [12, 3, 17, 5]
  - rect: [30, 3, 3, 2]
  - rect: [6, 5, 1, 3]
  - rect: [32, 5, 1, 9]
  - rect: [30, 6, 2, 8]
  - rect: [33, 6, 1, 8]
  - rect: [2, 9, 5, 15]
  - rect: [8, 9, 3, 15]
  - rect: [12, 9, 3, 5]
  - rect: [16, 9, 4, 5]
  - rect: [21, 9, 3, 5]
  - rect: [25, 9, 4, 3]
  - rect: [15, 11, 1, 3]
  - rect: [24, 11, 1, 3]
  - rect: [7, 12, 1, 12]
  - rect: [26, 12, 3, 2]
  - rect: [12, 15, 4, 3]
  - rect: [17, 15, 3, 5]
  - rect: [21, 15, 8, 3]
  - rect: [30, 15, 1, 5]
  - rect: [32, 15, 1, 5]
  - rect: [16, 17, 1, 3]
  - rect: [31, 17, 1, 3]
  - rect: [12, 18, 3, 2]
  - rect: [21, 18, 3, 2]
  - rect: [25, 18, 4, 2]
  - rect: [11, 21, 23, 3]
guards:
  # round the inner ring at full speed, clockwise and then back anticlockwise: 60 cells each way,
  # 120 steps
  - path: [[11.5, 8.5], [11.5, 20.5], [29.5, 20.5], [29.5, 8.5], [11.5, 8.5]]
    speed: 1.0
    mode: pingpong
    range: 8
    fov: 60
  # the outfall tunnel (south) at half speed: 18 cells each way, 72 steps
  - path: [[11.5, 2.5], [29.5, 2.5]]
    speed: 0.5
    mode: pingpong
    range: 8
    fov: 60
  # the middle east-west tunnel at full speed: 18 cells each way, 36 steps
  - path: [[29.5, 14.5], [11.5, 14.5]]
    speed: 1.0
    mode: pingpong
    range: 8
    fov: 60
expect:
  solvable: true
