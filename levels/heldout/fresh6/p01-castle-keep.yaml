# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# p01 -- a castle keep at night: gatehouse, bailey, and the keep's pillared great hall.
# The player starts in the gatehouse (south-west) and must reach the strongbox in the south-east
# corner of the great hall inside the keep. The keep has one door, in the middle of its north wall.
# A man-at-arms walks the bailey round the keep anticlockwise (east along the south side, north up the
# east side, west along the north side, south down the west side) at full speed, so he comes up from
# behind anyone walking the ring the same way; the deep nooks in the north parapet and the stables
# are the hiding places. A camera over the gate sweeps the bailey north-east of the gatehouse. Inside
# the keep a camera in the north-east corner sweeps the hall, and the steward walks round the four
# pillars at full speed, past the strongbox corner. Tests hiding from a full-speed guard arriving from
# behind, waiting in a nook for the ring to clear, and timing a pillared hall with a circling guard.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  27 ########################################
#  26 #####.########.#####.#####.#########.###
#  25 #####.########.#####.#####.#########.###
#  24 #......................................#
#  23 #......................................#
#  22 #......................................#
#  21 #......................................#
#  20 #......................................#
#  19 #.#####......########.########....####.#
#  18 #.#####......#..............C#....####.#
#  17 #.#####......#...............#....####.#
#  16 #.#####......#...##.....##...#....####.#
#  15 #.#####......#...##.....##...#....####.#
#  14 #............#...............#....####.#
#  13 #............#...##.....##...#....####.#
#  12 #............#...##.....##...#....####.#
#  11 #............#..g............#....####.#
#  10 #....##......#..............G#.........#
#   9 #....##......#################.........#
#   8 #......................................#
#   7 #......................................#
#   6 #.........g............................#
#   5 #........C.............................#
#   4 ####.####.........................####.#
#   3 #.......#.........................####.#
#   2 #.S.....#.........................####.#
#   1 #.......#..............................#
#   0 ########################################
#     0123456789012345678901234567890123456789
version: 1
name: p01-castle-keep
size: [40, 28]
horizon: 1000
start: {at: [2.5, 2.5], heading: north}
goal: {at: [28.5, 10.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 40, 1]
  - rect: [0, 1, 1, 27]
  - rect: [8, 1, 1, 4]
  - rect: [39, 1, 1, 27]
  - rect: [34, 2, 4, 3]
  - rect: [1, 4, 3, 1]
  - rect: [5, 4, 3, 1]
  - rect: [5, 9, 2, 2]
  - rect: [13, 9, 17, 1]
  - rect: [13, 10, 1, 10]
  - rect: [29, 10, 1, 10]
  - rect: [34, 11, 4, 9]
  - rect: [17, 12, 2, 2]
  - rect: [24, 12, 2, 2]
  - rect: [2, 15, 5, 5]
  - rect: [17, 15, 2, 2]
  - rect: [24, 15, 2, 2]
  - rect: [14, 19, 7, 1]
  - rect: [22, 19, 7, 1]
  - rect: [1, 25, 4, 3]
  - rect: [6, 25, 8, 3]
  - rect: [15, 25, 5, 3]
  - rect: [21, 25, 5, 3]
  - rect: [27, 25, 9, 3]
  - rect: [37, 25, 2, 3]
  - rect: [5, 27, 1, 1]
  - rect: [14, 27, 1, 1]
  - rect: [20, 27, 1, 1]
  - rect: [26, 27, 1, 1]
  - rect: [36, 27, 1, 1]
cameras:
  # over the gate, sweeping the bailey north-east and back: 80 steps
  - at: [9.5, 5.5]
    range: 7
    fov: 50
    sweep: {from: 0, to: 90, period: 80}
  # the great hall, from its north-east corner, west to south and back: 80 steps
  - at: [28.5, 18.5]
    range: 10
    fov: 70
    sweep: {from: 180, to: 270, period: 80}
guards:
  # the man-at-arms, round the bailey at full speed: 80 cells at 1, 80 steps
  - path: [[10.5, 6.5], [32.5, 6.5], [32.5, 24.5], [10.5, 24.5]]
    speed: 1
    mode: loop
    range: 5
    fov: 90
  # the steward, round the four pillars at full speed: 32 cells at 1, 32 steps
  - path: [[16.5, 11.5], [26.5, 11.5], [26.5, 17.5], [16.5, 17.5]]
    speed: 1
    mode: loop
    range: 5
    fov: 90
expect:
  solvable: true
