#include <pcl/common/point_tests.h>
#include <pcl/conversions.h>
#include <pcl/ibs/scene.h>

namespace pcl {
namespace ibs {

namespace {
void extend(Eigen::AlignedBox3f& box, const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  for (const auto& p : cloud)
    if (pcl::isFinite(p))
      box.extend(p.getVector3fMap());
}
} // namespace

Eigen::AlignedBox3f sceneBounds(const Scene& scene) {
  Eigen::AlignedBox3f box; // default-constructed box is empty
  for (const auto& object : scene.objects) {
    if (object.mesh) {
      pcl::PointCloud<pcl::PointXYZ> vertices;
      pcl::fromPCLPointCloud2(object.mesh->cloud, vertices);
      extend(box, vertices);
    }
    if (object.cloud)
      extend(box, *object.cloud);
  }
  if (scene.unlabelled)
    extend(box, *scene.unlabelled);
  return box;
}

} // namespace ibs
} // namespace pcl
