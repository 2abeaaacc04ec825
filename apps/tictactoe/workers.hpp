// Plays a session's games in several processes, for long benchmark runs on a multi-core
// machine. Each worker is a fork made before anything is loaded: it loads its own robot and
// takes the next game not yet taken from a counter the workers share, so that a worker whose
// games were quick does not idle while another plays on; every game's report comes back over a
// pipe as JSON. Each game is seeded from its number alone, so the figures are those of a
// single process.
#pragma once

#include <functional>
#include <optional>
#include <ostream>
#include <vector>

#include "match.hpp"

namespace tictactoe {

// Hands a played game (numbered from 0) to the session.
using GameSink = std::function<void(int game, const GameReport& report)>;
// The number of the next game to play, or -1 when every game of the session is taken.
using NextGame = std::function<int()>;
// Plays the games `next` gives until it gives -1, handing each to the sink.
using GamePlayer = std::function<void(const NextGame& next, const GameSink& sink)>;

// The worker processes to start for `requested` jobs: at least 1, at most one per game and
// one per core (each builds a whole robot; more than the cores only queue). A request cut
// down is said on `notes`. Throws manip::Error below 1.
int workerCount(int requested, int games, std::ostream& notes);

// The report of each of `games` games, played by `jobs` worker processes; a game a worker
// did not reach (it stopped on an arm fault) has none. Throws manip::Error when a worker
// fails, with what it said.
std::vector<std::optional<GameReport>> playInWorkers(int games, int jobs, const GamePlayer& play);

}  // namespace tictactoe
