# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# Held-out 1 -- a winding service duct, one cell wide, with one guard walking all of it.
# The duct zigzags from the start (west) to the target's room (east) round four bends. A guard
# walks it back and forth from five cells short of the start to four cells short of the room;
# in a duct one cell wide its cone covers the whole width, nobody can walk beside it, and a
# player who follows it is caught when it turns back. Five side pockets (one and two cells deep,
# on both sides, at uneven spacings) are the only cover: the player must step into one and wait
# while the guard passes. Tests hiding in alcoves round bends. Target to the east.
version: 1
name: h1-duct-pockets
size: [36, 20]
horizon: 1000
start: {at: [1.5, 3.5], heading: east}
goal: {at: [33.5, 16.5], radius: 1.0}
walls:
  # the duct: y 3 (x 0..12), x 12 (y 3..10), y 10 (x 12..25), x 25 (y 10..16), y 16 (x 25..30)
  - rect: [0, 0, 36, 3]
  - rect: [13, 3, 23, 1]
  # between the first two legs: a pocket at (9, 4)
  - rect: [0, 4, 9, 6]
  - rect: [9, 5, 1, 5]
  - rect: [10, 4, 2, 6]
  # east of the second leg: a pocket two deep at (13..14, 6); below the third: a pocket at (16, 9)
  - rect: [13, 4, 23, 2]
  - rect: [15, 6, 21, 1]
  - rect: [13, 7, 23, 2]
  - rect: [13, 9, 3, 1]
  - rect: [17, 9, 19, 1]
  - rect: [0, 10, 12, 1]
  - rect: [26, 10, 10, 1]
  # above the third leg: a pocket two deep at (21, 11..12); west of the fourth: one at (24, 13)
  - rect: [0, 11, 21, 5]
  - rect: [21, 13, 1, 3]
  - rect: [22, 11, 2, 5]
  - rect: [24, 11, 1, 2]
  - rect: [24, 14, 1, 2]
  # east of the fourth leg, and round the target's room (x 31..34, y 15..17)
  - rect: [26, 11, 10, 4]
  - rect: [26, 15, 5, 1]
  - rect: [35, 15, 1, 3]
  - rect: [0, 16, 25, 1]
  - rect: [0, 17, 31, 1]
  - rect: [0, 18, 36, 2]
guards:
  # turns at (6.5, 3.5), seeing no further west than x 2.5, and at (27.5, 16.5), seeing no
  # further east than the room's doorway
  - path: [[6.5, 3.5], [12.5, 3.5], [12.5, 10.5], [25.5, 10.5], [25.5, 16.5], [27.5, 16.5]]
    speed: 0.5
    mode: pingpong
    range: 4
    fov: 90
expect:
  solvable: true
