# The six-axis arm over an empty table: a joint goal across the workspace.
arm: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
objects:
  - { name: table, shape: box, size: [1.6, 1.6, 0.026], position: [0.0, 0.0, -0.030], movable: false }
request: { type: move_joints, joints: [1.8, -1.0, 1.4, -1.9, -1.5708, 0.5], time_limit: 30 }
