# The end of a full game: sweep the nine pieces off the board.
objects:
  - { name: placed0, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2800, -0.2800] }
  - { name: placed1, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.3360, -0.2300] }
  - { name: placed2, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2300, -0.3360] }
  - { name: placed3, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2800, -0.1750] }
  - { name: placed4, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.1750, -0.2800] }
  - { name: placed5, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2300, -0.2300] }
  - { name: placed6, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2300, -0.1250] }
  - { name: placed7, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.1240, -0.2300] }
  - { name: placed8, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.1750, -0.1750] }
request: { type: sweep, sweep_start: 1.5708, sweep_angle: -3.1416, time_limit: 30 }
