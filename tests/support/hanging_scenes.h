#pragma once
// The oracle's hanging tests' scene: a holder ("rack") and a hung object ("bag"), z up, judged
// as their own example (no floor to keep) by the oracle's hanging_on test.
#include <pcl/PolygonMesh.h>
#include <pcl/ibs/scene.h>
#include <pcl/ibs/synthesis/placement_oracle.h>

namespace pcl_ibs_test {

pcl::ibs::Scene hangingScene(const pcl::PolygonMesh& holder, const pcl::PolygonMesh& hung);

/** judgePlacement(s, s, "bag", "rack", HangingOn). */
pcl::ibs::PlacementVerdict judgeHanging(const pcl::ibs::Scene& s);

} // namespace pcl_ibs_test
