objects:
  - { name: a, shape: cone, position: [0.2, 0.2] }
request: { type: move_to, object: a, target: [0.23, -0.23] }
