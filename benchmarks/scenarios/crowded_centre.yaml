# A crowded board: squares [0, 1, 2, 3, 5, 6] taken, the next piece goes to square 4.
objects:
  - { name: placed0, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.3360, -0.2300] }
  - { name: placed1, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2800, -0.2800] }
  - { name: placed2, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2300, -0.3360] }
  - { name: placed3, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2800, -0.1750] }
  - { name: placed5, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.1750, -0.2800] }
  - { name: placed6, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2300, -0.1250] }
  - { name: next, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2000, 0.2000] }
request: { type: move_to, object: next, target: [0.2300, -0.2300], rest: settle, time_limit: 30 }
