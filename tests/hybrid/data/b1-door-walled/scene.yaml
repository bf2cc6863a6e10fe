# B1 with its door walled up (test fixture, issue 18): no sequence of actions brings FB into room B;
# the planner says so before searching, naming the object, the region and the separating wall.
# Otherwise problems/b1/scene.yaml.
# Walls are 0.2 m thick boxes centred on their line, 2.5 m high; room interiors x in [0.1, 9.9]
# (room A) and [10.1, 19.9] (room B), y in [0.1, 9.9].
format: 1
name: b1-door-walled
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
  - name: door-wall            # walls the door of wall-middle up
    shapes:
      - {box: [0.2, 2.2, 2.5], at: [10, 5, 1.25]}
  - name: beam                 # low beam in room A: x in [0.1, 6], y in [7, 9.9], z in [1.8, 2.0]
    shapes:
      - {box: [5.9, 2.9, 0.2], at: [3.05, 8.45, 1.9]}
  - name: alcove-west          # goal alcove in room B, opening y in [1.0, 2.1]
    wall: {along_x: 16, from: 0, to: 3, openings: [[1.0, 2.1]]}
  - name: alcove-north
    wall: {along_y: 3, from: 16, to: 20}

robots:
  - name: f1                   # tall, narrow
    steering: holonomic
    max_speed: 1.0
    max_yaw_rate: 1.0
    initial: [2, 2, 0]
    shapes:
      - {part: body, box: [1.2, 0.8, 2.2], at: [0, 0]}      # z 0..2.2
      - {part: forks, box: [1.0, 0.6, 0.1], at: [1.1, 0]}   # x 0.6..1.6, z 0..0.1
  - name: f2                   # low, wide
    steering: holonomic
    max_speed: 1.0
    max_yaw_rate: 1.0
    initial: [5, 5, pi/2]
    shapes:
      - {part: body, box: [1.6, 1.3, 1.5], at: [0, 0]}      # z 0..1.5
      - {part: forks, box: [1.2, 0.8, 0.1], at: [1.4, 0]}   # x 0.8..2.0, z 0..0.1

objects:
  - name: fb                   # flat box, under the beam
    initial: [3, 8.5, 0]
    shapes:
      - {box: [1.0, 0.8, 0.3], at: [0, 0]}
  - name: bb                   # big box, in front of the door
    initial: [9.0, 5.0, 0]
    shapes:
      - {box: [1.2, 1.2, 1.0], at: [0, 0]}

grasps:                        # F1 cannot take BB: it would overlap F1's body
  - {robot: f2, object: bb, object_in_robot: [1.45, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f2, object: fb, object_in_robot: [1.45, 0, 0], both_ends: true, overlap_parts: [forks]}
  - {robot: f1, object: fb, object_in_robot: [1.15, 0, 0], both_ends: true, overlap_parts: [forks]}

regions:
  - {name: goal, x: [17.5, 19.5], y: [0.5, 2.5]}
  - {name: room-a, x: [0.1, 9.9], y: [0.1, 9.9]}
  - {name: room-b, x: [10.1, 19.9], y: [0.1, 9.9]}
  - {name: alcove, x: [16.1, 19.9], y: [0.1, 2.9]}

named_configurations:
  f1-initial: [2, 2, 0]
  f2-initial: [5, 5, pi/2]
