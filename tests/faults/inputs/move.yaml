# The next piece at the spawn point, two pieces on the board; move it to the centre square.
arm: [0.0, 0.0, 0.0]
objects:
  - { name: blue1,  shape: cylinder, radius: 0.0185, height: 0.030, position: [0.200, 0.200] }
  - { name: green1, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.336, -0.230] }
  - { name: blue2,  shape: cylinder, radius: 0.0185, height: 0.030, position: [0.230, -0.125] }
request:
  type: move_to
  object: blue1
  target: [0.230, -0.230]
  rest: settle
  rest_state: [0.0, 0.0, 0.0]
  seed: 1
  time_limit: 60.0
