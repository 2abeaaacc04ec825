# The same shelf: the tool reaches under the lower board, pointing in.
arm: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
objects:
  - { name: table, shape: box, size: [1.6, 1.6, 0.026], position: [0.0, 0.0, -0.030], movable: false }
  - { name: side_left, shape: box, size: [0.30, 0.02, 0.80], position: [0.60, 0.26], movable: false }
  - { name: side_right, shape: box, size: [0.30, 0.02, 0.80], position: [0.60, -0.26], movable: false }
  - { name: back, shape: box, size: [0.02, 0.54, 0.80], position: [0.76, 0.0], movable: false }
  - { name: board_low, shape: box, size: [0.30, 0.48, 0.02], position: [0.60, 0.0, 0.30], movable: false }
  - { name: board_high, shape: box, size: [0.30, 0.48, 0.02], position: [0.60, 0.0, 0.60], movable: false }
request: { type: move_pose, position: [0.53, 0.0, 0.13], orientation: [0.0, 0.7071068, 0.0, 0.7071068], time_limit: 30 }
