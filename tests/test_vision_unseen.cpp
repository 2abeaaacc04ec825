// What the board reader cannot see it calls `unknown`, never empty: an empty square under the
// arm, a piece washed out by glare. And the thesis's camera, on top of the mast, looking at the
// board obliquely, reads as the one above does. Truth is how each scene was made.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "manip/vision/random_board.hpp"
#include "test_support.hpp"
#include "vision_scenes.hpp"

namespace manip::vision {
namespace {

using ::testing::HasSubstr;

CameraCalibration mastCamera() {
  return CameraCalibration::load((test::sourceDir() / "config/handeye_mast_camera.yaml").string());
}

// The Hand/Eye arm with its forearm lying over square 4 (the centre) and its hand over square 1.
std::vector<Box> armOverTheCentre() {
  // Shoulder -40 deg, elbow -20 deg: the forearm runs from (0.166, -0.139) towards the board's
  // far side, over the middle square.
  return handEyeArm({-40 * M_PI / 180, -20 * M_PI / 180, 0.0});
}

struct UnseenSquares : ::testing::Test {
  CameraCalibration calibration = handEyeCamera();
  TableRenderer renderer{calibration};
  BoardReader reader{calibration};
  Scene scene = pieces(calibration, {{PieceColour::blue, calibration.board.square(0)},
                                     {PieceColour::green, calibration.board.square(2)},
                                     {PieceColour::blue, calibration.board.square(6)}});
};

TEST_F(UnseenSquares, TheArmsPoseInTheTestCoversTheCentreSquare) {
  // The test's premise, from the link boxes alone: the forearm's footprint holds square 4's
  // centre, and no piece.
  const std::vector<Box> arm = armOverTheCentre();
  const Eigen::Vector2d centre = calibration.board.square(4);
  const Eigen::Vector3d local = arm[1].pose.inverse() * Eigen::Vector3d(centre.x(), centre.y(), 0);
  EXPECT_LT(std::abs(local.x()), arm[1].size.x() / 2);
  EXPECT_LT(std::abs(local.y()), arm[1].size.y() / 2);
}

TEST_F(UnseenSquares, AnEmptySquareUnderTheArmIsUnknownNotEmpty) {
  for (const Box& link : armOverTheCentre()) scene.table.boxes.push_back(link);
  const cv::Mat image = renderer.render(scene.table);
  const BoardReading reading = reader.read(image);
  ASSERT_TRUE(reading.ok) << reading.failure;
  // The forearm and the hand lie over the empty squares 7, 4 and 1.
  for (int square : {1, 4, 7}) EXPECT_EQ(reading.squares[square], PieceColour::unknown) << square;
  EXPECT_THAT(reading.notes, ::testing::Contains(HasSubstr("square 4 unknown")));
  // The squares the arm leaves in view are read as made.
  for (int square : {0, 2, 6}) EXPECT_EQ(reading.squares[square], scene.squares[square]);
  for (int square : {3, 5, 8}) EXPECT_EQ(reading.squares[square], PieceColour::none) << square;
  if (HasFailure()) saveForInspection("unseen_arm", reader.annotate(image, reading));
}

TEST_F(UnseenSquares, TheSameBoardWithoutTheArmHasNoUnknownSquare) {
  // The control: what makes square 4 unknown above is the arm, not the board.
  const BoardReading reading = reader.read(renderer.render(scene.table));
  EXPECT_TRUE(readsAsMade(reading, scene.squares, scene.pieces, 0.005));
}

TEST_F(UnseenSquares, APieceWashedOutByGlareIsNeverReadAsAnEmptySquare) {
  // A glare spot centred on the piece on square 2, strong enough to take most of its colour.
  const cv::Vec3d at =
      toCv(calibration.table_to_image) *
      cv::Vec3d(calibration.board.square(2).x(), calibration.board.square(2).y(), 1.0);
  for (double strength : {0.7, 0.85, 0.95, 1.0}) {
    Variation glare;
    glare.glare.push_back({{at[0] / at[2], at[1] / at[2]}, 30.0, strength});
    const BoardReading reading = reader.read(renderer.render(scene.table, glare));
    ASSERT_TRUE(reading.ok) << reading.failure;
    EXPECT_THAT(reading.squares[2], ::testing::AnyOf(PieceColour::green, PieceColour::unknown))
        << "glare strength " << strength << ": read " << toString(reading.squares[2]);
    // At full strength the piece's colour is gone: the square cannot be green, only unknown.
    if (strength == 1.0) {
      EXPECT_EQ(reading.squares[2], PieceColour::unknown);
    }
  }
}

TEST(MastCamera, ReadsSeededRandomBoardsObliquely) {
  const CameraCalibration calibration = mastCamera();
  const TableRenderer renderer(calibration);
  const BoardReader reader(calibration);
  std::mt19937 rng(11);
  const VariationLimits limits;
  int unknown = 0;
  for (int frame = 0; frame < 25; ++frame) {
    const RandomBoard board = randomBoard(rng, calibration);
    const Variation variation = randomVariation(rng, limits, calibration.width, calibration.height);
    const BoardReading reading = reader.read(renderer.render(board.scene, variation));
    ASSERT_TRUE(reading.ok) << reading.failure;
    // As made, or unknown (a glare over it) but then rarely: the bench's target is under 2%.
    for (int s = 0; s < 9; ++s) {
      unknown += reading.squares[s] == PieceColour::unknown;
      if (reading.squares[s] != PieceColour::unknown) {
        EXPECT_EQ(reading.squares[s], board.squares[s]) << "frame " << frame << ", square " << s;
      }
    }
    // Every piece on the board within 5 mm (a piece off it may be out of view).
    for (const TruePiece& truth : board.pieces) {
      if (truth.square < 0) continue;
      double nearest = 1e9;
      for (const PieceReading& p : reading.pieces)
        if (p.colour == truth.colour)
          nearest = std::min(nearest, (p.position - truth.position).norm());
      if (reading.squares[truth.square] != PieceColour::unknown) {
        EXPECT_LT(nearest, 0.005) << "frame " << frame << ", square " << truth.square;
      }
    }
  }
  EXPECT_LE(unknown, 4) << "of 225 squares";
}

TEST(MastCamera, APieceInFrontHidesPartOfTheSquareBehindItAndBothRead) {
  // From the mast, a piece on square 4 stands in front of the near edge of square 1, the next
  // square along the camera's line of sight: square 1 empty, then with a piece, is read as made.
  const CameraCalibration calibration = mastCamera();
  const TableRenderer renderer(calibration);
  const BoardReader reader(calibration);
  for (bool behind : {false, true}) {
    std::vector<std::pair<PieceColour, Eigen::Vector2d>> at{
        {PieceColour::green, calibration.board.square(4)}};
    if (behind) at.push_back({PieceColour::blue, calibration.board.square(1)});
    const Scene scene = pieces(calibration, at);
    const BoardReading reading = reader.read(renderer.render(scene.table));
    EXPECT_TRUE(readsAsMade(reading, scene.squares, scene.pieces, 0.005)) << "behind " << behind;
  }
}

}  // namespace
}  // namespace manip::vision
