# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# q05 -- a customs warehouse at night: four rows of shelving between the loading bay (south) and
# the inspection hall (north). The player starts in the clerk's office in the loading bay and must
# reach the bonded cage in the north-east of the inspection hall. Each shelving row has two or three
# gaps, never in line with the gaps of the next row, so every aisle must be walked along from one gap
# to the next; a guard patrols each aisle end to end and back (at full speed, half speed and 0.8).
# In the hall an inspector circles the x-ray scanners, and a camera in the cage sweeps slowly over
# its racks and door. Tests crossings that need waiting for a gap, guards of different speeds
# arriving from behind along an aisle, and a watched goal room.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  31 ##################################################
#  30 #....................................#..........C#
#  29 #....................................#...........#
#  28 #....................................#..#..G.#...#
#  27 #....................................#..#....#...#
#  26 #....................................#..#....#...#
#  25 #...........###.....###.....###......#..#....#...#
#  24 #...........###.....###.....###......#...........#
#  23 #....................................#...........#
#  22 #.....g..............................#...........#
#  21 #....................................#####..######
#  20 #................................................#
#  19 ################..##################..############
#  18 ################..##################..############
#  17 #................................................#
#  16 #...g............................................#
#  15 ########..################..################..####
#  14 ########..################..################..####
#  13 #................................................#
#  12 #...........................................g....#
#  11 ####################..##################..########
#  10 ####################..##################..########
#   9 #................................................#
#   8 #...g............................................#
#   7 ##########..##################..##################
#   6 ##########..##################..##################
#   5 ########.........................................#
#   4 #......#.........................................#
#   3 #......#......###.......###.........###..........#
#   2 #.............###.......###.........###..........#
#   1 #.S....#.........................................#
#   0 ##################################################
#     01234567890123456789012345678901234567890123456789
version: 1
name: q05-customs-warehouse
size: [50, 32]
horizon: 1000
start: {at: [2.5, 1.5], heading: north}
goal: {at: [43.5, 28.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 50, 1]
  - rect: [0, 1, 1, 4]
  - rect: [7, 1, 1, 1]
  - rect: [49, 1, 1, 5]
  - rect: [14, 2, 3, 2]
  - rect: [24, 2, 3, 2]
  - rect: [36, 2, 3, 2]
  - rect: [7, 3, 1, 2]
  - rect: [0, 5, 8, 1]
  - rect: [0, 6, 10, 2]
  - rect: [12, 6, 18, 2]
  - rect: [32, 6, 18, 2]
  - rect: [0, 8, 1, 2]
  - rect: [49, 8, 1, 2]
  - rect: [0, 10, 20, 2]
  - rect: [22, 10, 18, 2]
  - rect: [42, 10, 8, 2]
  - rect: [0, 12, 1, 2]
  - rect: [49, 12, 1, 2]
  - rect: [0, 14, 8, 2]
  - rect: [10, 14, 16, 2]
  - rect: [28, 14, 16, 2]
  - rect: [46, 14, 4, 2]
  - rect: [0, 16, 1, 2]
  - rect: [49, 16, 1, 2]
  - rect: [0, 18, 16, 2]
  - rect: [18, 18, 18, 2]
  - rect: [38, 18, 12, 2]
  - rect: [0, 20, 1, 11]
  - rect: [49, 20, 1, 1]
  - rect: [37, 21, 5, 1]
  - rect: [44, 21, 6, 1]
  - rect: [37, 22, 1, 9]
  - rect: [49, 22, 1, 9]
  - rect: [12, 24, 3, 2]
  - rect: [20, 24, 3, 2]
  - rect: [28, 24, 3, 2]
  - rect: [40, 25, 1, 4]
  - rect: [45, 25, 1, 4]
  - rect: [0, 31, 50, 1]
cameras:
  # the bonded cage, from its north-east corner over the racks and the door: 160 steps
  - at: [48.5, 30.5]
    range: 10
    fov: 40
    sweep: {from: 180, to: 270, period: 160}
guards:
  # aisle 1 at full speed: 40 cells each way, 80 steps
  - path: [[4.5, 8.5], [44.5, 8.5]]
    speed: 1.0
    mode: pingpong
    range: 6
    fov: 90
  # aisle 2 at half speed: 40 cells each way, 160 steps
  - path: [[44.5, 12.5], [4.5, 12.5]]
    speed: 0.5
    mode: pingpong
    range: 6
    fov: 90
  # aisle 3 at 0.8: 40 cells each way, 100 steps
  - path: [[4.5, 16.5], [44.5, 16.5]]
    speed: 0.8
    mode: pingpong
    range: 6
    fov: 90
  # the inspector, round the x-ray scanners at half speed: 50 cells, 100 steps
  - path: [[6.5, 22.5], [26.5, 22.5], [26.5, 27.5], [6.5, 27.5]]
    speed: 0.5
    mode: loop
    range: 5
    fov: 90
expect:
  solvable: true
