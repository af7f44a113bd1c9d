#include <pcl/ibs/ray_caster.h>

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <embree3/rtcore.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

namespace pcl {
namespace ibs {

namespace {

/** Bytes Embree holds now, as its memory monitor reports them (geometry buffers and BVHs). */
std::atomic<long long> embree_bytes{0};

bool countBytes(void*, ssize_t bytes, bool) {
  embree_bytes += bytes;
  return true; // never refuse an allocation
}

/** One Embree device for the process: it owns Embree's worker threads, so it is made once. */
RTCDevice device() {
  static const std::unique_ptr<RTCDeviceTy, void (*)(RTCDevice)> d(
      [] {
        RTCDevice created = rtcNewDevice(nullptr);
        rtcSetDeviceMemoryMonitorFunction(created, countBytes, nullptr);
        return created;
      }(),
      rtcReleaseDevice);
  return d.get();
}

/** embree_bytes, once the device (and with it the monitor) exists. */
long long embreeBytes() {
  device();
  return embree_bytes.load();
}

constexpr float kInfinity = std::numeric_limits<float>::infinity();

} // namespace

/** An Embree scene holding the one geometry of the object. */
struct RayCaster::Scene {
  RTCScene scene = nullptr;
  ~Scene() {
    if (scene)
      rtcReleaseScene(scene);
  }
};

RayCaster::RayCaster() = default;
RayCaster::~RayCaster() = default;

bool RayCaster::empty() const {
  return !scene_;
}

bool RayCaster::fail(const char* method, const std::string& why) {
  error_ = why;
  scene_.reset();
  point_radius_ = 0.f;
  memory_bytes_ = 0;
  PCL_ERROR("[pcl::ibs::RayCaster::%s] %s\n", method, why.c_str());
  return false;
}

bool RayCaster::commit(const char* method, RTCGeometryTy* geometry, float point_radius,
                       long long bytes_before) {
  auto scene = std::make_unique<Scene>();
  scene->scene = rtcNewScene(device());
  // Objects are built once and cast at many times: the slower, better (spatial-split) BVH pays.
  rtcSetSceneBuildQuality(scene->scene, RTC_BUILD_QUALITY_HIGH);
  rtcCommitGeometry(geometry);
  rtcAttachGeometry(scene->scene, geometry);
  rtcReleaseGeometry(geometry); // the scene holds it now
  rtcCommitScene(scene->scene);
  if (rtcGetDeviceError(device()) != RTC_ERROR_NONE)
    return fail(method, "Embree could not build the scene");
  scene_ = std::move(scene);
  point_radius_ = point_radius;
  memory_bytes_ = static_cast<std::size_t>(std::max(0ll, embree_bytes.load() - bytes_before));
  error_.clear();
  return true;
}

bool RayCaster::setMesh(const pcl::PolygonMesh& mesh) {
  if (mesh.polygons.empty()) // before the conversion, which would complain about the fields
    return fail("setMesh", "the mesh has no triangle");
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  std::vector<unsigned> triangles;
  for (const auto& polygon : mesh.polygons) {
    const auto& v = polygon.vertices;
    for (const auto i : v)
      if (static_cast<std::size_t>(i) >= vertices.size()) // pcl::index_t may be signed
        return fail("setMesh", "polygon vertex index " + std::to_string(i) + " out of range (" +
                                   std::to_string(vertices.size()) + " vertices)");
    for (std::size_t k = 1; k + 1 < v.size(); ++k) // fan
      triangles.insert(triangles.end(), {static_cast<unsigned>(v[0]), static_cast<unsigned>(v[k]),
                                         static_cast<unsigned>(v[k + 1])});
  }
  if (triangles.empty())
    return fail("setMesh", "the mesh has no triangle");
  for (const auto& p : vertices)
    if (!pcl::isFinite(p))
      return fail("setMesh", "the mesh has a non-finite vertex");

  const long long bytes_before = embreeBytes();
  RTCGeometry geometry = rtcNewGeometry(device(), RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* xyz = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertices.size()));
  for (std::size_t i = 0; i < vertices.size(); ++i)
    std::copy_n(vertices[i].data, 3, xyz + 3 * i);
  auto* index = static_cast<unsigned*>(
      rtcSetNewGeometryBuffer(geometry, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                              3 * sizeof(unsigned), triangles.size() / 3));
  std::copy(triangles.begin(), triangles.end(), index);
  return commit("setMesh", geometry, 0.f, bytes_before);
}

bool RayCaster::setPoints(const pcl::PointCloud<pcl::PointXYZ>& points, float radius) {
  auto finite = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : points)
    if (pcl::isFinite(p))
      finite->push_back(p);
  if (finite->empty())
    return fail("setPoints", "the cloud has no finite point");
  if (!(radius >= 0.f) || !std::isfinite(radius))
    return fail("setPoints", "the point radius must be finite and not negative");
  if (radius == 0.f) {
    // The median nearest-neighbour spacing (a few far outliers do not change it).
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(finite);
    std::vector<float> spacing;
    pcl::Indices nn(2);
    std::vector<float> d2(2);
    for (const auto& p : *finite)
      if (tree.nearestKSearch(p, 2, nn, d2) == 2 && d2[1] > 0.f)
        spacing.push_back(std::sqrt(d2[1]));
    if (spacing.empty())
      return fail("setPoints", "the points all coincide: give a radius");
    std::nth_element(spacing.begin(), spacing.begin() + spacing.size() / 2, spacing.end());
    radius = kPointRadiusFactor * spacing[spacing.size() / 2];
  }

  const long long bytes_before = embreeBytes();
  RTCGeometry geometry = rtcNewGeometry(device(), RTC_GEOMETRY_TYPE_SPHERE_POINT);
  auto* xyzr = static_cast<float*>(rtcSetNewGeometryBuffer(
      geometry, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 4 * sizeof(float), finite->size()));
  for (std::size_t i = 0; i < finite->size(); ++i) {
    std::copy_n((*finite)[i].data, 3, xyzr + 4 * i);
    xyzr[4 * i + 3] = radius;
  }
  return commit("setPoints", geometry, radius, bytes_before);
}

namespace {

RTCRayHit makeRay(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction) {
  RTCRayHit r;
  r.ray.org_x = origin.x();
  r.ray.org_y = origin.y();
  r.ray.org_z = origin.z();
  r.ray.dir_x = direction.x();
  r.ray.dir_y = direction.y();
  r.ray.dir_z = direction.z();
  r.ray.tnear = 0.f;
  r.ray.tfar = kInfinity;
  r.ray.mask = 0xffffffffu;
  r.ray.time = 0.f;
  r.ray.flags = 0;
  r.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  r.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return r;
}

} // namespace

float RayCaster::cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction) const {
  const float length = direction.norm();
  if (!scene_ || !(length > 0.f) || !origin.allFinite())
    return kInfinity;
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit r = makeRay(origin, direction / length);
  rtcIntersect1(scene_->scene, &context, &r);
  return r.hit.geomID == RTC_INVALID_GEOMETRY_ID ? kInfinity : r.ray.tfar;
}

void RayCaster::cast(const Eigen::Vector3f& origin, const Directions& directions,
                     std::vector<float>& distances) const {
  distances.resize(directions.size());
  cast(origin, directions, distances.data());
}

void RayCaster::cast(const Eigen::Vector3f& origin, const Directions& directions,
                     float* distances) const {
  std::fill_n(distances, directions.size(), kInfinity);
  if (!scene_ || directions.empty() || !origin.allFinite())
    return;
  // Packets of 16 rays (rtcIntersect16): rays from one origin with neighbouring directions
  // traverse the BVH together, which Embree runs in SIMD (16 lanes with AVX-512, two 8-lane
  // halves with AVX2). Faster here than the same rays as a stream (rtcIntersect1M).
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  RTCRayHit16 packet; // declared 64-byte aligned by Embree
  alignas(64) int valid[16];
  for (std::size_t first = 0; first < directions.size(); first += 16) {
    const std::size_t count = std::min<std::size_t>(16, directions.size() - first);
    for (std::size_t i = 0; i < 16; ++i) {
      const Eigen::Vector3f& d = directions[first + std::min(i, count - 1)];
      valid[i] = i < count ? -1 : 0;
      packet.ray.org_x[i] = origin.x();
      packet.ray.org_y[i] = origin.y();
      packet.ray.org_z[i] = origin.z();
      packet.ray.dir_x[i] = d.x();
      packet.ray.dir_y[i] = d.y();
      packet.ray.dir_z[i] = d.z();
      packet.ray.tnear[i] = 0.f;
      packet.ray.tfar[i] = kInfinity;
      packet.ray.mask[i] = 0xffffffffu; // Debian's Embree has ray masks on: 0 would hit nothing
      packet.ray.time[i] = 0.f;
      packet.ray.flags[i] = 0;
      packet.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, scene_->scene, &context, &packet);
    for (std::size_t i = 0; i < count; ++i)
      if (packet.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID)
        distances[first + i] = packet.ray.tfar[i];
  }
}

} // namespace ibs
} // namespace pcl

/* ---- All crossings along a ray (inside/outside tests) --------------------------------------- */

namespace pcl {
namespace ibs {

void RayCaster::crossings(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                          std::vector<Crossing>& out) const {
  out.clear();
  const float length = direction.norm();
  if (!scene_ || point_radius_ > 0.f || !(length > 0.f) || !origin.allFinite())
    return;
  const Eigen::Vector3f d = direction / length;
  RTCBounds bounds;
  rtcGetSceneBounds(scene_->scene, &bounds);
  const float diagonal =
      Eigen::Vector3f(bounds.upper_x - bounds.lower_x, bounds.upper_y - bounds.lower_y,
                      bounds.upper_z - bounds.lower_z)
          .norm();
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  // Trace again from just past each hit: tnear grows by at least kCrossingGap x diagonal per
  // step, and the ray leaves the object's bounds after finitely many.
  float tnear = 0.f;
  for (;;) {
    RTCRayHit r = makeRay(origin, d);
    r.ray.tnear = tnear;
    rtcIntersect1(scene_->scene, &context, &r);
    if (r.hit.geomID == RTC_INVALID_GEOMETRY_ID)
      return;
    const float t = r.ray.tfar;
    // Embree's Ng is the counter-clockwise normal (v1 - v0) x (v2 - v0), not normalised.
    const float facing = r.hit.Ng_x * d.x() + r.hit.Ng_y * d.y() + r.hit.Ng_z * d.z();
    out.push_back({t, facing < 0.f});
    tnear = t + kCrossingGap * (t + diagonal);
  }
}

} // namespace ibs
} // namespace pcl
