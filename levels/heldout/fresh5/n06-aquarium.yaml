# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# n06 -- a public aquarium after closing: the shark tunnel, the kelp gallery and the coral lab.
# The player starts in the quarantine room (south-west) and must reach the coral lab in the north-
# east. The quarantine room has a door east into the entrance hall and one north into the staff
# passage up the west side. In the entrance hall a night guard walks round the four cylinder tanks
# anticlockwise at full speed; the hall's east end has a two-wide door into the reef hall, where a
# camera turns full circle and back, and the reef hall a one-cell door north into the lab. The shark
# tunnel, two wide, runs east from the staff passage through the big tank to the reef hall, with
# five viewing bays two deep (three north, two south); a keeper walks it east and back west at half
# speed, and a camera at its east mouth looks back down it, turning a little either way. North of
# the big tank the kelp gallery runs from the staff passage to a two-wide door in the lab's west
# wall, with eight kelp columns against its walls; a diver walks it east and back west at full
# speed. Tests following a fast guard round a loop, hiding in bays from a guard and a camera that
# both look down a tunnel, using columns as cover from a fast guard and choosing among three routes.
# Target to the north-east. Meant to be fair: every enemy can be seen before it can see the player,
# though the kelp columns hide the full-speed diver until he is a few cells away.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  33 ######################################################
#  32 #...............##......##......##......##..#........#
#  31 #...............##......##......##......##..#.#......#
#  30 #.............................................#...G..#
#  29 #..g..........................................#......#
#  28 #...........................................#........#
#  27 #...........##......##......##......##......#........#
#  26 #...........##......##......##......##......#........#
#  25 #.......#####################################.####...#
#  24 #.......#####################################........#
#  23 #.......#####################################........#
#  22 #.......#####################################........#
#  21 #.......########################################.#####
#  20 #.......####################################.........#
#  19 #.......########..########..########..######.........#
#  18 #.......########..########..########..######.........#
#  17 #....................................................#
#  16 #..........g................................C..###...#
#  15 #.......#############..########..###########...###...#
#  14 #.......#############..########..###########...###...#
#  13 #.......####################################.........#
#  12 #.......####################################..C......#
#  11 #.......####################################.........#
#  10 #.......####################################.........#
#   9 #.......#######################################..#####
#   8 #.......#............................................#
#   7 ####.####............................................#
#   6 #.......#............................................#
#   5 #.......#............................................#
#   4 #.......#......##.......##.......##.......##.........#
#   3 #..S....#......##.......##.......##.......##.........#
#   2 #................................................###.#
#   1 #.......#...g........................................#
#   0 ######################################################
#     012345678901234567890123456789012345678901234567890123
version: 1
name: n06-aquarium
size: [54, 34]
horizon: 1000
start: {at: [3.5, 3.5], heading: north}
goal: {at: [50.5, 30.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 54, 1]
  - rect: [0, 1, 1, 33]
  - rect: [8, 1, 1, 1]
  - rect: [53, 1, 1, 33]
  - rect: [49, 2, 3, 1]
  - rect: [8, 3, 1, 13]
  - rect: [15, 3, 2, 2]
  - rect: [24, 3, 2, 2]
  - rect: [33, 3, 2, 2]
  - rect: [42, 3, 2, 2]
  - rect: [1, 7, 3, 1]
  - rect: [5, 7, 3, 1]
  - rect: [9, 9, 38, 1]
  - rect: [49, 9, 4, 1]
  - rect: [9, 10, 35, 4]
  - rect: [9, 14, 12, 2]
  - rect: [23, 14, 8, 2]
  - rect: [33, 14, 11, 2]
  - rect: [47, 14, 3, 3]
  - rect: [8, 18, 8, 8]
  - rect: [18, 18, 8, 8]
  - rect: [28, 18, 8, 8]
  - rect: [38, 18, 6, 8]
  - rect: [16, 20, 2, 6]
  - rect: [26, 20, 2, 6]
  - rect: [36, 20, 2, 8]
  - rect: [44, 21, 4, 1]
  - rect: [49, 21, 4, 1]
  - rect: [44, 22, 1, 7]
  - rect: [46, 25, 4, 1]
  - rect: [12, 26, 2, 2]
  - rect: [20, 26, 2, 2]
  - rect: [28, 26, 2, 2]
  - rect: [46, 29, 1, 3]
  - rect: [16, 31, 2, 3]
  - rect: [24, 31, 2, 3]
  - rect: [32, 31, 2, 3]
  - rect: [40, 31, 2, 3]
  - rect: [44, 31, 1, 3]
  - rect: [1, 33, 15, 1]
  - rect: [18, 33, 6, 1]
  - rect: [26, 33, 6, 1]
  - rect: [34, 33, 6, 1]
  - rect: [42, 33, 2, 1]
  - rect: [45, 33, 8, 1]
cameras:
  # at the tunnel's east mouth, looking down the tunnel, turning a little either way: 32 steps
  - at: [44.5, 16.5]
    range: 12
    fov: 30
    sweep: {from: 160, to: 200, period: 32}
  # over the reef hall, full circle and back: 48 steps
  - at: [46.5, 12.5]
    range: 6
    fov: 60
    sweep: {from: 0, to: 360, period: 48}
guards:
  # a night guard, round the cylinder tanks anticlockwise at full speed: 80 cells at 1.0, 80 steps
  - path: [[12.5, 1.5], [47.5, 1.5], [47.5, 6.5], [12.5, 6.5]]
    speed: 1.0
    mode: loop
    range: 5
    fov: 90
  # a keeper, the shark tunnel east and back west at half speed: 30 cells each way at 0.5, 120 steps
  - path: [[11.5, 16.5], [41.5, 16.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # a diver, the kelp gallery east and back west at full speed: 40 cells each way at 1.0, 80 steps
  - path: [[3.5, 29.5], [43.5, 29.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
