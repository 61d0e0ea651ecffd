# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# t11-tv-studio -- a TV studio: a swept corridor, two studios with sets, dollies and a floor manager, the gallery.
# The player starts in the green room (south-west) and must reach the control gallery (north-east of
# studio B). A camera at the east end sweeps the corridor; doors lead north into studio A and studio B.
# In studio A a camera dolly circles the sets at half speed under a sweeping ceiling camera; two doors
# link it to studio B, where the floor manager paces the front of the bleachers at full speed and a
# camera in the south-west corner of the gallery zone watches the gallery door. Tests a swept corridor,
# timing several sweeping cameras over doorways and a short fast pacing guard.
# Enemies repeat with a common period of 240 steps.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  25 ##########################################
#  24 ########.................#.......#.......#
#  23 ########........C........#C......#....G..#
#  22 ########.................#...............#
#  21 ########.................#.......#.......#
#  20 ########.........................#########
#  19 ########.................#...............#
#  18 ########...#####.........#...............#
#  17 ########.........#.......#...............#
#  16 ########.........#.......#.##########....#
#  15 ########.........#.......#...............#
#  14 ########.........#.......#...............#
#  13 ########.........#.......#...............#
#  12 ########.........#.......#.#####..######.#
#  11 ########.................#...............#
#  10 ########.................................#
#   9 ########...#####.........#...............#
#   8 ########.................#.g.............#
#   7 ########.................#...............#
#   6 ########.g...............#...............#
#   5 #......#.................#...............#
#   4 #.S....#####.####################.########
#   3 #......#.................................#
#   2 #.......................................C#
#   1 #......#.................................#
#   0 ##########################################
#     012345678901234567890123456789012345678901
version: 1
name: t11-tv-studio
size: [42, 26]
horizon: 1000
start: {at: [2.5, 4.5], heading: east}
goal: {at: [38.5, 23.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 42, 1]
  - rect: [0, 1, 1, 5]
  - rect: [7, 1, 1, 1]
  - rect: [41, 1, 1, 3]
  - rect: [7, 3, 1, 1]
  - rect: [7, 4, 5, 1]
  - rect: [13, 4, 20, 1]
  - rect: [34, 4, 8, 1]
  - rect: [7, 5, 1, 1]
  - rect: [25, 5, 1, 5]
  - rect: [41, 5, 1, 15]
  - rect: [0, 6, 8, 19]
  - rect: [11, 9, 5, 1]
  - rect: [25, 11, 1, 9]
  - rect: [17, 12, 1, 6]
  - rect: [27, 12, 5, 1]
  - rect: [34, 12, 6, 1]
  - rect: [27, 16, 10, 1]
  - rect: [11, 18, 5, 1]
  - rect: [33, 20, 9, 1]
  - rect: [25, 21, 1, 4]
  - rect: [33, 21, 1, 1]
  - rect: [41, 21, 1, 4]
  - rect: [33, 23, 1, 2]
  - rect: [0, 25, 42, 1]
cameras:
  # corridor camera at the east end, sweeping the corridor: 60 steps
  - at: [40.5, 2.5]
    range: 10
    fov: 50
    sweep: {from: 150, to: 210, period: 60}
  # studio A ceiling camera, sweeping south-west to south-east: 80 steps
  - at: [16.5, 23.5]
    range: 9
    fov: 70
    sweep: {from: 225, to: 315, period: 80}
  # studio B camera by the gallery, sweeping south to east over the gallery door: 48 steps
  - at: [26.5, 23.5]
    range: 8
    fov: 60
    sweep: {from: 270, to: 360, period: 48}
guards:
  # a camera dolly, round studio A at half speed (120 steps)
  - path: [[9.5, 6.5], [23.5, 6.5], [23.5, 22.5], [9.5, 22.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # the floor manager, pacing in front of the bleachers at full speed (24 steps)
  - path: [[27.5, 8.5], [39.5, 8.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
