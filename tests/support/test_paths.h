#pragma once
// Paths the test executables receive from CMake (see tests/CMakeLists.txt). They are compiled into
// one file, test_paths.cpp, rather than passed to every test as compile definitions: an absolute
// path on every compile line made ccache miss on every test in a fresh clone or worktree.
#include <string>

namespace pcl_ibs_test {
/** Root of the shared real data (../shared/data relative to the project). */
std::string dataDir();
/** The project's source tree (test inputs kept in the repository: tests/data). */
std::string sourceDir();
/** The pcl_ibs command-line tool built by this tree. */
std::string cliPath();
} // namespace pcl_ibs_test
