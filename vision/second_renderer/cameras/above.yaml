# The second renderer's camera above the Hand/Eye table (vision/second_renderer/): a USB camera
# on a boom, its lens 1.22 m over (0.105, 0.020), looking down at (0.160, -0.015) (2.6 deg off
# vertical) and turned 5 deg from the table's axes. Image up is about +x, image right about -y:
# the mast and the arm's base low in the middle, the board right of centre, the spawn point
# (0.2, 0.2) left of it. About 660 pixels to the metre on the table, a 43 deg wide view with
# mild barrel distortion. As a user would have measured it: intrinsics and distortion from
# calibrateCamera, the homography from the board's corners, the colours from a few frames.
# tests/test_second_renderer.cpp checks that it equals what the renderer draws through.
image: { width: 640, height: 480 }
intrinsics: { fx: 805, fy: 803.2, cx: 324.6, cy: 237.1 }
distortion: [-0.135, 0.062, 0.0006, -0.0004, -0.012]  # k1 k2 p1 p2 k3
table_to_image:  # table (x, y) in metres to undistorted pixels
  - [71.43743401, -667.6773226, 305.1954656]
  - [-649.4305406, -65.74968852, 341.5131827]
  - [0.03707885999, -0.02359563818, 1]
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
