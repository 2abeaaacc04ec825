# Every square of the board taken but the centre, and the next piece to go there. The 38 mm
# between neighbouring pieces is narrower than the bracket: the move can only be made by first
# pushing a neighbour out of the way (relocate: aside), and, to leave the board as it was,
# pushing it back afterwards (relocate: restore). With relocate: never it fails.
objects:
  - { name: green0, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.336, -0.230] }
  - { name: blue1, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.280, -0.280] }
  - { name: green2, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.230, -0.336] }
  - { name: blue3, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.280, -0.175] }
  - { name: green5, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.175, -0.280] }
  - { name: blue6, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.230, -0.125] }
  - { name: green7, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.175, -0.175] }
  - { name: blue8, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.124, -0.230] }
  - { name: next, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.200, 0.200] }
request: { type: move_to, object: next, target: [0.230, -0.230], relocate: restore, time_limit: 90 }
