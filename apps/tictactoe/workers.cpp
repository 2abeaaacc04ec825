#include "workers.hpp"

#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <new>
#include <string>
#include <thread>

#include "manip/types.hpp"
#include "tally.hpp"

namespace tictactoe {
namespace {

// A worker's whole life: play, write one JSON line per game, exit without returning.
[[noreturn]] void runWorker(std::atomic<int>& taken, int games, const GamePlayer& play, int fd) {
  FILE* out = fdopen(fd, "w");
  int status = 0;
  const NextGame next = [&] {
    const int game = taken.fetch_add(1);
    return game < games ? game : -1;
  };
  try {
    play(next, [&](int game, const GameReport& report) {
      const std::string line =
          manip::jsonText(nlohmann::json{{"game", game}, {"report", toJson(report)}});
      std::fprintf(out, "%s\n", line.c_str());
      std::fflush(out);
    });
  } catch (const std::exception& e) {
    std::fprintf(out, "%s\n", manip::jsonText(nlohmann::json{{"error", e.what()}}).c_str());
    status = 2;
  }
  std::fclose(out);
  std::cout.flush();
  std::cerr.flush();
  // Not exit(): the worker's copy of the parent's state is not its to tear down.
  _exit(status);
}

// A counter in memory the forked workers share (an anonymous shared mapping made before the
// forks; a lock-free atomic works across processes there).
class SharedCounter {
 public:
  SharedCounter() {
    void* memory = mmap(nullptr, sizeof(std::atomic<int>), PROT_READ | PROT_WRITE,
                        MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if (memory == MAP_FAILED) throw manip::Error("cannot share memory with the game workers");
    counter_ = new (memory) std::atomic<int>(0);
  }
  ~SharedCounter() { munmap(counter_, sizeof(std::atomic<int>)); }
  SharedCounter(const SharedCounter&) = delete;
  SharedCounter& operator=(const SharedCounter&) = delete;
  std::atomic<int>& get() { return *counter_; }

 private:
  static_assert(std::atomic<int>::is_always_lock_free);
  std::atomic<int>* counter_;
};

}  // namespace

int workerCount(int requested, int games, std::ostream& notes) {
  if (requested < 1) throw manip::Error("--jobs must be at least 1");
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int count = std::min({requested, games, cores});
  if (count < requested)
    notes << "tictactoe: --jobs " << requested << " cut to " << count << " (" << games
          << (games == 1 ? " game, " : " games, ") << cores << (cores == 1 ? " core)" : " cores)")
          << "\n";
  return count;
}

std::vector<std::optional<GameReport>> playInWorkers(int games, int jobs, const GamePlayer& play) {
  SharedCounter taken;
  std::vector<pid_t> pids;
  std::vector<FILE*> pipes;
  for (int worker = 0; worker < jobs; ++worker) {
    int fds[2];
    if (pipe(fds) != 0)
      throw manip::Error("cannot create a pipe for game worker " + std::to_string(worker + 1));
    std::cout.flush();
    std::cerr.flush();
    const pid_t pid = fork();
    if (pid < 0) throw manip::Error("cannot start game worker " + std::to_string(worker + 1));
    if (pid == 0) {
      close(fds[0]);
      for (FILE* other : pipes) std::fclose(other);
      runWorker(taken.get(), games, play, fds[1]);
    }
    close(fds[1]);
    pids.push_back(pid);
    pipes.push_back(fdopen(fds[0], "r"));
  }

  // Every pipe read at once, by a thread each: read one after the other, a worker whose pipe
  // filled up (some 60 games' reports) would wait for those before it to play all theirs.
  std::vector<std::vector<std::string>> lines(static_cast<size_t>(jobs));
  {
    std::vector<std::jthread> readers;
    for (int worker = 0; worker < jobs; ++worker)
      readers.emplace_back([&lines, &pipes, worker] {
        char* line = nullptr;
        size_t capacity = 0;
        while (getline(&line, &capacity, pipes[worker]) > 0) lines[worker].emplace_back(line);
        std::free(line);
        std::fclose(pipes[worker]);
      });
  }

  std::vector<std::optional<GameReport>> reports(games);
  std::string failure;
  for (int worker = 0; worker < jobs; ++worker) {
    for (const std::string& line : lines[worker]) {
      const auto message = nlohmann::json::parse(line, nullptr, false);
      if (!failure.empty()) continue;  // the first failure is the one reported
      if (message.is_discarded() || !message.is_object()) {
        failure = "game worker " + std::to_string(worker + 1) + " wrote something unreadable";
      } else if (message.contains("error")) {
        failure = "game worker " + std::to_string(worker + 1) + ": " +
                  message["error"].get<std::string>();
      } else {
        const int game = message.at("game").get<int>();
        if (game >= 0 && game < games) reports[game] = gameReportFromJson(message.at("report"));
      }
    }
    int status = 0;
    waitpid(pids[worker], &status, 0);
    if (failure.empty() && !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
      failure = "game worker " + std::to_string(worker + 1) + " stopped abnormally (status " +
                std::to_string(status) + ")";
  }
  if (!failure.empty()) throw manip::Error(failure);
  return reports;
}

}  // namespace tictactoe
