# Random clutter of 16 pieces out of the arm's way; the next piece goes to the centre square.
objects:
  - { name: clutter0, shape: cylinder, radius: 0.0185, height: 0.030, position: [-0.4866, -0.3119] }
  - { name: clutter1, shape: cylinder, radius: 0.0185, height: 0.030, position: [-0.3342, 0.6375] }
  - { name: clutter2, shape: cylinder, radius: 0.0185, height: 0.030, position: [-0.1003, -0.5911] }
  - { name: clutter3, shape: cylinder, radius: 0.0185, height: 0.030, position: [-0.7581, 0.2585] }
  - { name: clutter4, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.6220, -0.4720] }
  - { name: clutter5, shape: cylinder, radius: 0.0185, height: 0.030, position: [-0.9005, -0.2714] }
  - { name: clutter6, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2201, -0.8659] }
  - { name: clutter7, shape: cylinder, radius: 0.0185, height: 0.030, position: [-0.4487, -0.4098] }
  - { name: clutter8, shape: cylinder, radius: 0.0185, height: 0.030, position: [-0.2718, 0.6161] }
  - { name: clutter9, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.5423, 0.3053] }
  - { name: clutter10, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.5602, -0.5789] }
  - { name: clutter11, shape: cylinder, radius: 0.0185, height: 0.030, position: [-0.7100, -0.2956] }
  - { name: clutter12, shape: cylinder, radius: 0.0185, height: 0.030, position: [-0.1568, -0.5520] }
  - { name: clutter13, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.7385, -0.3613] }
  - { name: clutter14, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.5804, 0.3460] }
  - { name: clutter15, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2250, -0.6958] }
  - { name: next, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2000, 0.2000] }
request: { type: move_to, object: next, target: [0.2300, -0.2300], rest: settle, time_limit: 30 }
