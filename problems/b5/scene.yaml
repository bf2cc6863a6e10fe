# B5 — locked door (the paper's purely symbolic actions): B1's two rooms without beam or alcove; the
# door is a panel that is an obstacle until the symbolic fact (door-open d1) holds.
# Spec: ../../docs/benchmarks.md "B5"; format: ../../docs/scene-format.md.
format: 1
name: b5-locked-door
bounds: {x: [0, 20], y: [0, 10]}
defaults: {wall_thickness: 0.2, wall_height: 2.5}

obstacles:
  - name: wall-south
    wall: {along_y: 0, from: -0.1, to: 20.1}
  - name: wall-north
    wall: {along_y: 10, from: -0.1, to: 20.1}
  - name: wall-west
    wall: {along_x: 0, from: -0.1, to: 10.1}
  - name: wall-east
    wall: {along_x: 20, from: -0.1, to: 10.1}
  - name: wall-middle          # between room A (west) and room B (east), door y in [4, 6]
    wall: {along_x: 10, from: 0, to: 10, openings: [[4, 6]]}
  - name: d1                   # the door panel, closing the opening while (door-open d1) is false
    absent_when: "(door-open d1)"
    shapes:
      - {part: panel, box: [0.1, 2.0, 2.5], at: [10, 5]}

robots:
  - name: f1
    steering: holonomic
    max_speed: 1.0
    max_yaw_rate: 1.0
    initial: [2, 2, 0]
    shapes:
      - {part: body, box: [1.2, 0.8, 2.2], at: [0, 0]}
      - {part: forks, box: [1.0, 0.6, 0.1], at: [1.1, 0]}

objects:
  - name: box1                 # payload box in room A
    initial: [5, 2.5, 0]
    shapes:
      - {box: [0.8, 0.8, 0.5], at: [0, 0]}

grasps:                        # 5 cm between the box and F1's body (front face at x = 0.6)
  - {robot: f1, object: box1, object_in_robot: [1.05, 0, 0], both_ends: true, overlap_parts: [forks]}

regions:
  - {name: key_station, center: [2, 8], size: [1, 1]}
  - {name: door_area, center: [8.9, 5], size: [2, 2]}      # x in [7.9, 9.9], in front of the door
  - {name: goal, x: [15.5, 18.5], y: [3.5, 6.5]}
  - {name: room-a, x: [0.1, 9.9], y: [0.1, 9.9]}
  - {name: room-b, x: [10.1, 19.9], y: [0.1, 9.9]}

named_configurations:
  f1-initial: [2, 2, 0]
  key-station: [2, 8, 0]
  door-front: [8.2, 5, 0]
