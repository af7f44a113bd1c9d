#include <pcl/conversions.h>
#include <pcl/ibs/filters/scene_segmentation.h>
#include <pcl/ibs/synthesis/scan_example.h>
#include <pcl/surface/convex_hull.h>

#include <algorithm>
#include <set>

namespace pcl {
namespace ibs {
namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw SceneError("'" + path + "': " + what);
}

/** The points of the pixels labelled `label`. */
Cloud::Ptr pixelsOf(const OrganizedScan& scan, std::uint32_t label) {
  auto points = std::make_shared<Cloud>();
  for (std::size_t i = 0; i < scan.labels.size(); ++i)
    if (scan.labels[i] == label)
      points->push_back((*scan.cloud)[i]);
  return points;
}

/** `q`-quantile of up . p over the points. */
float heightQuantile(const Cloud& points, const Eigen::Vector3f& up, float q) {
  std::vector<float> h;
  h.reserve(points.size());
  for (const auto& p : points)
    h.push_back(up.dot(p.getVector3fMap()));
  const std::size_t k = std::min(h.size() - 1, static_cast<std::size_t>(q * (h.size() - 1)));
  std::nth_element(h.begin(), h.begin() + k, h.end());
  return h[k];
}

/** The support's plane completed: the convex hull (in the plane at `height` along `up`) of its
 * points, as a closed slab `thickness` deep below the plane. */
pcl::PolygonMesh::Ptr supportSlab(const Cloud& support, const Eigen::Vector3f& up, float height,
                                  float thickness) {
  const Eigen::Vector3f u = up.unitOrthogonal(), v = up.cross(u); // (u, v, up) right-handed
  auto flat = std::make_shared<Cloud>();
  for (const auto& p : support)
    flat->push_back(pcl::PointXYZ(u.dot(p.getVector3fMap()), v.dot(p.getVector3fMap()), 0.f));
  Cloud hull;
  pcl::ConvexHull<pcl::PointXYZ> builder;
  builder.setDimension(2);
  builder.setInputCloud(flat);
  builder.reconstruct(hull); // 2D: ordered round the hull
  if (hull.size() < 3)
    return nullptr;
  // Counter-clockwise seen from up, so the top faces up.
  double area = 0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto &a = hull[i], &b = hull[(i + 1) % hull.size()];
    area += a.x * b.y - b.x * a.y;
  }
  if (area < 0)
    std::reverse(hull.begin(), hull.end());
  const std::uint32_t n = static_cast<std::uint32_t>(hull.size());
  Cloud vertices;
  for (const float h : {height, height - thickness})
    for (const auto& p : hull) {
      const Eigen::Vector3f x = p.x * u + p.y * v + h * up;
      vertices.push_back(pcl::PointXYZ(x.x(), x.y(), x.z()));
    }
  auto mesh = std::make_shared<pcl::PolygonMesh>();
  auto triangle = [&](pcl::index_t a, pcl::index_t b, pcl::index_t c) {
    pcl::Vertices t;
    t.vertices = {a, b, c};
    mesh->polygons.push_back(t);
  };
  for (std::uint32_t i = 1; i + 1 < n; ++i) {
    triangle(0, i, i + 1);         // top, facing up
    triangle(n, n + i + 1, n + i); // bottom, facing down
  }
  for (std::uint32_t i = 0; i < n; ++i) { // sides, facing out
    const std::uint32_t j = (i + 1) % n;
    triangle(i, n + i, n + j);
    triangle(i, n + j, j);
  }
  pcl::toPCLPointCloud2(vertices, mesh->cloud);
  return mesh;
}

/** The closed convex hull of the points (outward triangles), or null when they span no volume. */
pcl::PolygonMesh::Ptr convexHull(const Cloud& points) {
  pcl::ConvexHull<pcl::PointXYZ> builder;
  builder.setDimension(3);
  builder.setInputCloud(std::make_shared<Cloud>(points));
  auto mesh = std::make_shared<pcl::PolygonMesh>();
  builder.reconstruct(*mesh);
  if (mesh->polygons.size() < 4)
    return nullptr;
  // Qhull's facets come in either winding: turn each to face away from the centroid (a convex
  // solid's interior point sees every facet from behind).
  Cloud vertices;
  pcl::fromPCLPointCloud2(mesh->cloud, vertices);
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  for (const auto& v : vertices)
    centroid += v.getVector3fMap();
  centroid /= static_cast<float>(vertices.size());
  for (auto& polygon : mesh->polygons) {
    if (polygon.vertices.size() < 3)
      continue;
    const Eigen::Vector3f a = vertices[polygon.vertices[0]].getVector3fMap(),
                          b = vertices[polygon.vertices[1]].getVector3fMap(),
                          c = vertices[polygon.vertices[2]].getVector3fMap();
    if ((b - a).cross(c - a).dot(a - centroid) < 0.f)
      std::reverse(polygon.vertices.begin(), polygon.vertices.end());
  }
  return mesh;
}

/** What the sensor saw of object `label` (named `name` in messages) and its completion. */
struct Surfaces {
  pcl::PolygonMesh::Ptr seen, completed;
};

Surfaces surfacesOf(const OrganizedScan& scan, std::uint32_t label, const std::string& name,
                    const ScanExampleParameters& params, const std::string& path) {
  std::vector<char> mask(scan.labels.size());
  for (std::size_t p = 0; p < mask.size(); ++p)
    mask[p] = scan.labels[p] == label;
  Surfaces out;
  out.seen = std::make_shared<pcl::PolygonMesh>();
  std::string error;
  if (!seenSurfaceMesh(scan.cloud, mask, *out.seen, error, params.surface))
    fail(path, "object '" + name + "': " + error);
  out.completed = out.seen;
  if (params.completion == ScanCompletion::ConvexHull) {
    Cloud vertices;
    pcl::fromPCLPointCloud2(out.seen->cloud, vertices);
    out.completed = convexHull(vertices);
    if (!out.completed)
      fail(path, "object '" + name + "': its seen points span no volume");
  }
  return out;
}

/** The scan's camera, for the free-space test. */
ScanFreeSpace::ConstPtr freeSpaceOf(const OrganizedScan& scan, const std::string& path) {
  auto free_space = std::make_shared<ScanFreeSpace>();
  if (!free_space->setScan(scan.cloud))
    fail(path, free_space->getLastError());
  return free_space;
}

} // namespace

ScanObject loadScanObject(const std::string& path, std::uint32_t label,
                          const ScanExampleParameters& params) {
  const OrganizedScan scan = loadOrganizedScan(path, params.load);
  const std::set<std::uint32_t> labels(scan.labels.begin(), scan.labels.end());
  if (label == 0 || label == params.support_label || !labels.count(label))
    fail(path, "has no object with label " + std::to_string(label) + " (the support is " +
                   std::to_string(params.support_label) + ")");
  if (!labels.count(params.support_label))
    fail(path, "has no support with label " + std::to_string(params.support_label));
  Scene clouds;
  clouds.source = path;
  clouds.objects.push_back(
      {"support", params.support_label, nullptr, pixelsOf(scan, params.support_label)});
  clouds.objects.push_back({"object", label, nullptr, pixelsOf(scan, label)});
  ScanObject out;
  out.up = supportPlaneUp(clouds, params.support_label, params.support_distance_threshold);
  const Surfaces surfaces = surfacesOf(scan, label, std::to_string(label), params, path);
  out.seen = surfaces.seen;
  out.mesh = surfaces.completed;
  out.free_space = freeSpaceOf(scan, path);
  out.free_space_tolerance = params.free_space_tolerance;
  return out;
}

ScanExample loadScanExample(const std::string& path, const ScanExampleParameters& params) {
  const OrganizedScan scan = loadOrganizedScan(path, params.load);
  if (params.objects.size() < 2)
    fail(path, "a synthesis example needs at least two objects of the scan");
  std::set<std::uint32_t> labels(scan.labels.begin(), scan.labels.end());
  std::set<std::uint32_t> chosen;
  std::set<std::string> names;
  for (const auto& o : params.objects) {
    if (o.label == params.support_label)
      fail(path, "object '" + o.name + "' is the support (label " + std::to_string(o.label) +
                     "); the support is the floor, not an object to replace");
    if (!labels.count(o.label) || o.label == 0)
      fail(path,
           "has no object with label " + std::to_string(o.label) + " (object '" + o.name + "')");
    if (!chosen.insert(o.label).second || !names.insert(o.name).second)
      fail(path, "object '" + o.name + "' (label " + std::to_string(o.label) + ") is named twice");
  }
  if (!labels.count(params.support_label))
    fail(path, "has no support with label " + std::to_string(params.support_label));

  ScanExample example;
  example.scene.source = path;
  example.scene.unit = params.load.cloud_unit;
  // Up: the support's plane, oriented toward the objects (as the scan work finds it).
  Scene clouds;
  clouds.source = path;
  const Cloud::Ptr support = pixelsOf(scan, params.support_label);
  clouds.objects.push_back({"support", params.support_label, nullptr, support});
  for (const auto& o : params.objects)
    clouds.objects.push_back({o.name, o.label, nullptr, pixelsOf(scan, o.label)});
  example.scene.up =
      supportPlaneUp(clouds, params.support_label, params.support_distance_threshold);
  const Eigen::Vector3f up = example.scene.up;
  // The plane's height: the median of the support's points along up (its top is most of them).
  example.evidence.floor_height = heightQuantile(*support, up, 0.5f);
  example.support =
      supportSlab(*support, up, example.evidence.floor_height, params.support_thickness);
  if (!example.support)
    fail(path, "the support's points span no area");
  example.support_pixels = support->size();

  for (std::size_t i = 0; i < params.objects.size(); ++i) {
    const Surfaces surfaces =
        surfacesOf(scan, params.objects[i].label, params.objects[i].name, params, path);
    Cloud vertices;
    pcl::fromPCLPointCloud2(surfaces.seen->cloud, vertices);
    SceneObject object;
    object.name = params.objects[i].name;
    object.label = static_cast<std::uint32_t>(i + 1); // 1..N in order, as JSON scenes have them
    object.mesh = surfaces.completed;
    example.scene.objects.push_back(object);
    example.seen.push_back(surfaces.seen);
    example.evidence.lowest.push_back(heightQuantile(vertices, up, params.lowest_quantile));
    example.pixels.push_back(clouds.objects[i + 1].cloud->size());
  }
  example.evidence.free_space = freeSpaceOf(scan, path);
  example.evidence.free_space_tolerance = params.free_space_tolerance;
  return example;
}

} // namespace ibs
} // namespace pcl
