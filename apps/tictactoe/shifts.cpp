// Walled-in squares filled by pushing the mover's own pieces on (pieces of a colour are
// alike): a neighbour into the square, and its square filled by the new piece or, in a chain,
// by a neighbour of its own.
#include <algorithm>
#include <cmath>

#include "match.hpp"

namespace tictactoe {
namespace {

// Squares this close are next to each other: along the board's rows and diagonally (75 mm and
// 106 mm apart on the data sheet's board).
constexpr double kNeighbourDistance = 0.115;

}  // namespace

bool Match::fillByShifts(const manip::Scene& table, Colour colour, int square,
                         const std::vector<std::string>& pieces, int pushes) {
  const unsigned part = shiftPart(shifts_.size());
  for (const auto& candidate : sameColourNeighbours(table, colour, square)) {
    // Named, not bound: clang 14 cannot capture a structured binding in a lambda.
    const int from = candidate.first;
    const std::string& neighbour = candidate.second;
    // Not a piece pushed already, nor one standing where an earlier push put it.
    const bool in_chain = std::any_of(shifts_.begin(), shifts_.end(), [&](const Shift& shift) {
      return shift.piece == neighbour || shift.into == from;
    });
    if (in_chain) continue;
    const manip::GraspResult& in = shiftPlan(table, neighbour, square, part);
    if (!in.ok) continue;
    manip::Scene after = table;
    for (auto& object : after.objects)
      if (object.spec.name == neighbour)
        object.spec.pose = {layout_.x[square], layout_.y[square], object.spec.pose.heading};
    after.arm = in.phases.back().path.back();
    shifts_.push_back(Shift{neighbour, from, square, {table, in}});
    if (pushes > 1) {
      // The neighbour's own square walled in too: filled from one of its neighbours in turn.
      if (fillByShifts(after, colour, from, pieces, pushes - 1)) return true;
    } else {
      for (const auto& name : pieces) {
        const manip::GraspResult planned = grasper_.plan(after, moveRequest(name, from, 2));
        feasibility_time_ += planned.planning_time;
        if (!planned.ok) {
          progress_ << "  square " << from << " (left by " << neighbour << "), " << name << ": "
                    << manip::toString(planned.error) << ": " << planned.message << "\n";
          continue;
        }
        piece_ = name;
        planned_ = {after, planned};
        for (const Shift& shift : shifts_)
          progress_ << "  square " << shift.into << ": " << shift.piece << " from square "
                    << shift.from << " into it\n";
        progress_ << "  " << name << " to square " << from << "\n";
        return true;
      }
    }
    shifts_.pop_back();
  }
  return false;
}

bool Match::runShifts(MoveRecord& move, GameReport& report) {
  bool extended = false;
  for (size_t k = 0; k < shifts_.size(); ++k) {
    // Copied: extendChain adds to shifts_.
    const std::string piece = shifts_[k].piece;
    const int vacated = shifts_[k].from, into = shifts_[k].into;
    const unsigned part = shiftPart(k);
    // Not kept, the push is planned again on the table as it is (runMove).
    keptOnTableAsSeen(shifts_[k].in, moveRequest(piece, into, part));
    if (!runMove(piece, into, part, shifts_[k].in, move, report)) return false;
    const std::string pushed = "I pushed " + piece + " from square " + std::to_string(vacated) +
                               " into square " + std::to_string(into);
    if (k + 1 < shifts_.size()) {
      announce(pushed + ".");
      continue;
    }
    replanAfterShift(move);
    // Pushed pieces end a few millimetres off, and the square left may no longer take the new
    // piece: the chain then goes on from there, planned on the table as it is (once a move,
    // within max_shifts).
    if (!planned_.result.ok && !extended) {
      extended = true;
      if (extendChain(move)) {
        announce(pushed + "; the new piece does not fit on square " + std::to_string(vacated) +
                 " now, so I fill it from a neighbour.");
        continue;
      }
    }
    // When the new piece has no way there either, runMove says so next.
    announce(pushed + (planned_.result.ok
                           ? "; the new piece goes to square " + std::to_string(vacated) + "."
                           : "."));
  }
  return true;
}

const manip::GraspResult& Match::shiftPlan(const manip::Scene& table, const std::string& neighbour,
                                           int square, unsigned part) {
  // Chains are tried shortest first, so the pushes they begin with are asked for again; the
  // table a push is planned on follows from the pushes before it.
  std::string key;
  for (const Shift& shift : shifts_) key += shift.piece + ">" + std::to_string(shift.into) + ";";
  key += neighbour + ">" + std::to_string(square);
  if (const auto known = shift_plans_.find(key); known != shift_plans_.end()) return known->second;
  manip::GraspResult& in = shift_plans_[key];
  in = grasper_.plan(table, moveRequest(neighbour, square, part));
  feasibility_time_ += in.planning_time;
  if (!in.ok)
    progress_ << "  square " << square << ", " << neighbour
              << " pushed in: " << manip::toString(in.error) << ": " << in.message << "\n";
  return in;
}

std::vector<std::pair<int, std::string>> Match::sameColourNeighbours(const manip::Scene& table,
                                                                     Colour colour,
                                                                     int square) const {
  std::vector<std::pair<double, std::pair<int, std::string>>> found;
  for (int from = 0; from < 9; ++from) {
    const double apart =
        std::hypot(layout_.x[from] - layout_.x[square], layout_.y[from] - layout_.y[square]);
    if (from == square || apart > kNeighbourDistance) continue;
    for (const auto& object : table.objects)
      if (colourOf(object.spec.name) == colour &&
          std::hypot(object.spec.pose.x - layout_.x[from], object.spec.pose.y - layout_.y[from]) <=
              layout_.square_tolerance)
        found.push_back({apart, {from, object.spec.name}});
  }
  std::sort(found.begin(), found.end());
  std::vector<std::pair<int, std::string>> neighbours;
  for (auto& entry : found) neighbours.push_back(entry.second);
  return neighbours;
}

std::vector<std::string> Match::newPieces(int square) const {
  std::vector<std::string> pieces{piece_};
  if (options_.supply == Supply::laid_out)
    for (const std::string& name : candidatesFor(turn_, square))
      if (name != piece_ && static_cast<int>(pieces.size()) <= options_.supply_pieces_tried)
        pieces.push_back(name);
  return pieces;
}

void Match::replanAfterShift(MoveRecord& move) {
  const int to = shifts_.back().from;
  if (keptOnTableAsSeen(planned_, moveRequest(piece_, to, 2))) return;
  // Planned on the table as it is, with the other pieces of the supply as well.
  for (const std::string& name : newPieces(to)) {
    const manip::GraspResult planned = grasper_.plan(scene_, moveRequest(name, to, 2));
    move.planning_time += planned.planning_time;
    // A failure is kept too: runMove then reports it instead of planning it once more.
    planned_ = {scene_, planned};
    if (!planned.ok) {
      progress_ << "  square " << to << ", " << name
                << " on the table as it is: " << manip::toString(planned.error) << ": "
                << planned.message << "\n";
      continue;
    }
    piece_ = name;
    return;
  }
}

bool Match::extendChain(MoveRecord& move) {
  const int square = shifts_.back().from;
  const Planned failed = planned_;
  // The cached pushes were planned on the table feasibility expected, not on this one.
  shift_plans_.clear();
  bool found = false;
  const int left = options_.max_shifts - static_cast<int>(shifts_.size());
  for (int pushes = 1; pushes <= left && !found; ++pushes)
    found = fillByShifts(scene_, turn_, square, newPieces(square), pushes);
  move.planning_time += feasibility_time_;
  feasibility_time_ = 0.0;
  if (!found) planned_ = failed;  // the failure replanAfterShift found is the one to report
  return found;
}

}  // namespace tictactoe
