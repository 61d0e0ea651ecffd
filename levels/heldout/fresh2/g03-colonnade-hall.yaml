# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh2 3 -- a colonnaded hall: a guard lapping the pillars and a turning camera among them.
# A hall 34 x 24 with fifteen square pillars (2 x 2) in three rows of five. The player enters by a
# door low in the west wall from a vestibule (south-west); the target is in an apse behind a door
# high in the east wall (north-east). A guard walks a rectangle anticlockwise at walking pace
# round the whole colonnade, in the aisle between the pillars and the hall's walls: it starts in
# the north-east corner, walks west along the north aisle, down past the vestibule door, east
# along the south aisle and up past the apse door. A camera among the pillars, in the middle of
# the hall, turns full circle and back; the pillars cast its shadows. The player crosses the
# guard's loop twice (leaving the door and reaching the apse) and the camera's reach in between:
# go from the lee of one pillar to the next while the cone turns past, and cross the aisles while
# the guard is on the far side of the hall. Tests moving from shadow to shadow in a pillared hall.
# Target to the north-east. Fair: the guard and the camera can be watched from the vestibule door.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  25 ############################################
#  24 #####..................................#####
#  23 #####..................................#...#
#  22 #####................................g.#...#
#  21 #####..................................#.G.#
#  20 #####......................................#
#  19 #####.....##....##....##....##....##.......#
#  18 #####.....##....##....##....##....##...#...#
#  17 #####..................................#####
#  16 #####..................................#####
#  15 #####..............C...................#####
#  14 #####..................................#####
#  13 #####.....##....##....##....##....##...#####
#  12 #####.....##....##....##....##....##...#####
#  11 #####..................................#####
#  10 #####..................................#####
#   9 #####..................................#####
#   8 #####..................................#####
#   7 #####.....##....##....##....##....##...#####
#   6 #...#.....##....##....##....##....##...#####
#   5 #...#..................................#####
#   4 #.S....................................#####
#   3 #......................................#####
#   2 #...#..................................#####
#   1 #####..................................#####
#   0 ############################################
#     01234567890123456789012345678901234567890123
version: 1
name: g03-colonnade-hall
size: [44, 26]
horizon: 1000
start: {at: [2.5, 4.5], heading: east}
goal: {at: [41.5, 21.5], radius: 1}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 44, 1]
  - rect: [0, 1, 5, 1]
  - rect: [39, 1, 5, 17]
  - rect: [0, 2, 1, 24]
  - rect: [4, 2, 1, 1]
  - rect: [4, 5, 1, 21]
  - rect: [10, 6, 2, 2]
  - rect: [16, 6, 2, 2]
  - rect: [22, 6, 2, 2]
  - rect: [28, 6, 2, 2]
  - rect: [34, 6, 2, 2]
  - rect: [1, 7, 3, 19]
  - rect: [10, 12, 2, 2]
  - rect: [16, 12, 2, 2]
  - rect: [22, 12, 2, 2]
  - rect: [28, 12, 2, 2]
  - rect: [34, 12, 2, 2]
  - rect: [10, 18, 2, 2]
  - rect: [16, 18, 2, 2]
  - rect: [22, 18, 2, 2]
  - rect: [28, 18, 2, 2]
  - rect: [34, 18, 2, 2]
  - rect: [39, 18, 1, 1]
  - rect: [43, 18, 1, 8]
  - rect: [39, 21, 1, 5]
  - rect: [40, 24, 3, 2]
  - rect: [5, 25, 34, 1]
cameras:
  # in the middle of the hall, between the pillars, turning full circle and back; the pillars cast
  # its shadows
  - at: [19.5, 15.5]
    range: 14
    fov: 40
    sweep: {from: 0, to: 360, period: 98}
guards:
  # anticlockwise round the whole colonnade, from the north-east corner: 98 cells, 196 steps
  - path: [[37.5, 22.5], [7.5, 22.5], [7.5, 3.5], [37.5, 3.5]]
    speed: 0.5
    mode: loop
    range: 6
    fov: 90
expect:
  solvable: true
