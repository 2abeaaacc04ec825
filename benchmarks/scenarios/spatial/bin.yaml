# An open bin on the table (walls 0.20 m high, 0.30 m square inside); the tool reaches down
# into it, pointing down.
arm: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
objects:
  - { name: table, shape: box, size: [1.6, 1.6, 0.026], position: [0.0, 0.0, -0.030], movable: false }
  - { name: bin_near, shape: box, size: [0.02, 0.34, 0.20], position: [0.29, -0.35], movable: false }
  - { name: bin_far, shape: box, size: [0.02, 0.34, 0.20], position: [0.61, -0.35], movable: false }
  - { name: bin_left, shape: box, size: [0.28, 0.02, 0.20], position: [0.45, -0.19], movable: false }
  - { name: bin_right, shape: box, size: [0.28, 0.02, 0.20], position: [0.45, -0.51], movable: false }
request: { type: move_pose, position: [0.45, -0.35, 0.10], orientation: [1.0, 0.0, 0.0, 0.0], time_limit: 30 }
