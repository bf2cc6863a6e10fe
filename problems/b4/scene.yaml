# B4 — non-monotonic bays (after Lagriffoul et al. P4): two dead-end bays through the north wall; the
# green boxes must swap bays while red and blue end on their front spots again, so boxes already in
# place must be moved away and brought back. One F1.
# Spec: ../../docs/benchmarks.md "B4"; format: ../../docs/scene-format.md.
# The room 12 x 8 and the bays (x in [3, 4.5] and [7.5, 9], y in [8, 12]) are interior: walls are
# centred 0.1 m outside them.
format: 1
name: b4-bays
bounds: {x: [-0.2, 12.2], y: [-0.2, 12.2]}
defaults: {wall_thickness: 0.2, wall_height: 2.5}

obstacles:
  - name: wall-south
    wall: {along_y: -0.1, from: -0.2, to: 12.2}
  - name: wall-north               # the room's north wall, open into the two bays
    wall: {along_y: 8.1, from: -0.2, to: 12.2, openings: [[3, 4.5], [7.5, 9]]}
  - name: wall-west
    wall: {along_x: -0.1, from: 0, to: 8}
  - name: wall-east
    wall: {along_x: 12.1, from: 0, to: 8}
  - name: bay1-west
    wall: {along_x: 2.9, from: 8.2, to: 12.2}
  - name: bay1-east
    wall: {along_x: 4.6, from: 8.2, to: 12.2}
  - name: bay1-back
    wall: {along_y: 12.1, from: 3.0, to: 4.5}
  - name: bay2-west
    wall: {along_x: 7.4, from: 8.2, to: 12.2}
  - name: bay2-east
    wall: {along_x: 9.1, from: 8.2, to: 12.2}
  - name: bay2-back
    wall: {along_y: 12.1, from: 7.5, to: 9.0}
  - name: fill-between-bays        # solid rock between and beside the bays, above the room
    shapes:
      - {box: [3.0, 4.0, 2.5], at: [1.3, 10.2]}
      - {box: [2.6, 4.0, 2.5], at: [6.0, 10.2]}
      - {box: [3.0, 4.0, 2.5], at: [10.7, 10.2]}

robots:
  - name: f1                   # tall, narrow
    steering: holonomic
    max_speed: 1.0
    max_yaw_rate: 1.0
    initial: [6, 3, pi/2]
    shapes:
      - {part: body, box: [1.2, 0.8, 2.2], at: [0, 0]}
      - {part: forks, box: [1.0, 0.6, 0.1], at: [1.1, 0]}

objects:
  - {name: red, initial: [3.75, 9.2, pi/2], shapes: [{box: [0.8, 0.8, 0.5], at: [0, 0]}]}
  - {name: green1, initial: [3.75, 11.2, pi/2], shapes: [{box: [0.8, 0.8, 0.5], at: [0, 0]}]}
  - {name: blue, initial: [8.25, 9.2, pi/2], shapes: [{box: [0.8, 0.8, 0.5], at: [0, 0]}]}
  - {name: green2, initial: [8.25, 11.2, pi/2], shapes: [{box: [0.8, 0.8, 0.5], at: [0, 0]}]}

grasps:                        # 5 cm between the box and F1's body (front face at x = 0.6)
  - {robot: f1, object: red, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: green1, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: blue, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: green2, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}

regions:
  - {name: bay1-back, x: [3, 4.5], y: [10.4, 12]}
  - {name: bay2-back, x: [7.5, 9], y: [10.4, 12]}
  # "back on the front spot within 0.25 m": the 0.8 m footprint inside the spot grown by 0.25 m
  - {name: red-spot, center: [3.75, 9.2], size: [1.3, 1.3]}
  - {name: blue-spot, center: [8.25, 9.2], size: [1.3, 1.3]}
  - {name: room, x: [0, 12], y: [0, 8]}

named_configurations:
  f1-initial: [6, 3, pi/2]
