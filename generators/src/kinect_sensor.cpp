#include "kinect_sensor.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace simulated_scans {
namespace {

using V3 = Eigen::Vector3f;
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kDegree = pair_generator::kPi / 180.f;

/** Standard normal from two uniforms (Box-Muller): the Rng's raw draws only. */
float gaussian(pair_generator::Rng& r) {
  const float u1 = 1.f - r.uni(0.f, 1.f); // (0, 1]
  const float u2 = r.uni(0.f, 1.f);
  return std::sqrt(-2.f * std::log(u1)) * std::cos(2.f * pair_generator::kPi * u2);
}

/** Nearest hit of every ray from `origin` over all casters: distance and part (-1: none). */
void nearestHits(const std::vector<std::shared_ptr<RayCaster>>& casters, const V3& origin,
                 const RayCaster::Directions& dirs, std::vector<float>& t, std::vector<int>& part) {
  t.assign(dirs.size(), kInf);
  part.assign(dirs.size(), -1);
  std::vector<float> d(dirs.size());
  for (std::size_t k = 0; k < casters.size(); ++k) {
    casters[k]->cast(origin, dirs, d.data());
    for (std::size_t i = 0; i < dirs.size(); ++i)
      if (d[i] < t[i]) {
        t[i] = d[i];
        part[i] = static_cast<int>(k);
      }
  }
}

} // namespace

KinectSensor::KinectSensor(const std::vector<LabelledPart>& parts) : parts_(parts) {
  for (const auto& p : parts_) {
    auto caster = std::make_shared<RayCaster>();
    if (!caster->setMesh(*p.mesh))
      throw std::runtime_error("simulated scan: a part cannot be ray cast: " +
                               caster->getLastError());
    casters_.push_back(caster);
  }
}

pcl::PointCloud<pcl::PointXYZRGBL> KinectSensor::render(const Eigen::Affine3f& world_from_camera,
                                                        const SimulatedScanParameters& p,
                                                        pair_generator::Rng& r) const {
  const int w = p.width, h = p.height;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  const Eigen::Matrix3f rot = world_from_camera.linear();
  const V3 eye = world_from_camera.translation();
  RayCaster::Directions optical(n), world(n);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      optical[i] =
          V3((u + 0.5f - w / 2.f) / p.focal, (v + 0.5f - h / 2.f) / p.focal, 1.f).normalized();
      world[i] = rot * optical[i];
    }
  std::vector<float> t;
  std::vector<int> part;
  nearestHits(casters_, eye, world, t, part);

  // The clean optical points (on each pixel's ray), NaN where the ray hits nothing.
  std::vector<V3, Eigen::aligned_allocator<V3>> clean(n, V3::Constant(kInf));
  for (std::size_t i = 0; i < n; ++i)
    if (part[i] >= 0)
      clean[i] = t[i] * optical[i];

  // The IR projector's shadow: a point the projector, `baseline` along the image's x, does not
  // reach first gets no depth (the band beside an object's edge on the far surface).
  std::vector<bool> valid(n, false);
  {
    const V3 projector = eye + p.baseline * rot.col(0);
    RayCaster::Directions to(n, V3::UnitZ());
    std::vector<float> length(n, 0.f);
    for (std::size_t i = 0; i < n; ++i)
      if (part[i] >= 0) {
        const V3 q = eye + t[i] * world[i] - projector;
        length[i] = q.norm();
        to[i] = q / length[i];
      }
    std::vector<float> s;
    std::vector<int> lit_part;
    nearestHits(casters_, projector, to, s, lit_part);
    for (std::size_t i = 0; i < n; ++i)
      valid[i] = part[i] >= 0 && s[i] >= length[i] - (2e-3f + 1e-3f * length[i]);
  }

  const auto at = [&](int u, int v) { return static_cast<std::size_t>(v) * w + u; };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  pcl::PointCloud<pcl::PointXYZRGBL> cloud;
  cloud.width = static_cast<std::uint32_t>(w);
  cloud.height = static_cast<std::uint32_t>(h);
  cloud.is_dense = false;
  pcl::PointXYZRGBL none;
  none.x = none.y = none.z = nan;
  none.r = none.g = none.b = 0;
  none.label = 0;
  cloud.points.assign(n, none);
  const float k_start = std::cos(p.grazing_start * kDegree);
  const float k_full = std::cos(p.grazing_full * kDegree);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const std::size_t i = at(u, v);
      if (!valid[i])
        continue;
      const float z = clean[i].z();
      // The surface normal from the clean neighbours of the same part (one side at a border).
      const auto same = [&](int uu, int vv) {
        return uu >= 0 && vv >= 0 && uu < w && vv < h && part[at(uu, vv)] == part[i];
      };
      const V3& c = clean[i];
      const V3 dx =
          (same(u + 1, v) ? clean[at(u + 1, v)] : c) - (same(u - 1, v) ? clean[at(u - 1, v)] : c);
      const V3 dy =
          (same(u, v + 1) ? clean[at(u, v + 1)] : c) - (same(u, v - 1) ? clean[at(u, v - 1)] : c);
      V3 normal = dx.cross(dy);
      const float cosine =
          normal.norm() > 0.f ? std::abs(normal.normalized().dot(optical[i])) : 1.f;
      // A depth jump to a 4-neighbour: Kinect's mixed pixels, dropped at random.
      bool edge = false;
      const int du[4] = {1, -1, 0, 0}, dv[4] = {0, 0, 1, -1};
      for (int k = 0; k < 4; ++k) {
        const int uu = u + du[k], vv = v + dv[k];
        if (uu < 0 || vv < 0 || uu >= w || vv >= h || part[at(uu, vv)] < 0)
          continue;
        edge = edge || std::abs(clean[at(uu, vv)].z() - z) > p.edge_jump * z * z;
      }
      if (edge && r.coin(p.edge_dropout))
        continue;
      // Grazing: certain dropout beyond grazing_full, none before grazing_start, linear between.
      if (cosine < k_full)
        continue;
      if (cosine < k_start) {
        const float angle = std::acos(cosine) / kDegree;
        if (r.uni(0.f, 1.f) < (angle - p.grazing_start) / (p.grazing_full - p.grazing_start))
          continue;
      }
      float noisy = z + p.depth_sigma * z * z * gaussian(r);
      // Disparity quantisation: 1/z in steps of depth_step, i.e. depth steps of depth_step z^2.
      noisy = 1.f / (std::round(1.f / (noisy * p.depth_step)) * p.depth_step);
      pcl::PointXYZRGBL& q = cloud.points[i];
      q.getVector3fMap() = c * (noisy / z);
      const LabelledPart& lp = parts_[static_cast<std::size_t>(part[i])];
      const float shade = 0.35f + 0.65f * cosine;
      q.r = static_cast<std::uint8_t>(lp.colour[0] * shade);
      q.g = static_cast<std::uint8_t>(lp.colour[1] * shade);
      q.b = static_cast<std::uint8_t>(lp.colour[2] * shade);
      q.label = lp.label;
    }
  return cloud;
}

} // namespace simulated_scans
} // namespace ibs
} // namespace pcl
