#include "hanging_scenes.h"

#include <memory>

namespace pcl_ibs_test {

pcl::ibs::Scene hangingScene(const pcl::PolygonMesh& holder, const pcl::PolygonMesh& hung) {
  pcl::ibs::Scene s;
  s.up = Eigen::Vector3f::UnitZ();
  s.objects = {{"rack", 1, std::make_shared<pcl::PolygonMesh>(holder), nullptr},
               {"bag", 2, std::make_shared<pcl::PolygonMesh>(hung), nullptr}};
  return s;
}

pcl::ibs::PlacementVerdict judgeHanging(const pcl::ibs::Scene& s) {
  return pcl::ibs::judgePlacement(s, s, "bag", "rack", pcl::ibs::PlacementRelation::HangingOn);
}

} // namespace pcl_ibs_test
