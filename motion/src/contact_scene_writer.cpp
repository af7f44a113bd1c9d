// A scene around a captured motion as a clip file: the BVH referred to where it is (relative to
// the clip's folder, so the captured data is not copied), the props as meshes in its units.
#include <pcl/ibs/motion/contact_scene.h>

#include <filesystem>

namespace pcl {
namespace ibs {

std::string writeContactScene(const ContactScene& scene, const PoseParameters& pose,
                              const std::string& bvh, const std::string& folder,
                              const std::string& name) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::create_directories(folder, error);
  if (error)
    throw std::runtime_error("cannot create the folder '" + folder + "': " + error.message());
  const fs::path skeleton =
      fs::weakly_canonical(fs::absolute(bvh)).lexically_relative(fs::weakly_canonical(folder));
  return writeClipFile(scene.objects, pose, scene.label, skeleton.generic_string(), folder, name);
}

} // namespace ibs
} // namespace pcl
