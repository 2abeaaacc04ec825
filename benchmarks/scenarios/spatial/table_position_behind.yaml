# A position goal behind the base: the arm turns round; any tool orientation will do.
arm: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
objects:
  - { name: table, shape: box, size: [1.6, 1.6, 0.026], position: [0.0, 0.0, -0.030], movable: false }
request: { type: move_pose, position: [-0.35, 0.30, 0.25], time_limit: 30 }
