# B7 — the environment as an OctoMap: B1 (two rooms, relay; the paper's Fig. 2) with the walls, beam and
# alcove given as an OctoMap of 5 cm voxels made from points sampled on the surfaces of B1's primitives
# (`asymov bench-octomap problems/b1/scene.yaml -o problems/b7/b1-environment.bt`), instead of the
# primitives. Same robots, boxes, grasps, regions and goal; domain/problem are B1's. `asymov bench`
# also re-validates every B7 plan against the exact primitives of problems/b1/scene.yaml.
# Spec: ../../docs/benchmarks.md "B7"; format: ../../docs/scene-format.md.
format: 1
name: b7-two-rooms-relay-octomap
bounds: {x: [0, 20], y: [0, 10]}

obstacles:
  - name: environment          # walls, door, beam and alcove of B1 as occupied voxels (world frame)
    shapes:
      - {octomap: b1-environment.bt, at: [0, 0, 0]}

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
