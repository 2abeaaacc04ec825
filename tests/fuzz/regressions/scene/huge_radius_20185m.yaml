# Move 8 of a full game: to square 8, reaching around the 7 pieces already placed.
objects:
  - { name: placed0, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2800, -0.2800] }
  - { name: placed1, shape: cylinder, radius: 020185, height: 0.030, position: [0.3360, -0.2300] }
  - { name: placed2, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2300, -0.3360] }
  - { name: placed3, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2800, -0.1750] }
  - { name: placed4, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.1750, -0.2800] }
  - { name: placed5, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2300, -0.2300] }
  - { name: placed6, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2300, -0.1250] }
  - { name: next, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2000, 0.2000] }
request: { type: move_to, object: next, target: [0.1240, -0.2300], rest: settle, time_limit: 30 }
