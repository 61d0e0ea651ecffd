# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# Held-out 5 -- four rooms in a row, each doorway watched by a sweeping camera.
# Three thick walls (three cells) cut the level into four rooms; each has one doorway, at a
# different height and width, and each doorway has its own camera: the first looks straight
# through its doorway from across the next room in a narrow, long sweep; the second hangs beside
# its doorway (one cell wide) and swings across its mouth; the third turns full circle in the
# middle of the last room, facing the doorway once a turn. The rooms themselves are out of sight
# except where the cones reach: the player must wait by each doorway and go through when its
# camera has swung away. Tests timing a passage past sweeping cameras. Target to the north-east.
version: 1
name: h5-camera-doorways
size: [44, 18]
horizon: 1000
start: {at: [1.5, 8.5], heading: east}
goal: {at: [42.5, 15.5], radius: 1.0}
walls:
  # first wall (x 10..12), doorway y 13..14
  - rect: [10, 0, 3, 13]
  - rect: [10, 15, 3, 3]
  # second wall (x 21..23), doorway y 3, one cell wide
  - rect: [21, 0, 3, 3]
  - rect: [21, 4, 3, 14]
  # third wall (x 32..34), doorway y 8..9
  - rect: [32, 0, 3, 8]
  - rect: [32, 10, 3, 8]
cameras:
  # across the second room, looking back west through the first doorway
  - at: [19.5, 13.5]
    range: 10
    fov: 30
    sweep: {from: 150, to: 230, period: 40}
  # beside the second doorway's mouth, swinging from the wall round to the south-east
  - at: [24.5, 5.5]
    range: 7
    fov: 50
    sweep: {from: 180, to: 330, period: 48}
  # in the middle of the last room, turning full circle
  - at: [38.5, 9.5]
    range: 6
    fov: 60
    sweep: {from: 0, to: 360, period: 60}
expect:
  solvable: true
