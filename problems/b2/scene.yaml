# B2 — wall of movable crates (after FFRob's wall-NAMO): one F1 must bring two payload boxes through a
# "wall" of 18 crates (three columns, six rows; every gap narrower than F1) and come back to its start.
# Spec: ../../docs/benchmarks.md "B2"; format: ../../docs/scene-format.md.
# The room 12 x 8 is interior: walls are centred 0.1 m outside it (x = -0.1, 12.1; y = -0.1, 8.1).
format: 1
name: b2-crate-wall
bounds: {x: [-0.2, 12.2], y: [-0.2, 8.2]}
defaults: {wall_thickness: 0.2, wall_height: 2.5}

obstacles:
  - name: wall-south
    wall: {along_y: -0.1, from: -0.2, to: 12.2}
  - name: wall-north
    wall: {along_y: 8.1, from: -0.2, to: 12.2}
  - name: wall-west
    wall: {along_x: -0.1, from: 0, to: 8}
  - name: wall-east
    wall: {along_x: 12.1, from: 0, to: 8}

robots:
  - name: f1                   # tall, narrow
    steering: holonomic
    max_speed: 1.0
    max_yaw_rate: 1.0
    initial: [1, 4, 0]
    shapes:
      - {part: body, box: [1.2, 0.8, 2.2], at: [0, 0]}
      - {part: forks, box: [1.0, 0.6, 0.1], at: [1.1, 0]}

objects:
  - name: payload1
    initial: [1.5, 2, 0]
    shapes:
      - {box: [0.8, 0.8, 0.5], at: [0, 0]}
  - name: payload2
    initial: [1.5, 6, 0]
    shapes:
      - {box: [0.8, 0.8, 0.5], at: [0, 0]}
  # the crate wall: columns x in {4.8, 6.0, 7.2}, rows y in {0.65, 1.95, 3.25, 4.55, 5.85, 7.15}
  - {name: c11, initial: [4.8, 0.65, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}
  - {name: c12, initial: [4.8, 1.95, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}
  - {name: c13, initial: [4.8, 3.25, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}
  - {name: c14, initial: [4.8, 4.55, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}
  - {name: c15, initial: [4.8, 5.85, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}
  - {name: c16, initial: [4.8, 7.15, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}
  - {name: c21, initial: [6.0, 0.65, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}
  - {name: c22, initial: [6.0, 1.95, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}
  - {name: c23, initial: [6.0, 3.25, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}
  - {name: c24, initial: [6.0, 4.55, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}
  - {name: c25, initial: [6.0, 5.85, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}
  - {name: c26, initial: [6.0, 7.15, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}
  - {name: c31, initial: [7.2, 0.65, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}
  - {name: c32, initial: [7.2, 1.95, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}
  - {name: c33, initial: [7.2, 3.25, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}
  - {name: c34, initial: [7.2, 4.55, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}
  - {name: c35, initial: [7.2, 5.85, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}
  - {name: c36, initial: [7.2, 7.15, 0], shapes: [{box: [0.6, 0.6, 1.0], at: [0, 0]}]}

grasps:                        # 5 cm between the object and F1's body (front face at x = 0.6)
  - {robot: f1, object: payload1, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: payload2, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c11, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c12, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c13, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c14, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c15, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c16, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c21, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c22, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c23, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c24, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c25, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c26, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c31, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c32, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c33, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c34, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c35, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: c36, object_in_robot: [0.95, 0, 0], both_ends: true, overlap_parts: [forks]}

regions:
  - {name: goal, x: [9.5, 11.5], y: [1, 7]}
  - {name: west, x: [0, 4.4], y: [0, 8]}

named_configurations:
  f1-initial: [1, 4, 0]
