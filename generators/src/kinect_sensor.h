#pragma once
// The sensor of a simulated tabletop scan (simulated_tabletop_scans.h): a pinhole camera's rays
// cast against labelled meshes (Embree), then what a Kinect does to them: depth noise growing
// with z^2, depth quantised in disparity, no depth in the IR projector's shadow, at grazing
// angles and (at random) beside depth jumps.
#include "seeded_random.h"

#include <pcl/ibs/generators/simulated_tabletop_scans.h>

#include <pcl/ibs/ray_caster.h>

#include <memory>
#include <vector>

namespace pcl {
namespace ibs {
namespace simulated_scans {

/** A surface the camera can see and the label its pixels get. */
struct LabelledPart {
  const pcl::PolygonMesh* mesh = nullptr;
  std::uint32_t label = 0;
  std::array<std::uint8_t, 3> colour{{128, 128, 128}};
};

/** The parts, ray cast (one Embree scene each, built once per layout, for every camera). */
class KinectSensor {
public:
  /** \throws std::runtime_error if a part's mesh cannot be ray cast (RayCaster::setMesh). */
  explicit KinectSensor(const std::vector<LabelledPart>& parts);
  /** The organized scan from the camera `world_from_camera` (optical frame: x right, y down, z
   * forward), in the optical frame, with Kinect's noise and dropout drawn from r. */
  pcl::PointCloud<pcl::PointXYZRGBL> render(const Eigen::Affine3f& world_from_camera,
                                            const SimulatedScanParameters& params,
                                            pair_generator::Rng& r) const;

private:
  std::vector<LabelledPart> parts_;
  std::vector<std::shared_ptr<RayCaster>> casters_;
};

} // namespace simulated_scans
} // namespace ibs
} // namespace pcl
