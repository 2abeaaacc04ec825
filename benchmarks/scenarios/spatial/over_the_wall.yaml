# A low wall across the table in front of the arm; the goal is on its far side, low, pointing
# down: the arm reaches over.
arm: [-1.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
objects:
  - { name: table, shape: box, size: [1.6, 1.6, 0.026], position: [0.0, 0.0, -0.030], movable: false }
  - { name: wall, shape: box, size: [0.70, 0.03, 0.30], position: [0.50, 0.0], movable: false }
request: { type: move_pose, position: [0.45, 0.20, 0.10], orientation: [1.0, 0.0, 0.0, 0.0], time_limit: 30 }
