// The board reader on rendered frames whose truth is known from how the scene was made: clean
// and varied frames, the arm hiding lines and part of a piece, lines worn away or missing,
// glare, clutter; bad images (blank, wrong size, no board) refused with the reason; the
// calibration file's checks.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "manip/vision/random_board.hpp"
#include "test_support.hpp"
#include "vision_scenes.hpp"

namespace manip::vision {
namespace {

using ::testing::HasSubstr;

struct Vision : ::testing::Test {
  CameraCalibration calibration = handEyeCamera();
  TableRenderer renderer{calibration};
  BoardReader reader{calibration};
  // A few pieces on the board, two off it (one at the spawn point), one near the image's edge.
  Scene scene =
      pieces(calibration,
             {{PieceColour::blue, calibration.board.square(0)},
              {PieceColour::green, calibration.board.square(4) + Eigen::Vector2d(0.008, -0.004)},
              {PieceColour::blue, calibration.board.square(5) + Eigen::Vector2d(-0.006, 0.007)},
              {PieceColour::green, calibration.board.square(7)},
              {PieceColour::green, {0.200, 0.200}},
              {PieceColour::blue, {-0.250, 0.300}}});
};

TEST_F(Vision, CalibrationPoseReproducesTheHomography) {
  const CameraPose pose = poseFromCalibration(calibration);
  const cv::Matx33d h = planeToImage(toCv(calibration.intrinsics), pose, 0.0);
  const cv::Matx33d given = toCv(calibration.table_to_image);
  for (const Eigen::Vector2d& p : {Eigen::Vector2d(0.23, -0.23), Eigen::Vector2d(-0.3, 0.35)}) {
    const cv::Vec3d a = h * cv::Vec3d(p.x(), p.y(), 1), b = given * cv::Vec3d(p.x(), p.y(), 1);
    EXPECT_NEAR(a[0] / a[2], b[0] / b[2], 1e-6);
    EXPECT_NEAR(a[1] / a[2], b[1] / b[2], 1e-6);
  }
  EXPECT_NEAR(pose.translation[2], 1.2, 1e-9);  // the camera is 1.2 m above the table
}

TEST_F(Vision, ReadsACleanFrameToAMillimetre) {
  const BoardReading reading = reader.read(renderer.render(scene.table));
  EXPECT_TRUE(readsAsMade(reading, scene.squares, scene.pieces, 0.001));
  EXPECT_EQ(reading.lines_found, 4);
  EXPECT_LT(reading.board_fit_mm, 0.5);
  EXPECT_GT(reading.confidence, 0.95);
  for (const PieceReading& p : reading.pieces)
    EXPECT_EQ(p.square, trueSquare(calibration.board, p.position));
}

TEST_F(Vision, ReadsSeededRandomBoardsInVariedLight) {
  std::mt19937 rng(7);
  for (int frame = 0; frame < 25; ++frame) {
    const RandomBoard board = randomBoard(rng, calibration);
    const Variation variation = randomVariation(rng, {}, calibration.width, calibration.height);
    const BoardReading reading = reader.read(renderer.render(board.scene, variation));
    EXPECT_TRUE(readsAsMade(reading, board.squares, board.pieces, 0.005)) << "frame " << frame;
  }
}

TEST_F(Vision, TheArmHidingLinesAndPartOfAPieceStillReads) {
  // The forearm lies across the board between squares 3/4 and 6/7, 5 cm above the table, over
  // two lines and over the edge of the piece on square 7.
  Box forearm;
  forearm.pose = Eigen::Translation3d(0.187, -0.153, 0.048) *
                 Eigen::AngleAxisd(-M_PI / 4, Eigen::Vector3d::UnitZ());
  forearm.size = {0.188, 0.040, 0.048};
  scene.table.boxes.push_back(forearm);
  Variation light;
  light.noise_sigma = 3;
  light.blur_sigma = 0.7;
  const cv::Mat image = renderer.render(scene.table, light);
  const BoardReading reading = reader.read(image);
  EXPECT_TRUE(readsAsMade(reading, scene.squares, scene.pieces, 0.005));
  EXPECT_EQ(reading.lines_found, 4);
  EXPECT_THAT(reading.notes, ::testing::Contains(HasSubstr("hidden")));
  if (HasFailure()) saveForInspection("arm", reader.annotate(image, reading));
}

TEST_F(Vision, AWornLineAndAMissingLineStillRead) {
  // Half of one line worn away: the other half still places it.
  scene.table.line_drawn[0] = {0.0, 0.5};
  scene.table.line_drawn[3] = {0.3, 1.0};
  Variation light;
  light.noise_sigma = 3;
  BoardReading reading = reader.read(renderer.render(scene.table, light));
  EXPECT_TRUE(readsAsMade(reading, scene.squares, scene.pieces, 0.002));
  EXPECT_EQ(reading.lines_found, 4);
  EXPECT_GT(reading.confidence, 0.9);
  // A whole line gone: the squares come from the calibration, at lower confidence, and say so.
  scene.table.line_drawn[0] = {0.0, 0.0};
  reading = reader.read(renderer.render(scene.table, light));
  EXPECT_TRUE(readsAsMade(reading, scene.squares, scene.pieces, 0.002));
  EXPECT_EQ(reading.lines_found, 3);
  EXPECT_LE(reading.confidence, 0.5);
  EXPECT_THAT(reading.notes, ::testing::Contains(HasSubstr("found 3 of the 4 board lines")));
}

TEST_F(Vision, GlareOverTheBoardAndAPieceStillReads) {
  const cv::Matx33d h = toCv(calibration.table_to_image);
  const cv::Vec3d corner = h * cv::Vec3d(calibration.board.square(4).x() + 0.02,
                                         calibration.board.square(4).y() + 0.02, 1.0);
  Variation glare;
  glare.glare.push_back({{corner[0] / corner[2], corner[1] / corner[2]}, 35, 0.6});
  glare.noise_sigma = 4;
  const BoardReading reading = reader.read(renderer.render(scene.table, glare));
  EXPECT_TRUE(readsAsMade(reading, scene.squares, scene.pieces, 0.005));
}

TEST_F(Vision, ThePoseErrorOfTheCameraIsCorrectedByTheBoard) {
  Variation off;
  off.camera_turn = {0.004, -0.004, 0.003};  // about 0.25 deg each way
  off.camera_shift = {0.003, -0.003, 0.003};
  const BoardReading reading = reader.read(renderer.render(scene.table, off));
  EXPECT_TRUE(readsAsMade(reading, scene.squares, scene.pieces, 0.004));
  // Without the board's correction the same frame is centimetres off: the test can fail.
  const CameraPose truth =
      poseFromCalibration(calibration).perturbed(off.camera_turn, off.camera_shift);
  const cv::Matx33d seen = planeToImage(toCv(calibration.intrinsics), truth, 0.0);
  const cv::Vec3d p = toCv(calibration.table_to_image).inv() * (seen * cv::Vec3d(0.2, 0.2, 1.0));
  EXPECT_GT(std::hypot(p[0] / p[2] - 0.2, p[1] / p[2] - 0.2), 0.006);
}

TEST_F(Vision, PensAndClutterAreNotPieces) {
  Box pen;
  pen.pose =
      Eigen::Translation3d(0.05, -0.30, 0.0045) * Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ());
  pen.size = {0.13, 0.009, 0.009};
  pen.colour = palette::blue;
  scene.table.boxes.push_back(pen);
  pen.pose =
      Eigen::Translation3d(0.35, 0.05, 0.0045) * Eigen::AngleAxisd(-1.0, Eigen::Vector3d::UnitZ());
  pen.colour = palette::green;
  scene.table.boxes.push_back(pen);
  scene.table.cylinders.push_back({{0.35, 0.25}, 0.02, 0.003, {40, 40, 200}});  // a red disc
  BoardReading reading = reader.read(renderer.render(scene.table));
  EXPECT_TRUE(readsAsMade(reading, scene.squares, scene.pieces, 0.002));
  // manip-vision-bench --seed 3, frame 141: a green pen touching a green piece made one long
  // blob, refused as a pen, and the piece was missed. It is found now.
  // And seed 2, frame 33: the rounded end of a green pen, left after that fix's opening, was
  // read as a piece.
  auto benchmarkFrame = [&](unsigned seed, int wanted) {
    std::mt19937 rng(seed);
    for (int frame = 0; frame < wanted; ++frame) {
      randomBoard(rng, calibration);
      randomVariation(rng, {}, calibration.width, calibration.height);
    }
    RandomBoard board = randomBoard(rng, calibration);
    const Variation variation = randomVariation(rng, {}, calibration.width, calibration.height);
    return std::pair{board, renderer.render(board.scene, variation)};
  };
  auto [board, image] = benchmarkFrame(3, 141);
  reading = reader.read(image);
  EXPECT_TRUE(readsAsMade(reading, board.squares, board.pieces, 0.005));
  EXPECT_THAT(reading.notes, ::testing::Contains(HasSubstr("a pen?")));
  if (HasFailure()) saveForInspection("pen", reader.annotate(image, reading));
  std::tie(board, image) = benchmarkFrame(2, 33);
  reading = reader.read(image);
  EXPECT_TRUE(readsAsMade(reading, board.squares, board.pieces, 0.005));
  if (HasFailure()) saveForInspection("pen", reader.annotate(image, reading));
}

TEST_F(Vision, PiecesPushedTogetherAreSplit) {
  // Two green pieces touching and three blue ones in a row, as a sweep leaves them.
  const Scene together = pieces(calibration, {{PieceColour::green, {0.02, -0.36}},
                                              {PieceColour::green, {0.057, -0.36}},
                                              {PieceColour::blue, {-0.25, -0.30}},
                                              {PieceColour::blue, {-0.25, -0.263}},
                                              {PieceColour::blue, {-0.25, -0.226}}});
  Variation light;
  light.noise_sigma = 3;
  light.blur_sigma = 0.8;
  const cv::Mat image = renderer.render(together.table, light);
  const BoardReading reading = reader.read(image);
  EXPECT_TRUE(readsAsMade(reading, together.squares, together.pieces, 0.004));
  EXPECT_THAT(reading.notes, ::testing::Contains(HasSubstr("blob split")));
  EXPECT_LE(reading.confidence, 0.5);
  if (HasFailure()) saveForInspection("together", reader.annotate(image, reading));
}

TEST_F(Vision, BadImagesGiveTheReason) {
  const cv::Mat blank(calibration.height, calibration.width, CV_8UC3, cv::Scalar(120, 120, 120));
  BoardReading reading = reader.read(blank);
  EXPECT_FALSE(reading.ok);
  EXPECT_THAT(reading.failure, HasSubstr("blank"));
  EXPECT_EQ(reading.confidence, 0.0);

  reading = reader.read(cv::Mat(240, 320, CV_8UC3, cv::Scalar(0, 0, 0)));
  EXPECT_FALSE(reading.ok);
  EXPECT_THAT(reading.failure, HasSubstr("320 x 240 pixels but the calibration"));
  EXPECT_THAT(reading.failure, HasSubstr("640 x 480"));

  reading = reader.read(cv::Mat());
  EXPECT_THAT(reading.failure, HasSubstr("empty"));
  reading = reader.read(cv::Mat(calibration.height, calibration.width, CV_8UC1, cv::Scalar(0)));
  EXPECT_THAT(reading.failure, HasSubstr("expected 8-bit blue-green-red"));

  scene.table.board = false;  // pieces on a table without the board
  reading = reader.read(renderer.render(scene.table));
  EXPECT_FALSE(reading.ok);
  EXPECT_THAT(reading.failure, HasSubstr("no board lines found"));
  // The annotated image says so too (and has the image's size).
  const cv::Mat annotated = reader.annotate(blank, reader.read(blank));
  EXPECT_EQ(annotated.size(), blank.size());
}

TEST(CameraCalibration, BadFilesSayWhereAndWhat) {
  const test::TempDir dir;
  const std::string good = test::readFile(test::sourceDir() / "config/handeye_camera.yaml");
  auto expectError = [&](std::string text, const std::string& what) {
    const std::string file = dir.write("camera.yaml", text);
    try {
      CameraCalibration::load(file);
      ADD_FAILURE() << "no error for " << what;
    } catch (const ConfigError& e) {
      EXPECT_THAT(e.what(), HasSubstr(what));
      EXPECT_THAT(e.what(), HasSubstr(file + ":"));
    }
  };
  auto replaced = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
  };
  expectError(replaced("  - [0, 0, 1]\n", ""), "must be 3 rows of 3 numbers");
  expectError(replaced("fx: 720", "fx: -720"), "intrinsics 'fx'");
  expectError(replaced("[-600, 0, 255]", "[-600, 0, 2550]"), "outside the 640 x 480 image");
  expectError(replaced("pitch: 0.075", "pitch: 0.075\n  colour: pink"), "unknown");
  expectError(replaced("high: [172, 255, 255]", "high: [190, 255, 255]"), "hue must be");
  expectError(replaced("row_direction: [-0.70710678, 0.70710678]", "row_direction: [1, 1]"),
              "perpendicular");
  expectError("", "empty");
  const std::string file = dir.write("camera.yaml", replaced("  - [0, 0, 1]\n", ""));
  try {
    CameraCalibration::load(file);
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.line(), 9) << e.what();  // table_to_image, where the third row is missing
  }
}

}  // namespace
}  // namespace manip::vision
