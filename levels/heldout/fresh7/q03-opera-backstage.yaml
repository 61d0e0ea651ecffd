# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# q03 -- backstage at the opera during the last act: a corridor behind the stage with wardrobe
# and prop rooms south of it and dressing rooms north of it. The player starts in the south-west
# wardrobe and must reach the prima donna's dressing room (north-east). The wardrobes are linked by
# doors to the east only as far as the third room; from there the corridor must be used, where the
# stage manager strides the whole length and back at full speed. The north dressing rooms are linked
# by doors on one line, along which a dresser walks and turns back at half speed. The goal room has a
# door from the corridor and one from the next dressing room and a camera in its corner sweeping over
# both. Tests an office block of rooms and doors, a full-speed guard arriving from behind in a
# corridor, a guard turning back in a line of rooms, and a watched goal room.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  29 ################################################
#  28 #...........#...........#...........#.........C#
#  27 #...........#...........#...........#..........#
#  26 #...........#...........#...........#..........#
#  25 #..#####....#..######...#..######...#.....G....#
#  24 #...........#...........#...........#..........#
#  23 #...........#...........#...........#..........#
#  22 #..g...........................................#
#  21 #...........#...........#...........#..#....#..#
#  20 #...........#...........#...........#..#....#..#
#  19 #..#####....#..##.......#......##...#..#....#..#
#  18 #...........#...........#...........#..........#
#  17 #...........#...........#...........#..........#
#  16 ######.###########.###########.##########.######
#  15 #..............................................#
#  14 #.g............................................#
#  13 #..............................................#
#  12 #####.#########.#########.#########.#######.####
#  11 #.........#.........#.........#.........#......#
#  10 #.........#.........#.........#.........#......#
#   9 #.........#.........#.........#.........#......#
#   8 #.........#..#..#.............#.........#......#
#   7 #.........#..#..#...#...###...#.........#......#
#   6 #..####...#..#..#...#...###...#.........#......#
#   5 #.........#..#..#...#...###...#.........#......#
#   4 #.........#..#..#...#.........#..####...#......#
#   3 #...................#.........#..####...#......#
#   2 #.S.......#.........#.........#.........#......#
#   1 #.........#.........#.........#.........#......#
#   0 ################################################
#     012345678901234567890123456789012345678901234567
version: 1
name: q03-opera-backstage
size: [48, 30]
horizon: 1000
start: {at: [2.5, 2.5], heading: north}
goal: {at: [42.5, 25.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 48, 1]
  - rect: [0, 1, 1, 11]
  - rect: [10, 1, 1, 2]
  - rect: [20, 1, 1, 7]
  - rect: [30, 1, 1, 11]
  - rect: [40, 1, 1, 11]
  - rect: [47, 1, 1, 11]
  - rect: [33, 3, 4, 2]
  - rect: [10, 4, 1, 8]
  - rect: [13, 4, 1, 5]
  - rect: [16, 4, 1, 5]
  - rect: [24, 5, 3, 3]
  - rect: [3, 6, 4, 1]
  - rect: [20, 9, 1, 3]
  - rect: [0, 12, 5, 1]
  - rect: [6, 12, 9, 1]
  - rect: [16, 12, 9, 1]
  - rect: [26, 12, 9, 1]
  - rect: [36, 12, 7, 1]
  - rect: [44, 12, 4, 1]
  - rect: [0, 13, 1, 3]
  - rect: [47, 13, 1, 3]
  - rect: [0, 16, 6, 1]
  - rect: [7, 16, 11, 1]
  - rect: [19, 16, 11, 1]
  - rect: [31, 16, 10, 1]
  - rect: [42, 16, 6, 1]
  - rect: [0, 17, 1, 12]
  - rect: [12, 17, 1, 5]
  - rect: [24, 17, 1, 5]
  - rect: [36, 17, 1, 5]
  - rect: [47, 17, 1, 12]
  - rect: [3, 19, 5, 1]
  - rect: [15, 19, 2, 1]
  - rect: [31, 19, 2, 1]
  - rect: [39, 19, 1, 3]
  - rect: [44, 19, 1, 3]
  - rect: [12, 23, 1, 6]
  - rect: [24, 23, 1, 6]
  - rect: [36, 23, 1, 6]
  - rect: [3, 25, 5, 1]
  - rect: [15, 25, 6, 1]
  - rect: [27, 25, 6, 1]
  - rect: [0, 29, 48, 1]
cameras:
  # the prima donna's room, from its north-east corner over both doors: 64 steps
  - at: [46.5, 28.5]
    range: 9
    fov: 50
    sweep: {from: 180, to: 270, period: 64}
guards:
  # the stage manager, along the corridor and back at full speed: 40 cells each way, 80 steps
  - path: [[2.5, 14.5], [42.5, 14.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # the dresser, through the dressing rooms and back at half speed: 30 cells each way, 120 steps
  - path: [[3.5, 22.5], [33.5, 22.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
