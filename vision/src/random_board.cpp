#include "manip/vision/random_board.hpp"

#include <algorithm>
#include <cmath>

namespace manip::vision {

Box handEyeMast() {
  Box mast;
  mast.pose = Eigen::Translation3d(-0.030, 0.0, 0.28325) * Eigen::Isometry3d::Identity();
  mast.size = {0.083, 0.032, 0.5665};
  mast.colour = palette::mast;
  return mast;
}

std::vector<Box> handEyeArm(const std::array<double, 3>& joints) {
  // Each link: its length to the next joint, and its box (length, centre along it); the links
  // are 48 mm tall boxes standing on the table, their joints 24 mm up.
  const std::array<std::array<double, 3>, 3> links{
      {{0.217, 0.219, 0.1095}, {0.186, 0.188, 0.094}, {0.0, 0.080, 0.040}}};
  std::vector<Box> boxes;
  Eigen::Isometry3d frame = Eigen::Translation3d(0, 0, 0.024) * Eigen::Isometry3d::Identity();
  for (size_t k = 0; k < links.size(); ++k) {
    frame = frame * Eigen::AngleAxisd(joints[k], Eigen::Vector3d::UnitZ());
    Box box;
    box.pose = frame * Eigen::Translation3d(links[k][2], 0, 0);
    box.size = {links[k][1], 0.040, 0.048};
    box.colour = palette::arm;
    boxes.push_back(box);
    frame = frame * Eigen::Translation3d(links[k][0], 0, 0);
  }
  return boxes;
}

namespace {

// Whether a box's footprint comes within `radius` of `point` (a piece there would be pushed).
bool touches(const Box& box, const Eigen::Vector2d& point, double radius) {
  const Eigen::Vector3d local = box.pose.inverse() * Eigen::Vector3d(point.x(), point.y(), 0.0);
  const double dx = std::max(0.0, std::abs(local.x()) - box.size.x() / 2),
               dy = std::max(0.0, std::abs(local.y()) - box.size.y() / 2);
  return std::hypot(dx, dy) < radius;
}

// The arm at random joint angles within the data sheet's limits, clear of every piece and the
// mast; none after 200 tries.
std::vector<Box> randomArm(std::mt19937& rng, const std::vector<TruePiece>& pieces,
                           double piece_radius) {
  const std::array<double, 3> limits{2.18166, 2.61799, 2.61799};
  for (int tries = 0; tries < 200; ++tries) {
    std::array<double, 3> joints;
    for (int k = 0; k < 3; ++k)
      joints[k] = std::uniform_real_distribution<double>(-limits[k], limits[k])(rng);
    std::vector<Box> arm = handEyeArm(joints);
    bool clear = true;
    for (size_t k = 0; k < arm.size(); ++k) {
      for (const TruePiece& piece : pieces) clear &= !touches(arm[k], piece.position, piece_radius);
      clear &= k == 0 || !touches(arm[k], {-0.030, 0.0}, 0.045);  // the mast, as the sheet says
    }
    if (clear) return arm;
  }
  return {};
}

}  // namespace

RandomBoard randomBoard(std::mt19937& rng, const CameraCalibration& calibration,
                        const RandomBoardOptions& options) {
  auto uniform = [&](double low, double high) {
    return std::uniform_real_distribution<double>(low, high)(rng);
  };
  RandomBoard board;
  board.squares.fill(PieceColour::none);
  const BoardMarks& marks = calibration.board;
  std::vector<std::pair<Eigen::Vector2d, double>> taken;  // centres and radii kept clear
  auto place = [&](PieceColour colour, const Eigen::Vector2d& at, int square) {
    board.pieces.push_back({colour, at, square});
    board.scene.cylinders.push_back({at, calibration.piece_radius, calibration.piece_height,
                                     colour == PieceColour::blue ? palette::blue : palette::green});
    taken.emplace_back(at, calibration.piece_radius + 0.005);
  };
  for (int square = 0; square < 9; ++square) {
    const int fill = std::uniform_int_distribution<int>(0, 2)(rng);
    if (fill == 0) continue;
    const PieceColour colour = fill == 1 ? PieceColour::blue : PieceColour::green;
    const double r = options.off_centre * std::sqrt(uniform(0, 1)), a = uniform(-M_PI, M_PI);
    place(colour, marks.square(square) + r * Eigen::Vector2d(std::cos(a), std::sin(a)), square);
    board.squares[square] = colour;
  }
  // The table the camera sees, less a margin so that a piece is wholly in view.
  const cv::Matx33d to_table = toCv(calibration.table_to_image).inv();
  auto table = [&](double u, double v) {
    const cv::Vec3d t = to_table * cv::Vec3d(u, v, 1.0);
    return Eigen::Vector2d(t[0] / t[2], t[1] / t[2]);
  };
  const Eigen::Vector2d a = table(0, 0), b = table(calibration.width, calibration.height);
  const double margin = 0.04;
  const Eigen::Vector2d low = a.cwiseMin(b).array() + margin, high = a.cwiseMax(b).array() - margin;
  const Eigen::Vector2d mast(-0.030, 0.0);
  const int off_board = std::uniform_int_distribution<int>(0, options.max_off_board)(rng);
  for (int placed = 0, tries = 0; placed < off_board && tries < 500; ++tries) {
    const Eigen::Vector2d at(uniform(low.x(), high.x()), uniform(low.y(), high.y()));
    bool clear = (at - marks.centre).norm() > 1.5 * std::sqrt(2.0) * marks.pitch + 0.03 &&
                 (!options.mast || (at - mast).norm() > 0.15);
    for (const auto& [centre, radius] : taken)
      clear &= (at - centre).norm() > radius + calibration.piece_radius + 0.01;
    if (!clear) continue;
    place(std::uniform_int_distribution<int>(0, 1)(rng) ? PieceColour::blue : PieceColour::green,
          at, -1);
    ++placed;
  }
  if (options.mast) {
    board.scene.boxes.push_back(handEyeMast());
    taken.emplace_back(mast, 0.15);
  }
  // Drawn only when asked for: boards without the arm stay those of the same seed before it.
  if (options.arm_share > 0 &&
      std::uniform_real_distribution<double>(0, 1)(rng) < options.arm_share)
    for (const Box& link : randomArm(rng, board.pieces, calibration.piece_radius)) {
      board.arm = true;
      board.scene.boxes.push_back(link);
      taken.emplace_back(link.pose.translation().head<2>(), link.size.head<2>().norm() / 2);
    }
  taken.emplace_back(marks.centre, 1.5 * std::sqrt(2.0) * marks.pitch + 0.02);
  const int distractors = std::uniform_int_distribution<int>(0, options.max_distractors)(rng);
  addDistractors(rng, distractors, {low.x(), low.y(), high.x(), high.y()}, taken, board.scene);
  return board;
}

}  // namespace manip::vision
