# Two tall cabinets with a 0.24 m slot between them; the tool goes down the slot to 0.25 m
# above the table, pointing down.
arm: [1.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
objects:
  - { name: table, shape: box, size: [1.6, 1.6, 0.026], position: [0.0, 0.0, -0.030], movable: false }
  - { name: cabinet_left, shape: box, size: [0.40, 0.30, 0.60], position: [0.50, 0.27], movable: false }
  - { name: cabinet_right, shape: box, size: [0.40, 0.30, 0.60], position: [0.50, -0.27], movable: false }
request: { type: move_pose, position: [0.50, 0.0, 0.25], orientation: [1.0, 0.0, 0.0, 0.0], time_limit: 30 }
