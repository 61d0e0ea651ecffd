# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# n07 -- a craft brewery by night: bottling line, a grid of fermentation tanks, the tasting room.
# The player starts in the malt store (south-west) and must reach the brewmaster's office at the
# east end of the tasting room (north-east). The malt store opens east into the bottling hall, where
# a line worker walks along the conveyor east and back west at half speed (the conveyor has two
# gaps), and north into the brewhouse, where the brewer walks past three mash tuns north and back
# south at half speed. The tank hall holds fifteen fermentation tanks, in three rows (against its
# south and north walls and between them) and five columns, and is crossed by its aisles: two east-
# west aisles, the south one walked east and back west by a cellarman at full speed and the north
# one by the head cellarman at half speed, and five north-south aisles, the third walked north and
# back south by another cellarman at half speed. The hall is entered from the bottling hall by two
# openings and from the brewhouse by two more; the east aisle ends at the office door, under a
# camera turning full circle and back. The tasting room, entered from the brewhouse or from the
# second north-south aisle, leads past four tables to the office's west door, swept by a camera in
# the room's north-east corner. Tests crossing a grid of aisles walked by three guards at different
# speeds and watched by a turning camera, with the tanks as cover, and a detour through the tasting
# room. Target to the north-east. Meant to be fair: every enemy can be seen before it can see the
# player, though the full-speed cellarman comes round the tank corners into the crossings.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  35 ##################################################
#  34 #.......................................C#.......#
#  33 #...........................................##...#
#  32 #.......##....##............##....##.....#.....G.#
#  31 #........................................#.......#
#  30 ####.##################.#######################.##
#  29 #.......######...#####...#####...#####...#####...#
#  28 #.......######...#####...#####...#####...#####...#
#  27 #.......######...#####...#####...#####...#####...#
#  26 #.......######...#####...#####...#####...#####...#
#  25 #.......######...#####...#####...#####...#####...#
#  24 #.###...######...#####...#####...#####...#####...#
#  23 #.###...#......................................C.#
#  22 #.###........................................g...#
#  21 #.......#........................................#
#  20 #.......######...#####...#####...#####...#####...#
#  19 #.......######...#####...#####...#####...#####...#
#  18 #.###...######...#####...#####...#####...#####...#
#  17 #.###...######...#####...#####...#####...#####...#
#  16 #.###...######...#####...#####...#####...#####...#
#  15 #.......#........................................#
#  14 #........g.......................................#
#  13 #.......#........................................#
#  12 #.###...######...#####...#####...#####...#####...#
#  11 #.###...######...#####...#####...#####...#####...#
#  10 #.###...######...#####...#####...#####...#####...#
#   9 #.......######...#####...#####...#####...#####...#
#   8 #.....g.######...#####...#####.g.#####...#####...#
#   7 ###.###########.###############.##################
#   6 #......#.........................................#
#   5 #......#.g.......................................#
#   4 #................................................#
#   3 #......#..##########.###########.###########.....#
#   2 #.S....#.........................................#
#   1 #......#.........................................#
#   0 ##################################################
#     01234567890123456789012345678901234567890123456789
version: 1
name: n07-brewery
size: [50, 36]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [47.5, 32.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 50, 1]
  - rect: [0, 1, 1, 35]
  - rect: [7, 1, 1, 3]
  - rect: [49, 1, 1, 35]
  - rect: [10, 3, 10, 1]
  - rect: [21, 3, 11, 1]
  - rect: [33, 3, 11, 1]
  - rect: [7, 5, 1, 3]
  - rect: [1, 7, 2, 1]
  - rect: [4, 7, 3, 1]
  - rect: [8, 7, 7, 1]
  - rect: [16, 7, 15, 1]
  - rect: [32, 7, 17, 1]
  - rect: [8, 8, 6, 5]
  - rect: [17, 8, 5, 5]
  - rect: [25, 8, 5, 5]
  - rect: [33, 8, 5, 5]
  - rect: [41, 8, 5, 5]
  - rect: [2, 10, 3, 3]
  - rect: [8, 13, 1, 1]
  - rect: [8, 15, 1, 7]
  - rect: [2, 16, 3, 3]
  - rect: [9, 16, 5, 5]
  - rect: [17, 16, 5, 5]
  - rect: [25, 16, 5, 5]
  - rect: [33, 16, 5, 5]
  - rect: [41, 16, 5, 5]
  - rect: [2, 22, 3, 3]
  - rect: [8, 23, 1, 8]
  - rect: [9, 24, 5, 7]
  - rect: [17, 24, 5, 7]
  - rect: [25, 24, 5, 7]
  - rect: [33, 24, 5, 7]
  - rect: [41, 24, 5, 7]
  - rect: [1, 30, 3, 1]
  - rect: [5, 30, 3, 1]
  - rect: [14, 30, 3, 1]
  - rect: [22, 30, 1, 1]
  - rect: [24, 30, 1, 1]
  - rect: [30, 30, 3, 1]
  - rect: [38, 30, 3, 1]
  - rect: [46, 30, 1, 1]
  - rect: [48, 30, 1, 1]
  - rect: [41, 31, 1, 2]
  - rect: [8, 32, 2, 1]
  - rect: [14, 32, 2, 1]
  - rect: [28, 32, 2, 1]
  - rect: [34, 32, 2, 1]
  - rect: [44, 33, 2, 1]
  - rect: [41, 34, 1, 2]
  - rect: [1, 35, 40, 1]
  - rect: [42, 35, 7, 1]
cameras:
  # in the east aisle, full circle and back: 60 steps
  - at: [47.5, 23.5]
    range: 6
    fov: 60
    sweep: {from: 0, to: 360, period: 60}
  # in the tasting room, over the office door, sweeping the room: 40 steps
  - at: [40.5, 34.5]
    range: 9
    fov: 50
    sweep: {from: 180, to: 270, period: 40}
guards:
  # a line worker, along the conveyor east and back west at half speed: 36 cells each way at 0.5,
  #   144 steps
  - path: [[9.5, 5.5], [45.5, 5.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # a cellarman, the south east-west aisle east and back west at full speed: 36 cells each way at
  #   1.0, 72 steps
  - path: [[9.5, 14.5], [45.5, 14.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # another cellarman, the third north-south aisle north and back south at half speed: 20 cells each
  #   way at 0.5, 80 steps
  - path: [[31.5, 8.5], [31.5, 28.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # the head cellarman, the north east-west aisle east and back west at half speed: 36 cells each
  #   way at 0.5, 144 steps
  - path: [[45.5, 22.5], [9.5, 22.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
  # the brewer, the brewhouse north and back south at half speed: 20 cells each way at 0.5, 80 steps
  - path: [[6.5, 8.5], [6.5, 28.5]]
    speed: 0.5
    mode: pingpong
    range: 5
    fov: 90
expect:
  solvable: true
