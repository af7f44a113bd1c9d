#pragma once
// A fresh folder under gtest's temp dir, removed (with everything in it) when it goes out of
// scope: also when an assertion ends a test early.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <stdexcept>
#include <string>

namespace pcl_ibs_test {

class ScratchDir {
public:
  explicit ScratchDir(const std::string& prefix) {
    std::string pattern = ::testing::TempDir() + prefix + "_XXXXXX";
    if (!mkdtemp(pattern.data()))
      throw std::runtime_error("cannot create a scratch folder from " + pattern);
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }

private:
  std::filesystem::path path_;
};

} // namespace pcl_ibs_test
