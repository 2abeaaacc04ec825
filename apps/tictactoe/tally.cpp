#include "tally.hpp"

#include <cstdio>

#include "cli.hpp"

namespace tictactoe {

using manip::cli::percentile;

nlohmann::json toJson(const GameReport& report) {
  nlohmann::json moves = nlohmann::json::array();
  for (const auto& move : report.moves)
    moves.push_back({{"ok", move.ok},
                     {"error", move.error},
                     {"planning_time", move.planning_time},
                     {"placement_error", move.placement_error},
                     {"relocations", move.relocations}});
  return {{"completed", report.completed},
          {"winner", toString(report.winner)},
          {"board_cleared", report.board_cleared},
          {"squares_refused", report.squares_refused},
          {"failure", report.failure},
          {"arm_fault", report.arm_fault},
          {"requests_rechecked", report.requests_rechecked},
          {"recheck_problems", report.recheck_problems},
          {"moves", moves}};
}

GameReport gameReportFromJson(const nlohmann::json& json) {
  GameReport report;
  report.completed = json.at("completed").get<bool>();
  const std::string winner = json.at("winner").get<std::string>();
  report.winner = winner == toString(Colour::blue)    ? Colour::blue
                  : winner == toString(Colour::green) ? Colour::green
                                                      : Colour::none;
  report.board_cleared = json.at("board_cleared").get<bool>();
  report.squares_refused = json.at("squares_refused").get<int>();
  report.failure = json.at("failure").get<std::string>();
  report.arm_fault = json.at("arm_fault").get<bool>();
  report.requests_rechecked = json.at("requests_rechecked").get<int>();
  report.recheck_problems = json.at("recheck_problems").get<std::vector<std::string>>();
  for (const auto& move : json.at("moves")) {
    MoveRecord record;
    record.ok = move.at("ok").get<bool>();
    record.error = move.at("error").get<std::string>();
    record.planning_time = move.at("planning_time").get<double>();
    record.placement_error = move.at("placement_error").get<double>();
    record.relocations = move.at("relocations").get<int>();
    report.moves.push_back(record);
  }
  return report;
}

void Tally::add(int game, const GameReport& report) {
  completed_ += report.completed;
  cleared_ += report.board_cleared;
  if (report.completed) ++winners_[toString(report.winner)];
  for (const auto& move : report.moves) {
    planning_.push_back(move.planning_time);
    relocated_ += move.relocations;
    if (move.ok) {
      ++placed_;
      placement_.push_back(move.placement_error);
    } else {
      ++failures_[move.error];
    }
  }
  if (!report.completed && report.failure.rfind("sweep", 0) == 0) ++failures_["sweep"];
  refused_ += report.squares_refused;
  rechecked_ += report.requests_rechecked;
  for (const std::string& problem : report.recheck_problems)
    recheck_problems_.push_back({{"game", game}, {"problem", problem}});
  if (!report.completed && !report.failure.empty())
    stopped_.push_back({{"game", game}, {"reason", report.failure}});
}

nlohmann::json Tally::summary(int games, const std::string& board_from) const {
  nlohmann::json summary = {
      {"games", games},
      {"board_from", board_from},
      {"completed", completed_},
      {"boards_cleared", cleared_},
      {"pieces_placed", placed_},
      {"failures", failures_},
      {"stopped", stopped_},
      {"results", winners_},
      {"squares_refused", refused_},
      {"relocations", relocated_},
      {"planning_time_s",
       {{"p50", percentile(planning_, 0.5)},
        {"p95", percentile(planning_, 0.95)},
        {"p99", percentile(planning_, 0.99)},
        {"max", percentile(planning_, 1.0)}}},
      {"placement_error_m",
       {{"p50", percentile(placement_, 0.5)}, {"max", percentile(placement_, 1.0)}}}};
  if (recheck_) summary["recheck"] = {{"requests", rechecked_}, {"problems", recheck_problems_}};
  return summary;
}

void Tally::print(std::ostream& out, int games) const {
  out << "\nsummary: " << completed_ << " of " << games << " games completed, " << placed_
      << " pieces placed, " << cleared_ << " boards swept clean, " << refused_
      << " squares refused as unreachable\n";
  for (const auto& [who, count] : winners_)
    out << "  " << (who == "none" ? "draws" : who + " won") << ": " << count << "\n";
  for (const auto& [kind, count] : failures_) out << "  failed: " << kind << " x" << count << "\n";
  for (const auto& stop : stopped_)
    out << "  game " << stop["game"] << " ended: " << stop["reason"].get<std::string>() << "\n";
  char line[160];
  std::snprintf(line, sizeof line,
                "  planning time per move: p50 %.2f ms, p95 %.2f ms, max %.2f ms\n",
                percentile(planning_, 0.5) * 1e3, percentile(planning_, 0.95) * 1e3,
                percentile(planning_, 1.0) * 1e3);
  out << line;
  std::snprintf(line, sizeof line, "  placement error: p50 %.1f mm, max %.1f mm\n",
                percentile(placement_, 0.5) * 1e3, percentile(placement_, 1.0) * 1e3);
  out << line;
  if (recheck_) {
    out << "  re-checked: " << rechecked_ << " requests, " << recheck_problems_.size()
        << " problems\n";
    for (const auto& found : recheck_problems_)
      out << "    game " << found["game"] << ": " << found["problem"].get<std::string>() << "\n";
  }
}

}  // namespace tictactoe
