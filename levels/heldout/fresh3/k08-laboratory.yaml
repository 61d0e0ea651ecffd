# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# k08 -- a laboratory: walled labs with doors and cameras turning full circle.
# Six labs (three south, three north) with lab benches, walled off from a cross of corridors
# (east-west three wide, two north-south two wide); every lab has two or three one-cell doors.
# Cameras turning full circle and back watch three of the labs and the east crossing of the
# corridors, each at its own period (60, 72, 90, 40); a guard runs the east-west corridor at full
# speed. The player starts in the south-west lab and the target is in the north-east lab, behind
# its turning camera. Tests choosing doors, hiding behind benches from a turning camera and
# crossing a corridor between a patrol and a camera. Target to the north-east. Fair: every enemy
# can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  29 ############################################
#  28 #...........#..#............#..#...........#
#  27 #...........#..#............#..#...........#
#  26 #...##......#..#...............#........G..#
#  25 #...##......#..#.###........#..#...........#
#  24 #..............#.###........#..#.....C.....#
#  23 #...........#..#............#..#..##...##..#
#  22 #...........#..#.....C......#..#..##...##..#
#  21 #..#####....#..#........##..#..#..##.......#
#  20 #..#####....#...........##..#.....##.......#
#  19 #...........#..#........##..#..#..##.......#
#  18 #...........#..#............#..#...........#
#  17 #...........#..#............#..#...........#
#  16 ######.######..#####.########..#####.#######
#  15 #..........................................#
#  14 #g...........................C.............#
#  13 #..........................................#
#  12 ######.######..#######.######..######.######
#  11 #...........#..#............#..#...........#
#  10 #...........#..#............#..#...........#
#   9 #.......##..#..#........##..#..............#
#   8 #.......##..#...........##..#..#..##.......#
#   7 #..##.......#..#........##..#..#..##.......#
#   6 #..##.......#..#.....C......#..#...........#
#   5 #..##..........#............#..#...........#
#   4 #..##.......#..#.###...........#..#####....#
#   3 #..##.......#..#.###........#..#..#####....#
#   2 #...........#..#............#..#...........#
#   1 #.S.........#..#............#..#...........#
#   0 ############################################
#     01234567890123456789012345678901234567890123
version: 1
name: k08-laboratory
size: [44, 30]
horizon: 1000
start: {at: [2.5, 1.5], heading: north}
goal: {at: [40.5, 26.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 44, 1]
  - rect: [0, 1, 1, 29]
  - rect: [12, 1, 1, 4]
  - rect: [15, 1, 1, 7]
  - rect: [28, 1, 1, 3]
  - rect: [31, 1, 1, 8]
  - rect: [43, 1, 1, 29]
  - rect: [3, 3, 2, 5]
  - rect: [17, 3, 3, 2]
  - rect: [34, 3, 5, 2]
  - rect: [28, 5, 1, 8]
  - rect: [12, 6, 1, 7]
  - rect: [24, 7, 2, 3]
  - rect: [34, 7, 2, 2]
  - rect: [8, 8, 2, 2]
  - rect: [15, 9, 1, 4]
  - rect: [31, 10, 1, 3]
  - rect: [1, 12, 5, 1]
  - rect: [7, 12, 5, 1]
  - rect: [16, 12, 6, 1]
  - rect: [23, 12, 5, 1]
  - rect: [32, 12, 5, 1]
  - rect: [38, 12, 5, 1]
  - rect: [1, 16, 5, 1]
  - rect: [7, 16, 6, 1]
  - rect: [15, 16, 5, 1]
  - rect: [21, 16, 8, 1]
  - rect: [31, 16, 5, 1]
  - rect: [37, 16, 6, 1]
  - rect: [12, 17, 1, 7]
  - rect: [15, 17, 1, 3]
  - rect: [28, 17, 1, 9]
  - rect: [31, 17, 1, 3]
  - rect: [24, 19, 2, 3]
  - rect: [34, 19, 2, 5]
  - rect: [3, 20, 5, 2]
  - rect: [15, 21, 1, 9]
  - rect: [31, 21, 1, 9]
  - rect: [39, 22, 2, 2]
  - rect: [17, 24, 3, 2]
  - rect: [4, 25, 2, 2]
  - rect: [12, 25, 1, 5]
  - rect: [28, 27, 1, 3]
  - rect: [1, 29, 11, 1]
  - rect: [13, 29, 2, 1]
  - rect: [16, 29, 12, 1]
  - rect: [29, 29, 2, 1]
  - rect: [32, 29, 11, 1]
cameras:
  # the middle south lab, turning full circle and back: 60 steps
  - at: [21.5, 6.5]
    range: 6
    fov: 50
    sweep: {from: 0, to: 360, period: 60}
  # the middle north lab, turning full circle and back: 72 steps
  - at: [21.5, 22.5]
    range: 6
    fov: 50
    sweep: {from: 90, to: 450, period: 72}
  # the target lab (north-east), turning full circle and back: 90 steps
  - at: [37.5, 24.5]
    range: 6
    fov: 50
    sweep: {from: 180, to: 540, period: 90}
  # the east crossing of the corridors, turning full circle and back: 40 steps
  - at: [29.5, 14.5]
    range: 6
    fov: 40
    sweep: {from: 0, to: 360, period: 40}
guards:
  # the east-west corridor at full speed: 40 cells each way, 80 steps
  - path: [[1.5, 14.5], [41.5, 14.5]]
    speed: 1.0
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
