# Every square taken but square 2, the corner farthest from the arm, and the next piece to go
# there: where many random games end. Square 2 is 407 mm from the base, and the wrist, 79.7 mm
# behind the piece, reaches 403 mm at most: the fingers must point outwards or along the
# board's edge, so the piece can arrive only from the board's side. There squares 1, 4 and 5
# stand 71 mm apart, leaving 34 mm between them, less than a piece (37 mm). None of the three
# can be pushed aside: the bracket would have to stand where the squares behind them are
# (0, 3, 6, 7, 8), or reach from outside the board, out of reach. The Grasper's answer is
# no_deliver_path, with the pieces and spots it tried to push aside. The game can still fill
# the square when the centre piece has the mover's colour: the centre piece is pushed into
# square 2 (set `object: blue4` here) and the new piece goes to the centre.
objects:
  - { name: green0, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.336, -0.230] }
  - { name: blue1, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.280, -0.280] }
  - { name: green3, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.280, -0.175] }
  - { name: blue4, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.230, -0.230] }
  - { name: green5, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.175, -0.280] }
  - { name: blue6, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.230, -0.125] }
  - { name: green7, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.175, -0.175] }
  - { name: blue8, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.124, -0.230] }
  - { name: next, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.200, 0.200] }
request: { type: move_to, object: next, target: [0.230, -0.336], relocate: restore, time_limit: 60 }
