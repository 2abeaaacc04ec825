# Every square taken but square 2, the corner farthest from the arm, and the next piece to go
# there: where many random games used to end. Square 2 is 407 mm from the base, and the wrist,
# 79.7 mm behind the piece, reaches 403 mm at most: the fingers must point outwards or along
# the board's edge. Squares 1, 4 and 5 leave 34 mm between them for a 37 mm piece, so it must
# come along the edge from beside square 8, fingers pointing along it, the elbow on the other
# side from where it is when the piece is taken at the spawn. A carried piece cannot change
# the arm's IK branch, and none of the neighbours can be pushed aside (the bracket would have
# to stand where the squares behind them are). With `relocate: aside` or `restore` the
# Grasper sets the piece down beside the board, takes it again on the other branch and pushes
# it in; the way home retraces the way in. With `relocation.max_staging_spots: 0` in the
# config's grasper section it fails with no_deliver_path, naming the pieces and spots tried.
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
