# The thesis's camera: a pan-tilt webcam on top of the Hand/Eye's mast. Its lens sits at
# (0.03, 0, 0.60) m, on a head 6 cm forward of the mast's axis so that the mast stays out of
# view, and looks at (0.22, -0.20) on the table, 24.7 deg from straight down: obliquely, so a
# piece hides part of the square behind it. Image up is away from the base; the board fills the
# middle, about 800 pixels per metre. The homography is K [r1 r2 t] of that pose, scaled to
# h33 = 1. sim_camera renders through it and the board reader reads through it.
image: { width: 640, height: 480 }
intrinsics: { fx: 520, fy: 520, cx: 320, cy: 240 }
distortion: [0, 0, 0, 0, 0]
table_to_image:  # table (x, y) in metres to pixels
  - [-531.082607, -848.192038, 341.080658]
  - [-477.814937, 502.963091, 501.122573]
  - [0.536269, -0.564493, 1.0]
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
