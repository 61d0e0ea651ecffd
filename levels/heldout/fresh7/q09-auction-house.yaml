# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# q09 -- an auction house the night before a big sale: a saleroom with rows of seats in the
# middle, the porters' store west of it, a gallery of display cases east of it, the foyer south of it
# and the strongroom of lots north of it. The player starts in the cloakroom (south-west) and must
# reach the lots in the west end of the strongroom. The saleroom has four doors: the south one is
# swept by a foyer camera and the west one by a camera on the porters' side; inside, a guard circles
# the seats at full speed. The passage in front of the strongroom is walked end to end by a porter at
# full speed; the strongroom opens from it in the middle and from the east gallery at its east end,
# and a camera in its north-west corner sweeps over the lots and both doors. Tests camera doorways,
# a pillared room with a circling guard, waiting for a gap in a fast passage, and a watched goal
# room.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  33 ####################################################
#  32 #............#C.......................#............#
#  31 #............#.....G...............................#
#  30 #............############.#############............#
#  29 #.....................................#............#
#  28 #...............g.....................#..##....##..#
#  27 #.....................................#..##....##..#
#  26 #............############.#############............#
#  25 #...####.....#........................#............#
#  24 #...####.....#........................#............#
#  23 #............#........................#............#
#  22 #............#..........###...........#............#
#  21 #............#........................#..##....##..#
#  20 #............#....######...######.....#..##....##..#
#  19 #...####.....#........................#............#
#  18 #...####....C#........................#............#
#  17 #.................######...######..................#
#  16 #............#........................#............#
#  15 #............#........................#............#
#  14 #............#....######...######.....#..##....##..#
#  13 #...####.....#........................#..##....##..#
#  12 #...####.....#........................#............#
#  11 #............#.g......................#............#
#  10 #............#........................#............#
#   9 #............############.#############............#
#   8 #..................................................#
#   7 ##########...............................##....##..#
#   6 #........#...............................##....##..#
#   5 #........#.........................................#
#   4 #.................###..........###..........g......#
#   3 #..####..#........###..........###.................#
#   2 #........#.........................................#
#   1 #.S......#...............C.........................#
#   0 ####################################################
#     0123456789012345678901234567890123456789012345678901
version: 1
name: q09-auction-house
size: [52, 34]
horizon: 1000
start: {at: [2.5, 1.5], heading: east}
goal: {at: [19.5, 31.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 52, 1]
  - rect: [0, 1, 1, 6]
  - rect: [9, 1, 1, 3]
  - rect: [51, 1, 1, 32]
  - rect: [3, 3, 4, 1]
  - rect: [18, 3, 3, 2]
  - rect: [31, 3, 3, 2]
  - rect: [9, 5, 1, 2]
  - rect: [41, 6, 2, 2]
  - rect: [47, 6, 2, 2]
  - rect: [0, 7, 10, 1]
  - rect: [0, 8, 1, 25]
  - rect: [13, 9, 12, 1]
  - rect: [26, 9, 13, 1]
  - rect: [13, 10, 1, 7]
  - rect: [38, 10, 1, 7]
  - rect: [4, 12, 4, 2]
  - rect: [41, 13, 2, 2]
  - rect: [47, 13, 2, 2]
  - rect: [18, 14, 6, 1]
  - rect: [27, 14, 6, 1]
  - rect: [18, 17, 6, 1]
  - rect: [27, 17, 6, 1]
  - rect: [4, 18, 4, 2]
  - rect: [13, 18, 1, 8]
  - rect: [38, 18, 1, 8]
  - rect: [18, 20, 6, 1]
  - rect: [27, 20, 6, 1]
  - rect: [41, 20, 2, 2]
  - rect: [47, 20, 2, 2]
  - rect: [24, 22, 3, 1]
  - rect: [4, 24, 4, 2]
  - rect: [13, 26, 12, 1]
  - rect: [26, 26, 13, 1]
  - rect: [38, 27, 1, 3]
  - rect: [41, 27, 2, 2]
  - rect: [47, 27, 2, 2]
  - rect: [13, 30, 12, 1]
  - rect: [26, 30, 13, 1]
  - rect: [13, 31, 1, 2]
  - rect: [38, 32, 1, 1]
  - rect: [0, 33, 52, 1]
cameras:
  # the foyer, over the saleroom's south door, left and right: 32 steps
  - at: [25.5, 1.5]
    range: 7
    fov: 30
    sweep: {from: 60, to: 120, period: 32}
  # the porters' side of the saleroom's west door, over the store: 48 steps
  - at: [12.5, 18.5]
    range: 5
    fov: 60
    sweep: {from: 240, to: 300, period: 48}
  # the strongroom, from its north-west corner over the lots and both doors: 64 steps
  - at: [14.5, 32.5]
    range: 10
    fov: 40
    sweep: {from: -60, to: 0, period: 64}
guards:
  # the saleroom guard, round the seats anticlockwise at full speed: 64 cells, 64 steps
  - path: [[15.5, 11.5], [35.5, 11.5], [35.5, 23.5], [15.5, 23.5]]
    speed: 1.0
    mode: loop
    range: 5
    fov: 90
  # the gallery attendant, among the display cases at half speed: 24 cells each way, 96 steps
  - path: [[44.5, 4.5], [44.5, 28.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # the strongroom porter, along the passage in front of it at full speed: 20 cells each way, 40 steps
  - path: [[16.5, 28.5], [36.5, 28.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
