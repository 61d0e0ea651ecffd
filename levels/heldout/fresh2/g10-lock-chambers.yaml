# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh2 10 -- three lock chambers in a row; each exit opens only now and then.
# A long level of three square chambers (14 x 15) in a row between the start's vestibule (west)
# and the target's room (east), each joined to the next by one door, three cells long, through a
# thick wall, the doors alternating high and low so no two line up. In each chamber a camera in
# the corner by the exit door turns slowly back and forth across the chamber (periods 96, 144 and
# 96 steps), and a guard walks slowly back and forth along the wall in front of the exit (96
# steps). The way out of a chamber is clear only when the camera has swung away and the guard is
# at the far end of its beat, which is seldom; the rest of the chamber is swept by the cone. The
# only places to wait are the corner diagonally opposite each camera, beyond its reach, and nine
# niches one cell deep in the chamber walls; some waits are long (tens of steps). Tests patience
# over a long level: waiting out of sight for a window and then moving at once. Target to the
# east. Fair: from the waiting places both the camera and the guard can be watched.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  23 ############################################################
#  22 ############################################################
#  21 ############################################################
#  20 ############################################################
#  19 ##########.####################.############.###############
#  18 #####.............C###..............###.............C#######
#  17 #####..............###............g.###..............#######
#  16 #####...............................###..............#######
#  15 #####..............###..............###..............#######
#  14 #####..............###..............###..............###...#
#  13 #...#...............##..............###..............###...#
#  12 #...#..............###..............###..................G.#
#  11 #.S................###..............###..............###...#
#  10 #...#..............###..............###..............###...#
#   9 #...#..............###...............##...............######
#   8 #####..............###..............###..............#######
#   7 #####..............###..............###..............#######
#   6 #####..............###...............................#######
#   5 #####............g.###..............###............g.#######
#   4 #####..............###.............C###..............#######
#   3 ##############.############.####################.###########
#   2 ############################################################
#   1 ############################################################
#   0 ############################################################
#     012345678901234567890123456789012345678901234567890123456789
version: 1
name: g10-lock-chambers
size: [60, 24]
horizon: 1000
start: {at: [2.5, 11.5], heading: east}
goal: {at: [57.5, 12.5], radius: 1}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 60, 3]
  - rect: [0, 3, 14, 1]
  - rect: [15, 3, 12, 1]
  - rect: [28, 3, 20, 1]
  - rect: [49, 3, 11, 1]
  - rect: [0, 4, 5, 5]
  - rect: [19, 4, 3, 9]
  - rect: [36, 4, 3, 2]
  - rect: [53, 4, 7, 5]
  - rect: [36, 7, 3, 2]
  - rect: [0, 9, 1, 15]
  - rect: [4, 9, 1, 2]
  - rect: [37, 9, 2, 15]
  - rect: [54, 9, 6, 1]
  - rect: [36, 10, 1, 14]
  - rect: [53, 10, 3, 2]
  - rect: [59, 10, 1, 14]
  - rect: [4, 12, 1, 12]
  - rect: [20, 13, 2, 3]
  - rect: [53, 13, 3, 11]
  - rect: [1, 14, 3, 10]
  - rect: [19, 14, 1, 2]
  - rect: [56, 15, 3, 9]
  - rect: [19, 17, 3, 7]
  - rect: [5, 19, 5, 5]
  - rect: [11, 19, 8, 5]
  - rect: [22, 19, 9, 5]
  - rect: [32, 19, 4, 5]
  - rect: [39, 19, 5, 5]
  - rect: [45, 19, 8, 5]
  - rect: [10, 20, 1, 4]
  - rect: [31, 20, 1, 4]
  - rect: [44, 20, 1, 4]
cameras:
  # chamber A, north-east corner, by the exit (y 16), turning from west to south and back
  - at: [18.5, 18.5]
    range: 16
    fov: 60
    sweep: {from: 180, to: 270, period: 96}
  # chamber B, south-east corner by the exit (y 6), turning from north to west and back
  - at: [35.5, 4.5]
    range: 16
    fov: 60
    sweep: {from: 90, to: 180, period: 144}
  # chamber C, north-east corner, turning from west to south and back
  - at: [52.5, 18.5]
    range: 16
    fov: 60
    sweep: {from: 180, to: 270, period: 96}
guards:
  # chamber A, along the east wall in front of the exit: 12 cells, pingpong at 0.25, 96 steps
  - path: [[17.5, 5.5], [17.5, 17.5]]
    speed: 0.25
    mode: pingpong
    range: 4
    fov: 90
  # chamber B, along the east wall: 12 cells, pingpong at 0.25, 96 steps
  - path: [[34.5, 17.5], [34.5, 5.5]]
    speed: 0.25
    mode: pingpong
    range: 4
    fov: 90
  # chamber C, along the east wall: 12 cells, pingpong at 0.25, 96 steps
  - path: [[51.5, 5.5], [51.5, 17.5]]
    speed: 0.25
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
