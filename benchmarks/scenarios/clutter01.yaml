# Random clutter of 1 pieces out of the arm's way; the next piece goes to the centre square.
objects:
  - { name: clutter0, shape: cylinder, radius: 0.0185, height: 0.030, position: [-0.3965, -0.5519] }
  - { name: next, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2000, 0.2000] }
request: { type: move_to, object: next, target: [0.2300, -0.2300], rest: settle, time_limit: 30 }
