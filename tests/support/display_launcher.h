#pragma once
// Putting a command that draws on an X display from a test: the display there is, else an
// xvfb-run of the test's own.
#include <string>
#include <vector>

namespace pcl_ibs_test {

/** The words to put before a command that draws so that it has an X display, in \a words: none
 * when DISPLAY is set, else `xvfb-run -a -n N -s "-screen 0 SCREEN -noreset"` (as
 * scripts/common.sh on_display). -noreset: Xvfb resets when its last client leaves and drops a
 * client that connects meanwhile; VTK connects once for each render window, so a command that
 * draws pictures one after the other aborted now and then with "bad X server connection" (CI,
 * test_cli's synthesis pictures). N comes from this process's id, so that tests ctest -j starts
 * together do not all look for a free display from :99 up. False if there is neither a display
 * nor xvfb-run. \a screen is e.g. "1024x768x24". */
bool displayLauncher(const std::string& screen, std::vector<std::string>& words);

/** \a words as one shell command prefix, each single-quoted (empty for no words). */
std::string shellPrefix(const std::vector<std::string>& words);

} // namespace pcl_ibs_test
