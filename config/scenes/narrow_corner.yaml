# Every square taken but square 2, the far corner, as a game left it (game 63 of
# `tictactoe --games 1000 --seed 11`, where the pieces were seen): the next piece must be set
# down beside the board and taken again on the other elbow branch (as in last_corner.yaml),
# and the way to that place passes between the arm's base and the row nearest it, with the
# elbow near its 150 deg limit. Here the piece on square 7 stands 2 mm nearer the base than
# its square's centre, and that closes the way: with `relocation.max_nudges: 0` the move fails
# with no_deliver_path, every set-down place unreachable. Nudged 5 mm outwards first (the
# Grasper's last resort: the objects nearest the base, each pushed a few millimetres away
# from it), it plans and runs (tests/test_relocation.cpp, AFarCornerPastACrowdedRow...).
objects:
  - { name: blue0, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.1278, -0.2346] }
  - { name: green1, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.3399, -0.2309] }
  - { name: blue2, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2293, -0.1292] }
  - { name: green3, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2807, -0.1760] }
  - { name: blue4, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.1788, -0.2812] }
  - { name: green5, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2293, -0.2296] }
  - { name: blue6, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.2779, -0.2813] }
  - { name: green7, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.1734, -0.1737] }
  - { name: next, shape: cylinder, radius: 0.0185, height: 0.030, position: [0.200, 0.200] }
request: { type: move_to, object: next, target: [0.230, -0.336], relocate: restore, time_limit: 60 }
