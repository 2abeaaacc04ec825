# The second renderer's camera on the mast (vision/second_renderer/): a webcam on a pan-tilt
# head on top of the 566.5 mm mast, the head's pan axis on the mast's axis (-0.03, 0), the lens
# 3.5 cm out from it towards the board and 0.622 m above the table, at (-0.003, -0.023). It looks
# obliquely down (64 deg) at the board's centre, panned 40 deg towards -y, with 1.5 deg of roll:
# a 54 deg wide view with the stronger barrel distortion of a webcam. A corner of the mast's top
# shows at the bottom of the image. As a user would have measured it: intrinsics and distortion
# from calibrateCamera, the homography from the board's corners, the colours from a few frames.
# tests/test_second_renderer.cpp checks that it equals what the renderer draws through.
image: { width: 640, height: 480 }
intrinsics: { fx: 628, fy: 626.4, cx: 318.2, cy: 243.5 }
distortion: [-0.17, 0.04, -0.0007, 0.0005, -0.004]  # k1 k2 p1 p2 k3
table_to_image:  # table (x, y) in metres to undistorted pixels
  - [-518.6940936, -1040.799036, 288.117589]
  - [-650.7958017, 510.3680968, 558.5689813]
  - [0.5954924644, -0.5020818817, 1]
board:  # the data sheet's board: square 4 at (0.230, -0.230), 75 mm pitch, turned 45 deg
  centre: [0.230, -0.230]
  pitch: 0.075
  column_direction: [-0.70710678, -0.70710678]
  row_direction: [-0.70710678, 0.70710678]
  line_width: 0.006
pieces: { radius: 0.0185, height: 0.030 }
colours:  # OpenCV HSV, from the spread in this camera's frames with a margin
  lines: { low: [135, 40, 40], high: [175, 255, 255] }
  blue: { low: [100, 50, 40], high: [125, 255, 255] }
  green: { low: [45, 35, 35], high: [78, 255, 255] }
