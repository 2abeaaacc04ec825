#include "bench_report.hpp"

#include <unistd.h>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <ctime>
#include <fstream>
#include <set>
#include <sstream>

#include "manip/types.hpp"

namespace manip::bench {
namespace {

constexpr const char* kRunsHeader =
    "planner\tscenario\tseed\tsolved\terror\tplanning_time\tplanner_time\tsmoothing_time\t"
    "joint_length\ttool_length\tcollision_checks\titerations\trecheck_passed";

// Planner names carry the parameters users typed: `<` or `&` in one must not break the SVG.
std::string xmlEscaped(const std::string& text) {
  std::string out;
  for (const char c : text)
    out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

// The shortest text that reads back as the same double.
std::string exact(double value) {
  char text[32];
  return std::string(text, std::to_chars(text, text + sizeof text, value).ptr);
}

template <typename T>
T parse(const std::string& text, const std::string& where) {
  T value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size())
    throw Error(where + "'" + text + "' is not a number");
  return value;
}

}  // namespace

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
  // Planner names carry their parameters: the column is as wide as the longest.
  int width = 22;
  for (const auto& [planner, per] : summary)
    width = std::max(width, static_cast<int>(planner.size()));
  std::vector<char> line(width + 256);
  auto row = [&](const std::string& a, const std::string& b, const std::string& c,
                 const std::string& d, const std::string& e) {
    if (markdown)
      std::snprintf(line.data(), line.size(), "| %s | %s | %s | %s | %s |\n", a.c_str(), b.c_str(),
                    c.c_str(), d.c_str(), e.c_str());
    else
      std::snprintf(line.data(), line.size(), "%-*s  %-16s  %10s  %10s  %8s\n", width, a.c_str(),
                    b.c_str(), c.c_str(), d.c_str(), e.c_str());
    out << line.data();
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
  size_t longest = 0;
  for (const auto& [planner, s] : summary) longest = std::max(longest, planner.size());
  // Room for the longest label (" (100%)" added) at about 7 px a character.
  const int left = std::max(190, 7 * static_cast<int>(longest + 7) + 20);
  const int width = left + 570, bar = 26, top = 40;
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
        << xmlEscaped(planner) << " (" << 100 * all.solved / std::max(1, all.runs) << "%)</text>\n";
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

std::string runsTsv(const std::vector<Run>& runs) {
  std::ostringstream out;
  out << kRunsHeader << "\n";
  for (const Run& r : runs)
    out << r.planner << '\t' << r.scenario << '\t' << r.seed << '\t' << r.solved << '\t' << r.error
        << '\t' << exact(r.planning_time) << '\t' << exact(r.planner_time) << '\t'
        << exact(r.smoothing_time) << '\t' << exact(r.joint_length) << '\t' << exact(r.tool_length)
        << '\t' << r.collision_checks << '\t' << r.iterations << '\t' << r.recheck_passed << "\n";
  return out.str();
}

std::vector<Run> readRunsTsv(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw Error(file + ": cannot open (not a manip-bench --out folder?)");
  std::string line;
  if (!std::getline(in, line) || line != kRunsHeader)
    throw Error(file + ":1: not a manip-bench runs.tsv (its first line is not the header)");
  std::vector<Run> runs;
  for (int number = 2; std::getline(in, line); ++number) {
    const std::string where = file + ":" + std::to_string(number) + ": ";
    std::vector<std::string> f;
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, '\t');) f.push_back(field);
    if (line.ends_with('\t')) f.emplace_back();
    if (f.size() != 13) throw Error(where + "expected 13 tab-separated fields");
    Run r;
    r.planner = f[0];
    r.scenario = f[1];
    r.seed = parse<unsigned>(f[2], where);
    r.solved = parse<int>(f[3], where) != 0;
    r.error = f[4];
    r.planning_time = parse<double>(f[5], where);
    r.planner_time = parse<double>(f[6], where);
    r.smoothing_time = parse<double>(f[7], where);
    r.joint_length = parse<double>(f[8], where);
    r.tool_length = parse<double>(f[9], where);
    r.collision_checks = parse<long>(f[10], where);
    r.iterations = parse<long>(f[11], where);
    r.recheck_passed = parse<int>(f[12], where) != 0;
    runs.push_back(std::move(r));
  }
  return runs;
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
