#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/ibs/filters/mesh_inside_test.h>

#include <array>
#include <cmath>
#include <vector>

namespace pcl {
namespace ibs {
namespace {

/** kRays directions spread over the sphere (a Fibonacci lattice, turned by an irrational angle
 * so none lies along an axis or a box diagonal, which run along the faces and through the
 * corners of axis-aligned meshes). */
const std::array<Eigen::Vector3f, MeshInsideTest::kRays>& rayDirections() {
  static const auto directions = [] {
    std::array<Eigen::Vector3f, MeshInsideTest::kRays> d;
    const double golden_angle = M_PI * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < MeshInsideTest::kRays; ++k) {
      const double z = 1.0 - (2.0 * k + 1.0) / MeshInsideTest::kRays;
      const double rho = std::sqrt(1.0 - z * z), phi = k * golden_angle + 0.3;
      d[k] = Eigen::Vector3d(rho * std::cos(phi), rho * std::sin(phi), z).cast<float>();
    }
    return d;
  }();
  return directions;
}

} // namespace

bool MeshInsideTest::setMesh(const pcl::PolygonMesh& mesh) {
  closure_ = MeshClosure();
  bounds_.setEmpty();
  if (!caster_.setMesh(mesh)) {
    error_ = caster_.getLastError();
    PCL_ERROR("[pcl::ibs::MeshInsideTest::setMesh] %s\n", error_.c_str());
    return false;
  }
  closure_ = analyseClosure(mesh);
  winding_ = WindingNumber();
  if (!closure_.closed() && closure_.triangles > 0) // the same welded triangles: it succeeds
    winding_.setMesh(mesh);
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  for (const auto& p : vertices)
    bounds_.extend(p.getVector3fMap()); // all finite: the caster checked
  error_.clear();
  return true;
}

bool MeshInsideTest::isInside(const Eigen::Vector3f& q) const {
  if (!hasInside() || !bounds_.contains(q))
    return false;
  if (!byRays())
    return winding_.isInside(q);
  const bool winding = closure_.oriented();
  std::vector<RayCaster::Crossing> crossings;
  int inside_votes = 0;
  for (const auto& d : rayDirections()) {
    caster_.crossings(q, d, crossings);
    int count = 0;
    for (const auto& c : crossings)
      count += winding ? (c.front ? -1 : 1) : 1;
    inside_votes += winding ? count != 0 : count % 2 != 0;
  }
  return 2 * inside_votes > kRays;
}

} // namespace ibs
} // namespace pcl
