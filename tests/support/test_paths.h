#pragma once
// Paths the test executables receive from CMake (see tests/CMakeLists.txt).
#include <string>

namespace pcl_ibs_test {
/** Root of the shared real data (../shared/data relative to the project). */
inline std::string dataDir() {
  return PCL_IBS_DATA_DIR;
}
/** The project's source tree (test inputs kept in the repository: tests/data). */
inline std::string sourceDir() {
  return PCL_IBS_SOURCE_DIR;
}
#ifdef PCL_IBS_CLI // defined for the test executables, not for the benchmarks
/** The pcl_ibs command-line tool built by this tree. */
inline std::string cliPath() {
  return PCL_IBS_CLI;
}
#endif
} // namespace pcl_ibs_test
