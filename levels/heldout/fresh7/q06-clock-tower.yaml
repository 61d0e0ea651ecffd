# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# q06 -- the gear room of a clock tower: six gear shafts in two rows, a stair head in the
# south-west corner (the start) and the bell loft in the north-east corner (the goal). The keeper
# walks round all six shafts anticlockwise at full speed and the oiler round the middle two clockwise
# at half speed, so the two meet and part in the aisles between the shafts. A camera behind the clock
# face sweeps the north aisle, and one in the bell loft sweeps its door. Tests a small pillared
# gallery with two guards circling in opposite directions (hide behind a shaft and move on a gap),
# and a watched goal room.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  19 ##############################
#  18 #.............C...........#..#
#  17 #.........................#G.#
#  16 #............................#
#  15 #...g.....................#..#
#  14 #.........................#.C#
#  13 #.......##....##....##....####
#  12 #.......##....##....##.......#
#  11 #............................#
#  10 #............................#
#   9 #............................#
#   8 #............................#
#   7 #.......##....##....##.......#
#   6 #.......##....##....##.......#
#   5 #............................#
#   4 #..........g.................#
#   3 ####.........................#
#   2 #..#.........................#
#   1 #S...........................#
#   0 ##############################
#     012345678901234567890123456789
version: 1
name: q06-clock-tower
size: [30, 20]
horizon: 1000
start: {at: [1.5, 1.5], heading: east}
goal: {at: [27.5, 17.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 30, 1]
  - rect: [0, 1, 1, 2]
  - rect: [29, 1, 1, 12]
  - rect: [3, 2, 1, 1]
  - rect: [0, 3, 4, 1]
  - rect: [0, 4, 1, 15]
  - rect: [8, 6, 2, 2]
  - rect: [14, 6, 2, 2]
  - rect: [20, 6, 2, 2]
  - rect: [8, 12, 2, 2]
  - rect: [14, 12, 2, 2]
  - rect: [20, 12, 2, 2]
  - rect: [26, 13, 4, 1]
  - rect: [26, 14, 1, 2]
  - rect: [29, 14, 1, 5]
  - rect: [26, 17, 1, 2]
  - rect: [0, 19, 30, 1]
cameras:
  # behind the clock face, looking down over the north aisle, west and back: 64 steps
  - at: [14.5, 18.5]
    range: 6
    fov: 60
    sweep: {from: 200, to: 340, period: 64}
  # the bell loft, from its south-east corner over the door: 32 steps
  - at: [28.5, 14.5]
    range: 4
    fov: 60
    sweep: {from: 90, to: 180, period: 32}
guards:
  # the keeper, round the gear shafts anticlockwise at full speed from the north-west: 64 cells, 64 steps
  - path: [[4.5, 15.5], [4.5, 3.5], [24.5, 3.5], [24.5, 15.5]]
    speed: 1.0
    mode: loop
    range: 5
    fov: 90
  # the oiler, round the middle shafts clockwise at half speed: 32 cells, 64 steps
  - path: [[11.5, 4.5], [11.5, 14.5], [17.5, 14.5], [17.5, 4.5]]
    speed: 0.5
    mode: loop
    range: 4
    fov: 90
expect:
  solvable: true
