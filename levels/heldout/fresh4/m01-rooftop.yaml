# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# m01 -- a rooftop at night: a skylight lantern with a circling guard and a fenced hatch.
# The player climbs off the fire escape into a corner behind the water tank (south-west) and must
# reach the roof-access hatch inside the fenced plant compound in the north-east. The middle of
# the roof is the big frosted lantern over the atrium, inside a low kerb with one gap west and one
# east; a guard circles the lantern clockwise at half speed on the three-wide walk between them.
# Around the kerb the player can instead take the north parapet, paced end to end by a second
# guard at half speed, with vent stacks against the parapet to duck between, or the south parapet,
# with two small skylights under a sweeping camera. East of the kerb a third guard runs the east
# walk at full speed; the compound has a gap in its west fence (off the north parapet) and one in
# its south fence (under a camera on the east parapet). Tests following a circling guard at a
# distance, waiting between vents while a pacing guard passes and choosing among three ways east.
# Target to the north-east. Fair: every enemy can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  31 ####################################################
#  30 #........##......##......##......##....#...........#
#  29 #........##......##......##......##....#...........#
#  28 #........##......##......##......##....#.......###.#
#  27 #..............................................###.#
#  26 #...................................g..............#
#  25 #......................................#...........#
#  24 #............#######################...#...........#
#  23 #............#.....................#...#......G....#
#  22 #............#...................g.#...#..##.......#
#  21 #............#.....................#...#..##.......#
#  20 #......##....#...###############...#...#..##.......#
#  19 #......##....#...###############...#...#...........#
#  18 #............#...###############...#...#...........#
#  17 #................###############...#...#####..######
#  16 #................###############...................#
#  15 #............#...###############...................#
#  14 #............#...###############...#...............#
#  13 #...##.......#...###############...#...............#
#  12 #...##.......#...###############...#..............C#
#  11 #............#.....................#...............#
#  10 #............#.....................#...............#
#   9 #............#.....................#...............#
#   8 #............#######################...............#
#   7 #########...............C..................###.....#
#   6 #########..................................###.....#
#   5 #########..........................................#
#   4 #................###.........###...................#
#   3 #.......#........###.........###...................#
#   2 #.......#............................g.............#
#   1 #.S.....#..........................................#
#   0 ####################################################
#     0123456789012345678901234567890123456789012345678901
version: 1
name: m01-rooftop
size: [52, 32]
horizon: 1000
start: {at: [2.5, 1.5], heading: east}
goal: {at: [46.5, 23.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 52, 1]
  - rect: [0, 1, 1, 31]
  - rect: [8, 1, 1, 3]
  - rect: [51, 1, 1, 31]
  - rect: [17, 3, 3, 2]
  - rect: [29, 3, 3, 2]
  - rect: [1, 5, 8, 3]
  - rect: [43, 6, 3, 2]
  - rect: [13, 8, 23, 1]
  - rect: [13, 9, 1, 7]
  - rect: [35, 9, 1, 6]
  - rect: [4, 12, 2, 2]
  - rect: [17, 12, 15, 9]
  - rect: [35, 17, 1, 8]
  - rect: [39, 17, 1, 9]
  - rect: [40, 17, 4, 1]
  - rect: [46, 17, 6, 1]
  - rect: [13, 18, 1, 7]
  - rect: [7, 19, 2, 2]
  - rect: [42, 20, 2, 3]
  - rect: [14, 24, 22, 1]
  - rect: [47, 27, 3, 2]
  - rect: [9, 28, 2, 4]
  - rect: [17, 28, 2, 4]
  - rect: [25, 28, 2, 4]
  - rect: [33, 28, 2, 4]
  - rect: [39, 28, 1, 4]
  - rect: [1, 31, 51, 1]
cameras:
  # the south parapet skylights, sweeping the walk from the kerb: 60 steps
  - at: [24.5, 7.5]
    range: 8
    fov: 50
    sweep: {from: 200, to: 340, period: 60}
  # the east parapet, sweeping the ground before the compound: 40 steps
  - at: [50.5, 12.5]
    range: 8
    fov: 50
    sweep: {from: 100, to: 200, period: 40}
guards:
  # round the lantern, clockwise from its north-east corner at half speed: 60 cells at 0.5, 120
  #   steps
  - path: [[33.5, 22.5], [33.5, 10.5], [15.5, 10.5], [15.5, 22.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # the north parapet, west and back east at half speed: 30 cells each way at 0.5, 120 steps
  - path: [[36.5, 26.5], [6.5, 26.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # the east walk between the kerb and the compound, north and back at full speed: 20 cells each
  #   way at 1.0, 40 steps
  - path: [[37.5, 2.5], [37.5, 22.5]]
    speed: 1.0
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
