#include "motion_fixtures.h"

#include "test_paths.h"

#include <pcl/ibs/motion/bvh_reader.h>
#include <pcl/ibs/primitives.h>

namespace pcl_ibs_test {

std::shared_ptr<pcl::ibs::Clip> cmuClipWithCubeInRightHand(float side, bool left) {
  auto clip = std::make_shared<pcl::ibs::Clip>();
  clip->motion = pcl::ibs::readBVH(dataDir() + "/motion/01_01.bvh");
  clip->pose.unit = kCmuUnit;
  pcl::ibs::ClipObject cube;
  cube.name = "cube";
  const Eigen::Vector3f half = Eigen::Vector3f::Constant(0.5f * side);
  cube.mesh = std::make_shared<pcl::PolygonMesh>(pcl::ibs::primitives::makeBox(-half, half));
  cube.placement = pcl::ibs::ClipObject::Placement::Attached;
  cube.joint = clip->motion.skeleton.find(left ? "LeftHand" : "RightHand");
  cube.transform =
      Eigen::Translation3f(left ? 0.16f : -0.16f, 0.f, 0.f) * Eigen::Isometry3f::Identity();
  clip->objects.push_back(cube);
  return clip;
}

} // namespace pcl_ibs_test
