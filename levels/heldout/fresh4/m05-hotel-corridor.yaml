# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# m05 -- a hotel floor: twelve rooms off one corridor, a guard checking rooms and a waiter.
# The player starts in the linen room at the west end of a hotel corridor (three wide) and must
# reach the fire stairs in the north-east corner, whose one-cell door is at the corridor's east
# end. Six rooms line each side of the corridor, each with a one-cell door, a bed and a bathroom;
# some neighbouring rooms have connecting doors (south 1-2-3, south 4-5-6, north 2-3, north 4-5),
# so part of the way can be made through the rooms. The night security guard walks the corridor
# east at half speed, stepping into north room 3 and south room 5 to look round, and walks back
# west; a room-service waiter runs the corridor back and forth at full speed; a camera over the
# stairs door sweeps the corridor's east end. Tests hiding inside a room beside its door while
# guards pass, using connecting doors as a detour and timing the last stretch to the stairs.
# Target to the north-east. Fair: every enemy can be seen before it can see the player, though a
# guard stepping into the room the player waits in comes in through its door.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  23 ########################################################
#  22 #....#......#......#......#......#......#......##......#
#  21 #....#...####...####...####...####...####...#####......#
#  20 #....#...####...####...####...####...####...#####...G..#
#  19 #....#......#......#......#......#......#......##......#
#  18 #....#......#.............#.............#......##......#
#  17 #....###....###....###....###....###....###....##.####.#
#  16 #....###....###....###....###....###....###....##.####.#
#  15 #....#......#......#......#......#......#......##......#
#  14 #....#......#......#......#......#......#......##......#
#  13 ##########.######.######.######.######.######.#####.####
#  12 #.................................................C....#
#  11 #.....g................................................#
#  10 #.............................................g........#
#   9 ###.###.######.######.######.######.######.##########.##
#   8 #....#......#......#......#......#......#......#.......#
#   7 ###..#......#......#......#......#......#......#.......#
#   6 #....#....###....###....###....###....###....###.......#
#   5 #....#....###....###....###....###....###....###.......#
#   4 ###..#....................#....................#.......#
#   3 #....#......#......#......#......#......#......#.......#
#   2 #....####...####...####...####...####...####...#.......#
#   1 #S...####...####...####...####...####...####...#.......#
#   0 ########################################################
#     01234567890123456789012345678901234567890123456789012345
version: 1
name: m05-hotel-corridor
size: [56, 24]
horizon: 1000
start: {at: [1.5, 1.5], heading: north}
goal: {at: [52.5, 20.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 56, 1]
  - rect: [0, 1, 1, 23]
  - rect: [5, 1, 1, 9]
  - rect: [6, 1, 3, 2]
  - rect: [12, 1, 4, 2]
  - rect: [19, 1, 4, 2]
  - rect: [26, 1, 1, 9]
  - rect: [27, 1, 3, 2]
  - rect: [33, 1, 4, 2]
  - rect: [40, 1, 4, 2]
  - rect: [47, 1, 1, 9]
  - rect: [55, 1, 1, 23]
  - rect: [12, 3, 1, 1]
  - rect: [19, 3, 1, 1]
  - rect: [33, 3, 1, 1]
  - rect: [40, 3, 1, 1]
  - rect: [1, 4, 2, 1]
  - rect: [10, 5, 3, 2]
  - rect: [17, 5, 3, 2]
  - rect: [24, 5, 3, 2]
  - rect: [31, 5, 3, 2]
  - rect: [38, 5, 3, 2]
  - rect: [45, 5, 3, 2]
  - rect: [1, 7, 2, 1]
  - rect: [12, 7, 1, 3]
  - rect: [19, 7, 1, 3]
  - rect: [33, 7, 1, 3]
  - rect: [40, 7, 1, 3]
  - rect: [1, 9, 2, 1]
  - rect: [4, 9, 3, 1]
  - rect: [8, 9, 6, 1]
  - rect: [15, 9, 6, 1]
  - rect: [22, 9, 6, 1]
  - rect: [29, 9, 6, 1]
  - rect: [36, 9, 6, 1]
  - rect: [43, 9, 10, 1]
  - rect: [54, 9, 2, 1]
  - rect: [1, 13, 9, 1]
  - rect: [11, 13, 6, 1]
  - rect: [18, 13, 6, 1]
  - rect: [25, 13, 6, 1]
  - rect: [32, 13, 6, 1]
  - rect: [39, 13, 6, 1]
  - rect: [46, 13, 5, 1]
  - rect: [52, 13, 4, 1]
  - rect: [5, 14, 1, 10]
  - rect: [12, 14, 1, 10]
  - rect: [19, 14, 1, 4]
  - rect: [26, 14, 1, 10]
  - rect: [33, 14, 1, 4]
  - rect: [40, 14, 1, 10]
  - rect: [47, 14, 2, 10]
  - rect: [6, 16, 2, 2]
  - rect: [13, 16, 2, 2]
  - rect: [20, 16, 2, 2]
  - rect: [27, 16, 2, 2]
  - rect: [34, 16, 2, 2]
  - rect: [41, 16, 2, 2]
  - rect: [50, 16, 4, 2]
  - rect: [19, 19, 1, 5]
  - rect: [33, 19, 1, 5]
  - rect: [9, 20, 4, 2]
  - rect: [16, 20, 4, 2]
  - rect: [23, 20, 4, 2]
  - rect: [30, 20, 4, 2]
  - rect: [37, 20, 4, 2]
  - rect: [44, 20, 5, 2]
  - rect: [1, 23, 55, 1]
cameras:
  # over the stairs door, sweeping the east end of the corridor: 50 steps
  - at: [50.5, 12.5]
    range: 9
    fov: 50
    sweep: {from: 150, to: 230, period: 50}
guards:
  # security, east with a look into north room 3 and south room 5, then back west, at half speed:
  #   100 cells at 0.5, 200 steps
  - path: [[6.5, 11.5], [24.5, 11.5], [24.5, 16.5], [24.5, 11.5], [35.5, 11.5], [35.5, 6.5],
      [35.5, 11.5], [46.5, 11.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # the waiter, the corridor east and back at full speed: 40 cells each way at 1.0, 80 steps
  - path: [[46.5, 10.5], [6.5, 10.5]]
    speed: 1.0
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
