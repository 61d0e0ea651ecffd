# yaml-language-server: $schema=../../stealthsim/schema/level-v1.json
# Paper Fig. 7 -- sensitivity to a dynamic environment (Choi & Na 2016, section 4.2).
# Six square walls in the centre, six guards patrolling around them: four each circle their own
# square, two walk a wide loop around the whole block. The player starts in the upper-left corner,
# heading east, and must reach a target in a sinkage in the middle of the bottom wall. Tests that
# the agent reacts to several moving view cones at once.
version: 1
name: fig7
size: [40, 30]
horizon: 1456
start: {at: [1.5, 28.5], heading: east}
goal: {at: [20.5, 1.5], radius: 1.0}
walls:
  # the bottom wall, with the sinkage (x 18..23) in the middle
  - rect: [0, 0, 18, 3]
  - rect: [23, 0, 17, 3]
  # six square walls, 4 x 4, in two rows of three
  - rect: [8, 8, 4, 4]
  - rect: [18, 8, 4, 4]
  - rect: [28, 8, 4, 4]
  - rect: [8, 17, 4, 4]
  - rect: [18, 17, 4, 4]
  - rect: [28, 17, 4, 4]
guards:
  # four guards, each around its own square (one lane away from the wall)
  - path: [[6.5, 6.5], [13.5, 6.5], [13.5, 13.5], [6.5, 13.5]]
    speed: 0.5
    range: 3
    fov: 90
  - path: [[33.5, 6.5], [33.5, 13.5], [26.5, 13.5], [26.5, 6.5]]
    speed: 0.5
    range: 3
    fov: 90
  - path: [[16.5, 22.5], [23.5, 22.5], [23.5, 15.5], [16.5, 15.5]]
    speed: 0.5
    range: 3
    fov: 90
  - path: [[33.5, 22.5], [26.5, 22.5], [26.5, 15.5], [33.5, 15.5]]
    speed: 0.5
    range: 3
    fov: 90
  # two guards on one wide loop around the block, half a loop apart
  - path: [[4.5, 4.5], [35.5, 4.5], [35.5, 25.5], [4.5, 25.5]]
    speed: 0.5
    range: 3
    fov: 90
  - path: [[35.5, 25.5], [4.5, 25.5], [4.5, 4.5], [35.5, 4.5]]
    speed: 0.5
    range: 3
    fov: 90
expect:
  solvable: true
