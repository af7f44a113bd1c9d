#pragma once
// The scene generator's real meshes (scene_dataset.h): a few furniture and household files of
// the shared mesh folder, read once, stood up and sized in metres from data/mesh_axes.json
// (each file's up axis and metres per unit), and referenced by path in the scene files.
#include "scene_model.h"

#include <map>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {
namespace scene_generator {

struct RealMesh {
  std::string path; ///< relative to the mesh folder
  std::string type; ///< what the generator uses it as ("chair", "lamp", ...)
  pcl::PolygonMesh raw;
  /** File frame -> z up, metres, base centred on the origin (before a size factor). */
  Eigen::Affine3f standard = Eigen::Affine3f::Identity();
  float height = 0;   ///< metres, in the standard frame
  float min_h, max_h; ///< plausible heights (metres) for the type
  float facing = 0;   ///< chairs: the yaw that turns the seat's front to +y
};

class RealMeshes {
public:
  RealMeshes() = default;
  /** Loads the generator's meshes from mesh_dir; nothing if mesh_dir is empty.
   * \throws std::runtime_error naming a missing file or a mesh missing from mesh_axes. */
  RealMeshes(const std::string& mesh_dir, const std::string& mesh_axes_file);
  bool has(const std::string& type) const { return by_type_.count(type) > 0; }
  /** A random mesh of the type, scaled to a plausible height, as a model (base centred on the
   * origin; chairs facing +y). */
  Model pick(const std::string& type, Rng& r) const;
  const RealMesh& operator[](int i) const { return meshes_[i]; }

private:
  std::vector<RealMesh> meshes_;
  std::map<std::string, std::vector<int>> by_type_;
};

} // namespace scene_generator
} // namespace ibs
} // namespace pcl
