# A bar across the front of the arm, 0.40 m above the table on two posts, with a roof behind
# it; the goal is under the roof, pointing away from the arm.
arm: [1.5708, -1.5708, 1.5708, -1.5708, -1.5708, 0.0]
objects:
  - { name: table, shape: box, size: [1.6, 1.6, 0.026], position: [0.0, 0.0, -0.030], movable: false }
  - { name: post_left, shape: box, size: [0.04, 0.04, 0.40], position: [0.45, 0.40], movable: false }
  - { name: post_right, shape: box, size: [0.04, 0.04, 0.40], position: [0.45, -0.40], movable: false }
  - { name: bar, shape: box, size: [0.04, 0.84, 0.04], position: [0.45, 0.0, 0.40], movable: false }
  - { name: roof, shape: box, size: [0.40, 0.84, 0.02], position: [0.67, 0.0, 0.44], movable: false }
request: { type: move_pose, position: [0.62, 0.0, 0.20], orientation: [0.0, 0.7071068, 0.0, 0.7071068], time_limit: 30 }
