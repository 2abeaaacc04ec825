# Boxes of several sizes on the table; the tool goes down between them, pointing down.
arm: [0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
objects:
  - { name: table, shape: box, size: [1.6, 1.6, 0.026], position: [0.0, 0.0, -0.030], movable: false }
  - { name: box1, shape: box, size: [0.12, 0.12, 0.30], position: [0.30, 0.45] , movable: false }
  - { name: box2, shape: box, size: [0.10, 0.20, 0.20], position: [0.50, 0.30], movable: false }
  - { name: box3, shape: box, size: [0.15, 0.15, 0.40], position: [0.15, 0.62], movable: false }
  - { name: box4, shape: cylinder, radius: 0.06, height: 0.35, position: [0.50, 0.55], movable: false }
  - { name: box5, shape: box, size: [0.20, 0.08, 0.25], position: [0.40, -0.20], movable: false }
  - { name: ball, shape: sphere, radius: 0.05, position: [0.60, 0.05], movable: false }
request: { type: move_pose, position: [0.38, 0.33, 0.10], orientation: [1.0, 0.0, 0.0, 0.0], time_limit: 30 }
