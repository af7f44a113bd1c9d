#include <pcl/ibs/canonical_path.h>

#include <filesystem>
#include <system_error>

namespace pcl {
namespace ibs {

std::string canonicalPath(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path p =
      std::filesystem::weakly_canonical(std::filesystem::absolute(path), ec);
  return ec ? path : p.string();
}

} // namespace ibs
} // namespace pcl
