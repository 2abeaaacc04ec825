#include "bench_report.hpp"

#include <unistd.h>
#include <algorithm>
#include <cmath>
#include <ctime>
#include <set>
#include <sstream>

namespace manip::bench {

std::map<std::string, std::map<std::string, Summary>> summarise(const std::vector<Run>& runs) {
  std::map<std::string, std::map<std::string, std::vector<double>>> times;
  std::map<std::string, std::map<std::string, Summary>> out;
  for (const Run& run : runs) {
    for (const std::string& scenario : {run.scenario, std::string("ALL")}) {
      Summary& s = out[run.planner][scenario];
      ++s.runs;
      if (run.solved) {
        ++s.solved;
        times[run.planner][scenario].push_back(run.planning_time);
      }
    }
  }
  // A whole game: the game_* scenarios of one seed, added up (solved only if all were).
  std::map<std::string, std::map<unsigned, std::pair<double, bool>>> games;
  std::map<std::string, std::map<unsigned, int>> game_parts;
  for (const Run& run : runs) {
    if (run.scenario.rfind("game_", 0) != 0) continue;
    auto& [sum, all_solved] = games[run.planner].try_emplace(run.seed, 0.0, true).first->second;
    sum += run.planning_time;
    all_solved = all_solved && run.solved;
    ++game_parts[run.planner][run.seed];
  }
  for (const auto& [planner, by_seed] : games) {
    Summary& s = out[planner]["GAME (sum)"];
    for (const auto& [seed, total] : by_seed) {
      ++s.runs;
      if (total.second && game_parts[planner][seed] >= 10) {
        ++s.solved;
        times[planner]["GAME (sum)"].push_back(total.first);
      }
    }
  }
  for (auto& [planner, scenarios] : out)
    for (auto& [scenario, s] : scenarios) {
      s.median = percentile(times[planner][scenario], 0.5);
      s.p95 = percentile(times[planner][scenario], 0.95);
    }
  return out;
}

std::string table(const std::vector<Run>& runs, bool markdown) {
  const auto summary = summarise(runs);
  std::set<std::string> scenarios;
  for (const Run& run : runs) scenarios.insert(run.scenario);
  scenarios.insert("ALL");
  for (const auto& [planner, per] : summary)
    if (per.contains("GAME (sum)")) scenarios.insert("GAME (sum)");
  std::ostringstream out;
  char line[256];
  auto row = [&](const std::string& a, const std::string& b, const std::string& c,
                 const std::string& d, const std::string& e) {
    if (markdown)
      std::snprintf(line, sizeof line, "| %s | %s | %s | %s | %s |\n", a.c_str(), b.c_str(),
                    c.c_str(), d.c_str(), e.c_str());
    else
      std::snprintf(line, sizeof line, "%-22s  %-16s  %10s  %10s  %8s\n", a.c_str(), b.c_str(),
                    c.c_str(), d.c_str(), e.c_str());
    out << line;
  };
  row("planner", "scenario", "median ms", "p95 ms", "solved");
  if (markdown) out << "|---|---|---:|---:|---:|\n";
  auto ms = [](double s) {
    char b[32];
    std::snprintf(b, sizeof b, std::isnan(s) ? "-" : "%.3f", s * 1e3);
    return std::string(b);
  };
  for (const auto& [planner, per_scenario] : summary)
    for (const auto& scenario : scenarios) {
      const auto found = per_scenario.find(scenario);
      if (found == per_scenario.end()) continue;
      const Summary& s = found->second;
      row(planner, scenario, ms(s.median), ms(s.p95),
          std::to_string(100 * s.solved / std::max(1, s.runs)) + "%");
    }
  return out.str();
}

std::string plotSvg(const std::vector<Run>& runs) {
  const auto summary = summarise(runs);
  const int width = 760, bar = 26, left = 190, top = 40;
  double largest = 1e-6;
  for (const auto& [planner, s] : summary)
    largest = std::max(largest, std::isnan(s.at("ALL").p95) ? 0.0 : s.at("ALL").p95);
  // A log scale: planners differ by orders of magnitude.
  const double low = std::log10(1e-5), high = std::log10(largest) + 0.3;
  auto x = [&](double seconds) {
    return left + (width - left - 20) * (std::log10(std::max(seconds, 1e-5)) - low) / (high - low);
  };
  std::ostringstream out;
  const int height = top + static_cast<int>(summary.size()) * (bar + 10) + 50;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
      << "\" font-family=\"sans-serif\" font-size=\"13\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"10\" y=\"22\" font-size=\"15\">Time to plan a request over the suite (median "
         "bar, p95 tick; log scale)</text>\n";
  int i = 0;
  for (const auto& [planner, s] : summary) {
    const Summary& all = s.at("ALL");
    const int y = top + i++ * (bar + 10);
    out << "<text x=\"" << left - 8 << "\" y=\"" << y + bar * 0.7 << "\" text-anchor=\"end\">"
        << planner << " (" << 100 * all.solved / std::max(1, all.runs) << "%)</text>\n";
    if (!std::isnan(all.median)) {
      out << "<rect x=\"" << left << "\" y=\"" << y << "\" width=\"" << x(all.median) - left
          << "\" height=\"" << bar << "\" fill=\"#4a7bd0\"/>\n";
      out << "<line x1=\"" << x(all.p95) << "\" x2=\"" << x(all.p95) << "\" y1=\"" << y
          << "\" y2=\"" << y + bar << "\" stroke=\"#d9480f\" stroke-width=\"3\"/>\n";
      char label[64];
      std::snprintf(label, sizeof label, "%.3f ms", all.median * 1e3);
      out << "<text x=\"" << x(all.median) + 4 << "\" y=\"" << y + bar * 0.7 << "\">" << label
          << "</text>\n";
    }
  }
  for (double decade = 1e-5; decade <= std::pow(10.0, high); decade *= 10) {
    const double px = x(decade);
    char label[32];
    std::snprintf(label, sizeof label,
                  decade < 1e-3 ? "%.0f us"
                  : decade < 1  ? "%.0f ms"
                                : "%.0f s",
                  decade < 1e-3 ? decade * 1e6
                  : decade < 1  ? decade * 1e3
                                : decade);
    out << "<line x1=\"" << px << "\" x2=\"" << px << "\" y1=\"" << top - 5 << "\" y2=\""
        << height - 40 << "\" stroke=\"#ccc\"/>\n"
        << "<text x=\"" << px << "\" y=\"" << height - 22 << "\" text-anchor=\"middle\">" << label
        << "</text>\n";
  }
  out << "</svg>\n";
  return out.str();
}

std::string omplLog(const std::vector<Run>& runs, const std::string& experiment, double time_limit,
                    unsigned seed, double total_time) {
  std::map<std::string, std::vector<const Run*>> by_planner;
  for (const Run& run : runs) by_planner[run.planner].push_back(&run);
  char host[256] = "localhost";
  gethostname(host, sizeof host);
  std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
  std::ostringstream out;
  out << "manip version 0.1.0\nExperiment " << experiment << "\nRunning on " << host
      << "\nStarting at " << date << "\n"
      << "<<<|\nmanip Grasper requests over the scenario suite\n|>>>\n<<<|\n|>>>\n"
      << seed << " is the random seed\n"
      << time_limit << " seconds per run\n0 MB per run\n"
      << (by_planner.empty() ? 0 : by_planner.begin()->second.size()) << " runs per planner\n"
      << total_time << " seconds spent to collect the data\n0 enum types\n"
      << by_planner.size() << " planners\n";
  for (const auto& [planner, list] : by_planner) {
    std::string name = planner;
    std::replace(name.begin(), name.end(), '/', '_');
    out << "manip_" << name << "\n0 common properties\n10 properties for each run\n"
        << "time REAL\nsolved BOOLEAN\nsmoothing_time REAL\npath_length REAL\ntool_path_length "
           "REAL\n"
        << "collision_checks INTEGER\niterations INTEGER\nrecheck_passed BOOLEAN\nseed "
           "INTEGER\nscenario VARCHAR(128)\n"
        << list.size() << " runs\n";
    for (const Run* r : list)
      out << r->planning_time << "; " << r->solved << "; " << r->smoothing_time << "; "
          << r->joint_length << "; " << r->tool_length << "; " << r->collision_checks << "; "
          << r->iterations << "; " << r->recheck_passed << "; " << r->seed << "; " << r->scenario
          << "; \n";
    out << ".\n";
  }
  return out.str();
}

}  // namespace manip::bench
