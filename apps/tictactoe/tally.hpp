// The figures of a session of games: what `tictactoe` prints at the end, as text or JSON.
// Games can be played by several worker processes (workers.hpp); each game's report crosses
// the pipe as JSON, so the tally is the same whichever process played a game.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "match.hpp"

namespace tictactoe {

// What the tally needs of a game, and the JSON it crosses a pipe as.
nlohmann::json toJson(const GameReport& report);
GameReport gameReportFromJson(const nlohmann::json& json);

class Tally {
 public:
  // `rechecked`: the games re-check their requests (--recheck); the summary then says how many
  // and what was found, even when none was.
  explicit Tally(bool rechecked = false) : recheck_(rechecked) {}
  // `game` counts from 1.
  void add(int game, const GameReport& report);
  int completed() const { return completed_; }
  nlohmann::json summary(int games, const std::string& board_from) const;
  void print(std::ostream& out, int games) const;

 private:
  int completed_ = 0, placed_ = 0, cleared_ = 0, refused_ = 0, relocated_ = 0;
  std::map<std::string, int> failures_, winners_;
  nlohmann::json stopped_ = nlohmann::json::array();  // why each uncompleted game ended
  std::vector<double> planning_, placement_;
  bool recheck_ = false;
  int rechecked_ = 0;
  nlohmann::json recheck_problems_ = nlohmann::json::array();  // {game, problem}
};

}  // namespace tictactoe
