# Small fixture for the roadmap and CLI tests: two 6 x 6 rooms joined by a 1.2 m door, one small
# fork-lift robot with a pallet it can carry. Format: ../../../../docs/scene-format.md.
format: 1
name: roadmap-test-two-rooms
bounds: {x: [0, 12], y: [0, 6]}
defaults: {wall_thickness: 0.2, wall_height: 2.5}

obstacles:
  - name: wall-middle
    wall: {along_x: 6, from: 0, to: 6, openings: [[2.4, 3.6]]}

robots:
  - name: r
    steering: holonomic
    max_speed: 1.0
    max_yaw_rate: 1.0
    initial: [1, 1, 0]
    shapes:
      - {part: body, box: [0.8, 0.5, 1.5], at: [0, 0]}
      - {part: forks, box: [0.6, 0.3, 0.1], at: [0.7, 0]}
  - name: car
    steering: reeds_shepp
    turning_radius: 1.0
    max_speed: 1.0
    max_yaw_rate: 1.0
    initial: [1, 5, 0]
    shapes:
      - {part: body, box: [0.8, 0.5, 1.5], at: [0, 0]}

objects:
  - name: o
    initial: [3, 1, 0]
    shapes:
      - {box: [0.6, 0.6, 0.5], at: [0, 0]}

grasps:
  - {robot: r, object: o, object_in_robot: [0.75, 0, 0], both_ends: true, overlap_parts: [forks]}
