#pragma once
/**
 * Canonical two-object scenes whose IBS topology is known from the geometry alone (thesis 3.4.1,
 * fig. 3.10), built from procedural meshes. Each carries the reasoning for its expected Betti
 * numbers; nothing here is read off the implementation.
 */
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/scene.h>

#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace pcl_ibs_test {

struct CanonicalScene {
  std::string name;
  pcl::ibs::Scene scene;           ///< objects "a" (label 1) and "b" (label 2), meshes
  pcl::ibs::BettiNumbers expected; ///< of IBS(a, b), which is the whole IBS here
  std::string why;                 ///< the geometric argument for `expected`
};

CanonicalScene twoBoxesSideBySide();
CanonicalScene ballInClosedBox();
CanonicalScene ringAroundPole();
CanonicalScene houseInsideFence();
CanonicalScene rollOnHolder();
/** The roll's holder with its back plate removed: rod and arms only, no closed loop. */
pcl::PolygonMesh holderWithoutPlate();
std::vector<CanonicalScene> allCanonicalScenes();

/** The same scene moved rigidly (meshes transformed). */
pcl::ibs::Scene transformed(const pcl::ibs::Scene& scene, const Eigen::Affine3f& t);

} // namespace pcl_ibs_test
