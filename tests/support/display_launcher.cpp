#include "display_launcher.h"

#include <unistd.h>

#include <cstdlib>

namespace pcl_ibs_test {

bool displayLauncher(const std::string& screen, std::vector<std::string>& words) {
  words.clear();
  const char* display = std::getenv("DISPLAY");
  if (display && *display)
    return true;
  if (std::system("command -v xvfb-run >/dev/null 2>&1") != 0)
    return false;
  // Spaced 8 apart from :200 up, so that the search of one test (-a tries N, N+1, ... while a
  // display is taken) rarely reaches another's start.
  const long server = 200 + 8 * (static_cast<long>(getpid()) % 500);
  words = {"xvfb-run", "-a",
           "-n",       std::to_string(server),
           "-s",       "-screen 0 " + screen + " -noreset -nolisten tcp"};
  return true;
}

std::string shellPrefix(const std::vector<std::string>& words) {
  std::string prefix;
  for (const auto& word : words) {
    std::string quoted = "'";
    for (const char c : word)
      quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    prefix += quoted + "' ";
  }
  return prefix;
}

} // namespace pcl_ibs_test
