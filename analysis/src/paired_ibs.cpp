#include <pcl/ibs/analysis/paired_ibs.h>

#include <pcl/conversions.h>
#include <pcl/ibs/object_surface.h>
#include <pcl/ibs/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pcl {
namespace ibs {

PairedIBS pairPolygons(const pcl::PolygonMesh& ibs, const pcl::ibs::Scene& scene) {
  PairedIBS out;
  const auto has_field = [&](const char* name) {
    return std::any_of(ibs.cloud.fields.begin(), ibs.cloud.fields.end(),
                       [&](const pcl::PCLPointField& f) { return f.name == name; });
  };
  if (!has_field("x") || !has_field("y") || !has_field("z"))
    throw std::runtime_error("the IBS mesh has no x, y, z vertex coordinates");
  pcl::fromPCLPointCloud2(ibs.cloud, out.vertices);
  out.polygons = ibs.polygons;

  std::vector<pcl::ibs::ObjectSurface::ConstPtr> surfaces;
  std::vector<std::uint32_t> labels;
  for (const auto& o : scene.objects) {
    auto surface = o.mesh ? pcl::ibs::ObjectSurface::fromMesh(*o.mesh)
                          : pcl::ibs::ObjectSurface::fromPoints(*o.cloud);
    if (surface) {
      surfaces.push_back(surface);
      labels.push_back(o.label);
    }
  }
  if (surfaces.size() < 2)
    throw std::runtime_error("the scene has fewer than two objects with a surface");

  const std::size_t n = out.polygons.size();
  out.pair.resize(n);
  out.distance.assign(n, std::numeric_limits<float>::infinity());
  pcl::ibs::parallelFor(n, 0, [&](std::size_t k) {
    const auto& poly = out.polygons[k].vertices;
    if (poly.empty())
      return;
    Eigen::Vector3f c = Eigen::Vector3f::Zero();
    for (const auto v : poly) {
      if (v < 0 || static_cast<std::size_t>(v) >= out.vertices.size())
        return; // an index past the vertices: left unpaired, at infinite distance
      c += out.vertices[v].getVector3fMap();
    }
    c /= static_cast<float>(poly.size());
    // The nearest two; the second search is bounded by the best second distance so far.
    float d1 = std::numeric_limits<float>::infinity(), d2 = d1;
    std::size_t i1 = 0, i2 = 1;
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
      const pcl::ibs::SurfacePoint p = surfaces[i]->nearest(c, d2);
      if (!p.found)
        continue;
      if (p.distance < d1) {
        d2 = d1, i2 = i1;
        d1 = p.distance, i1 = i;
      } else if (p.distance < d2) {
        d2 = p.distance, i2 = i;
      }
    }
    out.pair[k] = std::minmax(labels[i1], labels[i2]);
    out.distance[k] = d1;
  });
  return out;
}

pcl::PolygonMesh PairedIBS::meshOf(const std::vector<std::size_t>& polygon_subset) const {
  std::vector<int> remap(vertices.size(), -1);
  pcl::PointCloud<pcl::PointXYZ> used;
  pcl::PolygonMesh mesh;
  for (const auto k : polygon_subset) {
    pcl::Vertices poly;
    for (const auto v : polygons[k].vertices) {
      if (remap[v] < 0) {
        remap[v] = static_cast<int>(used.size());
        used.push_back(vertices[v]);
      }
      poly.vertices.push_back(static_cast<std::uint32_t>(remap[v]));
    }
    mesh.polygons.push_back(poly);
  }
  pcl::toPCLPointCloud2(used, mesh.cloud);
  return mesh;
}

double PairedIBS::area(std::size_t k) const {
  const auto& poly = polygons[k].vertices;
  Eigen::Vector3f sum = Eigen::Vector3f::Zero();
  for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
    const Eigen::Vector3f a = vertices[poly[0]].getVector3fMap();
    sum +=
        (vertices[poly[i]].getVector3fMap() - a).cross(vertices[poly[i + 1]].getVector3fMap() - a);
  }
  return 0.5 * sum.norm();
}

Eigen::AlignedBox3f PairedIBS::bounds(const std::vector<std::size_t>& polygon_subset) const {
  Eigen::AlignedBox3f box;
  for (const auto k : polygon_subset)
    for (const auto v : polygons[k].vertices)
      box.extend(vertices[v].getVector3fMap());
  return box;
}

double distanceWeight(double d, double half_diagonal, double n) {
  return std::pow(std::max(0.0, 1.0 - d / half_diagonal), n);
}

} // namespace ibs
} // namespace pcl
