#pragma once
// A command's output, or a report, as its lines: what the tests compare line by line.
#include <sstream>
#include <string>
#include <vector>

namespace pcl_ibs_test {

/** The lines of \a text, without their newlines (a last line without one counts too). */
inline std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    out.push_back(line);
  return out;
}

} // namespace pcl_ibs_test
