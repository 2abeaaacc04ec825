// `manip calibrate-camera` on images made through a known camera: a chessboard in several poses
// and the board's '#' on the table, each drawn through the camera's own projection and lens
// distortion at sub-pixel accuracy. What the command writes is compared with that camera.
#include <gtest/gtest.h>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "manip/camera.hpp"
#include "test_support.hpp"

namespace manip {
namespace {

// The camera every image is made with: fx and fy differ, the principal point is off-centre,
// and the barrel distortion moves the board's far ends by about 8 pixels.
const cv::Matx33d kK(610, 0, 322, 0, 600, 236, 0, 0, 1);
const cv::Vec<double, 5> kDistortion(-0.22, 0.08, 0.0012, -0.0008, -0.01);
const cv::Size kSize(640, 480);
const cv::Size kPattern(9, 6);  // inner corners
constexpr double kSquare = 0.025;
constexpr int kShift = 8;  // fillPoly's sub-pixel bits
constexpr int kSuper = 8;  // fine pixels a pixel's side

struct Pose {
  cv::Vec3d rvec, tvec;
};

std::vector<cv::Point2d> project(const std::vector<cv::Point3d>& points, const Pose& pose) {
  std::vector<cv::Point2d> pixels;
  cv::projectPoints(points, pose.rvec, pose.tvec, kK, kDistortion, pixels);
  return pixels;
}

// The parallelogram from `corner` along `u` and `v` (z = 0), its sides cut into pieces so that
// their curved images are drawn curved.
std::vector<cv::Point3d> outline(cv::Point2d corner, cv::Point2d u, cv::Point2d v, int u_steps,
                                 int v_steps) {
  std::vector<cv::Point3d> points;
  const cv::Point2d sides[4] = {u, v, -u, -v};
  const int steps[4] = {u_steps, v_steps, u_steps, v_steps};
  for (int s = 0; s < 4; ++s) {
    for (int i = 0; i < steps[s]; ++i) {
      const cv::Point2d p = corner + sides[s] * (static_cast<double>(i) / steps[s]);
      points.emplace_back(p.x, p.y, 0.0);
    }
    corner += sides[s];
  }
  return points;
}

// The fraction of each pixel that `shapes` cover as the camera sees them from `pose`, blurred
// by `blur` pixels. Drawn kSuper times larger without antialiasing and averaged down, so that
// each pixel gets the area it sees: OpenCV's antialiased fill draws shapes about half a pixel
// larger each way, which would move the line ends and corners the tests check.
cv::Mat coverage(const std::vector<std::vector<cv::Point3d>>& shapes, const Pose& pose,
                 double blur) {
  cv::Mat fine(kSize.height * kSuper, kSize.width * kSuper, CV_8UC1, cv::Scalar(0));
  for (const auto& shape : shapes) {
    std::vector<cv::Point> fixed;
    // Pixel x covers the fine pixels kSuper x to kSuper x + kSuper - 1: its centre is at
    // (x + 0.5) kSuper - 0.5 there.
    for (const cv::Point2d& p : project(shape, pose))
      fixed.emplace_back(cvRound(((p.x + 0.5) * kSuper - 0.5) * (1 << kShift)),
                         cvRound(((p.y + 0.5) * kSuper - 0.5) * (1 << kShift)));
    // One polygon a call: overlapping ones in one call would cancel where they cross.
    cv::fillPoly(fine, std::vector<std::vector<cv::Point>>{fixed}, cv::Scalar(255), cv::LINE_8,
                 kShift);
  }
  cv::Mat coarse;
  cv::resize(fine, coarse, kSize, 0, 0, cv::INTER_AREA);
  coarse.convertTo(coarse, CV_32F, 1.0 / 255);
  cv::GaussianBlur(coarse, coarse, cv::Size(0, 0), blur);
  return coarse;
}

// `ink` where `cover` is 1, `background` where it is 0, mixed in between, with a camera's
// noise (2 grey levels, the same every run).
cv::Mat paint(const cv::Mat& cover, const cv::Scalar& background, const cv::Scalar& ink) {
  cv::Mat noise(kSize, CV_32FC3);
  cv::RNG(12345).fill(noise, cv::RNG::NORMAL, 0, 2);
  cv::Mat image(kSize, CV_8UC3);
  for (int y = 0; y < kSize.height; ++y)
    for (int x = 0; x < kSize.width; ++x) {
      const double a = cover.at<float>(y, x);
      for (int c = 0; c < 3; ++c)
        image.at<cv::Vec3b>(y, x)[c] = cv::saturate_cast<uchar>(
            background[c] * (1 - a) + ink[c] * a + noise.at<cv::Vec3f>(y, x)[c]);
    }
  return image;
}

// A view of the chessboard with its middle at pixel `at`, `depth` metres away, turned by `turn`.
Pose chessboardPose(cv::Vec3d turn, cv::Point2d at, double depth) {
  cv::Matx33d r;
  cv::Rodrigues(turn, r);
  const cv::Vec3d middle((kPattern.width - 1) * kSquare / 2, (kPattern.height - 1) * kSquare / 2,
                         0);
  return {turn, kK.inv() * cv::Vec3d(at.x, at.y, 1) * depth - r * middle};
}

cv::Mat chessboardImage(const Pose& pose) {
  std::vector<std::vector<cv::Point3d>> squares;
  for (int y = -1; y < kPattern.height; ++y)
    for (int x = -1; x < kPattern.width; ++x) {
      if ((x + y + 2) % 2 != 0) continue;
      squares.push_back(outline({x * kSquare, y * kSquare}, {kSquare, 0}, {0, kSquare}, 8, 8));
      // Every square must be in the image, away from its edge: a test that drew boards off
      // the image would test nothing.
      for (const cv::Point2d& p : project(squares.back(), pose))
        EXPECT_TRUE(p.inside(cv::Rect2d(8, 8, kSize.width - 16, kSize.height - 16))) << p;
    }
  return paint(coverage(squares, pose, 0.8), cv::Scalar::all(225), cv::Scalar::all(30));
}

const std::vector<Pose>& trainingViews() {
  static const std::vector<Pose> views{chessboardPose({0, 0, 0}, {320, 240}, 0.55),
                                       chessboardPose({0.4, 0, 0.1}, {220, 170}, 0.55),
                                       chessboardPose({-0.4, 0, -0.1}, {420, 310}, 0.55),
                                       chessboardPose({0, 0.4, 0.2}, {200, 320}, 0.6),
                                       chessboardPose({0, -0.4, -0.2}, {440, 160}, 0.6),
                                       chessboardPose({0.3, 0.3, 0.5}, {230, 270}, 0.6),
                                       chessboardPose({-0.3, 0.3, -0.4}, {420, 250}, 0.6),
                                       chessboardPose({0.25, -0.35, 0.3}, {330, 180}, 0.5),
                                       chessboardPose({-0.35, -0.25, 0}, {300, 320}, 0.5)};
  return views;
}

// The camera over the table: 0.6 m above (0.22, -0.15), image right towards -y and image down
// towards -x, tilted a few degrees, so that the board is away from the image's middle.
Pose tablePose() {
  const cv::Matx33d base(0, -1, 0, -1, 0, 0, 0, 0, -1);
  cv::Matx33d tilt;
  cv::Rodrigues(cv::Vec3d(0.10, -0.07, 0.05), tilt);
  const cv::Matx33d r = tilt * base;
  Pose pose;
  cv::Rodrigues(r, pose.rvec);
  pose.tvec = -(r * cv::Vec3d(0.22, -0.15, 0.6));
  return pose;
}

const CameraCalibration& handEye() {
  static const CameraCalibration c =
      CameraCalibration::load((test::sourceDir() / "config/handeye_camera.yaml").string());
  return c;
}

cv::Point2d toPoint(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

cv::Matx33d toCv(const Eigen::Matrix3d& m) {
  cv::Matx33d out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) out(r, c) = m(r, c);
  return out;
}

// Line k of the board: its first end, and the vectors along it (3 pitches) and across it (one
// line width), as the data sheet's board is laid out (docs/formats.md).
std::array<cv::Point2d, 3> boardLine(int k) {
  const BoardMarks& b = handEye().board;
  const Eigen::Vector2d across = k < 2 ? b.row_direction : b.column_direction;
  const Eigen::Vector2d along = k < 2 ? b.column_direction : b.row_direction;
  const Eigen::Vector2d first =
      b.centre + (k % 2 ? 0.5 : -0.5) * b.pitch * across - 1.5 * b.pitch * along;
  return {toPoint(first), toPoint(3 * b.pitch * along), toPoint(b.line_width * across)};
}

cv::Mat boardImage() {
  std::vector<std::vector<cv::Point3d>> lines;
  for (int k = 0; k < 4; ++k) {
    const auto [first, along, across] = boardLine(k);
    lines.push_back(outline(first - across / 2, along, across, 60, 2));
  }
  // The shipped renderer's table and line colours (vision/table_renderer.hpp).
  return paint(coverage(lines, tablePose(), 0.7), cv::Scalar(172, 192, 206),
               cv::Scalar(150, 50, 215));
}

// Where the true camera sees the ends of the board's lines, in the documented order.
std::vector<cv::Point2d> trueLineEnds() {
  std::vector<cv::Point3d> ends;
  for (int k = 0; k < 4; ++k) {
    const auto [first, along, across] = boardLine(k);
    ends.emplace_back(first.x, first.y, 0);
    ends.emplace_back(first.x + along.x, first.y + along.y, 0);
  }
  return project(ends, tablePose());
}

std::string lineEndsText(const std::vector<cv::Point2d>& ends) {
  std::string text;
  for (const cv::Point2d& p : ends)
    text += cv::format("%s%.2f,%.2f", text.empty() ? "" : ",", p.x, p.y);
  return text;
}

// The 16 corners of the board's squares on the table.
std::vector<Eigen::Vector2d> squareCorners() {
  const BoardMarks& b = handEye().board;
  std::vector<Eigen::Vector2d> corners;
  for (double row : {-1.5, -0.5, 0.5, 1.5})
    for (double col : {-1.5, -0.5, 0.5, 1.5})
      corners.push_back(b.centre + b.pitch * (col * b.column_direction + row * b.row_direction));
  return corners;
}

// The largest distance between where `c` sees the 16 corners of the board's squares (its
// table_to_image, then its lens's distortion) and where the true camera sees them: in the image
// as taken, so that a measured lens's slightly different undistorted frame is no error.
double worstCornerError(const CameraCalibration& c) {
  std::vector<cv::Point3d> rays, table;
  for (const Eigen::Vector2d& p : squareCorners()) {
    const Eigen::Vector3d ray = c.intrinsics.inverse() * (c.table_to_image * p.homogeneous());
    rays.emplace_back(ray.x() / ray.z(), ray.y() / ray.z(), 1.0);
    table.emplace_back(p.x(), p.y(), 0.0);
  }
  std::vector<cv::Point2d> seen;
  cv::projectPoints(rays, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), toCv(c.intrinsics),
                    std::vector<double>(c.distortion.begin(), c.distortion.end()), seen);
  const std::vector<cv::Point2d> truth = project(table, tablePose());
  double worst = 0;
  for (size_t i = 0; i < seen.size(); ++i) worst = std::max(worst, cv::norm(seen[i] - truth[i]));
  return worst;
}

class CalibrateCamera : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(cv::imwrite(board(), boardImage()));
    for (const cv::Point2d& p : trueLineEnds())
      ASSERT_TRUE(p.inside(cv::Rect2d(20, 20, kSize.width - 40, kSize.height - 40))) << p;
  }
  std::string board() const { return (dir.path() / "board.png").string(); }
  std::string output() const { return (dir.path() / "out.yaml").string(); }
  // The shipped calibration with the true camera's lens: the board marks and colours of the
  // data sheet, and a table_to_image for another camera (1.2 m up, straight down).
  std::string trueLens() const {
    std::string text = test::readFile(test::sourceDir() / "config/handeye_camera.yaml");
    const std::string k = "intrinsics: { fx: 720, fy: 720, cx: 320, cy: 240 }";
    const std::string d = "distortion: [0, 0, 0, 0, 0]";
    EXPECT_NE(text.find(k), std::string::npos);
    EXPECT_NE(text.find(d), std::string::npos);
    text.replace(text.find(k), k.size(), "intrinsics: { fx: 610, fy: 600, cx: 322, cy: 236 }");
    text.replace(text.find(d), d.size(), "distortion: [-0.22, 0.08, 0.0012, -0.0008, -0.01]");
    return dir.write("true_lens.yaml", text);
  }
  test::CommandResult run(const std::string& options) const {
    return test::runCommand((test::binaryDir() / "bin/manip-vision").string() +
                            " calibrate-camera " + options);
  }
  std::string blank(const std::string& name, cv::Size size = kSize) const {  // no board
    const std::string file = (dir.path() / name).string();
    std::filesystem::create_directories(std::filesystem::path(file).parent_path());
    EXPECT_TRUE(cv::imwrite(file, cv::Mat(size, CV_8UC3, cv::Scalar::all(200))));
    return file;
  }
  test::CommandResult runWithTrueLens(const std::string& options) const {
    return run("--intrinsics " + trueLens() + " --board-image " + board() + " --output " +
               output() + " " + options);
  }
  test::TempDir dir;
};

TEST_F(CalibrateCamera, RecoversTheLensAndTheTableFromSyntheticImages) {
  const auto chess = dir.path() / "chess";
  blank("chess/blank.png");
  for (size_t v = 0; v < trainingViews().size(); ++v)
    ASSERT_TRUE(cv::imwrite((chess / cv::format("view%zu.png", v)).string(),
                            chessboardImage(trainingViews()[v])));
  dir.write("chess/notes.txt", "not an image, and not named like one: left alone\n");
  const std::string handeye = (test::sourceDir() / "config/handeye_camera.yaml").string();
  const auto result =
      run("--chessboard " + chess.string() + " --pattern 9x6 --square 0.025 " + "--board-image " +
          board() + " --template " + handeye + " --output " + output());
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("blank.png"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("9 of 10 images"), std::string::npos) << result.output;
  const CameraCalibration c = CameraCalibration::load(output());
  EXPECT_EQ(c.width, kSize.width);
  EXPECT_EQ(c.height, kSize.height);
  EXPECT_NEAR(c.intrinsics(0, 0), kK(0, 0), 0.01 * kK(0, 0));
  EXPECT_NEAR(c.intrinsics(1, 1), kK(1, 1), 0.01 * kK(1, 1));
  EXPECT_NEAR(c.intrinsics(0, 2), kK(0, 2), 0.01 * kK(0, 2));
  EXPECT_NEAR(c.intrinsics(1, 2), kK(1, 2), 0.01 * kK(1, 2));
  std::cout << cv::format("recovered fx %.3f fy %.3f cx %.3f cy %.3f (true 610 600 322 236)\n",
                          c.intrinsics(0, 0), c.intrinsics(1, 1), c.intrinsics(0, 2),
                          c.intrinsics(1, 2));

  // A view it has not seen, in the image's corner where the distortion is strongest: the
  // recovered lens, posed by solvePnP, must put the corners where the true camera sees them.
  const Pose unseen = chessboardPose({0.2, -0.2, 0.3}, {190, 145}, 0.6);
  std::vector<cv::Point3d> corners;
  for (int r = 0; r < kPattern.height; ++r)
    for (int col = 0; col < kPattern.width; ++col)
      corners.emplace_back(col * kSquare, r * kSquare, 0);
  const std::vector<cv::Point2d> truth = project(corners, unseen);
  const cv::Matx33d k = toCv(c.intrinsics);
  const std::vector<double> d(c.distortion.begin(), c.distortion.end());
  cv::Vec3d rvec, tvec;
  ASSERT_TRUE(cv::solvePnP(corners, truth, k, d, rvec, tvec));
  std::vector<cv::Point2d> again;
  cv::projectPoints(corners, rvec, tvec, k, d, again);
  double worst = 0;
  for (size_t i = 0; i < truth.size(); ++i) worst = std::max(worst, cv::norm(again[i] - truth[i]));
  EXPECT_LT(worst, 0.5);
  std::cout << cv::format("unseen view: worst corner %.3f px\n", worst);

  EXPECT_LT(worstCornerError(c), 1.0);
  std::cout << cv::format("board corners: worst %.3f px\n", worstCornerError(c));
  const std::string text = test::readFile(output());
  EXPECT_EQ(text.rfind("# Made by `manip calibrate-camera` on ", 0), 0u) << text;
  EXPECT_NE(text.find("RMS reprojection"), std::string::npos) << text;
}

TEST_F(CalibrateCamera, TableFromLineEndsGiven) {
  const std::vector<cv::Point2d> all = trueLineEnds();  // and each line's first end alone:
  for (const auto& ends : {all, std::vector<cv::Point2d>{all[0], all[2], all[4], all[6]}}) {
    const auto result = runWithTrueLens("--line-ends " + lineEndsText(ends));
    ASSERT_EQ(result.status, 0) << result.output;
    const double worst = worstCornerError(CameraCalibration::load(output()));
    EXPECT_LT(worst, 1.0);
    std::cout << cv::format("%zu ends given: worst corner %.3f px\n", ends.size(), worst);
  }
}

TEST_F(CalibrateCamera, TableFromLinesFoundInTheImage) {
  const auto result = runWithTrueLens("");
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("8 line ends found in"), std::string::npos) << result.output;
  const double worst = worstCornerError(CameraCalibration::load(output()));
  EXPECT_LT(worst, 1.0);
  std::cout << cv::format("lines found: worst corner %.3f px\n", worst);
}

class CalibrateCameraRefuses : public CalibrateCamera {
 protected:
  std::string chessboardRun(const std::string& chessboards) const {
    return "--chessboard " + chessboards + " --pattern 9x6 --square 0.025 --board-image " +
           board() + " --template " + trueLens() + " --output " + output();
  }
};

TEST_F(CalibrateCameraRefuses, AFileThatIsNotAnImage) {
  const std::string text = dir.write("notes.png", "a text file named like an image\n");
  auto result = run(chessboardRun(text));
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("notes.png' is not an image"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("--chessboard"), std::string::npos) << result.output;
  result = run("--intrinsics " + trueLens() + " --board-image " + text + " --output " + output());
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("--board-image: '" + text + "'"), std::string::npos)
      << result.output;
  EXPECT_FALSE(std::filesystem::exists(output()));
}

TEST_F(CalibrateCameraRefuses, AnEmptyFolderAndImagesOfDifferentSizes) {
  std::filesystem::create_directories(dir.path() / "empty");
  auto result = run(chessboardRun((dir.path() / "empty").string()));
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("empty' has no .png"), std::string::npos) << result.output;
  const std::string a = blank("a.png"), b = blank("b.png", {320, 240}), c = blank("c.png");
  result = run(chessboardRun(a + " " + b + " " + c));
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("'" + b + "' is 320 x 240 pixels"), std::string::npos)
      << result.output;
}

TEST_F(CalibrateCameraRefuses, ImagesWithoutAChessboard) {
  const std::string a = blank("none/a.png"), b = blank("none/b.png"), c = blank("none/c.png");
  const auto result = run(chessboardRun((dir.path() / "none").string()));
  EXPECT_EQ(result.status, 1) << result.output;
  for (const std::string& file : {a, b, c})
    EXPECT_NE(result.output.find("chessboard found in '" + file + "'"), std::string::npos)
        << result.output;
  EXPECT_NE(result.output.find("found in 0 of 3 images"), std::string::npos) << result.output;
  EXPECT_FALSE(std::filesystem::exists(output()));
}

TEST_F(CalibrateCameraRefuses, LineEndsOfTheWrongCount) {
  std::vector<cv::Point2d> ends = trueLineEnds();
  ends.resize(5);
  const auto result = runWithTrueLens("--line-ends " + lineEndsText(ends));
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("--line-ends: 10 numbers"), std::string::npos) << result.output;
}

TEST_F(CalibrateCameraRefuses, LineEndsThatDoNotFitTheBoard) {
  std::vector<cv::Point2d> ends = trueLineEnds();
  ends[3] += cv::Point2d(25, -10);
  auto result = runWithTrueLens("--line-ends " + lineEndsText(ends));
  EXPECT_EQ(result.status, 1) << result.output;
  EXPECT_NE(result.output.find("RMS error"), std::string::npos) << result.output;
  // Lines 0, 1 named 2, 3 and the other way round: the board seen in a mirror.
  ends = trueLineEnds();
  std::rotate(ends.begin(), ends.begin() + 4, ends.end());
  result = runWithTrueLens("--line-ends " + lineEndsText(ends));
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("mirrored"), std::string::npos) << result.output;
  EXPECT_FALSE(std::filesystem::exists(output()));
}

TEST_F(CalibrateCameraRefuses, AnImageWithoutTheBoard) {
  const auto result = run("--intrinsics " + trueLens() + " --board-image " + blank("table.png") +
                          " --output " + output());
  EXPECT_EQ(result.status, 1) << result.output;
  EXPECT_NE(result.output.find("found 0 line(s)"), std::string::npos) << result.output;
}

TEST_F(CalibrateCameraRefuses, AnOutputFolderThatIsNotThere) {
  const std::string missing = (dir.path() / "missing/out.yaml").string();
  const auto result =
      run("--intrinsics " + trueLens() + " --board-image " + board() + " --output " + missing);
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("--output: folder '" + (dir.path() / "missing").string()),
            std::string::npos)
      << result.output;
}

}  // namespace
}  // namespace manip
