# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# Training 6 -- an open plaza crossed by two guards on perpendicular pingpong routes and a
# slowly sweeping camera in a corner. The agent learns to wait for a gap in moving cones.
# Target to the north-west.
version: 1
name: t6-crossing-patrols
size: [22, 22]
horizon: 1020
start: {at: [20.5, 1.5], heading: north}
goal: {at: [1.5, 20.5], radius: 1.0}
walls:
  - rect: [7, 7, 2, 2]
  - rect: [13, 13, 2, 2]
cameras:
  - at: [20.5, 20.5]
    range: 5
    fov: 45
    sweep: {from: 180, to: 270, period: 60}
guards:
  - path: [[2.5, 11.5], [19.5, 11.5]]
    speed: 0.5
    mode: pingpong
    range: 3
    fov: 90
  - path: [[11.5, 2.5], [11.5, 19.5]]
    speed: 0.5
    mode: pingpong
    range: 3
    fov: 90
expect:
  solvable: true
