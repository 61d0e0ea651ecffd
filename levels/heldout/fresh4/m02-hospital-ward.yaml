# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# m02 -- a hospital ward at night: curtained bays along an aisle, a nurse and a service corridor.
# The player steps out of the lift lobby (west) and must reach the drug store at the far east end
# of the ward. The ward is one aisle, four wide, with six curtained bays along its south side and
# five along its north side (each bay has a bed at the back and its curtain half drawn across the
# front, so the cells behind the curtain are hidden from the aisle); the nurses' station takes the
# place of the third north bay, with a camera over its desk sweeping the aisle both ways. A night
# nurse walks the aisle back and forth at half speed. The store has two doors: one at the east end
# of the aisle and one off the service corridor that runs behind the south bays from the lobby,
# where an orderly pushes a cart back and forth at half speed past three linen trolleys. Tests
# ducking behind bay curtains while a guard passes, timing a swept aisle and weighing the long
# service-corridor detour. Target to the east. Fair: every enemy can be seen before it can see the
# player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  23 ##################################################
#  22 #......#..##.#..##.#.....#..##.#..##.#..##.#.....#
#  21 #......#..##.#..##.#.....#..##.#..##.#..##.#.....#
#  20 #.S....#..##.#..##.#.###.#..##.#..##.#..##.#.....#
#  19 #......#.....#.....#.###.#.....#.....#.....#.....#
#  18 #......#.....#.....#.....#.....#.....#.....#..G..#
#  17 #......#.....#.....#..C..#.....#.....#.....#.....#
#  16 #......#..####..####.....#..####..####..####.....#
#  15 #..........................................#.....#
#  14 ###..............................................#
#  13 ###.......g..................................###.#
#  12 ###........................................#.....#
#  11 #......####..####..####..####..####..####..#.....#
#  10 #......#.....#.....#.....#.....#.....#.....#.....#
#   9 ###....#.....#.....#.....#.....#.....#.....#.###.#
#   8 ###....#.....#.....#.....#.....#.....#.....#.....#
#   7 ###....#.##..#.##..#.##..#.##..#.##..#.##..#.....#
#   6 #......#.##..#.##..#.##..#.##..#.##..#.##..#.....#
#   5 #......#.##..#.##..#.##..#.##..#.##..#.##..#.....#
#   4 ###.##########################################.###
#   3 #................................................#
#   2 #............................................g...#
#   1 #................#...........#.........#.........#
#   0 ##################################################
#     01234567890123456789012345678901234567890123456789
version: 1
name: m02-hospital-ward
size: [50, 24]
horizon: 1000
start: {at: [2.5, 20.5], heading: east}
goal: {at: [46.5, 18.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 50, 1]
  - rect: [0, 1, 1, 23]
  - rect: [17, 1, 1, 1]
  - rect: [29, 1, 1, 1]
  - rect: [39, 1, 1, 1]
  - rect: [49, 1, 1, 23]
  - rect: [1, 4, 2, 1]
  - rect: [4, 4, 42, 1]
  - rect: [47, 4, 3, 1]
  - rect: [7, 5, 1, 7]
  - rect: [9, 5, 2, 3]
  - rect: [13, 5, 1, 7]
  - rect: [15, 5, 2, 3]
  - rect: [19, 5, 1, 7]
  - rect: [21, 5, 2, 3]
  - rect: [25, 5, 1, 7]
  - rect: [27, 5, 2, 3]
  - rect: [31, 5, 1, 7]
  - rect: [33, 5, 2, 3]
  - rect: [37, 5, 1, 7]
  - rect: [39, 5, 2, 3]
  - rect: [43, 5, 1, 8]
  - rect: [1, 7, 2, 3]
  - rect: [45, 9, 3, 1]
  - rect: [8, 11, 3, 1]
  - rect: [14, 11, 3, 1]
  - rect: [20, 11, 3, 1]
  - rect: [26, 11, 3, 1]
  - rect: [32, 11, 3, 1]
  - rect: [38, 11, 3, 1]
  - rect: [1, 12, 2, 3]
  - rect: [45, 13, 3, 1]
  - rect: [43, 15, 1, 9]
  - rect: [7, 16, 1, 8]
  - rect: [10, 16, 4, 1]
  - rect: [16, 16, 4, 1]
  - rect: [25, 16, 1, 8]
  - rect: [28, 16, 4, 1]
  - rect: [34, 16, 4, 1]
  - rect: [40, 16, 4, 1]
  - rect: [13, 17, 1, 7]
  - rect: [19, 17, 1, 7]
  - rect: [31, 17, 1, 7]
  - rect: [37, 17, 1, 7]
  - rect: [21, 19, 3, 2]
  - rect: [10, 20, 2, 4]
  - rect: [16, 20, 2, 4]
  - rect: [28, 20, 2, 4]
  - rect: [34, 20, 2, 4]
  - rect: [40, 20, 2, 4]
  - rect: [1, 23, 49, 1]
cameras:
  # over the nurses' station desk, sweeping the aisle from west to east: 80 steps
  - at: [22.5, 17.5]
    range: 9
    fov: 50
    sweep: {from: 190, to: 350, period: 80}
guards:
  # the night nurse, the aisle east and back west at half speed: 30 cells each way at 0.5, 120
  #   steps
  - path: [[10.5, 13.5], [40.5, 13.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # the orderly, the service corridor west and back east at half speed: 40 cells each way at 0.5,
  #   160 steps
  - path: [[45.5, 2.5], [5.5, 2.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
