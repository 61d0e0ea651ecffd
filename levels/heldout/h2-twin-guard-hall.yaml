# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# Held-out 2 -- a U-shaped hall, three cells wide, walked back and forth by two guards.
# The hall runs east along the bottom, north up the east side and back west along the top to
# the target. Both guards walk the same middle lane end to end, half a cycle apart: while one
# walks away from the player the other walks towards it, so following one guard always means
# meeting the other head-on, and its cone covers the whole width. Ten pockets (one and two
# cells deep, one and two wide, on both walls, at uneven spacings) and the inside corners of the
# two bends (out of sight of a guard coming round them) are the only cover: the player must step
# into one and wait while a guard passes, perhaps more than once. Tests hiding from two patrols
# in a bent hall. Target to the north-west.
version: 1
name: h2-twin-guard-hall
size: [44, 28]
horizon: 1000
start: {at: [1.5, 3.5], heading: east}
goal: {at: [5.5, 23.5], radius: 1.0}
walls:
  # below the bottom leg (the hall: y 2..4 x 0..40, x 38..40 y 2..24, y 22..24 x 4..40):
  # pockets at x 11 (two deep) and x 26..27 (one deep)
  - rect: [0, 0, 11, 2]
  - rect: [12, 0, 14, 2]
  - rect: [26, 0, 2, 1]
  - rect: [28, 0, 13, 2]
  # the block inside the U: pockets at (18..19, 5..6), (33, 5), (36..37, 12), (24, 20..21)
  - rect: [0, 5, 18, 17]
  - rect: [18, 7, 2, 15]
  - rect: [20, 5, 4, 17]
  - rect: [24, 5, 1, 15]
  - rect: [25, 5, 8, 17]
  - rect: [33, 6, 1, 16]
  - rect: [34, 5, 2, 17]
  - rect: [36, 5, 2, 7]
  - rect: [36, 13, 2, 9]
  - rect: [0, 22, 4, 3]
  # east of the east leg: pockets at (41..42, 9) and (41, 16..17)
  - rect: [41, 0, 3, 9]
  - rect: [43, 9, 1, 1]
  - rect: [41, 10, 3, 6]
  - rect: [42, 16, 2, 2]
  - rect: [41, 18, 3, 7]
  # above the top leg: pockets at (17, 25) and (30..31, 25..26)
  - rect: [0, 25, 17, 3]
  - rect: [17, 26, 1, 2]
  - rect: [18, 25, 12, 3]
  - rect: [30, 27, 2, 1]
  - rect: [32, 25, 12, 3]
guards:
  # the same route, the second walking it backwards from the far end: they turn at (6.5, 3.5),
  # seeing no further west than x 2.5, and at (11.5, 23.5), no further west than x 7.5
  - path: [[6.5, 3.5], [39.5, 3.5], [39.5, 23.5], [11.5, 23.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
  - path: [[11.5, 23.5], [39.5, 23.5], [39.5, 3.5], [6.5, 3.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
