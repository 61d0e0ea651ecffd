# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# Held-out 4 -- a square hall round a solid central block, patrolled by six guards.
# The start and the target face each other across the block, so the player must go round it,
# north or south. Two guards circle the block in opposite directions (one at walking pace, one
# at full speed), two walk north-south lanes across both ends of the hall, and two walk the
# north and south sides east-west. Pillars at the corners, in the middle of each side and at
# both ends of the block give a little cover. Either way round passes the two lanes, a side
# patrol and both guards circling the block: the player must time each stretch between the
# moving cones. Tests reacting to several moving cones at once. Start west, target east.
version: 1
name: h4-ring-hall
size: [34, 26]
horizon: 1000
start: {at: [1.5, 12.5], heading: east}
goal: {at: [32.5, 12.5], radius: 1.0}
walls:
  - rect: [12, 9, 10, 8]       # the central block
  # corner pillars
  - rect: [4, 4, 2, 2]
  - rect: [28, 4, 2, 2]
  - rect: [4, 20, 2, 2]
  - rect: [28, 20, 2, 2]
  # pillars in the middle of the south and north sides, and at both ends of the block
  - rect: [16, 3, 2, 2]
  - rect: [16, 20, 2, 2]
  - rect: [8, 12, 1, 2]
  - rect: [25, 12, 1, 2]
guards:
  # round the block, anticlockwise at walking pace: 48 cells, 96 steps
  - path: [[10.5, 7.5], [23.5, 7.5], [23.5, 18.5], [10.5, 18.5]]
    speed: 0.5
    range: 4
    fov: 90
  # the same round clockwise, from the opposite corner, at full speed: 48 steps
  - path: [[23.5, 18.5], [23.5, 7.5], [10.5, 7.5], [10.5, 18.5]]
    speed: 1.0
    range: 4
    fov: 90
  # north-south across the west end (80 steps) and the east end (40 steps)
  - path: [[6.5, 2.5], [6.5, 22.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
  - path: [[27.5, 22.5], [27.5, 2.5]]
    speed: 1.0
    mode: pingpong
    range: 4
    fov: 90
  # east-west along the north side (96 steps) and the south side (48 steps)
  - path: [[4.5, 22.5], [28.5, 22.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
  - path: [[28.5, 2.5], [4.5, 2.5]]
    speed: 1.0
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
