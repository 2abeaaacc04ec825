# The camera above the Hand/Eye table: 1.2 m over (0.025, 0), looking straight down, image right
# towards -y and image down towards -x (the board at the upper right, the arm's base below the
# middle), 600 pixels per metre on the table. sim_camera renders through it; the board reader
# reads through it. For a real camera, measure these (docs/formats.md#camera-calibration-files).
image: { width: 640, height: 480 }
intrinsics: { fx: 720, fy: 720, cx: 320, cy: 240 }
distortion: [0, 0, 0, 0, 0]
table_to_image:  # table (x, y) in metres to pixels
  - [0, -600, 320]
  - [-600, 0, 255]
  - [0, 0, 1]
board:  # the data sheet's board: square 0 at about (0.336, -0.230), square 4 in the middle
  centre: [0.230, -0.230]
  pitch: 0.075
  column_direction: [-0.70710678, -0.70710678]
  row_direction: [-0.70710678, 0.70710678]
  line_width: 0.006
pieces: { radius: 0.0185, height: 0.030 }
colours:  # OpenCV HSV: hue 0..179, saturation and value 0..255
  lines: { low: [145, 60, 50], high: [172, 255, 255] }
  blue: { low: [95, 45, 35], high: [125, 255, 255] }
  green: { low: [45, 45, 35], high: [85, 255, 255] }
