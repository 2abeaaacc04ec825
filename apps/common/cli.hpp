// What the command-line tools (manip, tictactoe, manip-bench) share.
#pragma once

#include <boost/program_options.hpp>
#include <vector>

namespace manip::cli {

// The p-quantile (p in [0, 1]) of `values`, interpolated between neighbouring ranks; NaN when
// there are none (JSON shows it as null).
double percentile(std::vector<double> values, double p);

// Parses the command line into `vm`. For --help, prints the options and returns false.
bool parseCommandLine(int argc, const char* const* argv,
                      const boost::program_options::options_description& options,
                      boost::program_options::variables_map& vm);

}  // namespace manip::cli
