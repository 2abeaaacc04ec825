// Outputs of the comparison harness: the summary table (text and Markdown), an SVG plot of
// planning time per planner, a log in OMPL's benchmark format, which Debian's
// ompl_benchmark_statistics turns into the database Planner Arena reads, and runs.tsv, every
// run's measurements, from which `manip-bench --merge` summarises the shards of a campaign.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "cli.hpp"

namespace manip::bench {

struct Run {
  std::string planner;  // planner/collision, e.g. "native/sat2d"
  std::string scenario;
  unsigned seed = 0;
  bool solved = false;
  std::string error;
  double planning_time = 0.0;   // s, the whole request as the Grasper plans it
  double planner_time = 0.0;    // s, of which in the planner (searching and smoothing)
  double smoothing_time = 0.0;  // s, of which smoothing
  double joint_length = 0.0, tool_length = 0.0;  // rad, m
  long collision_checks = 0, iterations = 0;
  bool recheck_passed = false;
};

struct Summary {
  int runs = 0, solved = 0;
  double median = 0.0, p95 = 0.0;  // s, over solved runs
};

using cli::percentile;
std::map<std::string, std::map<std::string, Summary>> summarise(
    const std::vector<Run>& runs);  // planner -> scenario
std::string table(const std::vector<Run>& runs, bool markdown);
std::string plotSvg(const std::vector<Run>& runs);
// One run a line, tab-separated, every field, times to the last bit: merged shards give the
// table one unsharded run would.
std::string runsTsv(const std::vector<Run>& runs);
// Throws Error with file:line for anything but runsTsv's format.
std::vector<Run> readRunsTsv(const std::string& file);
std::string omplLog(const std::vector<Run>& runs, const std::string& experiment, double time_limit,
                    unsigned seed, double total_time);

}  // namespace manip::bench
