# A tool pose just above the table, tool pointing down (rotated pi about x).
arm: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
objects:
  - { name: table, shape: box, size: [1.6, 1.6, 0.026], position: [0.0, 0.0, -0.030], movable: false }
request: { type: move_pose, position: [0.45, -0.25, 0.12], orientation: [1.0, 0.0, 0.0, 0.0], time_limit: 30 }
