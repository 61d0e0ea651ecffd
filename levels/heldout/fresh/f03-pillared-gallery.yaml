# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh 3 -- a pillared gallery: fifteen square pillars, a guard circling the middle ones and
# three sweeping cameras.
# An open gallery (34 x 22 inside) with five columns of three 2 x 2 pillars. A guard circles the
# middle row's three centre pillars at walking pace; cameras in the north-west and south-east
# corners sweep a quarter turn each, and one on the middle of the north wall sweeps down. The
# player starts on the west wall and must reach the middle of the east wall; the pillars cast
# shadows that move with the cones, so the player moves from shadow to shadow. Tests reading
# moving occlusion in open space. Target to the east. Fair: everything is visible from the
# entrance.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  23 ####################################
#  22 #C.................C...............#
#  21 #..................................#
#  20 #..................................#
#  19 #..................................#
#  18 #..................................#
#  17 #...##....##....##....##....##.....#
#  16 #...##....##....##....##....##.....#
#  15 #..................................#
#  14 #..................................#
#  13 #..................................#
#  12 #S...............................G.#
#  11 #...##....##....##....##....##.....#
#  10 #...##....##....##....##....##.....#
#   9 #..................................#
#   8 #..................................#
#   7 #......g...........................#
#   6 #..................................#
#   5 #...##....##....##....##....##.....#
#   4 #...##....##....##....##....##.....#
#   3 #..................................#
#   2 #..................................#
#   1 #.................................C#
#   0 ####################################
#     012345678901234567890123456789012345
version: 1
name: f03-pillared-gallery
size: [36, 24]
horizon: 1000
start: {at: [1.5, 12.5], heading: east}
goal: {at: [33.5, 12.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 36, 1]
  - rect: [0, 1, 1, 23]
  - rect: [35, 1, 1, 23]
  - rect: [4, 4, 2, 2]
  - rect: [10, 4, 2, 2]
  - rect: [16, 4, 2, 2]
  - rect: [22, 4, 2, 2]
  - rect: [28, 4, 2, 2]
  - rect: [4, 10, 2, 2]
  - rect: [10, 10, 2, 2]
  - rect: [16, 10, 2, 2]
  - rect: [22, 10, 2, 2]
  - rect: [28, 10, 2, 2]
  - rect: [4, 16, 2, 2]
  - rect: [10, 16, 2, 2]
  - rect: [16, 16, 2, 2]
  - rect: [22, 16, 2, 2]
  - rect: [28, 16, 2, 2]
  - rect: [1, 23, 34, 1]
cameras:
  # north-west corner, sweeping from east to south
  - at: [1.5, 22.5]
    range: 14
    fov: 30
    sweep: {from: 0, to: -90, period: 120}
  # south-east corner, sweeping from north to west
  - at: [34.5, 1.5]
    range: 14
    fov: 30
    sweep: {from: 90, to: 180, period: 60}
  # the middle of the north wall, sweeping down
  - at: [19.5, 22.5]
    range: 10
    fov: 40
    sweep: {from: 210, to: 330, period: 40}
guards:
  # round the middle row's centre pillars, anticlockwise: 50 cells, 100 steps
  - path: [[7.5, 7.5], [26.5, 7.5], [26.5, 13.5], [7.5, 13.5]]
    speed: 0.5
    range: 4
    fov: 90
expect:
  solvable: true
