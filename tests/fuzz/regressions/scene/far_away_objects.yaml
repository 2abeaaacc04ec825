# Found by fuzzing: objects 1e91 m away made the overlap grid's cell index overflow (undefined
# behaviour). They share the grid's border cells now.
objects:
  - { name: a, shape: cylinder, radius: 0.0185, height: 0.030, position: [1.11111e+91, -3] }
  - { name: b, shape: cylinder, radius: 0.0185, height: 0.030, position: [-9e18, -1e300] }
  - { name: c, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2, 0.2] }
request: { type: move_to, object: c, target: [0.23, -0.23] }
