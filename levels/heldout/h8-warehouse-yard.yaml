# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# Held-out 8 -- a yard, a warehouse with shelving and an office, two guards and two cameras.
# The player starts in the yard (south), among a few crates, where a guard walks along the
# warehouse front. The warehouse has two doors: the west one is half covered by a static camera
# inside, the east one is open. Inside, three rows of shelves make aisles; a second guard walks
# round the middle shelf. The target is in the office in the north-east corner, whose only door
# opens off the east aisle, which a camera sweeps. Tests crossing a patrolled yard, choosing a
# door, and timing the way through the aisles to a watched door. Target to the north-east.
version: 1
name: h8-warehouse-yard
size: [48, 34]
horizon: 1000
start: {at: [2.5, 2.5], heading: east}
goal: {at: [44.5, 30.5], radius: 1.0}
walls:
  # crates in the yard
  - rect: [12, 3, 4, 3]
  - rect: [26, 2, 3, 4]
  - rect: [34, 5, 4, 2]
  # the warehouse front (y 10), doors at x 8..9 and x 38..39
  - rect: [0, 10, 8, 1]
  - rect: [10, 10, 28, 1]
  - rect: [40, 10, 8, 1]
  # three rows of shelves
  - rect: [14, 13, 2, 15]
  - rect: [22, 15, 2, 16]
  - rect: [31, 13, 2, 15]
  # the office (x 39..47, y 22..33), its door at y 25..26
  - rect: [38, 21, 10, 1]
  - rect: [38, 22, 1, 3]
  - rect: [38, 27, 1, 7]
cameras:
  # inside the west door, static, looking straight down at the door's east cell: the west cell
  # and the cells north of it stay out of its narrow cone
  - at: [9.5, 16.5]
    range: 6
    fov: 20
    heading: 270
  # at the north end of the east aisle, sweeping down it and across to the office door
  - at: [35.5, 31.5]
    range: 8
    fov: 40
    sweep: {from: 270, to: 360, period: 60}
guards:
  # along the warehouse front: 40 cells each way, 160 steps
  - path: [[4.5, 7.5], [44.5, 7.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
  # round the middle shelf: 60 cells, 120 steps
  - path: [[18.5, 12.5], [28.5, 12.5], [28.5, 32.5], [18.5, 32.5]]
    speed: 0.5
    range: 4
    fov: 90
expect:
  solvable: true
