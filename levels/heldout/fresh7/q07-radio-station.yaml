# yaml-language-server: $schema=../../../stealthsim/schema/level-v1.json
# q07 -- a radio station during the night show: a corridor with studios north of it and the
# record library and offices south of it. The player starts in the south-west office and must reach
# the on-air studio (north-east). The south rooms are linked by doors, so the player can go most of
# the way east out of the corridor, but every studio door opens from the corridor, which is swept by
# two ceiling cameras and walked end to end and back by the night guard at full speed, starting from
# the west end behind the player. A producer paces between the two middle studios, and the on-air
# studio has a camera in its corner sweeping over its desk and door. Tests sweeping cameras over a
# corridor and its doorways, a full-speed guard arriving from behind, and a watched goal room.
#
# The map, north up (row numbers are y, the last line x mod 10); # wall, S start, G goal,
# C camera, g a guard's first waypoint:
#  25 ########################################
#  24 #.........#.........#.........#.......C#
#  23 #.........#.........#.........#...G....#
#  22 #.........#.g.................#........#
#  21 #.........#.........#.........#..###...#
#  20 #..####...#..####...#..####...#..###...#
#  19 #..####...#..####...#..####...#........#
#  18 #.........#.........#.........#........#
#  17 #.........#.........#.........#........#
#  16 #.........#.........#.........#........#
#  15 #.........#.........#.........#........#
#  14 #####.#########.#########.#########.####
#  13 #...........C..........................#
#  12 #g.....................................#
#  11 #..........................C...........#
#  10 #####.########.#########.#########.#####
#   9 #........#.........#.........#.........#
#   8 #........#.........#.........#.........#
#   7 #........#..#..#...#..#####..#.........#
#   6 #..####..#..#..#.............#..####...#
#   5 #........#..#..#...#.........#..####...#
#   4 #........#..#..#...#.........#..####...#
#   3 #...........#..#...#..#####............#
#   2 #........#.........#.........#.........#
#   1 #.S......#.........#.........#.........#
#   0 ########################################
#     0123456789012345678901234567890123456789
version: 1
name: q07-radio-station
size: [40, 26]
horizon: 1000
start: {at: [2.5, 1.5], heading: north}
goal: {at: [34.5, 23.5], radius: 1.0}
walls:
  # the wall cells of the map above, as rectangles (x, y, width, height)
  - rect: [0, 0, 40, 1]
  - rect: [0, 1, 1, 9]
  - rect: [9, 1, 1, 2]
  - rect: [19, 1, 1, 5]
  - rect: [29, 1, 1, 2]
  - rect: [39, 1, 1, 9]
  - rect: [12, 3, 1, 5]
  - rect: [15, 3, 1, 5]
  - rect: [22, 3, 5, 1]
  - rect: [9, 4, 1, 6]
  - rect: [29, 4, 1, 6]
  - rect: [32, 4, 4, 3]
  - rect: [3, 6, 4, 1]
  - rect: [19, 7, 1, 3]
  - rect: [22, 7, 5, 1]
  - rect: [0, 10, 5, 1]
  - rect: [6, 10, 8, 1]
  - rect: [15, 10, 9, 1]
  - rect: [25, 10, 9, 1]
  - rect: [35, 10, 5, 1]
  - rect: [0, 11, 1, 3]
  - rect: [39, 11, 1, 3]
  - rect: [0, 14, 5, 1]
  - rect: [6, 14, 9, 1]
  - rect: [16, 14, 9, 1]
  - rect: [26, 14, 9, 1]
  - rect: [36, 14, 4, 1]
  - rect: [0, 15, 1, 10]
  - rect: [10, 15, 1, 10]
  - rect: [20, 15, 1, 7]
  - rect: [30, 15, 1, 10]
  - rect: [39, 15, 1, 10]
  - rect: [3, 19, 4, 2]
  - rect: [13, 19, 4, 2]
  - rect: [23, 19, 4, 2]
  - rect: [33, 20, 3, 2]
  - rect: [20, 23, 1, 2]
  - rect: [0, 25, 40, 1]
cameras:
  # the corridor ceiling west, looking down, west and back: 48 steps
  - at: [12.5, 13.5]
    range: 6
    fov: 60
    sweep: {from: 190, to: 350, period: 48}
  # the corridor ceiling east, looking up, east and back: 64 steps
  - at: [27.5, 11.5]
    range: 6
    fov: 60
    sweep: {from: 10, to: 170, period: 64}
  # the on-air studio, from its north-east corner over the desk and the door: 96 steps
  - at: [38.5, 24.5]
    range: 8
    fov: 45
    sweep: {from: 180, to: 270, period: 96}
guards:
  # the night guard, from the west end of the corridor east and back at full speed: 36 cells each way, 72 steps
  - path: [[1.5, 12.5], [37.5, 12.5]]
    speed: 1.0
    mode: pingpong
    range: 5
    fov: 90
  # a producer pacing between the two middle studios at half speed: 16 cells each way, 64 steps
  - path: [[12.5, 22.5], [28.5, 22.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
