#pragma once
// Running the pcl_ibs tool from a test: the exit code, and what it wrote to stderr.
#include <string>

namespace pcl_ibs_test {

/** Runs `pcl_ibs ARGS` (stdout discarded; stderr through \a err_file into \a err). Returns the
 * exit code, or -1 if it did not exit (a crash). */
int runCli(const std::string& cli, const std::string& args, const std::string& err_file,
           std::string& err);

} // namespace pcl_ibs_test
