// The second renderer (vision/second_renderer/): its calibration files load and equal what it
// draws through; what it draws lands where OpenCV's own projection of the calibration says; its
// truth agrees with its pixels and with geometry worked out here; frames are deterministic and
// varied; its colours fall in its calibration's ranges.
//
// MANIP_SECOND_RENDERER_DUMP=<folder> also writes frames of both views there as PNGs, with the
// time a frame takes and the HSV spread of lines and pieces (how the calibration's ranges were
// chosen).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>

#include "manip/second_renderer/second_renderer.hpp"
#include "second_renderer_views.hpp"
#include "test_support.hpp"

namespace manip::second_renderer {
namespace {

class BothViews : public ::testing::TestWithParam<View> {};

TEST_P(BothViews, CalibrationFileLoadsAndMatches) {
  const CameraCalibration& mine = renderer(GetParam()).calibration();
  const auto file =
      test::sourceDir() / "vision/second_renderer/cameras" / (viewName(GetParam()) + ".yaml");
  const CameraCalibration loaded = CameraCalibration::load(file.string());
  EXPECT_EQ(loaded.width, mine.width);
  EXPECT_EQ(loaded.height, mine.height);
  const Eigen::Matrix3d a = loaded.table_to_image / loaded.table_to_image(2, 2);
  const Eigen::Matrix3d b = mine.table_to_image / mine.table_to_image(2, 2);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-6 * b.cwiseAbs().maxCoeff()) << a << "\n\n" << b;
  EXPECT_LT((loaded.intrinsics - mine.intrinsics).cwiseAbs().maxCoeff(),
            1e-6 * mine.intrinsics.norm());
  for (int i = 0; i < 5; ++i)
    EXPECT_NEAR(loaded.distortion[i], mine.distortion[i],
                1e-6 * std::abs(mine.distortion[i]) + 1e-12);
  EXPECT_LT((loaded.board.centre - mine.board.centre).norm(), 1e-9);
  EXPECT_NEAR(loaded.board.pitch, mine.board.pitch, 1e-9);
  EXPECT_LT((loaded.board.column_direction - mine.board.column_direction).norm(), 1e-6);
  EXPECT_LT((loaded.board.row_direction - mine.board.row_direction).norm(), 1e-6);
  EXPECT_NEAR(loaded.board.line_width, mine.board.line_width, 1e-9);
  EXPECT_NEAR(loaded.piece_radius, 0.0185, 1e-9);
  EXPECT_NEAR(loaded.piece_height, 0.030, 1e-9);
  for (const auto& [x, y] : {std::pair{&loaded.lines, &mine.lines},
                             {&loaded.blue, &mine.blue},
                             {&loaded.green, &mine.green}}) {
    EXPECT_EQ(x->low, y->low);
    EXPECT_EQ(x->high, y->high);
  }
}

TEST_P(BothViews, CameraSeesTheWholeBoardAndLooksDown) {
  const CameraCalibration& c = renderer(GetParam()).calibration();
  const Pose pose = poseOf(c);
  const BoardMarks& b = c.board;
  for (int corner = 0; corner < 4; ++corner) {
    const Eigen::Vector2d p = b.centre + 1.5 * b.pitch *
                                             ((corner & 1 ? 1 : -1) * b.column_direction +
                                              (corner & 2 ? 1 : -1) * b.row_direction);
    EXPECT_TRUE(inImage(projected(pose, {p.x(), p.y(), 0.0}), 10)) << "board corner " << corner;
  }
  cv::Mat rot;
  cv::Rodrigues(pose.rvec, rot);
  const cv::Mat centre = -rot.t() * pose.tvec;  // the lens, in table metres
  if (GetParam() == View::above) {
    EXPECT_NEAR(centre.at<double>(2), 1.2, 0.1);
    for (const Eigen::Vector3d& p : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.2, 0.2, 0)})
      EXPECT_TRUE(inImage(projected(pose, p), 20)) << p.transpose();
  } else {
    // On the pan-tilt head on top of the mast: within 4 cm of its axis, a little above its top.
    EXPECT_LT(std::hypot(centre.at<double>(0) + 0.03, centre.at<double>(1)), 0.04);
    EXPECT_NEAR(centre.at<double>(2), 0.61, 0.02);
  }
}

// The drawn top of every fully seen piece is centred where cv::projectPoints puts the top's
// centre through the calibration's pose and distortion.
TEST_P(BothViews, PiecesLandWhereOpenCvProjectsThem) {
  const SecondRenderer& r = renderer(GetParam());
  const Pose pose = poseOf(r.calibration());
  int checked = 0;
  double worst = 0.0;
  for (int index = 0; index < 8; ++index) {
    const Frame f = r.frame(11, index);
    for (size_t i = 0; i < f.pieces.size(); ++i) {
      if (f.pieces[i].visible < 1.0) continue;
      cv::Moments m =
          cv::moments((f.piece_index == int(i)) & (f.surface == int(Surface::piece_top)), true);
      ASSERT_GT(m.m00, 50.0);
      const cv::Point2d drawn(m.m10 / m.m00, m.m01 / m.m00);
      const Eigen::Vector2d& p = f.pieces[i].position;
      const cv::Point2d expected = projected(pose, {p.x(), p.y(), 0.030});
      worst = std::max(worst, cv::norm(drawn - expected));
      EXPECT_LT(cv::norm(drawn - expected), 0.6) << "frame " << index << " piece " << i;
      ++checked;
    }
  }
  EXPECT_GT(checked, 20);
  RecordProperty("worst_pixel_error", std::to_string(worst));
}

// The board's line centres, away from their ends, are drawn as ink wherever nothing is in front.
TEST_P(BothViews, LinesLandWhereOpenCvProjectsThem) {
  const SecondRenderer& r = renderer(GetParam());
  const Pose pose = poseOf(r.calibration());
  const BoardMarks& b = r.calibration().board;
  int ink = 0, seen = 0;
  for (int index = 0; index < 4; ++index) {
    const Frame f = r.frame(5, index);
    for (int line = 0; line < 4; ++line)
      for (int k = 0; k <= 20; ++k) {
        const double across = (line % 2 ? 0.5 : -0.5) * b.pitch,
                     along = (k / 20.0 - 0.5) * 2.8 * b.pitch;
        const Eigen::Vector2d p =
            b.centre + (line < 2 ? across * b.column_direction + along * b.row_direction
                                 : along * b.column_direction + across * b.row_direction);
        const Surface s = surfaceAt(f, projected(pose, {p.x(), p.y(), 0.0}));
        if (s != Surface::ink && s != Surface::table) continue;  // behind a piece or the arm
        ++seen;
        ink += s == Surface::ink;
      }
  }
  EXPECT_GT(seen, 150);
  EXPECT_EQ(ink, seen);
}

// The arm's forward kinematics from the data sheet, worked out here: where a ray from the lens
// to a point crosses the arm's height, is it inside one of the two links' bars?
bool armCovers(const Frame& f, const Eigen::Vector3d& lens, const Eigen::Vector3d& point) {
  const double l1 = 0.217, l2 = 0.186, q1 = f.arm_joints[0], q12 = q1 + f.arm_joints[1];
  const Eigen::Vector2d elbow = l1 * Eigen::Vector2d(std::cos(q1), std::sin(q1));
  const double s = (lens.z() - f.arm_height) / (lens.z() - point.z());
  const Eigen::Vector2d x = (lens + s * (point - lens)).head<2>();
  const auto inBar = [&](const Eigen::Vector2d& from, double heading, double length) {
    const Eigen::Vector2d d = Eigen::Rotation2Dd(-heading) * (x - from);
    return d.x() > 0.01 && d.x() < length - 0.01 && std::abs(d.y()) < 0.015;
  };
  return inBar({0, 0}, q1, l1) || inBar(elbow, q12, l2);
}

TEST_P(BothViews, ArmOverASquareHidesIt) {
  const SecondRenderer& r = renderer(GetParam());
  const Pose pose = poseOf(r.calibration());
  cv::Mat rot;
  cv::Rodrigues(pose.rvec, rot);
  const cv::Mat c = -rot.t() * pose.tvec;
  const Eigen::Vector3d lens(c.at<double>(0), c.at<double>(1), c.at<double>(2));
  int covered = 0, parked = 0;
  for (int index = 0; index < 60; ++index) {
    const Frame f = r.frame(3, index);
    parked += f.arm_parked;
    for (int k = 0; k < 9; ++k) {
      Eigen::Vector3d target(0, 0, 0);
      target.head<2>() = r.calibration().board.square(k);
      for (const TruePiece& p : f.pieces)
        if (p.square == k) target = {p.position.x(), p.position.y(), 0.030};
      if (!armCovers(f, lens, target)) continue;
      ++covered;
      EXPECT_LT(f.square_visible[k], 1.0) << "frame " << index << " square " << k;
      EXPECT_EQ(surfaceAt(f, projected(pose, target)), Surface::arm) << "frame " << index;
      EXPECT_FALSE(f.arm_parked);
    }
  }
  EXPECT_GE(covered, 5);
  EXPECT_GT(parked, 15);
  EXPECT_LT(parked, 45);
}

// The arm as the data sheet has it: joints within their limits, carried 5-10 cm above the
// table, and when parked, its two links' bars clear of the board's squares.
TEST_P(BothViews, ArmPosesAreTheDataSheets) {
  const SecondRenderer& r = renderer(GetParam());
  const BoardMarks& b = r.calibration().board;
  const std::array<double, 3> limits{2.18166, 2.61799, 2.61799};
  int arm_pixels = 0;
  for (int index = 0; index < 40; ++index) {
    const Frame f = r.frame(8, index);
    for (int j = 0; j < 3; ++j) EXPECT_LE(std::abs(f.arm_joints[j]), limits[j] + 1e-9);
    EXPECT_GE(f.arm_height, 0.05);
    EXPECT_LE(f.arm_height, 0.10);
    arm_pixels += cv::countNonZero(f.surface == int(Surface::arm)) > 500;
    if (!f.arm_parked) continue;
    const double q1 = f.arm_joints[0], q12 = q1 + f.arm_joints[1];
    const Eigen::Vector2d elbow = 0.217 * Eigen::Vector2d(std::cos(q1), std::sin(q1));
    for (int k = 0; k <= 20; ++k) {
      const double s = k / 20.0;
      for (const Eigen::Vector2d& p :
           {Eigen::Vector2d(s * elbow),
            Eigen::Vector2d(elbow + s * 0.186 * Eigen::Vector2d(std::cos(q12), std::sin(q12)))}) {
        const Eigen::Vector2d d = p - b.centre;
        EXPECT_TRUE(std::abs(d.dot(b.column_direction)) > 1.5 * b.pitch + 0.02 ||
                    std::abs(d.dot(b.row_direction)) > 1.5 * b.pitch + 0.02)
            << "frame " << index;
      }
    }
  }
  EXPECT_GT(arm_pixels, 20);  // the arm is in most frames
}

TEST_P(BothViews, SameSeedAndIndexSameBytes) {
  const Frame a = renderer(GetParam()).frame(42, 7), b = renderer(GetParam()).frame(42, 7);
  ASSERT_EQ(a.bgr.size(), cv::Size(640, 480));
  ASSERT_EQ(a.bgr.type(), CV_8UC3);
  EXPECT_EQ(cv::norm(a.bgr, b.bgr, cv::NORM_INF), 0.0);
  EXPECT_EQ(a.squares, b.squares);
  EXPECT_EQ(a.square_visible, b.square_visible);
  ASSERT_EQ(a.pieces.size(), b.pieces.size());
  for (size_t i = 0; i < a.pieces.size(); ++i)
    EXPECT_EQ(a.pieces[i].position, b.pieces[i].position);
}

TEST_P(BothViews, FramesDifferAcrossIndicesAndSeeds) {
  const SecondRenderer& r = renderer(GetParam());
  const Frame a = r.frame(42, 0), b = r.frame(42, 1), c = r.frame(43, 0);
  EXPECT_GT(cv::norm(a.bgr, b.bgr, cv::NORM_L1) / a.bgr.total(), 5.0);
  EXPECT_GT(cv::norm(a.bgr, c.bgr, cv::NORM_L1) / a.bgr.total(), 5.0);
  std::set<std::array<Colour, 9>> boards;
  std::set<int> qualities;
  for (int index = 0; index < 12; ++index) {
    const Frame f = r.frame(42, index);
    boards.insert(f.squares);
    qualities.insert(f.jpeg_quality);
    EXPECT_GE(f.jpeg_quality, 70);
    EXPECT_LE(f.jpeg_quality, 95);
  }
  EXPECT_GE(boards.size(), 11u);
  EXPECT_GE(qualities.size(), 5u);
}

// The truth is one story: squares, pieces and their places agree with the board's geometry.
TEST_P(BothViews, TruthSquaresMatchThePieces) {
  const SecondRenderer& r = renderer(GetParam());
  const BoardMarks& b = r.calibration().board;
  const Pose pose = poseOf(r.calibration());
  std::array<int, 3> counts{};
  int spares = 0;
  for (int index = 0; index < 30; ++index) {
    const Frame f = r.frame(9, index);
    std::array<int, 9> on_square{};
    for (const TruePiece& p : f.pieces) {
      EXPECT_GE(p.visible, 0.0);
      EXPECT_LE(p.visible, 1.0);
      EXPECT_NE(p.colour, Colour::empty);
      const Eigen::Vector2d d = p.position - b.centre;
      const double u = d.dot(b.column_direction), v = d.dot(b.row_direction);
      if (p.square < 0) {
        ++spares;
        EXPECT_TRUE(std::abs(u) > 1.5 * b.pitch + 0.0185 || std::abs(v) > 1.5 * b.pitch + 0.0185);
        EXPECT_TRUE(inImage(projected(pose, {p.position.x(), p.position.y(), 0.03}), 15));
        continue;
      }
      ASSERT_LT(p.square, 9);
      ++on_square[p.square];
      EXPECT_EQ(f.squares[p.square], p.colour);
      EXPECT_LE((p.position - b.square(p.square)).norm(), 0.010 + 1e-9);
    }
    for (int k = 0; k < 9; ++k) {
      EXPECT_EQ(on_square[k], f.squares[k] == Colour::empty ? 0 : 1);
      ++counts[int(f.squares[k])];
      EXPECT_GE(f.square_visible[k], 0.0);
      EXPECT_LE(f.square_visible[k], 1.0);
    }
    EXPECT_LE(f.pieces.size(), 13u);
  }
  for (int n : counts) EXPECT_GT(n, 60);  // of 270: each a third, roughly
  EXPECT_GT(spares, 20);                  // 0..4 a frame
}

// The truth's visible fractions, found by casting rays at points of each top, agree with the
// pixels: a fully seen piece is what the image shows at its top's centre; a hidden one is not.
TEST_P(BothViews, VisibilityAgreesWithPixels) {
  const SecondRenderer& r = renderer(GetParam());
  const Pose pose = poseOf(r.calibration());
  int full = 0, hidden = 0, partial = 0;
  for (int index = 0; index < 40; ++index) {
    const Frame f = r.frame(21, index);
    for (size_t i = 0; i < f.pieces.size(); ++i) {
      const TruePiece& p = f.pieces[i];
      const cv::Point2d c = projected(pose, {p.position.x(), p.position.y(), 0.030});
      const bool drawn = inImage(c) && f.piece_index.at<std::int16_t>(
                                           int(std::lround(c.y)), int(std::lround(c.x))) == int(i);
      if (p.visible == 1.0) {
        ++full;
        EXPECT_TRUE(drawn) << "frame " << index << " piece " << i;
      } else if (p.visible == 0.0) {
        ++hidden;
        EXPECT_FALSE(drawn) << "frame " << index << " piece " << i;
      } else {
        ++partial;
      }
    }
  }
  EXPECT_GT(full, 100);
  EXPECT_GT(hidden + partial, 5);
}

// Paper never lies on a square; the pieces' tops and the lines read in the calibration's ranges
// where they are seen and not washed out; empty cells read as neither colour.
TEST_P(BothViews, ColoursFallInTheCalibrationsRanges) {
  const SecondRenderer& r = renderer(GetParam());
  const CameraCalibration& cal = r.calibration();
  const Pose pose = poseOf(cal);
  int pieces = 0, right = 0, cells = 0, clean_cells = 0;
  for (int index = 0; index < 40; ++index) {
    const Frame f = r.frame(33, index);
    for (const TruePiece& p : f.pieces) {
      if (p.visible < 1.0 || p.washed_out) continue;
      const cv::Vec3b hsv = hsvAt(f, projected(pose, {p.position.x(), p.position.y(), 0.030}));
      const bool blue = inRange(hsv, cal.blue), green = inRange(hsv, cal.green);
      ++pieces;
      right += p.colour == Colour::blue ? blue && !green : green && !blue;
    }
    for (int k = 0; k < 9; ++k) {
      if (f.squares[k] != Colour::empty || f.square_visible[k] < 1.0) continue;
      const Eigen::Vector2d c = cal.board.square(k);
      const cv::Point2d px = projected(pose, {c.x(), c.y(), 0.0});
      EXPECT_NE(surfaceAt(f, px), Surface::paper);
      const cv::Vec3b hsv = hsvAt(f, px);
      ++cells;
      clean_cells += !inRange(hsv, cal.blue) && !inRange(hsv, cal.green);
    }
  }
  EXPECT_GT(pieces, 100);
  EXPECT_GE(right, 0.97 * pieces);
  EXPECT_GT(cells, 40);
  EXPECT_GE(clean_cells, 0.97 * cells);
}

// Strong glare does wash pieces out now and then, and those read far less saturated.
TEST_P(BothViews, GlareWashesSomePiecesOut) {
  const SecondRenderer& r = renderer(GetParam());
  const Pose pose = poseOf(r.calibration());
  std::vector<int> washed, clean;
  for (int index = 0; index < 120 && washed.size() < 4; ++index) {
    const Frame f = r.frame(17, index);
    for (const TruePiece& p : f.pieces) {
      if (p.visible < 0.9) continue;
      const int s = hsvAt(f, projected(pose, {p.position.x(), p.position.y(), 0.030}))[1];
      (p.washed_out ? washed : clean).push_back(s);
    }
  }
  ASSERT_GE(washed.size(), 2u);
  std::sort(clean.begin(), clean.end());
  const int median_clean = clean[clean.size() / 2];
  for (int s : washed) EXPECT_LT(s, 0.6 * median_clean);
}

INSTANTIATE_TEST_SUITE_P(SecondRenderer, BothViews, ::testing::Values(View::above, View::mast),
                         [](const auto& info) { return viewName(info.param); });

}  // namespace
}  // namespace manip::second_renderer
