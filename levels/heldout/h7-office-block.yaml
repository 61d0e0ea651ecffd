# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# Held-out 7 -- an office block: rooms off a central hallway, two guards and two cameras.
# Three offices open south off an east-west hallway, two large rooms north of it. The player
# starts in the south-west office and must reach the far corner of the north-east room. A guard
# walks the hallway back and forth at full speed and a camera at its east end sweeps along it;
# the north-east room has a guard circling it; its second door, from the north-west room, is
# watched by a sweeping camera in that room. The player chooses a door (the hallway door of the
# north-east room, or round through the north-west room) and times each crossing. Tests choosing
# and timing routes through rooms and doors. Target to the north-east.
version: 1
name: h7-office-block
size: [40, 28]
horizon: 1000
start: {at: [2.5, 3.5], heading: east}
goal: {at: [36.5, 24.5], radius: 1.0}
walls:
  # the outer walls
  - rect: [0, 0, 40, 1]
  - rect: [0, 27, 40, 1]
  - rect: [0, 0, 1, 28]
  - rect: [39, 0, 1, 28]
  # the south offices (x 1..12, 14..25, 27..38; y 1..10)
  - rect: [13, 1, 1, 10]
  - rect: [26, 1, 1, 10]
  # the hallway's south wall (y 11), doors at x 9..10, 18..19 and 33..34
  - rect: [1, 11, 8, 1]
  - rect: [11, 11, 7, 1]
  - rect: [20, 11, 13, 1]
  - rect: [35, 11, 4, 1]
  # the hallway's north wall (y 15), doors at x 4..5 (north-west room) and 24..25 (north-east)
  - rect: [1, 15, 3, 1]
  - rect: [6, 15, 18, 1]
  - rect: [26, 15, 13, 1]
  # between the north rooms (x 19), a door at y 22..23
  - rect: [19, 16, 1, 6]
  - rect: [19, 24, 1, 3]
cameras:
  # at the hallway's east end, sweeping along it
  - at: [38.5, 13.5]
    range: 8
    fov: 40
    sweep: {from: 150, to: 210, period: 40}
  # in the north-west room, sweeping across the way to the door between the rooms
  - at: [17.5, 17.5]
    range: 6
    fov: 50
    sweep: {from: 30, to: 150, period: 60}
guards:
  # the hallway, at full speed: 32 cells each way, 64 steps
  - path: [[4.5, 13.5], [36.5, 13.5]]
    speed: 1.0
    mode: pingpong
    range: 4
    fov: 90
  # round the north-east room, past the target: 40 cells, 80 steps
  - path: [[22.5, 18.5], [36.5, 18.5], [36.5, 24.5], [22.5, 24.5]]
    speed: 0.5
    range: 4
    fov: 90
expect:
  solvable: true
