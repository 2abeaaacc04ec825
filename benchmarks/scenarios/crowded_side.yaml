# A crowded board: squares [1, 0, 2, 4, 6, 8] taken, the next piece goes to square 3.
objects:
  - { name: placed1, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2800, -0.2800] }
  - { name: placed0, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.3360, -0.2300] }
  - { name: placed2, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2300, -0.3360] }
  - { name: placed4, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2300, -0.2300] }
  - { name: placed6, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2300, -0.1250] }
  - { name: placed8, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.1240, -0.2300] }
  - { name: next, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2000, 0.2000] }
request: { type: move_to, object: next, target: [0.2800, -0.1750], rest: settle, time_limit: 30 }
