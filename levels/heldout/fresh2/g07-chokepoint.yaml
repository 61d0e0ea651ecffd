# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# Fresh2 7 -- two yards joined by a one-cell passage, watched from both sides.
# A thick wall divides the map into a west yard (the start, south-west) and an east yard (the
# target's room, north-east); the only way through is a one-cell passage four cells long in the
# middle of the wall. Everything turns on that chokepoint: a guard walks back and forth through
# the passage itself, from the west yard to the east yard, so it can be entered only behind it and
# must be left before it turns; a camera on each side of the wall swings its cone across the
# passage's mouth; a guard circles a rectangle in the west yard that runs along the wall past the
# mouth, and another circles the east yard past the target's door. Two blocks flank each mouth as
# cover to wait behind. Tests combining cameras and guards at one chokepoint: wait behind the
# blocks, go through behind the passage guard while both cones look away, and hide on the far
# side. Target to the north-east. Fair: the passage guard and both cameras can be watched from the
# west blocks.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  29 ################################################
#  28 #.....................####..............#......#
#  27 #.....................####..............#......#
#  26 #.....................####..............#...G..#
#  25 #...........######....####..............#......#
#  24 #...........######....####..............#......#
#  23 #.....................####..............#......#
#  22 #....................C####..............###.####
#  21 #.....................####.....................#
#  20 #.....................####................g....#
#  19 #.....................####.....................#
#  18 #................##...####...##................#
#  17 #.......###......##...####...##.....##.........#
#  16 #.......###...........####..........##.........#
#  15 #.......###...........####..........##.........#
#  14 #.......###.....g...................##.........#
#  13 #.......###...........####..........##.........#
#  12 #.......###...........####..........##.........#
#  11 #................##...####...##.....##.........#
#  10 #................##...####...##................#
#   9 #.....................####.....................#
#   8 #.....................####.....................#
#   7 #.....................####......#####..........#
#   6 #....g................####C.....#####..........#
#   5 #.........######......####.....................#
#   4 #.........######......####.....................#
#   3 #.....................####.....................#
#   2 #.S...................####.....................#
#   1 #.....................####.....................#
#   0 ################################################
#     012345678901234567890123456789012345678901234567
version: 1
name: g07-chokepoint
size: [48, 30]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [44.5, 26.5], radius: 1}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 48, 1]
  - rect: [0, 1, 1, 29]
  - rect: [22, 1, 4, 13]
  - rect: [47, 1, 1, 29]
  - rect: [10, 4, 6, 2]
  - rect: [32, 6, 5, 2]
  - rect: [17, 10, 2, 2]
  - rect: [29, 10, 2, 2]
  - rect: [36, 11, 2, 7]
  - rect: [8, 12, 3, 6]
  - rect: [22, 15, 4, 15]
  - rect: [17, 17, 2, 2]
  - rect: [29, 17, 2, 2]
  - rect: [40, 22, 3, 1]
  - rect: [44, 22, 3, 1]
  - rect: [40, 23, 1, 7]
  - rect: [12, 24, 6, 2]
  - rect: [1, 29, 21, 1]
  - rect: [26, 29, 14, 1]
  - rect: [41, 29, 6, 1]
cameras:
  # west side, against the wall north of the mouth, swinging from south to south-east across the
  # approach to the mouth
  - at: [21.5, 22.5]
    range: 9
    fov: 40
    sweep: {from: 260, to: 330, period: 60}
  # east side, against the wall south of the mouth, swinging from north to north-west across the
  # exit
  - at: [26.5, 6.5]
    range: 9
    fov: 40
    sweep: {from: 80, to: 150, period: 40}
guards:
  # through the passage, from the west yard to the east yard and back: 15 cells, pingpong at 0.5,
  # 60 steps
  - path: [[16.5, 14.5], [31.5, 14.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
  # clockwise round the west yard, down along the dividing wall past the mouth: 60 cells, 120
  # steps
  - path: [[5.5, 6.5], [5.5, 21.5], [20.5, 21.5], [20.5, 6.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # clockwise round the east yard, past the target's door: 60 cells, 120 steps
  - path: [[42.5, 20.5], [42.5, 4.5], [28.5, 4.5], [28.5, 20.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
expect:
  solvable: true
