objects:
  - { name: a, shape: cylinder, radius: 0.0185, height: 0.03, position: [0.2, 0.2] }
request: { type: move_to, object: a, target: [0.23, -0.23], rest_state: [0.0, 9.0, 0.0] }
