#include "match.hpp"

#include <algorithm>
#include <cmath>
#include <istream>

#include "manip/check/path_recheck.hpp"

namespace tictactoe {
namespace {

// The sweep's way to its start pose is one search whose failure ends the game, among the
// pieces left in a laid-out supply: it may use the planner's whole budget, not the cap the
// config may set for the many searches of relocation (laid out, 30,000 iterations failed where
// 1,000,000 found it).
manip::GrasperOptions sweepOptions(manip::GrasperOptions options) {
  options.planning.max_iterations = std::max(options.planning.max_iterations, 1000000);
  return options;
}

// Whether two tables hold the same objects at the same poses, the arm at the same joints.
bool sameTable(const manip::Scene& a, const manip::Scene& b) {
  constexpr double kSame = 1e-9;
  if (a.objects.size() != b.objects.size() || a.arm.has_value() != b.arm.has_value()) return false;
  if (a.arm && (a.arm->size() != b.arm->size() || (*a.arm - *b.arm).cwiseAbs().maxCoeff() > kSame))
    return false;
  for (size_t i = 0; i < a.objects.size(); ++i) {
    const manip::PlanarPose& p = a.objects[i].spec.pose;
    const manip::PlanarPose& q = b.objects[i].spec.pose;
    if (a.objects[i].spec.name != b.objects[i].spec.name || std::abs(p.x - q.x) > kSame ||
        std::abs(p.y - q.y) > kSame || std::abs(p.heading - q.heading) > kSame)
      return false;
  }
  return true;
}

}  // namespace

Match::Match(manip::Robot& robot, Layout layout, Player blue, Player green, MatchOptions options,
             std::ostream& say, std::ostream& progress, manip::Replay* replay)
    : robot_(robot),
      grasper_(robot, options.grasper ? *options.grasper
                                      : manip::GrasperOptions::fromConfig(robot.config())),
      sweeper_(robot, sweepOptions(grasper_.options())),
      layout_(layout),
      blue_(std::move(blue)),
      green_(std::move(green)),
      options_(std::move(options)),
      say_(say),
      progress_(progress),
      replay_(replay),
      own_board_(options_.board
                     ? nullptr
                     : worldBoard(layout_, robot.actuator() && robot.actuator()->observer())),
      board_(options_.board ? options_.board : own_board_.get()),
      recheck_world_(options_.recheck ? recheckWorld(robot) : nullptr) {}

void Match::announce(const std::string& message) {
  say_ << message << "\n";
  if (replay_) replay_->addMessage(message);
}

manip::SceneObject makePiece(const Layout& layout, const std::string& name, double x, double y) {
  return {
      {name, manip::Shape::cylinder(layout.piece_radius, layout.piece_height), {x, y, 0.0}, 0.0},
      true};
}

manip::Request Match::moveRequest(const std::string& object, int square, unsigned part) const {
  manip::Request request = manip::Request::moveTo(object, {layout_.x[square], layout_.y[square]});
  request.type = manip::RequestType::check_movable;
  // A square walled in by placed pieces is reached by pushing one aside and back.
  request.relocate = manip::Relocate::restore;
  request.seed = options_.seed + move_number_ + 7919u * part;
  request.time_limit = options_.move_time_limit;
  return request;
}

std::string Match::nextPieceName(Colour colour) const {
  return std::string(toString(colour)) + std::to_string(pieces_made_);
}

// Whether a piece of `colour` can be planned onto `square` (executing nothing); the piece that
// can becomes the one to move.
bool Match::feasible(Colour colour, int square) {
  manip::Scene trial = scene_;
  std::vector<std::string> pieces;
  if (options_.supply == Supply::spawn) {
    // The piece as it will be put down, under the name it will have.
    pieces.push_back(nextPieceName(colour));
    trial.objects.push_back(makePiece(layout_, pieces.back(), layout_.spawn_x, layout_.spawn_y));
  } else {
    pieces = candidatesFor(colour, square);
    if (static_cast<int>(pieces.size()) > options_.supply_pieces_tried)
      pieces.resize(static_cast<size_t>(std::max(0, options_.supply_pieces_tried)));
  }
  shifts_.clear();
  for (const auto& name : pieces) {
    const manip::GraspResult planned = grasper_.plan(trial, moveRequest(name, square));
    feasibility_time_ += planned.planning_time;
    if (planned.ok) {
      piece_ = name;
      planned_ = {trial, planned};
      return true;
    }
    progress_ << "  square " << square << ", " << name << ": " << manip::toString(planned.error)
              << ": " << planned.message << "\n";
  }
  // Walled in, the square may still be filled from a neighbour: a piece of the same colour is
  // pushed in from a square next to it, and the new piece put where that one stood. The board
  // is the same as if the new piece had gone to the square (pieces of a colour are alike).
  // Shorter chains first: fewer moves.
  shift_plans_.clear();
  for (int pushes = 1; pushes <= options_.max_shifts; ++pushes)
    if (fillByShifts(trial, colour, square, pieces, pushes)) return true;
  return false;
}

void Match::stopFor(GameReport& report, const manip::GraspResult& result,
                    const std::string& apology) {
  report.arm_fault = result.error == manip::ErrorKind::actuator_fault ||
                     result.error == manip::ErrorKind::interrupted;
  // The reason goes to the players, the progress log and the replay alike.
  announce(report.arm_fault ? "The game ends: the arm has a fault (" + result.message + ")."
                            : apology);
  progress_ << "  " << report.failure << "\n";
}

GameReport Match::play(std::istream& in) {
  GameReport report;
  scene_ = manip::Scene{};
  scene_.arm = manip::JointVector::Zero(robot_.arm().dof());
  move_number_ = 0;
  State state = State::who_goes_first;
  while (state != State::done) {
    switch (state) {
      case State::who_goes_first:
        state = whoGoesFirst(in);
        break;
      case State::read_board:  // the scene holds what the actuator last saw
      case State::parse_board:
        state = parseBoard(report);
        break;
      case State::choose_square:
        state = chooseSquare(report);
        break;
      case State::put_down_next_piece:
        state = putDownNextPiece();
        break;
      case State::find_pieces:  // the scene holds where every piece is
        state = State::move_piece;
        break;
      case State::move_piece:
        state = movePiece(report);
        break;
      case State::sweep:
        state = sweep(report);
        break;
      case State::done:
        break;
    }
  }
  return report;
}

Match::State Match::whoGoesFirst(std::istream& in) {
  if (options_.first == "ask") {
    say_ << "Who goes first, blue or green? " << std::flush;
    std::string answer;
    in >> answer;
    turn_ = answer == "green" ? Colour::green : Colour::blue;
  } else {
    turn_ = options_.first == "green" ? Colour::green : Colour::blue;
  }
  announce(std::string(toString(turn_)) + " goes first.");
  if (options_.supply == Supply::laid_out) layOutPieces(turn_);
  manip::resetSimulation(robot_, scene_);  // the table as the game sets it out
  return State::read_board;
}

// The arm stretched away from the board (the first joint turned opposite the board's middle, as
// far as its limits allow, the others straight): from a camera near the base it hides nothing
// on the board.
manip::JointVector Match::clearViewState() const {
  const auto& joints = robot_.arm().joints();
  manip::JointVector q = manip::JointVector::Zero(static_cast<int>(joints.size()));
  const double away = std::atan2(-layout_.y[4], -layout_.x[4]);
  q[0] = std::clamp(away, joints[0].lower, joints[0].upper);
  return q;
}

bool Match::moveArmTo(manip::Scene& scene, const manip::JointVector& state,
                      manip::GraspResult& result) {
  manip::Request rest;
  rest.type = manip::RequestType::rest;
  rest.rest_state = state;
  rest.time_limit = options_.move_time_limit;
  scene.arm = robot_.actuator()->jointState();
  result = grasper_.run(scene, rest);
  if (replay_) replay_->addResult(result);
  scene.arm = robot_.actuator()->jointState();
  return result.ok;
}

BoardRead Match::readBoard(manip::Scene& scene, const manip::GraspResult* last) {
  BoardRead seen = board_->read(scene, last);
  if (!seen.ok || seen.unknown.empty()) return seen;
  const auto listed = [](const std::vector<int>& unknown) {
    std::string out;
    for (const int square : unknown) out += (out.empty() ? "" : ", ") + std::to_string(square);
    return out;
  };
  std::string squares = listed(seen.unknown);
  announce("I cannot see square(s) " + squares + ": moving the arm out of the way.");
  // At rest first (a move ends there), then stretched away from the board.
  const manip::JointVector rest = manip::JointVector::Zero(robot_.arm().joints().size());
  for (const manip::JointVector& clear : {rest, clearViewState()}) {
    if ((robot_.actuator()->jointState() - clear).norm() < 1e-3) continue;
    manip::GraspResult moved;
    if (!moveArmTo(scene, clear, moved)) {  // the move's own error, not a square unseen
      seen.ok = false;
      seen.failure = std::string(
                         "unknown_square: the arm could not move out of the camera's "
                         "way: ") +
                     manip::toString(moved.error) + ": " + moved.message;
      return seen;
    }
    seen = board_->read(scene, &moved);
    if (!seen.ok || seen.unknown.empty()) return seen;
  }
  squares = listed(seen.unknown);
  seen.ok = false;
  seen.failure = "unknown_square: the camera cannot see square(s) " + squares +
                 " (hidden, or washed out by glare) with the arm out of the way";
  return seen;
}

Match::State Match::parseBoard(GameReport& report) {
  const BoardRead seen = readBoard(scene_, nullptr);
  if (!seen.ok) {
    report.failure = seen.failure;
    announce("Sorry! I cannot read the board (" + seen.failure + ").");
    return State::done;
  }
  report.board = seen.board;
  report.winner = winner(report.board);
  if (report.winner == Colour::none && !full(report.board)) return State::choose_square;
  announce(report.winner != Colour::none ? std::string(toString(report.winner)) + " wins."
                                         : "It's a draw.");
  return State::sweep;
}

Match::State Match::chooseSquare(GameReport& report) {
  announce("Next move.");
  // The player chooses among the squares the robot can still fill: a square it cannot reach
  // around the pieces already placed is taken off the player's board and the player chooses
  // again.
  Board offered = report.board;
  while (!emptySquares(offered).empty()) {
    square_ = (turn_ == Colour::blue ? blue_ : green_)(offered, turn_);
    if (feasible(turn_, square_)) {
      progress_ << "  " << toString(turn_) << " to square " << square_ << "\n";
      return options_.supply == Supply::spawn ? State::put_down_next_piece : State::find_pieces;
    }
    announce("Sorry! I cannot reach square " + std::to_string(square_) +
             ". Please choose another.");
    ++report.squares_refused;
    offered[square_] = other(turn_);  // looks taken to the player
  }
  announce("Sorry! I cannot reach any empty square around the pieces on the board.");
  // Which squares were left, for telling the ways games end apart.
  std::string left;
  for (const int square : emptySquares(report.board))
    left += (left.empty() ? "" : ", ") + std::to_string(square);
  report.failure = "no_reachable_square: square(s) " + left + " left";
  MoveRecord stuck;
  stuck.colour = turn_;
  stuck.error = "no_reachable_square";
  stuck.planning_time = feasibility_time_;
  feasibility_time_ = 0.0;
  report.moves.push_back(stuck);
  report.stuck = true;
  return State::sweep;
}

Match::State Match::putDownNextPiece() {
  piece_ = nextPieceName(turn_);  // as feasibility named it
  ++pieces_made_;
  scene_.objects.push_back(makePiece(layout_, piece_, layout_.spawn_x, layout_.spawn_y));
  if (replay_) replay_->addObjects(scene_);
  return State::find_pieces;
}

Match::State Match::movePiece(GameReport& report) {
  MoveRecord move;
  move.colour = turn_;
  move.square = square_;
  move.planning_time = feasibility_time_;
  feasibility_time_ = 0.0;
  if (!runShifts(move, report)) return State::done;
  const bool shifted = !shifts_.empty();
  if (!runMove(piece_, shifted ? shifts_.back().from : square_, shifted ? 2 : 0, planned_, move,
               report))
    return State::done;
  ++move_number_;
  report.moves.push_back(move);
  turn_ = other(turn_);
  return State::read_board;
}

bool Match::keptOnTableAsSeen(Planned& planned, const manip::Request& request) {
  if (sameTable(planned.table, scene_)) return true;
  // Pieces stand where they were seen, a few millimetres from where the plan had them.
  const std::string why = grasper_.revalidate(scene_, request, planned.result);
  if (!why.empty()) {
    progress_ << "  the plan for " << request.object
              << " does not hold on the table as seen: " << why << "\n";
    return false;
  }
  progress_ << "  the plan for " << request.object << " holds on the table as seen\n";
  planned.table = scene_;
  return true;
}

bool Match::runMove(const std::string& piece, int square, unsigned part, const Planned& planned,
                    MoveRecord& move, GameReport& report) {
  // The move as feasibility planned it: the same request, and its plan while the table is the
  // same (after a shift the neighbour stands where it was seen, not where it was planned to).
  manip::Request request = moveRequest(piece, square, part);
  request.type = manip::RequestType::move_to;
  // The table as the game knows it (with a newly put-down piece) is the simulator's.
  manip::resetSimulation(robot_, scene_);
  const bool unchanged = sameTable(planned.table, scene_);
  const manip::GraspResult result =
      unchanged ? grasper_.execute(scene_, request, planned.result) : grasper_.run(scene_, request);
  if (options_.on_move) options_.on_move(scene_, request, result);
  // A re-plan after a slip started from a table the game did not see.
  if (options_.recheck && result.ok && result.replans == 0) {
    ++report.requests_rechecked;
    // Every phase at 0.5 mrad, a carry by the data sheet's push rule.
    for (const std::string& problem : manip::check::recheckResult(
             robot_.arm(), *recheck_world_, scene_, request, result, 0.0005)) {
      progress_ << "  re-check: " << problem << "\n";
      report.recheck_problems.push_back(request.object + " to square " + std::to_string(square) +
                                        ", " + problem);
    }
  }
  // A plan executed as made was counted at feasibility; re-plans after a slip were not.
  move.planning_time += result.planning_time - (unchanged ? planned.result.planning_time : 0.0);
  if (replay_) replay_->addResult(result);
  move.ok = result.ok;
  if (!result.ok) {
    ++move_number_;
    move.error = manip::toString(result.error);
    report.moves.push_back(move);
    report.failure = move.error + ": " + result.message;
    stopFor(report, result, std::string("Sorry! I cannot move the ") + toString(turn_) + " piece.");
    return false;
  }
  if (board_->seesTable()) {  // where the piece went, as the board source sees it
    const BoardRead seen = readBoard(scene_, &result);
    if (!seen.ok) {
      ++move_number_;
      report.moves.push_back(move);
      report.failure = seen.failure;
      announce("Sorry! I cannot read the board (" + seen.failure + ").");
      return false;
    }
    for (const auto& object : scene_.objects)
      if (object.spec.name == piece)
        move.placement_error =
            std::max(move.placement_error, std::hypot(object.spec.pose.x - layout_.x[square],
                                                      object.spec.pose.y - layout_.y[square]));
  } else {
    // An actuator that cannot see the table (servos without a camera): the piece is taken to
    // be where it was delivered.
    for (auto& object : scene_.objects)
      if (object.spec.name == piece)
        object.spec.pose = {layout_.x[square], layout_.y[square], object.spec.pose.heading};
  }
  scene_.arm = robot_.actuator()->jointState();
  move.relocations += static_cast<int>(result.relocations.size());
  for (const manip::Relocation& pushed : result.relocations)
    announce(pushed.object == piece
                 ? "I set the piece down on the way and took it from another side."
             : pushed.nudged ? "I nudged " + pushed.object + " a few millimetres to make room."
                             : "I pushed " + pushed.object + " out of the way" +
                                   (pushed.restored ? " and back." : "."));
  return true;
}

Match::State Match::sweep(GameReport& report) {
  announce("Sweeping the board.");
  manip::Request sweep = manip::Request::sweep(M_PI / 2, -M_PI);
  sweep.time_limit = 30.0;
  manip::resetSimulation(robot_, scene_);
  // Laid out, the pieces left in the supply stand where the swing goes and are swept with the
  // board. Planned around, they can leave the arm no way to the start pose (in 3 of 10 games
  // even with 1,000,000 iterations), so the way there may push them too.
  manip::Scene planned = scene_;
  for (const Colour colour : {Colour::blue, Colour::green})
    for (const std::string& name : candidatesFor(colour, 4))
      std::erase_if(planned.objects,
                    [&](const manip::SceneObject& o) { return o.spec.name == name; });
  const manip::GraspResult result = sweeper_.run(planned, sweep);
  if (replay_) replay_->addResult(result);
  report.completed = result.ok && !report.stuck;
  if (!result.ok) {
    report.failure = std::string("sweep: ") + manip::toString(result.error) + ": " + result.message;
    stopFor(report, result, "Sorry! I cannot sweep the board.");
  }
  manip::Scene swept = scene_;
  const BoardRead after = board_->read(swept, &result);
  report.board_cleared =
      result.ok && (!board_->seesTable() ||
                    (after.ok && after.unknown.empty() && emptySquares(after.board).size() == 9));
  return State::done;
}

}  // namespace tictactoe
