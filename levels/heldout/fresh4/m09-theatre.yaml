# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# m09 -- a theatre after the show: seat rows, a follow-spot, an usher and the stage.
# The player starts in the cloakroom off the foyer (south-west) and must reach the stage door in
# the far corner of the east wing (north-east). A cleaner mops the foyer slowly back and forth.
# From the foyer three doors lead into the auditorium: one at the foot of each side aisle and a
# double door at the centre aisle. Seven rows of seats in two blocks fill the auditorium; the
# one-cell gaps between the rows are hidden from almost everywhere except along their length. An
# usher walks round the auditorium at half speed (up the west aisle, along the front, down the
# east aisle, along the back), the follow-spot in the lighting booth at the back sweeps a narrow
# beam across the seats, and a camera on the east side of the proscenium sweeps the east aisle and
# the front. The east wing is reached by the stage door at the top of the east aisle, or across
# the stage (where the stage manager paces at half speed) or the long way round: the west stage
# door, the west wing and the crossover passage behind the backdrop. Tests crawling between seat
# rows out of a looping guard's sight, timing a narrow sweeping beam and choosing between the
# short east door and the crossover detour. Target to the north-east. Fair: every enemy can be
# seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  35 ####################################################
#  34 #..................................................#
#  33 #......######################################......#
#  32 #......#....................................#......#
#  31 #......#....................................#...G..#
#  30 #..##...................................g..........#
#  29 #..##..#....................................#.##...#
#  28 #......#....................................#.##...#
#  27 #......#....................................#......#
#  26 ###.########............................########.###
#  25 #............................................C.....#
#  24 #..................................................#
#  23 #..................................................#
#  22 #..................................................#
#  21 #.....##################....##################.....#
#  20 #..................................................#
#  19 #.....##################....##################.....#
#  18 #..................................................#
#  17 #.....##################....##################.....#
#  16 #..................................................#
#  15 #.....##################....##################.....#
#  14 #..................................................#
#  13 #.....##################....##################.....#
#  12 #..................................................#
#  11 #.....##################....##################.....#
#  10 #..................................................#
#   9 #.....##################....##################.....#
#   8 #..................................................#
#   7 #...g..............................................#
#   6 #........................C.........................#
#   5 ###.#####################..#####################.###
#   4 #..................................................#
#   3 ######..g..........................................#
#   2 #..................................................#
#   1 #S...#......########..............########.........#
#   0 ####################################################
#     0123456789012345678901234567890123456789012345678901
version: 1
name: m09-theatre
size: [52, 36]
horizon: 1000
start: {at: [1.5, 1.5], heading: east}
goal: {at: [48.5, 31.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 52, 1]
  - rect: [0, 1, 1, 35]
  - rect: [5, 1, 1, 1]
  - rect: [12, 1, 8, 1]
  - rect: [34, 1, 8, 1]
  - rect: [51, 1, 1, 35]
  - rect: [1, 3, 5, 1]
  - rect: [1, 5, 2, 1]
  - rect: [4, 5, 21, 1]
  - rect: [27, 5, 21, 1]
  - rect: [49, 5, 3, 1]
  - rect: [6, 9, 18, 1]
  - rect: [28, 9, 18, 1]
  - rect: [6, 11, 18, 1]
  - rect: [28, 11, 18, 1]
  - rect: [6, 13, 18, 1]
  - rect: [28, 13, 18, 1]
  - rect: [6, 15, 18, 1]
  - rect: [28, 15, 18, 1]
  - rect: [6, 17, 18, 1]
  - rect: [28, 17, 18, 1]
  - rect: [6, 19, 18, 1]
  - rect: [28, 19, 18, 1]
  - rect: [6, 21, 18, 1]
  - rect: [28, 21, 18, 1]
  - rect: [1, 26, 2, 1]
  - rect: [4, 26, 8, 1]
  - rect: [40, 26, 8, 1]
  - rect: [49, 26, 3, 1]
  - rect: [7, 27, 1, 3]
  - rect: [44, 27, 1, 3]
  - rect: [46, 28, 2, 2]
  - rect: [3, 29, 2, 2]
  - rect: [7, 31, 1, 3]
  - rect: [44, 31, 1, 3]
  - rect: [8, 33, 37, 1]
  - rect: [1, 35, 51, 1]
cameras:
  # the follow-spot in the lighting booth, a narrow beam across the seats: 60 steps
  - at: [25.5, 6.5]
    range: 14
    fov: 30
    sweep: {from: 30, to: 150, period: 60}
  # the east side of the proscenium, sweeping the east aisle and the front: 80 steps
  - at: [45.5, 25.5]
    range: 9
    fov: 50
    sweep: {from: 190, to: 300, period: 80}
guards:
  # the usher, round the auditorium clockwise at half speed: 120 cells at 0.5, 240 steps
  - path: [[4.5, 7.5], [4.5, 24.5], [47.5, 24.5], [47.5, 7.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # a cleaner, the foyer east and back at quarter speed: 30 cells each way at 0.25, 240 steps
  - path: [[8.5, 3.5], [38.5, 3.5]]
    speed: 0.25
    mode: pingpong
    range: 4
    fov: 90
  # the stage manager, across the stage and back at half speed: 30 cells each way at 0.5, 120
  #   steps
  - path: [[40.5, 30.5], [10.5, 30.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
