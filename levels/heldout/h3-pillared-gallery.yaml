# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# Held-out 3 -- a long pillared gallery patrolled by five guards.
# Nine square pillars stand in two staggered rows along a gallery sixteen cells deep. Two guards
# walk wide rounds of the west and east thirds in opposite directions, one walks the middle of
# the gallery back and forth, one crosses it north-south in the middle, and one circles the
# middle pillars. The gallery is too narrow to go round them: every way east passes through
# all five patrols, and the player has to wait for gaps between the cones, behind a guard's
# back or in a pillar's shadow, before each stretch. Tests reacting to several moving cones at
# once. Start west, target east.
version: 1
name: h3-pillared-gallery
size: [44, 16]
horizon: 1000
start: {at: [1.5, 7.5], heading: east}
goal: {at: [42.5, 8.5], radius: 1.0}
walls:
  # the south row of pillars (one a cell lower, next to the north-south guard)
  - rect: [6, 4, 2, 2]
  - rect: [14, 4, 2, 2]
  - rect: [22, 3, 2, 2]
  - rect: [30, 4, 2, 2]
  - rect: [36, 4, 2, 2]
  # the north row, staggered (one a cell higher)
  - rect: [10, 10, 2, 2]
  - rect: [18, 11, 2, 2]
  - rect: [23, 10, 2, 2]
  - rect: [34, 10, 2, 2]
guards:
  # round the west third, anticlockwise: 48 cells, 96 steps; from x 4.5 it never sees the start
  - path: [[4.5, 1.5], [16.5, 1.5], [16.5, 13.5], [4.5, 13.5]]
    speed: 0.5
    range: 4
    fov: 90
  # round the east third, clockwise: 48 cells, 96 steps
  - path: [[39.5, 13.5], [39.5, 1.5], [27.5, 1.5], [27.5, 13.5]]
    speed: 0.5
    range: 4
    fov: 90
  # along the middle of the gallery: 24 cells each way, 96 steps
  - path: [[10.5, 7.5], [34.5, 7.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
  # north-south across the middle: 12 cells each way, 48 steps
  - path: [[21.5, 1.5], [21.5, 13.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
  # round the middle pillars, anticlockwise: 40 cells, 80 steps
  - path: [[16.5, 2.5], [25.5, 2.5], [25.5, 13.5], [16.5, 13.5]]
    speed: 0.5
    range: 3
    fov: 90
expect:
  solvable: true
