# From the spawn point to square 4 of an empty board.
objects:
  - { name: next, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2000, 0.2000] }
request: { type: move_to, object: next, target: [0.2300, -0.2300], rest: settle, time_limit: 30 }
