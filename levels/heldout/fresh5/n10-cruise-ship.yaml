# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# n10 -- a cruise ship at anchor: promenades with lifeboats, the engine casing, the purser's office.
# The player starts in the deckhouse on the aft deck (west) and must reach the purser's office near
# the bow (east). The superstructure has no door aft: the ways in are along the two promenade decks,
# each with five lifeboats two deep on its rail and pockets between them. The deck officer walks the
# south promenade east and back west at full speed and a steward the north one at half speed. Doors
# lead from the north promenade into the saloon (where a waiter walks between the tables north and
# back south at quarter speed), the engine room and the atrium, and from the south promenade into
# the engine room, where an engineer walks clockwise round the engine casing at half speed. The
# atrium, under a camera over the grand staircase turning full circle and back, has a one-cell door
# into the purser's office; the office also has a door from the foredeck, at the bow end of both
# promenades, swept by a camera at the bow looking aft. Tests hiding in the pockets between
# lifeboats (a pocket hides the player from a guard coming from one side only), two patrols on
# parallel decks, a loop round a casing, a turning camera and a sweep over the foredeck. Target to
# the east. Meant to be fair: every enemy can be seen before it can see the player, though a pocket
# that hides from the deck officer going one way does not hide from him coming back.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  23 ############################################################
#  22 #.........####....####....####....####....####....##########
#  21 #.........####....####....####....####....####.....#########
#  20 #.................................................g.########
#  19 #........##########.#############.######.#########...#######
#  18 #........#.............#.............#......#....#...#######
#  17 #........#.............#.............#......#....#....######
#  16 #........#...........................#......#....#.....#####
#  15 #.#####..#..##..##.....#.............#.####.#..G.#......####
#  14 #.#...#..#.............#...########..#......#....#..#....###
#  13 #.#...#..#..........##.#...########..#......#....#........##
#  12 #.#...#..#.............#...########.........#...........C..#
#  11 #.#.S....#..##..##.....#...########.....C...#.##.#.........#
#  10 #.#...#..#.............#...########..#......#....#........##
#   9 #.#...#..#..........##.#...########..#......#....#..#....###
#   8 #.#####..#.............#.............#...........#......####
#   7 #........#..##..##.......g...........#......#....#.....#####
#   6 #........#....g........#.............#......#....#....######
#   5 #........#.............#.............#......#....#...#######
#   4 #........################.########################...#######
#   3 #.......g...........................................########
#   2 #...........####....####....####....####....####...#########
#   1 #...........####....####....####....####....####..##########
#   0 ############################################################
#     012345678901234567890123456789012345678901234567890123456789
version: 1
name: n10-cruise-ship
size: [60, 24]
horizon: 1000
start: {at: [4.5, 11.5], heading: east}
goal: {at: [47.5, 15.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 60, 1]
  - rect: [0, 1, 1, 23]
  - rect: [12, 1, 4, 2]
  - rect: [20, 1, 4, 2]
  - rect: [28, 1, 4, 2]
  - rect: [36, 1, 4, 2]
  - rect: [44, 1, 4, 2]
  - rect: [50, 1, 10, 1]
  - rect: [51, 2, 9, 1]
  - rect: [52, 3, 8, 1]
  - rect: [9, 4, 16, 1]
  - rect: [26, 4, 24, 1]
  - rect: [53, 4, 7, 2]
  - rect: [9, 5, 1, 15]
  - rect: [23, 5, 1, 2]
  - rect: [37, 5, 1, 6]
  - rect: [44, 5, 1, 3]
  - rect: [49, 5, 1, 7]
  - rect: [54, 6, 6, 1]
  - rect: [12, 7, 2, 1]
  - rect: [16, 7, 2, 1]
  - rect: [55, 7, 5, 1]
  - rect: [2, 8, 5, 1]
  - rect: [23, 8, 1, 8]
  - rect: [56, 8, 4, 1]
  - rect: [2, 9, 1, 7]
  - rect: [6, 9, 1, 2]
  - rect: [20, 9, 2, 1]
  - rect: [27, 9, 8, 6]
  - rect: [44, 9, 1, 11]
  - rect: [52, 9, 1, 1]
  - rect: [57, 9, 3, 1]
  - rect: [58, 10, 2, 1]
  - rect: [12, 11, 2, 1]
  - rect: [16, 11, 2, 1]
  - rect: [46, 11, 2, 1]
  - rect: [59, 11, 1, 13]
  - rect: [6, 12, 1, 4]
  - rect: [20, 13, 2, 1]
  - rect: [37, 13, 1, 7]
  - rect: [49, 13, 1, 7]
  - rect: [58, 13, 1, 11]
  - rect: [52, 14, 1, 1]
  - rect: [57, 14, 1, 10]
  - rect: [3, 15, 3, 1]
  - rect: [12, 15, 2, 1]
  - rect: [16, 15, 2, 1]
  - rect: [39, 15, 4, 1]
  - rect: [56, 15, 1, 9]
  - rect: [55, 16, 1, 8]
  - rect: [23, 17, 1, 3]
  - rect: [54, 17, 1, 7]
  - rect: [53, 18, 1, 6]
  - rect: [10, 19, 9, 1]
  - rect: [20, 19, 3, 1]
  - rect: [24, 19, 9, 1]
  - rect: [34, 19, 3, 1]
  - rect: [38, 19, 2, 1]
  - rect: [41, 19, 3, 1]
  - rect: [45, 19, 4, 1]
  - rect: [52, 20, 1, 4]
  - rect: [10, 21, 4, 3]
  - rect: [18, 21, 4, 3]
  - rect: [26, 21, 4, 3]
  - rect: [34, 21, 4, 3]
  - rect: [42, 21, 4, 3]
  - rect: [51, 21, 1, 3]
  - rect: [50, 22, 1, 2]
  - rect: [1, 23, 9, 1]
  - rect: [14, 23, 4, 1]
  - rect: [22, 23, 4, 1]
  - rect: [30, 23, 4, 1]
  - rect: [38, 23, 4, 1]
  - rect: [46, 23, 4, 1]
cameras:
  # over the atrium's grand staircase, full circle and back: 60 steps
  - at: [40.5, 11.5]
    range: 6
    fov: 60
    sweep: {from: 0, to: 360, period: 60}
  # at the bow, looking aft over the foredeck, sweeping: 40 steps
  - at: [56.5, 12.5]
    range: 9
    fov: 50
    sweep: {from: 140, to: 220, period: 40}
guards:
  # the deck officer, the south promenade east and back west at full speed: 40 cells each way at
  #   1.0, 80 steps
  - path: [[8.5, 3.5], [48.5, 3.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # a steward, the north promenade west and back east at half speed: 40 cells each way at 0.5, 160
  #   steps
  - path: [[50.5, 20.5], [10.5, 20.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # an engineer, round the engine casing clockwise at half speed: 40 cells at 0.5, 80 steps
  - path: [[25.5, 7.5], [25.5, 16.5], [36.5, 16.5], [36.5, 7.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
  # a waiter, between the saloon tables north and back south at quarter speed: 10 cells each way at
  #   0.25, 80 steps
  - path: [[14.5, 6.5], [14.5, 16.5]]
    speed: 0.25
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
