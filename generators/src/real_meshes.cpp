#include "real_meshes.h"

#include "mesh_placement.h"

#include <pcl/ibs/primitives.h>
#include <pcl/ibs/scene_io.h>

#include <filesystem>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace pair_generator {
namespace {

namespace prim = pcl::ibs::primitives;

struct MeshFile {
  const char* path; ///< relative to the mesh folder
  bool z_up;        ///< the file's up axis is z (else y, as Sweet Home 3D and Minetest write)
};

// Chosen by role from the shared folder (see ../shared/data/SOURCES.md). Tables and cabinets
// are supports; the chairs double as items.
const MeshFile kItems[] = {{"classic/stanford-bunny.obj", false},
                           {"classic/spot.obj", false},
                           {"classic/cow.obj", false},
                           {"classic/teapot.obj", false},
                           {"classic/suzanne.obj", false},
                           {"household/homedecor_toilet_paper.obj", false},
                           {"household/homedecor_flowerpot.obj", false},
                           {"household/homedecor_hanging_lantern.obj", false},
                           {"hanging/backpack_0.obj", false},
                           {"hanging/bag0_5.obj", false},
                           {"hanging/simple_rack.obj", true},
                           {"furniture/lamp.obj", false},
                           {"furniture/laptop.obj", false},
                           {"furniture/plant.obj", false},
                           {"furniture/flatTV.obj", false}};
const MeshFile kSupports[] = {{"furniture/table.obj", false},
                              {"furniture/squareTable.obj", false},
                              {"furniture/roundTable.obj", false},
                              {"furniture/coffeeTable.obj", false},
                              {"furniture/bedsideTable.obj", false},
                              {"furniture/tvUnit.obj", false},
                              {"household/homedecor_table_small_square.obj", false}};
const MeshFile kSeats[] = {{"furniture/chair.obj", false},
                           {"furniture/chair2.obj", false},
                           {"furniture/stool.obj", false},
                           {"household/homedecor_kitchen_chair.obj", false},
                           {"household/homedecor_office_chair_basic.obj", false}};
const MeshFile kPoles[] = {{"household/homedecor_coatrack.obj", false}};

RealMesh load(const std::string& dir, const MeshFile& f) {
  return loadRealMesh(dir, f.path, f.z_up);
}

template <std::size_t N>
std::vector<RealMesh> loadAll(const std::string& dir, const MeshFile (&files)[N]) {
  std::vector<RealMesh> out;
  for (const auto& f : files)
    out.push_back(load(dir, f));
  return out;
}

} // namespace

RealMesh loadRealMesh(const std::string& dir, const std::string& relative_path, bool z_up) {
  const std::filesystem::path path = std::filesystem::path(dir) / relative_path;
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error("the mesh folder '" + dir + "' has no " + relative_path);
  RealMesh m;
  m.name = path.stem().string();
  m.category = path.parent_path().filename().string();
  pcl::PolygonMesh mesh = *loadMesh(path.string());
  if (!z_up) // y up -> z up: (x, y, z) -> (x, -z, y), a rotation
    mesh = prim::transform(mesh, Eigen::Affine3f(Eigen::AngleAxisf(kPi / 2, V3::UnitX())));
  const Eigen::AlignedBox3f bb = bounds(mesh);
  const V3 base(bb.center().x(), bb.center().y(), bb.min().z());
  mesh = translated(mesh, -base);
  m.mesh = scaledAbout(mesh, V3::Zero(), 1.0f / bb.sizes().maxCoeff());
  return m;
}

RealMeshLibrary::RealMeshLibrary(const std::string& dir)
    : items_(loadAll(dir, kItems)), supports_(loadAll(dir, kSupports)),
      seats_(loadAll(dir, kSeats)), poles_(loadAll(dir, kPoles)) {}

const std::vector<RealMesh>& RealMeshLibrary::all(MeshRole role) const {
  switch (role) {
  case MeshRole::Support:
    return supports_;
  case MeshRole::Seat:
    return seats_;
  case MeshRole::Pole:
    return poles_;
  default:
    return items_;
  }
}

const RealMesh& RealMeshLibrary::pick(Rng& r, MeshRole role) const {
  const auto& from = all(role);
  return from[r.pick(static_cast<int>(from.size()))];
}

pcl::PolygonMesh placedReal(const RealMesh& m, float s, float angle) {
  return yawedAbout(scaledAbout(m.mesh, V3::Zero(), s), V3::Zero(), angle);
}

} // namespace pair_generator
} // namespace ibs
} // namespace pcl
