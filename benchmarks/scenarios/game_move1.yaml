# Move 1 of a full game: to square 1, reaching around the 0 pieces already placed.
objects:
  - { name: next, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2000, 0.2000] }
request: { type: move_to, object: next, target: [0.2800, -0.2800], rest: settle, time_limit: 30 }
