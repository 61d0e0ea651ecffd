# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# Held-out 6 -- a zigzag corridor (two cells wide) whose straights are swept by cameras.
# The corridor runs east, north, west, north and east again. A camera in each of the first two
# corners swings between looking down the straight the player is walking along and looking up
# the next leg, and a third, on the north wall of the last straight, swings from looking west
# along it, down across it, to looking east. Each long straight is in full view for part of the
# sweep and there is nowhere to hide in it: the player must wait out of range or round a corner
# and go when the camera has turned away, leg by leg. Tests timing a passage along swept
# corridors. Target to the north-east.
version: 1
name: h6-swept-corridors
size: [40, 24]
horizon: 1000
start: {at: [1.5, 2.5], heading: east}
goal: {at: [37.5, 20.5], radius: 1.0}
walls:
  # the corridor: y 2..3 (x 1..34), x 33..34 (y 2..12), y 11..12 (x 5..34), x 5..6 (y 11..21),
  # y 20..21 (x 5..38)
  - rect: [0, 0, 40, 2]
  - rect: [0, 2, 1, 2]
  - rect: [35, 2, 5, 18]
  - rect: [0, 4, 33, 7]
  - rect: [0, 11, 5, 9]
  - rect: [7, 13, 28, 7]
  - rect: [0, 20, 5, 2]
  - rect: [39, 20, 1, 2]
  - rect: [0, 22, 40, 2]
cameras:
  # first corner: between looking north up the second leg and west down the first
  - at: [34.5, 3.5]
    range: 10
    fov: 40
    sweep: {from: 90, to: 180, period: 40}
  # second corner: between looking east down the third leg and north up the fourth
  - at: [5.5, 11.5]
    range: 10
    fov: 40
    sweep: {from: 0, to: 90, period: 60}
  # on the north wall of the last straight: west along it, down across it, east along it
  - at: [20.5, 21.5]
    range: 7
    fov: 40
    sweep: {from: 190, to: 350, period: 48}
expect:
  solvable: true
