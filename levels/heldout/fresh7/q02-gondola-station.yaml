# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# q02 -- the valley station of a ski-resort gondola after closing. The player starts in the
# ticket hall (west) and must reach the control cabin (north-east). The hall's only door is a
# turnstile in the south of its east wall. In the station the attendant walks round the bullwheel
# housing at full speed, the liftie paces the east platform at half speed, a camera over the boarding
# gate sweeps the north platform, and a camera inside the control cabin sweeps over the desk and the
# cabin's one door. Tests keeping clear of a full-speed guard lapping a small hall (wait inside his
# loop or follow him), a fast pacing guard, and entering a small watched goal room on a gap.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  21 ##################################
#  20 #......#..............C...#.....C#
#  19 #......#.##.............###......#
#  18 #.S....#.##.............###.G.#..#
#  17 #......#..................#...#..#
#  16 #......#..................#......#
#  15 #......#..................#......#
#  14 #......#..................###.####
#  13 #.###..#.....########............#
#  12 #......#.....########............#
#  11 #......#.....########............#
#  10 #......#.....########.......##...#
#   9 #......#.....########.......##...#
#   8 #.###..#.....########............#
#   7 #......#.........................#
#   6 #......#...g.....................#
#   5 #......#....................##...#
#   4 #......#....................##...#
#   3 #........##......................#
#   2 #......#.##..............g.......#
#   1 #......#.........................#
#   0 ##################################
#     0123456789012345678901234567890123
version: 1
name: q02-gondola-station
size: [34, 22]
horizon: 1000
start: {at: [2.5, 18.5], heading: south}
goal: {at: [28.5, 18.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 34, 1]
  - rect: [0, 1, 1, 20]
  - rect: [7, 1, 1, 2]
  - rect: [33, 1, 1, 13]
  - rect: [9, 2, 2, 2]
  - rect: [7, 4, 1, 17]
  - rect: [28, 4, 2, 2]
  - rect: [2, 8, 3, 1]
  - rect: [13, 8, 8, 6]
  - rect: [28, 9, 2, 2]
  - rect: [2, 13, 3, 1]
  - rect: [26, 14, 3, 1]
  - rect: [30, 14, 4, 1]
  - rect: [26, 15, 1, 3]
  - rect: [33, 15, 1, 6]
  - rect: [30, 17, 1, 2]
  - rect: [9, 18, 2, 2]
  - rect: [24, 18, 3, 2]
  - rect: [26, 20, 1, 1]
  - rect: [0, 21, 34, 1]
cameras:
  # the control cabin, from its north-east corner over the desk and the door: 80 steps
  - at: [32.5, 20.5]
    range: 7
    fov: 45
    sweep: {from: 180, to: 270, period: 80}
  # the boarding gate, over the north platform, west and back: 40 steps
  - at: [22.5, 20.5]
    range: 6
    fov: 60
    sweep: {from: 200, to: 340, period: 40}
guards:
  # the attendant, round the bullwheel anticlockwise at full speed: 40 cells, 40 steps
  - path: [[11.5, 6.5], [22.5, 6.5], [22.5, 15.5], [11.5, 15.5]]
    speed: 1.0
    mode: loop
    range: 5
    fov: 90
  # the liftie, up and down the east platform at half speed: 10 cells each way, 40 steps
  - path: [[25.5, 2.5], [25.5, 12.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
