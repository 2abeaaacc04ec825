# Random clutter of 4 pieces out of the arm's way; the next piece goes to the centre square.
objects:
  - { name: clutter0, shape: cylinder, radius: 0.0185, height: 0.030, position: [-0.7279, -0.3562] }
  - { name: clutter1, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.5080, -0.5712] }
  - { name: clutter2, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.5726, 0.0268] }
  - { name: clutter3, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.5166, -0.2288] }
  - { name: next, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2000, 0.2000] }
request: { type: move_to, object: next, target: [0.2300, -0.2300], rest: settle, time_limit: 30 }
