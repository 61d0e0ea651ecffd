# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# n05 -- an airport terminal at night: check-in hall, security, concourse and gate 6.
# The player starts in the staff locker room (south-west) and must reach the jet-bridge door at gate
# 6 (north-east). The locker room opens east into the check-in hall and north into a staff corridor
# two wide up the west side, where a cleaner pushes a cart north and back south at quarter speed;
# three one-cell niches off it are the only places to let him pass, and it comes out at the
# concourse's west end, round security. In the check-in hall four kiosks and four desk islands stand
# between the player and the security wall, along which a police officer walks east and back west at
# full speed; three one-cell screening lanes go through the wall. Airside, a camera over the middle
# lane's exit turns full circle and back, and airside security walks the concourse east and back
# west at half speed. North of the concourse are lounge A, the duty-free shop (a clerk walks round
# its central display at quarter speed, and its stock door leads into lounge B), lounge B (rows of
# seats either side of an aisle a gate agent walks north and back south at half speed) and gate 6,
# entered from the concourse's east end or by a door from lounge B, under a camera sweeping from the
# gate's east wall. Tests timing a dash past a fast guard to a one-cell lane, reading a full-circle
# camera, using seat rows as cover from a pacing guard and weighing the staff corridor's slow guard
# against the check-in hall's fast one. Target to the north-east. Meant to be fair: every enemy can
# be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  31 ##########################################################
#  30 ######...............#..............#..............#.....#
#  29 #..###...............#..............#..............#..G..#
#  28 #..###...............#.###......###.#..............#.....#
#  27 #..###.#####.######..#................####....####.#.....#
#  26 #...##...............#..............#..............#.....#
#  25 #..###...............#....######....#..............#.....#
#  24 #..###.#####.######..#....######....#.####....####.......#
#  23 #..###...............#....######....#..............#.##..#
#  22 #..###...............#....######....#..............#.....#
#  21 #..###.#####.######..#..............#.####....####.#.....#
#  20 #...##...............#..g...........#..............#...C.#
#  19 #..###...............#..............#......g.......#.....#
#  18 #..#######...###############.###########...##########..###
#  17 #..##....................................................#
#  16 #..##.............................................g......#
#  15 #.............................C..........................#
#  14 #..##....................................................#
#  13 #..###############.###########.###########.###############
#  12 #..###############.###########.###########.###############
#  11 #..###############.###########.###########.###############
#  10 #...####.................................................#
#   9 #..#####..g..............................................#
#   8 #g.#####.................................................#
#   7 #..#####....#######...#######...#######...#######...##...#
#   6 #..#####....#######...#######...#######...#######...##...#
#   5 #......#............................................##...#
#   4 #......#............................................##...#
#   3 #...................................................##...#
#   2 #...S..#......###.......###.......###.......###..........#
#   1 #......#.................................................#
#   0 ##########################################################
#     0123456789012345678901234567890123456789012345678901234567
version: 1
name: n05-airport-terminal
size: [58, 32]
horizon: 1000
start: {at: [4.5, 2.5], heading: west}
goal: {at: [54.5, 29.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 58, 1]
  - rect: [0, 1, 1, 31]
  - rect: [7, 1, 1, 2]
  - rect: [57, 1, 1, 31]
  - rect: [14, 2, 3, 1]
  - rect: [24, 2, 3, 1]
  - rect: [34, 2, 3, 1]
  - rect: [44, 2, 3, 1]
  - rect: [52, 3, 2, 5]
  - rect: [7, 4, 1, 10]
  - rect: [3, 6, 4, 4]
  - rect: [12, 6, 7, 2]
  - rect: [22, 6, 7, 2]
  - rect: [32, 6, 7, 2]
  - rect: [42, 6, 7, 2]
  - rect: [4, 10, 3, 4]
  - rect: [3, 11, 1, 4]
  - rect: [8, 11, 10, 3]
  - rect: [19, 11, 11, 3]
  - rect: [31, 11, 11, 3]
  - rect: [43, 11, 14, 3]
  - rect: [4, 14, 1, 1]
  - rect: [3, 16, 2, 4]
  - rect: [5, 18, 5, 1]
  - rect: [13, 18, 15, 1]
  - rect: [29, 18, 11, 1]
  - rect: [43, 18, 10, 1]
  - rect: [55, 18, 2, 1]
  - rect: [5, 19, 1, 13]
  - rect: [21, 19, 1, 13]
  - rect: [36, 19, 1, 8]
  - rect: [51, 19, 1, 5]
  - rect: [4, 20, 1, 12]
  - rect: [3, 21, 1, 5]
  - rect: [7, 21, 5, 1]
  - rect: [13, 21, 6, 1]
  - rect: [38, 21, 4, 1]
  - rect: [46, 21, 4, 1]
  - rect: [26, 22, 6, 4]
  - rect: [53, 23, 2, 1]
  - rect: [7, 24, 5, 1]
  - rect: [13, 24, 6, 1]
  - rect: [38, 24, 4, 1]
  - rect: [46, 24, 4, 1]
  - rect: [51, 25, 1, 7]
  - rect: [3, 27, 1, 5]
  - rect: [7, 27, 5, 1]
  - rect: [13, 27, 6, 1]
  - rect: [38, 27, 4, 1]
  - rect: [46, 27, 4, 1]
  - rect: [23, 28, 3, 1]
  - rect: [32, 28, 3, 1]
  - rect: [36, 28, 1, 4]
  - rect: [1, 30, 2, 2]
  - rect: [6, 31, 15, 1]
  - rect: [22, 31, 14, 1]
  - rect: [37, 31, 14, 1]
  - rect: [52, 31, 5, 1]
cameras:
  # over the screening exits, full circle and back: 80 steps
  - at: [30.5, 15.5]
    range: 7
    fov: 60
    sweep: {from: 0, to: 360, period: 80}
  # at gate 6, sweeping the gate from its east wall: 40 steps
  - at: [55.5, 20.5]
    range: 9
    fov: 50
    sweep: {from: 90, to: 180, period: 40}
guards:
  # a police officer, along the security wall east and back west at full speed: 40 cells each way at
  #   1.0, 80 steps
  - path: [[10.5, 9.5], [50.5, 9.5]]
    speed: 1.0
    mode: pingpong
    range: 6
    fov: 90
  # a cleaner with a cart, the staff corridor north and back south at quarter speed: 20 cells each
  #   way at 0.25, 160 steps
  - path: [[1.5, 8.5], [1.5, 28.5]]
    speed: 0.25
    mode: pingpong
    range: 5
    fov: 90
  # airside security, the concourse east and back west at half speed: 40 cells each way at 0.5, 160
  #   steps
  - path: [[50.5, 16.5], [10.5, 16.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # a shop clerk, round the central display clockwise at quarter speed: 30 cells at 0.25, 120 steps
  - path: [[24.5, 20.5], [24.5, 26.5], [33.5, 26.5], [33.5, 20.5]]
    speed: 0.25
    mode: loop
    range: 4
    fov: 90
  # a gate agent, lounge B's aisle north and back south at half speed: 10 cells each way at 0.5, 40
  #   steps
  - path: [[43.5, 19.5], [43.5, 29.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
