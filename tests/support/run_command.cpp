#include <sys/wait.h>
#include <array>
#include <cstdio>

#include "test_support.hpp"

namespace manip::test {

CommandResult runCommand(const std::string& command) {
  CommandResult result;
  // In a subshell, so that a command's own stderr redirection wins over the merge.
  FILE* pipe = popen(("( " + command + " ) 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace manip::test
