// Where things lie: the pieces on the board's squares and beside it, and the clutter a table
// collects (sheets of paper, blocks, a pen), placed where the camera sees the table and never
// on the board's squares.
#include <Eigen/Geometry>
#include <cmath>

#include "scene.hpp"

namespace manip::second_renderer {
namespace {

constexpr double kPieceRadius = 0.0185;
constexpr double kPieceHeight = 0.030;

// An oriented rectangle on the table: what a thing covers, for keeping things apart.
struct Footprint {
  Eigen::Vector2d centre;
  double angle;
  Eigen::Vector2d half;
};

// Separating-axis test of two oriented rectangles, each grown by `gap`/2.
bool footprintsOverlap(const Footprint& a, const Footprint& b, double gap) {
  const Footprint* both[2] = {&a, &b};
  for (const Footprint* f : both) {
    for (int k = 0; k < 2; ++k) {
      const double ang = f->angle + k * kPi / 2;
      const Eigen::Vector2d axis(std::cos(ang), std::sin(ang));
      double reach = gap;
      for (const Footprint* g : both)
        reach += g->half.x() * std::abs(std::cos(g->angle - ang)) +
                 g->half.y() * std::abs(std::sin(g->angle - ang));
      if (std::abs(axis.dot(b.centre - a.centre)) > reach) return false;
    }
  }
  return true;
}

// What the layout must keep clear: the board's squares, the mast, everything put down so far.
struct Layout {
  std::vector<Footprint> taken;
  Footprint board;
  bool clear(const Footprint& f, double gap) const {
    if (footprintsOverlap(f, board, 0.008)) return false;
    for (const Footprint& t : taken)
      if (footprintsOverlap(f, t, gap)) return false;
    return true;
  }
};

Layout startLayout(const manip::BoardMarks& b) {
  Layout layout;
  const double angle = std::atan2(b.column_direction.y(), b.column_direction.x());
  layout.board = {b.centre, angle, Eigen::Vector2d::Constant(1.5 * b.pitch)};
  layout.taken.push_back({{-0.030, 0.0}, 0.0, {0.0415 + 0.01, 0.016 + 0.01}});  // the mast
  return layout;
}

// A table point the camera sees, at least `margin` pixels inside the image.
Eigen::Vector2d seenTablePoint(const CameraModel& c, std::mt19937& rng, int margin) {
  std::uniform_int_distribution<int> x(margin, c.width - 1 - margin);
  std::uniform_int_distribution<int> y(margin, c.height - 1 - margin);
  for (;;) {
    const Eigen::Vector3f& d = c.ray(x(rng), y(rng));
    if (d.z() > -0.05f) continue;  // towards the horizon: not the table near the arm
    const double t = -c.centre.z() / d.z();
    return c.centre.head<2>() + t * d.head<2>().cast<double>();
  }
}

double uniform(std::mt19937& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

Solid pieceSolid(Colour colour, const Eigen::Vector2d& p, int index, std::mt19937& rng) {
  Solid s = uprightSolid(Shape::cylinder, {p.x(), p.y(), kPieceHeight / 2},
                         {kPieceRadius, kPieceRadius, kPieceHeight / 2}, 0.0);
  s.surface = Surface::piece_top;
  // The same plastic every time, moulded in batches a shade apart.
  const float shade = float(uniform(rng, 0.94, 1.06));
  s.albedo = colour == Colour::blue ? Eigen::Vector3f(0.025f, 0.085f, 0.42f) * shade
                                    : Eigen::Vector3f(0.045f, 0.26f, 0.055f) * shade;
  s.gloss = 0.22f;
  s.shininess = 30.0f;
  s.on_table = true;
  s.piece = index;
  return s;
}

void addPiece(Colour colour, const Eigen::Vector2d& p, int square, std::mt19937& rng,
              Scene& scene) {
  scene.solids.push_back(pieceSolid(colour, p, int(scene.pieces.size()), rng));
  scene.pieces.push_back({colour, p, square, 0.0, false});
}

// A piece off the board, on the table where the camera sees it; now and then at the spawn point
// where the next piece is put down.
bool placeSparePiece(const CameraModel& c, std::mt19937& rng, Layout& layout, Scene& scene) {
  const Colour colour = rng() % 2 ? Colour::blue : Colour::green;
  for (int attempt = 0; attempt < 60; ++attempt) {
    Eigen::Vector2d p = seenTablePoint(c, rng, 24);
    if (attempt == 0 && rng() % 3 == 0)
      p = Eigen::Vector2d(0.2, 0.2) + Eigen::Vector2d(uniform(rng, -4e-3, 4e-3), 0.0);
    const Footprint f{p, 0.0, Eigen::Vector2d::Constant(kPieceRadius)};
    const auto top = c.project({p.x(), p.y(), kPieceHeight});
    if (!top || top->x() < 20 || top->y() < 20 || top->x() > c.width - 21 ||
        top->y() > c.height - 21 || !layout.clear(f, 0.006))
      continue;
    layout.taken.push_back(f);
    addPiece(colour, p, -1, rng, scene);
    return true;
  }
  return false;
}

// A sheet of paper or a sticky note, lying flat.
Solid sheet(const Footprint& f, std::mt19937& rng, bool note) {
  Solid s = uprightSolid(Shape::box, {f.centre.x(), f.centre.y(), 1.5e-4},
                         {f.half.x(), f.half.y(), 1.5e-4}, f.angle);
  s.surface = Surface::paper;
  s.albedo = note ? Eigen::Vector3f(0.80f, 0.62f, 0.10f) : Eigen::Vector3f(0.78f, 0.78f, 0.74f);
  s.albedo *= float(uniform(rng, 0.92, 1.04));
  s.printed = !note && rng() % 3 != 0;
  return s;
}

Solid block(const Footprint& f, double height, std::mt19937& rng) {
  static const Eigen::Vector3f colours[] = {{0.45f, 0.30f, 0.16f},
                                            {0.45f, 0.04f, 0.03f},
                                            {0.70f, 0.50f, 0.05f},
                                            {0.70f, 0.70f, 0.68f},
                                            {0.08f, 0.08f, 0.08f}};
  Solid s = uprightSolid(Shape::box, {f.centre.x(), f.centre.y(), height / 2},
                         {f.half.x(), f.half.y(), height / 2}, f.angle);
  s.albedo = colours[rng() % 5];
  s.gloss = 0.08f;
  s.on_table = true;
  return s;
}

// A pen lying on the table, blue or green like the pieces: the colour alone does not make a piece.
Solid pen(const Footprint& f, std::mt19937& rng) {
  const double r = f.half.y();
  Solid s;
  s.shape = Shape::cylinder;
  s.axes.col(2) = Eigen::Vector3f(std::cos(f.angle), std::sin(f.angle), 0.0f);
  s.axes.col(0) = Eigen::Vector3f(0.0f, 0.0f, 1.0f);
  s.axes.col(1) = s.axes.col(2).cross(s.axes.col(0));
  s.centre = Eigen::Vector3f(f.centre.x(), f.centre.y(), r);
  s.half = Eigen::Vector3f(r, r, f.half.x());
  s.albedo =
      rng() % 2 ? Eigen::Vector3f(0.03f, 0.08f, 0.40f) : Eigen::Vector3f(0.04f, 0.25f, 0.06f);
  s.gloss = 0.35f;
  s.shininess = 40.0f;
  s.on_table = true;
  return s;
}

// One clutter object of a random kind, somewhere the camera sees and clear of the board.
void placeOneClutter(const CameraModel& c, std::mt19937& rng, Layout& layout, Scene& scene,
                     bool& pen_placed) {
  const int kind = int(rng() % 10);  // 0-3 paper, 4-7 block, 8-9 pen
  for (int attempt = 0; attempt < 40; ++attempt) {
    Footprint f{seenTablePoint(c, rng, 10), uniform(rng, -kPi, kPi), {0.0, 0.0}};
    if (kind < 2)
      f.half = {0.105, 0.1485};  // A4
    else if (kind < 3)
      f.half = {0.074, 0.105};  // A5
    else if (kind < 4)
      f.half = {0.038, 0.038};  // a sticky note
    else if (kind < 8)
      f.half = {uniform(rng, 0.012, 0.03), uniform(rng, 0.01, 0.02)};
    else
      f.half = {uniform(rng, 0.065, 0.074), 0.0045};
    if (kind >= 8 && pen_placed) return;
    if (!layout.clear(f, kind < 4 ? 0.0 : 0.01)) continue;
    layout.taken.push_back(f);
    if (kind < 4)
      scene.solids.push_back(sheet(f, rng, kind == 3));
    else if (kind < 8)
      scene.solids.push_back(block(f, uniform(rng, 0.012, 0.028), rng));
    else
      scene.solids.push_back(pen(f, rng));
    pen_placed = pen_placed || kind >= 8;
    return;
  }
}

}  // namespace

Solid uprightSolid(Shape shape, const Eigen::Vector3d& centre, const Eigen::Vector3d& half,
                   double yaw) {
  Solid s;
  s.shape = shape;
  s.axes = Eigen::AngleAxisf(float(yaw), Eigen::Vector3f::UnitZ()).toRotationMatrix();
  s.centre = centre.cast<float>();
  s.half = half.cast<float>();
  return s;
}

// Clutter first, then the spare pieces around it: both must keep off the board, and the spare
// pieces off the clutter.
void placeClutter(const CameraModel& camera, const manip::BoardMarks& board, std::mt19937& rng,
                  Scene& scene) {
  Layout layout = startLayout(board);
  bool pen_placed = false;
  const int count = 1 + int(rng() % 4);
  for (int i = 0; i < count; ++i) placeOneClutter(camera, rng, layout, scene, pen_placed);
  const int spares = int(rng() % 5);
  for (int i = 0; i < spares; ++i) placeSparePiece(camera, rng, layout, scene);
}

// Each square independently empty, blue or green, a piece up to 10 mm off its square's centre.
void placePieces(const manip::BoardMarks& board, std::mt19937& rng, Scene& scene) {
  for (int k = 0; k < 9; ++k) {
    const Colour colour = Colour(rng() % 3);
    scene.squares[k] = colour;
    if (colour == Colour::empty) continue;
    const double r = 0.010 * std::sqrt(uniform(rng, 0.0, 1.0)), a = uniform(rng, -kPi, kPi);
    addPiece(colour, board.square(k) + r * Eigen::Vector2d(std::cos(a), std::sin(a)), k, rng,
             scene);
  }
}

}  // namespace manip::second_renderer
