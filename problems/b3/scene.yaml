# B3 — sorting with distractors (after Lagriffoul et al. P3): two fork-lifts put the three blue boxes
# into drop zone E and the three green ones into zone W; the six red boxes are distractors.
# Spec: ../../docs/benchmarks.md "B3"; format: ../../docs/scene-format.md.
# The room 14 x 14 is interior: walls are centred 0.1 m outside it. Box colours: a fixed shuffle
# (Python random.Random(3).shuffle of 3 blue, 3 green, 6 red), row by row from y = 3.25, x ascending.
format: 1
name: b3-sorting
bounds: {x: [-0.2, 14.2], y: [-0.2, 14.2]}
defaults: {wall_thickness: 0.2, wall_height: 2.5}

obstacles:
  - name: wall-south
    wall: {along_y: -0.1, from: -0.2, to: 14.2}
  - name: wall-north
    wall: {along_y: 14.1, from: -0.2, to: 14.2}
  - name: wall-west
    wall: {along_x: -0.1, from: 0, to: 14}
  - name: wall-east
    wall: {along_x: 14.1, from: 0, to: 14}

robots:
  - name: f1                   # tall, narrow
    steering: holonomic
    max_speed: 1.0
    max_yaw_rate: 1.0
    initial: [1.5, 1.5, 0]
    shapes:
      - {part: body, box: [1.2, 0.8, 2.2], at: [0, 0]}
      - {part: forks, box: [1.0, 0.6, 0.1], at: [1.1, 0]}
  - name: f2                   # low, wide
    steering: holonomic
    max_speed: 1.0
    max_yaw_rate: 1.0
    initial: [12.5, 12.5, pi]
    shapes:
      - {part: body, box: [1.6, 1.3, 1.5], at: [0, 0]}
      - {part: forks, box: [1.2, 0.8, 0.1], at: [1.4, 0]}

objects:
  - {name: blue1, initial: [4.5, 3.25, 0], shapes: [{box: [0.8, 0.8, 0.5], at: [0, 0]}]}
  - {name: red1, initial: [7.0, 3.25, 0], shapes: [{box: [0.8, 0.8, 0.5], at: [0, 0]}]}
  - {name: red2, initial: [9.5, 3.25, 0], shapes: [{box: [0.8, 0.8, 0.5], at: [0, 0]}]}
  - {name: blue2, initial: [4.5, 5.75, 0], shapes: [{box: [0.8, 0.8, 0.5], at: [0, 0]}]}
  - {name: red3, initial: [7.0, 5.75, 0], shapes: [{box: [0.8, 0.8, 0.5], at: [0, 0]}]}
  - {name: red4, initial: [9.5, 5.75, 0], shapes: [{box: [0.8, 0.8, 0.5], at: [0, 0]}]}
  - {name: green1, initial: [4.5, 8.25, 0], shapes: [{box: [0.8, 0.8, 0.5], at: [0, 0]}]}
  - {name: green2, initial: [7.0, 8.25, 0], shapes: [{box: [0.8, 0.8, 0.5], at: [0, 0]}]}
  - {name: blue3, initial: [9.5, 8.25, 0], shapes: [{box: [0.8, 0.8, 0.5], at: [0, 0]}]}
  - {name: red5, initial: [4.5, 10.75, 0], shapes: [{box: [0.8, 0.8, 0.5], at: [0, 0]}]}
  - {name: red6, initial: [7.0, 10.75, 0], shapes: [{box: [0.8, 0.8, 0.5], at: [0, 0]}]}
  - {name: green3, initial: [9.5, 10.75, 0], shapes: [{box: [0.8, 0.8, 0.5], at: [0, 0]}]}

grasps:                        # 5 cm between the box and the body (F1 front face x = 0.6, F2 x = 0.8)
  - {robot: f1, object: blue1, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f2, object: blue1, object_in_robot: [1.25, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: red1, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f2, object: red1, object_in_robot: [1.25, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: red2, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f2, object: red2, object_in_robot: [1.25, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: blue2, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f2, object: blue2, object_in_robot: [1.25, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: red3, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f2, object: red3, object_in_robot: [1.25, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: red4, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f2, object: red4, object_in_robot: [1.25, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: green1, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f2, object: green1, object_in_robot: [1.25, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: green2, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f2, object: green2, object_in_robot: [1.25, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: blue3, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f2, object: blue3, object_in_robot: [1.25, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: red5, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f2, object: red5, object_in_robot: [1.25, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: red6, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f2, object: red6, object_in_robot: [1.25, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: green3, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f2, object: green3, object_in_robot: [1.25, 0, 0], both_ends: true, overlap_parts: [forks]}

regions:                       # drop zones 3 wide x 1.5 deep, centred on each wall
  - {name: zone-e, x: [12.5, 14], y: [5.5, 8.5]}
  - {name: zone-w, x: [0, 1.5], y: [5.5, 8.5]}
  - {name: zone-n, x: [5.5, 8.5], y: [12.5, 14]}
  - {name: zone-s, x: [5.5, 8.5], y: [0, 1.5]}

named_configurations:
  f1-initial: [1.5, 1.5, 0]
  f2-initial: [12.5, 12.5, pi]
