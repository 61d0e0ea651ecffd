# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh2 5 -- an office warren: sixteen small rooms opening into each other, no hallway.
# Sixteen offices (7 x 5 each) in four rows of four, with no hallway: the rooms open into each
# other through one-cell doors, twenty in all, so every route is a chain of rooms. The player
# starts in the south-west office; the target is in the north-east one, whose only door opens from
# the office below it. Three guards walk between rooms at walking pace: one goes back and forth up
# and down the second column of offices through its three doors, so any route east has to cross
# its line; one walks back and forth along the top row through two doors; and one circles the four
# offices in the east half of the middle two rows, through four doors, one of which is the way in
# to the office below the target. Two cameras in room corners swing between the doors of their
# rooms. A door shows only a slice of the next room, so look through it, wait beside it out of the
# line of the doorway, and go through behind a guard that has just passed. Tests choosing doors
# and timing crossings between rooms. Target to the north-east. Fair: every guard can be watched
# through a door before stepping through it.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  24 #################################
#  23 #.......#.......#.......#.......#
#  22 #.......#...g...#.......#.....G.#
#  21 #......................g#.......#
#  20 #.......#.......#.......#.......#
#  19 #.......#.......#.......#.......#
#  18 ###.########.#######.########.###
#  17 #.......#.......#......C#.......#
#  16 #.......#.......#...............#
#  15 #.......#...............#.......#
#  14 #...............#.......#.......#
#  13 #.......#.......#.......#.......#
#  12 ############.######.#######.#####
#  11 #.......#.......#.......#.......#
#  10 #.......#.......#.......#.......#
#   9 #...............#..g............#
#   8 #.......#.......#.......#.......#
#   7 #.......#.......#.......#......C#
#   6 ####.#######.###############.####
#   5 #.......#.......#.......#.......#
#   4 #.......#.......#...............#
#   3 #...............#.......#.......#
#   2 #.S.....#...............#.......#
#   1 #.......#.......#.......#.......#
#   0 #################################
#     012345678901234567890123456789012
version: 1
name: g05-office-warren
size: [33, 25]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [30.5, 22.5], radius: 1}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 33, 1]
  - rect: [0, 1, 1, 24]
  - rect: [8, 1, 1, 2]
  - rect: [16, 1, 1, 1]
  - rect: [24, 1, 1, 3]
  - rect: [32, 1, 1, 24]
  - rect: [16, 3, 1, 12]
  - rect: [8, 4, 1, 5]
  - rect: [24, 5, 1, 4]
  - rect: [1, 6, 3, 1]
  - rect: [5, 6, 3, 1]
  - rect: [9, 6, 3, 1]
  - rect: [13, 6, 3, 1]
  - rect: [17, 6, 7, 1]
  - rect: [25, 6, 3, 1]
  - rect: [29, 6, 3, 1]
  - rect: [8, 10, 1, 4]
  - rect: [24, 10, 1, 6]
  - rect: [1, 12, 7, 1]
  - rect: [9, 12, 3, 1]
  - rect: [13, 12, 3, 1]
  - rect: [17, 12, 2, 1]
  - rect: [20, 12, 4, 1]
  - rect: [25, 12, 2, 1]
  - rect: [28, 12, 4, 1]
  - rect: [8, 15, 1, 6]
  - rect: [16, 16, 1, 5]
  - rect: [24, 17, 1, 8]
  - rect: [1, 18, 2, 1]
  - rect: [4, 18, 4, 1]
  - rect: [9, 18, 3, 1]
  - rect: [13, 18, 3, 1]
  - rect: [17, 18, 3, 1]
  - rect: [21, 18, 3, 1]
  - rect: [25, 18, 4, 1]
  - rect: [30, 18, 2, 1]
  - rect: [8, 22, 1, 3]
  - rect: [16, 22, 1, 3]
  - rect: [1, 24, 7, 1]
  - rect: [9, 24, 7, 1]
  - rect: [17, 24, 7, 1]
  - rect: [25, 24, 7, 1]
cameras:
  # the north-east corner of the third office of the third row, swinging from its west door (west)
  # to its south door (south)
  - at: [23.5, 17.5]
    range: 8
    fov: 40
    sweep: {from: 180, to: 270, period: 60}
  # the south-east corner of the east office of the second row, swinging from its north door
  # (north) to its west door (west)
  - at: [31.5, 7.5]
    range: 8
    fov: 40
    sweep: {from: 90, to: 180, period: 80}
guards:
  # down and up the second column of offices through its three doors, from the top: 20 cells,
  # pingpong at 0.5, 80 steps
  - path: [[12.5, 22.5], [12.5, 2.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
  # along the top row through its two doors, from the third office west: 20 cells, pingpong at
  # 0.5, 80 steps
  - path: [[23.5, 21.5], [3.5, 21.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
  # anticlockwise round the four middle-east offices through four doors: 30 cells, 60 steps
  - path: [[19.5, 9.5], [27.5, 9.5], [27.5, 16.5], [19.5, 16.5]]
    speed: 0.5
    mode: loop
    range: 4
    fov: 90
expect:
  solvable: true
