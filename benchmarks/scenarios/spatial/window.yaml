# A wall in front of the arm with a square window (0.23 m wide, 0.24 m high); the goal is behind it, pointing
# through the window.
arm: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
objects:
  - { name: table, shape: box, size: [1.6, 1.6, 0.026], position: [0.0, 0.0, -0.030], movable: false }
  - { name: wall_left, shape: box, size: [0.03, 0.48, 0.90], position: [0.62, 0.36], movable: false }
  - { name: wall_right, shape: box, size: [0.03, 0.48, 0.90], position: [0.62, -0.36], movable: false }
  - { name: wall_below, shape: box, size: [0.03, 0.23, 0.30], position: [0.62, 0.0], movable: false }
  - { name: wall_above, shape: box, size: [0.03, 0.23, 0.36], position: [0.62, 0.0, 0.54], movable: false }
request: { type: move_pose, position: [0.70, 0.0, 0.45], orientation: [0.0, 0.7071068, 0.0, 0.7071068], time_limit: 30 }
