#include "cli_run.h"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

namespace pcl_ibs_test {

int runCli(const std::string& cli, const std::string& args, const std::string& err_file,
           std::string& err) {
  const int status = std::system((cli + " " + args + " 2>" + err_file + " >/dev/null").c_str());
  std::ifstream in(err_file);
  std::stringstream text;
  text << in.rdbuf();
  err = text.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace pcl_ibs_test
