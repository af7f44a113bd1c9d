#include <pcl/ibs/generators/simulated_tabletop_scans.h>

#include "kinect_sensor.h"
#include "real_meshes.h"
#include "tabletop_layout.h"

#include <pcl/ibs/primitives.h>

#include <cmath>
#include <map>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

using pair_generator::Rng;
using V3 = Eigen::Vector3f;
constexpr float kDegree = pair_generator::kPi / 180.f;
constexpr int kCameraDraws = 30;
constexpr int kLayoutDraws = 50;

void require(bool ok, const std::string& what) {
  if (!ok)
    throw std::invalid_argument("SimulatedScanParameters: " + what);
}

/** The camera at `range` from `target`, looking down at `pitch` from the azimuth `azimuth`,
 * rolled about its axis: the world from its optical frame (x right, y down, z forward). */
Eigen::Affine3f camera(const V3& target, float range, float azimuth, float pitch, float roll) {
  const V3 forward(std::cos(pitch) * std::cos(azimuth), std::cos(pitch) * std::sin(azimuth),
                   -std::sin(pitch));
  const V3 right = forward.cross(V3::UnitZ()).normalized();
  const V3 down = forward.cross(right);
  Eigen::Matrix3f rot;
  rot.col(0) = right;
  rot.col(1) = down;
  rot.col(2) = forward;
  rot = rot * Eigen::AngleAxisf(roll, V3::UnitZ()).toRotationMatrix();
  Eigen::Affine3f pose = Eigen::Affine3f::Identity();
  pose.linear() = rot;
  pose.translation() = target - range * forward;
  return pose;
}

std::array<std::uint8_t, 3> colourOf(std::size_t k) {
  static const std::array<std::uint8_t, 3> palette[] = {
      {{220, 70, 60}},  {{60, 140, 220}}, {{240, 190, 40}}, {{90, 190, 90}},
      {{180, 90, 200}}, {{240, 130, 40}}, {{60, 200, 200}}, {{200, 200, 200}}};
  return palette[k % 8];
}

} // namespace

const std::vector<std::string>& simulatedScanMeshFiles() {
  static const std::vector<std::string> files = {"classic/stanford-bunny.obj",
                                                 "classic/spot.obj",
                                                 "classic/cow.obj",
                                                 "classic/teapot.obj",
                                                 "classic/suzanne.obj",
                                                 "furniture/laptop.obj",
                                                 "furniture/plant.obj",
                                                 "furniture/lamp.obj",
                                                 "household/homedecor_flowerpot.obj",
                                                 "household/homedecor_toilet_paper.obj"};
  return files;
}

std::vector<std::array<std::uint32_t, 2>> SimulatedScan::rests_on() const {
  std::vector<std::array<std::uint32_t, 2>> out;
  const auto relabel = [](std::uint32_t raw) { return raw / 10; }; // mOSD: 20 + 10 k -> k + 2
  for (const auto& o : objects)
    out.push_back(
        {relabel(o.label),
         o.support < 0 ? 1u : relabel(objects[static_cast<std::size_t>(o.support)].label)});
  return out;
}

void SimulatedTabletopScans::setParameters(const SimulatedScanParameters& p) {
  require(p.min_objects >= 1 && p.min_objects <= p.max_objects && p.max_objects <= 8,
          "objects need 1 <= min_objects <= max_objects <= 8");
  require(p.min_size > 0.f && p.min_size <= p.max_size, "sizes need 0 < min_size <= max_size");
  require(p.max_size >= simulated_scans::kStackBaseMinSide,
          "max_size must be at least 0.12 m (a stack's base box)");
  require(p.min_gap > 0.f && p.min_gap <= p.max_gap, "gaps need 0 < min_gap <= max_gap");
  require(p.width > 2 && p.height > 2 && p.focal > 0.f,
          "the image needs width, height > 2, focal > 0");
  require(p.min_range > 0.f && p.min_range <= p.max_range, "ranges need 0 < min <= max");
  require(p.min_pitch > 0.f && p.min_pitch <= p.max_pitch && p.max_pitch < 90.f,
          "pitches need 0 < min <= max < 90");
  require(p.max_roll >= 0.f && p.max_roll < 90.f, "max_roll needs [0, 90)");
  require(p.depth_sigma >= 0.f && p.depth_step > 0.f && p.baseline >= 0.f,
          "noise needs depth_sigma >= 0, depth_step > 0, baseline >= 0");
  require(p.grazing_start < p.grazing_full && p.grazing_full <= 90.f,
          "grazing needs start < full <= 90");
  require(p.edge_dropout >= 0.f && p.edge_dropout <= 1.f && p.edge_jump > 0.f,
          "edges need edge_dropout in [0, 1], edge_jump > 0");
  std::vector<UnitMesh> meshes;
  for (const std::string& file : simulatedScanMeshFiles()) {
    const pair_generator::RealMesh m = pair_generator::loadRealMesh(p.mesh_dir, file, false);
    meshes.push_back({m.source(), m.mesh});
  }
  params_ = p;
  meshes_ = std::move(meshes);
}

SimulatedScan SimulatedTabletopScans::generate(std::size_t index) const {
  if (meshes_.empty())
    throw std::runtime_error("SimulatedTabletopScans::generate: setParameters first");
  const SimulatedScanParameters& p = params_;
  // Scan i's own stream: the seed and the index mixed (odd multipliers, wrapping).
  Rng r(p.seed * 2654435761u + static_cast<unsigned>(index) * 2246822519u + 1u);
  const pcl::PolygonMesh floor = primitives::makeBox(V3(-5.f, -5.f, -0.02f), V3(5.f, 5.f, 0.f));
  for (int layout_draw = 0; layout_draw < kLayoutDraws; ++layout_draw) {
    simulated_scans::TabletopLayout layout;
    if (!simulated_scans::drawLayout(r, p, meshes_, layout))
      continue;
    std::vector<simulated_scans::LabelledPart> parts;
    parts.push_back({&floor, 0u, {{150, 140, 125}}});
    for (std::size_t k = 0; k < layout.table_parts.size(); ++k)
      parts.push_back(
          {&layout.table_parts[k], static_cast<std::uint32_t>(k + 1), {{170, 120, 70}}});
    for (std::size_t k = 0; k < layout.objects.size(); ++k)
      parts.push_back({&layout.objects[k].mesh, layout.objects[k].label, colourOf(k)});
    const simulated_scans::KinectSensor sensor(parts);
    V3 target = V3::Zero();
    for (const auto& o : layout.objects)
      target += o.bounds.center();
    target /= static_cast<float>(layout.objects.size());
    target.z() = layout.top.max().z();
    for (int draw = 1; draw <= kCameraDraws; ++draw) {
      SimulatedScan scan;
      scan.range = r.uni(p.min_range, p.max_range);
      scan.pitch = r.uni(p.min_pitch, p.max_pitch);
      scan.roll = r.uni(-p.max_roll, p.max_roll);
      const float azimuth = r.angle();
      scan.world_from_camera =
          camera(target, scan.range, azimuth, scan.pitch * kDegree, scan.roll * kDegree);
      scan.cloud = sensor.render(scan.world_from_camera, p, r);
      std::map<std::uint32_t, std::size_t> pixels;
      for (const auto& q : scan.cloud)
        if (std::isfinite(q.z))
          ++pixels[q.label];
      bool seen = true;
      for (auto& o : layout.objects) {
        o.pixels = pixels[o.label];
        seen = seen && o.pixels >= p.min_object_pixels;
      }
      if (!seen)
        continue;
      char id[32];
      std::snprintf(id, sizeof id, "scan_%04zu", index);
      scan.id = id;
      scan.seed = p.seed;
      scan.index = index;
      scan.table_top = layout.top;
      scan.table_parts = layout.table_parts;
      scan.objects = layout.objects;
      scan.camera_draws = static_cast<std::size_t>(draw);
      return scan;
    }
  }
  throw std::runtime_error("SimulatedTabletopScans::generate: no camera of " +
                           std::to_string(kLayoutDraws) + " layouts saw every object with " +
                           std::to_string(p.min_object_pixels) + " pixels (scan " +
                           std::to_string(index) + ")");
}

} // namespace ibs
} // namespace pcl
