#include "scene_real_meshes.h"

#include <pcl/ibs/generators/scene_dataset.h>

#include <pcl/ibs/primitives.h>
#include <pcl/ibs/scene_io.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace scene_generator {
namespace {

namespace prim = pcl::ibs::primitives;
using pair_generator::bounds;
using pair_generator::verticesOf;

struct MeshFile {
  const char* path;
  const char* type;
  float min_h, max_h; ///< plausible height in metres
};

// Meshes whose top or seat the generator can use as it uses its own parts' (see SOURCES.md).
const MeshFile kFiles[] = {{"furniture/chair2.obj", "chair", 0.75f, 0.95f},
                           {"furniture/chair.obj", "chair", 0.8f, 1.0f},
                           {"household/homedecor_kitchen_chair.obj", "chair", 0.8f, 1.0f},
                           {"furniture/lamp.obj", "lamp", 0.35f, 0.55f},
                           {"furniture/plant.obj", "plant", 0.25f, 0.9f},
                           {"household/homedecor_flowerpot.obj", "plant", 0.2f, 0.5f},
                           {"furniture/laptop.obj", "laptop", 0.17f, 0.25f},
                           {"furniture/bed90x190.obj", "bed", 0.6f, 0.8f},
                           {"furniture/bedsideTable.obj", "cabinet", 0.45f, 0.6f}};

/** The yaw (a quarter turn) that puts the top of a chair's back at -y: the back is where the
 * highest quarter of the vertices lies. */
float chairFacing(const pcl::PolygonMesh& standing, float height) {
  Eigen::Vector2f sum = Eigen::Vector2f::Zero();
  int n = 0;
  for (const auto& p : verticesOf(standing))
    if (p.z > 0.75f * height) {
      sum += Eigen::Vector2f(p.x, p.y);
      ++n;
    }
  if (n == 0)
    return 0;
  const Eigen::Vector2f d = sum / n;
  const float turn = -kPi / 2 - std::atan2(d.y(), d.x());
  return std::round(turn / (kPi / 2)) * (kPi / 2);
}

} // namespace

RealMeshes::RealMeshes(const std::string& mesh_dir, const std::string& mesh_axes_file) {
  if (mesh_dir.empty())
    return;
  std::ifstream in(mesh_axes_file);
  const nlohmann::json axes = nlohmann::json::parse(in, nullptr, false);
  if (!in || !axes.is_object() || !axes.contains("meshes"))
    throw std::runtime_error("cannot read the mesh axes file '" + mesh_axes_file + "'");
  for (const auto& f : kFiles) {
    const auto entry = axes["meshes"].find(f.path);
    if (entry == axes["meshes"].end())
      throw std::runtime_error("'" + mesh_axes_file + "' has no entry for " + f.path);
    const std::filesystem::path path = std::filesystem::path(mesh_dir) / f.path;
    if (!std::filesystem::is_regular_file(path))
      throw std::runtime_error("the mesh folder '" + mesh_dir + "' has no " + f.path);
    RealMesh m;
    m.path = f.path;
    m.type = f.type;
    m.min_h = f.min_h;
    m.max_h = f.max_h;
    m.raw = *loadMesh(path.string());
    const auto& up = (*entry)["up"];
    Eigen::Affine3f turn = Eigen::Affine3f::Identity();
    if (up.at(1).get<float>() != 0.f) // y up -> z up: (x, y, z) -> (x, -z, y)
      turn = Eigen::AngleAxisf(kPi / 2, V3::UnitX());
    const Eigen::AlignedBox3f bb = bounds(prim::transform(m.raw, turn));
    const V3 base(bb.center().x(), bb.center().y(), bb.min().z());
    const float unit = entry->value("metres_per_unit", 1.0f);
    m.standard = Eigen::Scaling(unit) * Eigen::Translation3f(-base) * turn;
    m.height = bb.sizes().z() * unit;
    if (m.type == "chair")
      m.facing = chairFacing(prim::transform(m.raw, m.standard), m.height);
    by_type_[m.type].push_back(static_cast<int>(meshes_.size()));
    meshes_.push_back(std::move(m));
  }
}

Model RealMeshes::pick(const std::string& type, Rng& r) const {
  const auto& of_type = by_type_.at(type);
  const int index = of_type[r.pick(static_cast<int>(of_type.size()))];
  const RealMesh& m = meshes_[index];
  float h = m.height * r.uni(0.9f, 1.1f);
  if (h < m.min_h || h > m.max_h)
    h = r.uni(m.min_h, m.max_h);
  Model model;
  model.real = index;
  model.canonical = pair_generator::yaw(m.facing) * Eigen::Scaling(h / m.height) * m.standard;
  model.mesh = prim::transform(m.raw, model.canonical);
  return model;
}

} // namespace scene_generator

std::string meshFolderOf(const std::string& mesh_axes_file) {
  std::ifstream in(mesh_axes_file);
  const nlohmann::json axes = nlohmann::json::parse(in, nullptr, false);
  if (!in || !axes.is_object() || !axes.contains("root") || !axes["root"].is_string())
    throw std::runtime_error("cannot read the mesh folder (\"root\") of '" + mesh_axes_file + "'");
  return (std::filesystem::path(mesh_axes_file).parent_path() / axes["root"].get<std::string>())
      .lexically_normal()
      .string();
}

} // namespace ibs
} // namespace pcl
