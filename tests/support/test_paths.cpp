// The build's paths (tests/CMakeLists.txt sets these definitions on this file alone).
#include "test_paths.h"

namespace pcl_ibs_test {
std::string dataDir() {
  return PCL_IBS_DATA_DIR;
}
std::string sourceDir() {
  return PCL_IBS_SOURCE_DIR;
}
std::string cliPath() {
  return PCL_IBS_CLI;
}
} // namespace pcl_ibs_test
