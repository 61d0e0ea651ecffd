# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# q04 -- a glacier research base: modules dug into the ice and joined by one-cell ducts. The
# player starts in the accommodation module (south-west) and must reach the core store (north-east).
# Four long ducts join the corner modules, each with side pockets two cells deep (the back cell of a
# pocket cannot be seen from the duct), and a short duct leads from the south and the north duct into
# the ice-core lab, where a camera turns full circle and back. Technicians walk the south and the
# north duct and back at full speed, and the west and east ducts at half speed. The core store is
# watched by a camera sweeping over its racks. Tests one-cell ducts with side pockets (step into the
# back of a pocket and let a guard pass), a full-speed guard turning back at the duct's end, and a
# watched goal room.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  39 ############################################################
#  38 #..........###################################.............#
#  37 #..........###################################.............#
#  36 #..........#####.######.#############.#####.##..........G..#
#  35 #..........#####.######.#############.#####.##....#...#....#
#  34 #...........g.....................................#...#....#
#  33 #..........########.#########.###.######.#####....#...#....#
#  32 #..........########.#########.###.######.#####....#...#....#
#  31 #..........##################.################....#...#....#
#  30 #####.#######################.################.............#
#  29 #####.#######################.################............C#
#  28 #####.#######################.#######################.######
#  27 #####.#######################.#######################.######
#  26 #####.##############...................##############.######
#  25 #####.##############...................##############.######
#  24 #####...############...................##############.######
#  23 #####.##############....###.....###....##############.######
#  22 #####.##############....###.....###....##############...####
#  21 #####.##############...................##############.######
#  20 #####.##############.........C.........##############.######
#  19 #####.##############....###.....###....############...######
#  18 #####.##############....###.....###....##############.######
#  17 #####.##############....###.....###....##############.######
#  16 #####.##############...................##############.######
#  15 #####.##############...................##############...####
#  14 #####...############...................##############.######
#  13 #####.#######################.#######################.######
#  12 #####.#######################.#######################g######
#  11 #####.#######################.#######################.######
#  10 #####g#######################.##################...........#
#   9 #####.#######################.##################...........#
#   8 #..........##################.##################...........#
#   7 #..........##################.##################...........#
#   6 #..#...#...#########.########.###.#####.########...###.....#
#   5 #..#...#...#########.########.###.#####.########...###.....#
#   4 #..#...#....g......................................###.....#
#   3 #..#...#...#####.#######.##########.######.#####...........#
#   2 #..........#####.#######.##########.######.#####...........#
#   1 #.S........#####################################...........#
#   0 ############################################################
#     012345678901234567890123456789012345678901234567890123456789
version: 1
name: q04-glacier-base
size: [60, 40]
horizon: 1000
start: {at: [2.5, 1.5], heading: north}
goal: {at: [56.5, 36.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 60, 1]
  - rect: [0, 1, 1, 8]
  - rect: [11, 1, 37, 1]
  - rect: [59, 1, 1, 10]
  - rect: [11, 2, 5, 2]
  - rect: [17, 2, 7, 2]
  - rect: [25, 2, 10, 2]
  - rect: [36, 2, 6, 2]
  - rect: [43, 2, 5, 2]
  - rect: [3, 3, 1, 4]
  - rect: [7, 3, 1, 4]
  - rect: [51, 4, 3, 3]
  - rect: [11, 5, 9, 2]
  - rect: [21, 5, 8, 2]
  - rect: [30, 5, 3, 2]
  - rect: [34, 5, 5, 2]
  - rect: [40, 5, 8, 2]
  - rect: [11, 7, 18, 2]
  - rect: [30, 7, 18, 4]
  - rect: [0, 9, 5, 22]
  - rect: [6, 9, 23, 5]
  - rect: [30, 11, 23, 3]
  - rect: [54, 11, 6, 4]
  - rect: [8, 14, 12, 1]
  - rect: [39, 14, 14, 5]
  - rect: [6, 15, 14, 9]
  - rect: [56, 15, 4, 1]
  - rect: [54, 16, 6, 6]
  - rect: [24, 17, 3, 3]
  - rect: [32, 17, 3, 3]
  - rect: [39, 19, 12, 1]
  - rect: [39, 20, 14, 7]
  - rect: [24, 22, 3, 2]
  - rect: [32, 22, 3, 2]
  - rect: [56, 22, 4, 1]
  - rect: [54, 23, 6, 6]
  - rect: [8, 24, 12, 1]
  - rect: [6, 25, 14, 2]
  - rect: [6, 27, 23, 4]
  - rect: [30, 27, 23, 2]
  - rect: [30, 29, 16, 3]
  - rect: [59, 29, 1, 10]
  - rect: [0, 31, 1, 8]
  - rect: [11, 31, 18, 1]
  - rect: [50, 31, 1, 5]
  - rect: [54, 31, 1, 5]
  - rect: [11, 32, 8, 2]
  - rect: [20, 32, 9, 2]
  - rect: [30, 32, 3, 2]
  - rect: [34, 32, 6, 2]
  - rect: [41, 32, 5, 2]
  - rect: [11, 35, 5, 2]
  - rect: [17, 35, 6, 2]
  - rect: [24, 35, 13, 2]
  - rect: [38, 35, 5, 2]
  - rect: [44, 35, 2, 2]
  - rect: [11, 37, 35, 2]
  - rect: [0, 39, 60, 1]
cameras:
  # the lab, from its middle, turning full circle and back: 96 steps
  - at: [29.5, 20.5]
    range: 6
    fov: 60
    sweep: {from: 0, to: 360, period: 96}
  # the core store, from its south-east corner over the racks: 64 steps
  - at: [58.5, 29.5]
    range: 10
    fov: 45
    sweep: {from: 90, to: 180, period: 64}
guards:
  # a technician in the south duct at full speed: 32 cells each way, 64 steps
  - path: [[12.5, 4.5], [44.5, 4.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # a technician in the north duct at full speed: 32 cells each way, 64 steps
  - path: [[12.5, 34.5], [44.5, 34.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # the east duct at half speed: 16 cells each way, 64 steps
  - path: [[53.5, 12.5], [53.5, 28.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # the west duct at half speed: 16 cells each way, 64 steps
  - path: [[5.5, 10.5], [5.5, 26.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
