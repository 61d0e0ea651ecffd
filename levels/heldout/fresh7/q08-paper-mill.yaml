# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# q08 -- a paper mill on the night shift: the paper machine fills the middle of the mill,
# with the basement corridor south of it, the machine-floor corridor north of it, and three one-cell
# stairs through it. The player starts in the shift office (south-west) and must reach the finishing
# room (north-east). In the basement the foreman walks back and forth at half speed and turns back in
# the middle of the corridor, short of both ends; one-cell pockets in the corridor's north wall and
# landings off the stairs are the places to wait. On the machine floor the tender walks the corridor
# end to end and back at full speed; alcoves in its north wall bend sideways at the back. The
# finishing room has a camera over its door. Tests long corridors where a guard turns back, hiding in
# side pockets off one-cell stairs, and a full-speed guard arriving from behind.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  27 ############################################
#  26 #..................................##.....C#
#  25 #..................................##...G..#
#  24 #..................................##..##..#
#  23 #####################################......#
#  22 #####..########..##########..########......#
#  21 #####.#########.###########.#########......#
#  20 #####.#########.###########.##########..####
#  19 #..........................................#
#  18 #..g.......................................#
#  17 #..........................................#
#  16 ##########.###########.###########.#########
#  15 ##########.###########.###########.#########
#  14 ##########.#########...###########.#########
#  13 ##########.###########.###########.#########
#  12 ##########...#########.###########.#########
#  11 ##########.###########.###########...#######
#  10 ##########.###########.###########.#########
#   9 ##########.#.#########.##.########.###.#####
#   8 #..........................................#
#   7 #..........................................#
#   6 #........g.................................#
#   5 ########...................................#
#   4 #......#...................................#
#   3 #......#...................................#
#   2 #.............###...........###............#
#   1 #.S....#......###...........###............#
#   0 ############################################
#     01234567890123456789012345678901234567890123
version: 1
name: q08-paper-mill
size: [44, 28]
horizon: 1000
start: {at: [2.5, 1.5], heading: north}
goal: {at: [40.5, 25.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 44, 1]
  - rect: [0, 1, 1, 4]
  - rect: [7, 1, 1, 1]
  - rect: [14, 1, 3, 2]
  - rect: [28, 1, 3, 2]
  - rect: [43, 1, 1, 8]
  - rect: [7, 3, 1, 2]
  - rect: [0, 5, 8, 1]
  - rect: [0, 6, 1, 3]
  - rect: [0, 9, 10, 8]
  - rect: [11, 9, 1, 1]
  - rect: [13, 9, 9, 1]
  - rect: [23, 9, 2, 1]
  - rect: [26, 9, 8, 1]
  - rect: [35, 9, 3, 1]
  - rect: [39, 9, 5, 1]
  - rect: [11, 10, 11, 2]
  - rect: [23, 10, 11, 7]
  - rect: [35, 10, 9, 1]
  - rect: [37, 11, 7, 1]
  - rect: [13, 12, 9, 1]
  - rect: [35, 12, 9, 5]
  - rect: [11, 13, 11, 1]
  - rect: [11, 14, 9, 1]
  - rect: [11, 15, 11, 2]
  - rect: [0, 17, 1, 3]
  - rect: [43, 17, 1, 3]
  - rect: [0, 20, 5, 3]
  - rect: [6, 20, 9, 2]
  - rect: [16, 20, 11, 2]
  - rect: [28, 20, 10, 1]
  - rect: [40, 20, 4, 1]
  - rect: [28, 21, 9, 1]
  - rect: [43, 21, 1, 6]
  - rect: [7, 22, 8, 1]
  - rect: [17, 22, 10, 1]
  - rect: [29, 22, 8, 1]
  - rect: [0, 23, 37, 1]
  - rect: [0, 24, 1, 3]
  - rect: [35, 24, 2, 3]
  - rect: [39, 24, 2, 1]
  - rect: [0, 27, 44, 1]
cameras:
  # the finishing room, from its north-east corner over the door: 48 steps
  - at: [42.5, 26.5]
    range: 6
    fov: 50
    sweep: {from: 180, to: 270, period: 48}
guards:
  # the machine tender, along the upper corridor and back at full speed: 36 cells each way, 72 steps
  - path: [[3.5, 18.5], [39.5, 18.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # the basement foreman, turning back mid-corridor at half speed: 24 cells each way, 96 steps
  - path: [[9.5, 6.5], [33.5, 6.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
