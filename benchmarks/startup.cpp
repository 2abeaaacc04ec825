#include "startup.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <cassert>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

#include "manip/types.hpp"

extern char** environ;

namespace manip::bench {
namespace {

// Wall time of one run of `args`, stdout and stderr to /dev/null; spawned directly, so no shell
// start-up is counted.
double runOnce(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& arg : args) argv.push_back(const_cast<char*>(arg.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  if (posix_spawn_file_actions_init(&actions) != 0 ||
      posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0) != 0 ||
      posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0) != 0)
    throw Error("cannot prepare to start " + args[0]);
  const auto started = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) throw Error("cannot start " + args[0] + ": " + std::strerror(spawned));
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw Error("cannot wait for " + args[0] + ": " + std::strerror(errno));
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  const std::string command = "'" + args[0] + " " + args[1] + "'";
  if (WIFSIGNALED(status))
    throw Error(command + " was killed by signal " + std::to_string(WTERMSIG(status)));
  // 1 is a request that failed: the process started and answered all the same.
  if (WEXITSTATUS(status) > 1)
    throw Error(command + " ended with exit status " + std::to_string(WEXITSTATUS(status)));
  return ms;
}

double median(std::vector<double> values) {
  assert(!values.empty());
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

StartupFigures measureStartup(const std::filesystem::path& tool, const std::string& config,
                              const std::string& scene, int runs) {
  std::vector<double> checks, plans;
  for (int r = 0; r < runs; ++r) {
    checks.push_back(runOnce({tool.string(), "check-config", config}));
    plans.push_back(runOnce({tool.string(), "plan", scene, "--config", config}));
  }
  return {runs, median(checks), median(plans)};
}

std::string startupLine(const StartupFigures& figures, const std::string& scene_name) {
  char line[200];
  std::snprintf(line, sizeof line,
                "start-up (median of %d whole processes): check-config %.1f ms, plan %s %.1f ms",
                figures.runs, figures.check_config_ms, scene_name.c_str(), figures.plan_ms);
  return line;
}

}  // namespace manip::bench
