# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# k01 -- a museum at night: galleries of display cases and one long round.
# Four rooms: the lobby (south-west, the start), the west gallery above it (a door in the middle
# wall), the middle hall (two doors in its west wall, two in its east wall) and the east gallery
# holding the exhibit on its plinth (the target, east of the plinth). Display cases (2 x 2 blocks)
# stand in every room. One night guard walks a long anticlockwise round through all four rooms and
# every door, towards the player on the natural route; a camera over the exhibit sweeps the floor
# in front of the plinth. Tests following a patrol at a distance, hiding behind cases while it
# passes and timing the last steps to the plinth against the camera. Target to the east. Fair:
# every enemy can be seen before it can see the player.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  25 ########################################
#  24 #............#............#............#
#  23 #............#............#.........C..#
#  22 #.....###....#............#............#
#  21 #.....###....#.........................#
#  20 #............#.........................#
#  19 #.........................#............#
#  18 #.........................#............#
#  17 #............#............#..##........#
#  16 #.....###....#............#..##...##...#
#  15 #.....###....#..##....##..#.......##.G.#
#  14 #............#..##....##..#.......##...#
#  13 #............#............#............#
#  12 ###..#########.........................#
#  11 #............#..................g......#
#  10 #............#............#............#
#   9 #......##....#..##....##..#............#
#   8 #......##....#..##....##..#............#
#   7 #............#............#............#
#   6 #.........................#..##....##..#
#   5 #.........................#..##....##..#
#   4 #......##....#............#............#
#   3 #......##....#............#............#
#   2 #............#............#............#
#   1 #.S..........#............#............#
#   0 ########################################
#     0123456789012345678901234567890123456789
version: 1
name: k01-museum
size: [40, 26]
horizon: 1000
start: {at: [2.5, 1.5], heading: north}
goal: {at: [37.5, 15.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 40, 1]
  - rect: [0, 1, 1, 25]
  - rect: [13, 1, 1, 4]
  - rect: [26, 1, 1, 10]
  - rect: [39, 1, 1, 25]
  - rect: [7, 3, 2, 2]
  - rect: [29, 5, 2, 2]
  - rect: [35, 5, 2, 2]
  - rect: [13, 7, 1, 11]
  - rect: [7, 8, 2, 2]
  - rect: [16, 8, 2, 2]
  - rect: [22, 8, 2, 2]
  - rect: [1, 12, 2, 1]
  - rect: [5, 12, 8, 1]
  - rect: [26, 13, 1, 7]
  - rect: [16, 14, 2, 2]
  - rect: [22, 14, 2, 2]
  - rect: [34, 14, 2, 3]
  - rect: [6, 15, 3, 2]
  - rect: [29, 16, 2, 2]
  - rect: [13, 20, 1, 6]
  - rect: [6, 21, 3, 2]
  - rect: [26, 22, 1, 4]
  - rect: [1, 25, 12, 1]
  - rect: [14, 25, 12, 1]
  - rect: [27, 25, 12, 1]
cameras:
  # over the exhibit in the east gallery, sweeping the floor in front of the plinth: 88 steps
  - at: [36.5, 23.5]
    range: 9
    fov: 50
    sweep: {from: 200, to: 300, period: 88}
guards:
  # the night guard's round through all four rooms and every door, anticlockwise from the east
  # gallery: 88 cells at 0.5, 176 steps
  - path: [[32.5, 11.5], [20.5, 11.5], [20.5, 5.5], [3.5, 5.5], [3.5, 18.5], [20.5, 18.5], [20.5, 20.5], [32.5, 20.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
expect:
  solvable: true
