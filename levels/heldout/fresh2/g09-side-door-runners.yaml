# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh2 9 -- held up behind a slow walker while full-speed runners come out of doors behind.
# A straight corridor two cells wide leads east from the start (west end) to the target's room. A
# guard walks it east at walking pace from just in front of the start, its back to the player, and
# cannot be passed (its cone fills both lanes); near the far end it turns and walks back west, to
# be let by from a niche. Three more guards run at full speed, as fast as the player, each round
# its own short loop: out of a side door into the corridor, east along it for 15 cells (the
# player's own way), and back into a duct by a second door. So the player, held to walking pace
# behind the walker, is caught up from behind again and again by runners coming out of doors
# behind them. Seven niches one cell deep in the corridor walls are the cover: step into one as a
# runner comes out behind, let it go by, and catch up with the walker again; hide again when it
# turns back. Tests watching behind you while held up in front, against patrols as fast as you.
# Target to the east. Deliberately unfair to a first-time player: the runners appear from side
# doors behind the player without warning.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  23 ##################################################
#  22 ##################################################
#  21 ##################################################
#  20 ##################################################
#  19 ##################################################
#  18 ##################################################
#  17 ##################################################
#  16 ######g...............#######........g.......#####
#  15 ######.##############.#######.##############.#####
#  14 ######.##############.#######.##############.....#
#  13 ######.##############.#######.##############.....#
#  12 ##.###.######.#######.##.####.#######.######.....#
#  11 #..............................................G.#
#  10 #.S.g............................................#
#   9 ##########.######.########.#####.#######.####....#
#   8 #################.##############.############....#
#   7 #################.##############.############....#
#   6 #################.##############.#################
#   5 #################........g.......#################
#   4 ##################################################
#   3 ##################################################
#   2 ##################################################
#   1 ##################################################
#   0 ##################################################
#     01234567890123456789012345678901234567890123456789
version: 1
name: g09-side-door-runners
size: [50, 24]
horizon: 1000
start: {at: [2.5, 10.5], heading: east}
goal: {at: [47.5, 11.5], radius: 1}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 50, 5]
  - rect: [0, 5, 17, 4]
  - rect: [33, 5, 17, 2]
  - rect: [18, 6, 14, 3]
  - rect: [33, 7, 12, 2]
  - rect: [49, 7, 1, 17]
  - rect: [0, 9, 10, 1]
  - rect: [11, 9, 6, 1]
  - rect: [18, 9, 8, 1]
  - rect: [27, 9, 5, 1]
  - rect: [33, 9, 7, 1]
  - rect: [41, 9, 4, 1]
  - rect: [0, 10, 1, 14]
  - rect: [1, 12, 1, 12]
  - rect: [3, 12, 3, 12]
  - rect: [7, 12, 6, 4]
  - rect: [14, 12, 7, 4]
  - rect: [22, 12, 2, 12]
  - rect: [25, 12, 4, 12]
  - rect: [30, 12, 7, 4]
  - rect: [38, 12, 6, 4]
  - rect: [2, 13, 1, 11]
  - rect: [13, 13, 1, 3]
  - rect: [24, 13, 1, 11]
  - rect: [37, 13, 1, 3]
  - rect: [45, 15, 4, 9]
  - rect: [6, 17, 16, 7]
  - rect: [29, 17, 16, 7]
guards:
  # the walker: east along the south lane from in front of the start and back: 36 cells, pingpong
  # at 0.5, 144 steps
  - path: [[4.5, 10.5], [40.5, 10.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
  # runner 1, starting in its duct above its first door: down, east along the north lane, up, and
  # back west: 40 cells, 40 steps
  - path: [[6.5, 16.5], [6.5, 11.5], [21.5, 11.5], [21.5, 16.5]]
    speed: 1
    mode: loop
    range: 4
    fov: 90
  # runner 2, starting in its duct (south): up, east along the south lane, down, and back west: 40
  # cells, 40 steps
  - path: [[25.5, 5.5], [17.5, 5.5], [17.5, 10.5], [32.5, 10.5], [32.5, 5.5]]
    speed: 1
    mode: loop
    range: 4
    fov: 90
  # runner 3, starting in its duct (north): down, east along the north lane past the target's
  # door, up, and back: 40 cells, 40 steps
  - path: [[37.5, 16.5], [29.5, 16.5], [29.5, 11.5], [44.5, 11.5], [44.5, 16.5]]
    speed: 1
    mode: loop
    range: 4
    fov: 90
expect:
  solvable: true
