# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# n08 -- a film studio lot at night: sound stages, a western street set and the film vault.
# The player starts in a dressing room in the south-west corner of sound stage 1 and must reach the
# film vault in the north-east block. The lot is four blocks between streets four wide: stage 1
# (south-west, with the flats of a saloon set and doors north, east and south), stage 2 (south-east,
# where a stagehand walks clockwise round four pieces of scenery at half speed; doors west, north
# and east), the western street set (north-west, an open-air street between two rows of false fronts
# with alleys, under a camera on a crane turning full circle and back) and the vault (north-east,
# doors west and south, three racks of reels swept by a camera). The security cart drives round the
# outer streets anticlockwise at full speed; one watchman walks the middle north-south street north
# and back south at half speed and another the middle east-west street east and back west at half
# speed. Tests crossing streets between patrols from doorway to doorway, cutting through buildings,
# moving through a set under a turning camera and reading a sweep over rack aisles. Target to the
# north-east. Meant to be fair: every enemy can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  35 ########################################################
#  34 #......................................................#
#  33 #......................................................#
#  32 #......................................................#
#  31 #......................................................#
#  30 #.....####..######..#####.....#####################....#
#  29 #.....####..######..#####.....#...................#....#
#  28 #.....####..######..#####.....#.................G.#....#
#  27 #.....####..######..#####.....#...##..##..##......#....#
#  26 #.............................#...##..##..##..#####....#
#  25 #..............C..................##..##..##......#....#
#  24 #.............................#...##..##..##......#....#
#  23 #.....#####..####..######.....#...##..##..##......#....#
#  22 #.....#####..####..######.....#...............C...#....#
#  21 #.....#####..####..######.....#...................#....#
#  20 #.....#####..####..######.....##########.##########....#
#  19 #......................................................#
#  18 #......................................................#
#  17 #......g...............................................#
#  16 #......................................................#
#  15 #....##########.##########....##########.##########....#
#  14 #....#...................#....#...................#....#
#  13 #....#............#......#....#...................#....#
#  12 #....#............#......#....#...####....####.........#
#  11 #....#.......#....#......#....#...####....####....#....#
#  10 #....#.......#.......#............................#....#
#   9 #....#####...#.......#...#....#...####....####....#....#
#   8 #....#....#..######..#...#....#...####....####....#....#
#   7 #....#...............#...#....#.g.................#....#
#   6 #....#.S..#..............#....#...................#....#
#   5 #....######.##############....#####################....#
#   4 #......................................................#
#   3 #......................................................#
#   2 #.g........................g...........................#
#   1 #......................................................#
#   0 ########################################################
#     01234567890123456789012345678901234567890123456789012345
version: 1
name: n08-film-studio
size: [56, 36]
horizon: 1000
start: {at: [7.5, 6.5], heading: north}
goal: {at: [48.5, 28.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 56, 1]
  - rect: [0, 1, 1, 35]
  - rect: [55, 1, 1, 35]
  - rect: [5, 5, 6, 1]
  - rect: [12, 5, 14, 1]
  - rect: [30, 5, 21, 1]
  - rect: [5, 6, 1, 10]
  - rect: [10, 6, 1, 1]
  - rect: [25, 6, 1, 4]
  - rect: [30, 6, 1, 4]
  - rect: [50, 6, 1, 6]
  - rect: [21, 7, 1, 4]
  - rect: [10, 8, 1, 1]
  - rect: [13, 8, 6, 1]
  - rect: [34, 8, 4, 2]
  - rect: [42, 8, 4, 2]
  - rect: [6, 9, 4, 1]
  - rect: [13, 9, 1, 3]
  - rect: [18, 11, 1, 3]
  - rect: [25, 11, 1, 5]
  - rect: [30, 11, 1, 5]
  - rect: [34, 11, 4, 2]
  - rect: [42, 11, 4, 2]
  - rect: [50, 13, 1, 3]
  - rect: [6, 15, 9, 1]
  - rect: [16, 15, 9, 1]
  - rect: [31, 15, 9, 1]
  - rect: [41, 15, 9, 1]
  - rect: [6, 20, 5, 4]
  - rect: [13, 20, 4, 4]
  - rect: [19, 20, 6, 4]
  - rect: [30, 20, 10, 1]
  - rect: [41, 20, 10, 1]
  - rect: [30, 21, 1, 4]
  - rect: [50, 21, 1, 10]
  - rect: [34, 23, 2, 5]
  - rect: [38, 23, 2, 5]
  - rect: [42, 23, 2, 5]
  - rect: [30, 26, 1, 5]
  - rect: [46, 26, 4, 1]
  - rect: [6, 27, 4, 4]
  - rect: [12, 27, 6, 4]
  - rect: [20, 27, 5, 4]
  - rect: [31, 30, 19, 1]
  - rect: [1, 35, 54, 1]
cameras:
  # on the crane over the western street, full circle and back: 80 steps
  - at: [15.5, 25.5]
    range: 8
    fov: 60
    sweep: {from: 0, to: 360, period: 80}
  # in the film vault, over the racks, sweeping the aisles: 40 steps
  - at: [46.5, 22.5]
    range: 9
    fov: 50
    sweep: {from: 90, to: 180, period: 40}
guards:
  # the security cart, round the outer streets anticlockwise at full speed: 160 cells at 1.0, 160
  #   steps
  - path: [[2.5, 2.5], [52.5, 2.5], [52.5, 32.5], [2.5, 32.5]]
    speed: 1.0
    mode: loop
    range: 6
    fov: 90
  # a watchman, the middle north-south street north and back south at half speed: 30 cells each way
  #   at 0.5, 120 steps
  - path: [[27.5, 2.5], [27.5, 32.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # a second watchman, the middle east-west street east and back west at half speed: 40 cells each
  #   way at 0.5, 160 steps
  - path: [[7.5, 17.5], [47.5, 17.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # a stagehand, round the scenery on stage 2 clockwise at half speed: 40 cells at 0.5, 80 steps
  - path: [[32.5, 7.5], [32.5, 13.5], [46.5, 13.5], [46.5, 7.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
expect:
  solvable: true
