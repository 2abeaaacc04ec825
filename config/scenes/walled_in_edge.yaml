# Every square taken but square 1, the middle of the far edge, and the next piece to go there:
# game 27 of `tictactoe --games 1000 --seed 11` (blue on 0, 2, 5 and 6, green on 3, 4, 7 and 8),
# with every piece at its square's centre; most spawn games that stop end so. Square 1 is
# 396 mm from the base. A hold there has the wrist 79.7 mm behind the piece: towards the
# base it stands on square 4, along the edge on square 0 or 2, and in the gaps between them
# the wrist or the forearm touches the pieces on squares 0, 2, 3, 4 or 5. Nor can those be
# pushed out of the way: the bracket would have to stand where other pieces are, or, for the
# piece on square 0, push it out past the arm's reach. So `manip plan` fails with
# no_deliver_state, naming the pushes it tried and the pieces it found no spot for
# (tests/test_relocation.cpp, TheWalledInEdgeNamesTheNeighboursThatCannotBeMoved). The game
# fills such a square only by pushing in a neighbour of the mover's colour, which fails here
# the same way.
objects:
  - { name: blue0, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.336, -0.230] }
  - { name: blue2, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.230, -0.336] }
  - { name: green3, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.280, -0.175] }
  - { name: green4, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.230, -0.230] }
  - { name: blue5, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.175, -0.280] }
  - { name: blue6, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.230, -0.125] }
  - { name: green7, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.175, -0.175] }
  - { name: green8, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.124, -0.230] }
  - { name: next, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.200, 0.200] }
request: { type: move_to, object: next, target: [0.280, -0.280], relocate: restore, time_limit: 30 }
