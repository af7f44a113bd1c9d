#pragma once
/**
 * \file ray_caster.h
 * Ray casting against one object on Intel Embree 3 (thesis 6.3: the shape coverage feature casts
 * 400 rays from every query point; the open-space sampler and synthesis's penetration test cast
 * more). One Embree scene per object, built once by setMesh / setPoints and then shared,
 * read-only, by every query on every thread.
 *
 * Meshes are Embree triangle geometry (polygons fan-triangulated). Point clouds (scans) are
 * Embree sphere points whose radius closes the gaps between samples: by default 0.75 x the
 * median nearest-neighbour spacing (the centre of a square of four samples h apart is 0.71 h
 * from each, so a ray cannot slip through a regularly sampled surface).
 */
#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>
#include <Eigen/StdVector>

#include <memory>
#include <string>
#include <vector>

struct RTCGeometryTy; // Embree's, kept out of this header

namespace pcl {
namespace ibs {

/** \brief Rays against one object (Embree 3): a mesh as triangles, a cloud as spheres; built
 * once, then shared read-only by every thread. */
class RayCaster {
public:
  using Ptr = std::shared_ptr<RayCaster>;            ///< shared pointer
  using ConstPtr = std::shared_ptr<const RayCaster>; ///< shared pointer to const
  /** Unit ray directions, aligned for Eigen. */
  using Directions = std::vector<Eigen::Vector3f, Eigen::aligned_allocator<Eigen::Vector3f>>;

  /** Default sphere radius of a cloud's points, as a multiple of their median spacing. */
  static constexpr float kPointRadiusFactor = 0.75f;

  RayCaster();
  ~RayCaster();
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;

  /** The object is this mesh. False (PCL_ERROR, getLastError, the caster left empty) if it has
   * no triangle, a non-finite vertex or a polygon index out of range. */
  bool setMesh(const pcl::PolygonMesh& mesh);
  /** The object is these points, spheres of `radius` (0: kPointRadiusFactor x the median
   * nearest-neighbour spacing). False as setMesh if there is no finite point or radius < 0. */
  bool setPoints(const pcl::PointCloud<pcl::PointXYZ>& points, float radius = 0.f);

  /** True until a setMesh / setPoints succeeded. */
  bool empty() const;
  /** The sphere radius of the points (0 for a mesh). */
  float getPointRadius() const { return point_radius_; }
  /** Bytes Embree allocated for this object (geometry buffers and BVH), as its memory monitor
   * counted them during the build; approximate if other scenes were built at the same time. */
  std::size_t getMemoryBytes() const { return memory_bytes_; }
  /** Why the last setMesh / setPoints failed; empty after a success. */
  const std::string& getLastError() const { return error_; }

  /** Distance from `origin` along `direction` (need not be unit) to the first surface hit;
   * +infinity on a miss, an empty caster or a zero direction. Safe to call from many threads. */
  float cast(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction) const;
  /** The same for many unit directions from one origin, traced as one Embree ray stream:
   * distances[i] for directions[i]. */
  void cast(const Eigen::Vector3f& origin, const Directions& directions,
            std::vector<float>& distances) const;
  /** The same into distances[0 .. directions.size()), reusing a per-thread ray buffer (no
   * allocation per call once a thread has cast as many rays). */
  void cast(const Eigen::Vector3f& origin, const Directions& directions, float* distances) const;

  /** A surface the ray crosses: its distance and which side of it the ray came from. */
  struct Crossing {
    float distance = 0.f; ///< along the unit direction, from the origin
    /// The ray came from the side the triangle's normal faces (counter-clockwise winding): for a
    /// mesh wound outward, the ray enters the solid here.
    bool front = false;
  };
  /** Every surface the ray from `origin` along `direction` (need not be unit) crosses, nearest
   * first, for ray parity and winding numbers. Surfaces closer together along the ray than
   * kCrossingGap x (distance + the object's bounding-box diagonal) count once, so a ray through
   * an edge shared by two triangles crosses it once. A mesh only: empty for points, an empty
   * caster or a zero direction. Safe to call from many threads. */
  void crossings(const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
                 std::vector<Crossing>& out) const;
  /** Surfaces nearer than this times (distance + diagonal) along a ray count as one crossing. */
  static constexpr float kCrossingGap = 1e-5f;

private:
  bool fail(const char* method, const std::string& why);
  /** Puts the filled geometry into a new scene and builds it; false (fail) if Embree cannot. */
  bool commit(const char* method, RTCGeometryTy* geometry, float point_radius,
              long long bytes_before);

  struct Scene;
  std::unique_ptr<Scene> scene_;
  float point_radius_ = 0.f;
  std::size_t memory_bytes_ = 0;
  std::string error_;
};

} // namespace ibs
} // namespace pcl
