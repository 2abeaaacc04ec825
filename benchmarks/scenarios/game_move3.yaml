# Move 3 of a full game: to square 2, reaching around the 2 pieces already placed.
objects:
  - { name: placed0, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2800, -0.2800] }
  - { name: placed1, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.3360, -0.2300] }
  - { name: next, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2000, 0.2000] }
request: { type: move_to, object: next, target: [0.2300, -0.3360], rest: settle, time_limit: 30 }
