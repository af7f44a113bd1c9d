#include <pcl/common/point_tests.h>
#include <pcl/conversions.h>
#include <pcl/ibs/filters/seen_surface.h>
#include <pcl/surface/organized_fast_mesh.h>

#include <cmath>

namespace pcl {
namespace ibs {
namespace {

/** Calls f(col, row, q) for every finite pixel in front of the sensor, q in the sensor's frame. */
template <typename F>
void forEachSeenPixel(const pcl::PointCloud<pcl::PointXYZ>& cloud, const Eigen::Matrix3f& to_sensor,
                      const Eigen::Vector3f& origin, F&& f) {
  for (std::uint32_t row = 0; row < cloud.height; ++row)
    for (std::uint32_t col = 0; col < cloud.width; ++col) {
      const pcl::PointXYZ& p = cloud.at(col, row);
      if (!pcl::isFinite(p))
        continue;
      const Eigen::Vector3f q = to_sensor * (p.getVector3fMap() - origin);
      if (q.z() > 0.f)
        f(col, row, q);
    }
}

} // namespace

bool seenSurfaceMesh(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& organized,
                     const std::vector<char>& mask, pcl::PolygonMesh& mesh, std::string& error,
                     const SeenSurfaceParameters& params) {
  mesh = pcl::PolygonMesh();
  if (!organized || organized->height < 2) {
    error = "the scan is not organized (its pixel grid is needed)";
    return false;
  }
  if (mask.size() != organized->size()) {
    error = "the pixel mask does not match the scan's size";
    return false;
  }
  // The object's pixels alone: OrganizedFastMesh joins finite neighbours only.
  auto only = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(*organized);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t i = 0; i < only->size(); ++i)
    if (!mask[i])
      (*only)[i] = pcl::PointXYZ(nan, nan, nan);
  pcl::OrganizedFastMesh<pcl::PointXYZ> triangulation;
  triangulation.setInputCloud(only);
  triangulation.setTrianglePixelSize(1);
  triangulation.setTriangulationType(pcl::OrganizedFastMesh<pcl::PointXYZ>::TRIANGLE_ADAPTIVE_CUT);
  triangulation.setMaxEdgeLength(params.max_edge_a, params.max_edge_b, params.max_edge_c);
  triangulation.setAngleTolerance(params.shadow_angle_degrees * static_cast<float>(M_PI / 180.0));
  triangulation.storeShadowedFaces(false);
  triangulation.useDepthAsDistance(true);
  std::vector<pcl::Vertices> polygons;
  triangulation.reconstruct(polygons);
  // Compact: the used pixels become the vertices, in pixel order.
  std::vector<int> index(only->size(), -1);
  pcl::PointCloud<pcl::PointXYZ> vertices;
  for (auto& polygon : polygons)
    for (auto& v : polygon.vertices) {
      if (index[v] < 0) {
        index[v] = static_cast<int>(vertices.size());
        vertices.push_back((*only)[v]);
      }
      v = static_cast<std::uint32_t>(index[v]);
    }
  if (polygons.empty()) {
    error = "no two neighbouring pixels of the object make a triangle";
    return false;
  }
  pcl::toPCLPointCloud2(vertices, mesh.cloud);
  mesh.polygons = std::move(polygons);
  return true;
}

bool ScanFreeSpace::setScan(const pcl::PointCloud<pcl::PointXYZ>::ConstPtr& organized) {
  cloud_.reset();
  if (!organized || organized->height < 2) {
    error_ = "the scan is not organized (its pixel grid is needed)";
    return false;
  }
  to_sensor_ = organized->sensor_orientation_.toRotationMatrix().transpose();
  origin_ = organized->sensor_origin_.head<3>();
  // u = fx x / z + cx and v = fy y / z + cy, each a line fitted by least squares over every
  // finite pixel in front of the sensor.
  double n = 0, sa = 0, saa = 0, su = 0, sau = 0, sb = 0, sbb = 0, sv = 0, sbv = 0;
  forEachSeenPixel(*organized, to_sensor_, origin_,
                   [&](std::uint32_t col, std::uint32_t row, const Eigen::Vector3f& q) {
                     const double a = q.x() / q.z(), b = q.y() / q.z();
                     n += 1;
                     sa += a, saa += a * a, su += col, sau += a * col;
                     sb += b, sbb += b * b, sv += row, sbv += b * row;
                   });
  if (n < 100) {
    error_ = "fewer than 100 seen pixels in front of the sensor";
    return false;
  }
  const double da = n * saa - sa * sa, db = n * sbb - sb * sb;
  if (!(da > 0) || !(db > 0)) {
    error_ = "the seen pixels do not span the image";
    return false;
  }
  fx_ = static_cast<float>((n * sau - sa * su) / da);
  cx_ = static_cast<float>((su - fx_ * sa) / n);
  fy_ = static_cast<float>((n * sbv - sb * sv) / db);
  cy_ = static_cast<float>((sv - fy_ * sb) / n);
  double squared = 0;
  forEachSeenPixel(*organized, to_sensor_, origin_,
                   [&](std::uint32_t col, std::uint32_t row, const Eigen::Vector3f& q) {
                     const double du = fx_ * q.x() / q.z() + cx_ - col,
                                  dv = fy_ * q.y() / q.z() + cy_ - row;
                     squared += du * du + dv * dv;
                   });
  fit_error_ = static_cast<float>(std::sqrt(squared / n));
  if (!(fit_error_ <= 1.f)) {
    error_ = "no pinhole camera explains the pixel grid (fit error " + std::to_string(fit_error_) +
             " pixels)";
    return false;
  }
  cloud_ = organized;
  return true;
}

bool ScanFreeSpace::isSeenFree(const Eigen::Vector3f& p, float tolerance) const {
  if (!cloud_)
    return false;
  const Eigen::Vector3f q = to_sensor_ * (p - origin_);
  if (!(q.z() > 0.f))
    return false;
  const long col = std::lround(fx_ * q.x() / q.z() + cx_),
             row = std::lround(fy_ * q.y() / q.z() + cy_);
  if (col < 0 || row < 0 || col >= static_cast<long>(cloud_->width) ||
      row >= static_cast<long>(cloud_->height))
    return false;
  const pcl::PointXYZ& seen = cloud_->at(col, row);
  if (!pcl::isFinite(seen))
    return false;
  // Along one pixel's ray depth and range order the same.
  return q.z() <= (to_sensor_ * (seen.getVector3fMap() - origin_)).z() + tolerance;
}

bool ScanFreeSpace::isBallSeenFree(const Eigen::Vector3f& p, float radius, float tolerance) const {
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      for (int k = -1; k <= 1; ++k) {
        const Eigen::Vector3f d(i, j, k);
        const Eigen::Vector3f q = d.isZero() ? p : Eigen::Vector3f(p + radius * d.normalized());
        if (!isSeenFree(q, tolerance))
          return false;
      }
  return true;
}

} // namespace ibs
} // namespace pcl
