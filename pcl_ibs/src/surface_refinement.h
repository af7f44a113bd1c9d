#pragma once
// The steps of surface-tested refinement (ibs_computation.cpp runs them in rounds). Private to
// the core library: the public face is IBSParameters / RefinementReport.
#include <pcl/ibs/ibs_mesh.h>
#include <pcl/ibs/object_surface.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstdint>
#include <functional>
#include <map>
#include <vector>

namespace pcl {
namespace ibs {
namespace detail {

/** The contact distance of every pair of objects (IBSParameters::contact_spacing_ratio,
 * contact_length, contact_distance), its bisector tolerance and band. */
class PairContacts {
public:
  /** Per object the median nearest-sample distance of its samples; then each pair's contact
   * distance by the rule of params (diagonal: the samples' bounding-box diagonal). */
  PairContacts(const pcl::PointCloud<pcl::PointXYZL>& samples, float spacing_ratio, float length,
               float diagonal_fraction, float diagonal, float tolerance_ratio, float band_ratio);
  /** Contact distance of the pair (a, b); a == b: the smallest of a's pairs. */
  float of(std::uint32_t a, std::uint32_t b) const;
  /** The smallest contact distance of any pair containing a. */
  float smallestFor(std::uint32_t a) const;
  float smallest() const { return smallest_; }
  float largest() const { return largest_; }
  float tolerance(float contact) const { return tolerance_ratio_ * contact; }
  float band(float contact) const { return band_ratio_ * contact; }
  const std::map<std::uint32_t, float>& spacing() const { return spacing_; }
  const char* rule() const { return rule_; }

private:
  std::map<std::uint32_t, float> spacing_, smallest_for_;
  std::map<std::pair<std::uint32_t, std::uint32_t>, float> pair_;
  float smallest_ = 0.f, largest_ = 0.f, tolerance_ratio_ = 1.f, band_ratio_ = 2.f;
  const char* rule_ = "sample spacing";
};

/** An IBS vertex nearer to an object's true surface than to the two samples it bisects. */
struct SurfaceOffender {
  std::uint32_t vertex = 0;
  std::uint32_t label = 0;       ///< the object whose surface comes nearer than the sites
  Eigen::Vector3f surface_point; ///< that surface's nearest point to the vertex: the new sample
  float excess = 0.f;            ///< site distance minus surface distance
  bool offending = false;        ///< excess above the tolerance (else: a nearby side, refined too)
  Eigen::Vector3f vertex_position;
  float site_distance = 0.f; ///< the vertex's distance to the samples it bisects
  bool inside_solid = false; ///< the vertex lies inside this object's solid (not an overlap)
};

/** Which vertices to test, by position and site distance (all when null). The tests below run
 * on `threads` threads (0: every core); their results do not depend on the count. */
using VertexFilter = std::function<bool(const Eigen::Vector3f&, float)>;

/**
 * The vertices of ibs whose distance r to their generating samples exceeds their distance to
 * the true surface of an object by more than max(tolerance, relative_tolerance * r): the Voronoi
 * vertex lies inside or beyond that object, where no sample is near enough to stop it. Every
 * object whose bounds come within the site distance is tested, not only the two the vertex
 * separates. A vertex within the contact band of every object it separates lies on their
 * contact, where the samples are mirrored pairs and r says nothing: there it offends when the
 * signed distances to the objects it separates differ by more than the pair's bisector
 * tolerance (the nearer object's surface point is the candidate). Anywhere, a vertex deeper than
 * half that tolerance inside a solid offends (inside_solid), unless it lies inside every solid it
 * separates (the middle of an overlap, judged by the bisector test). The tolerance of the
 * excess test and the band are the pair's (contacts). `sites` are the coordinates the Voronoi
 * diagram was computed from. For an offending vertex every object nearer than its sites is
 * listed (offending = false for those within the tolerance), so refinement can add points on
 * both sides of a gap.
 */
std::vector<SurfaceOffender>
findSurfaceOffenders(const IBSMesh& ibs, const std::vector<double>& sites,
                     const ObjectSurfaces& surfaces, const PairContacts& contacts,
                     float relative_tolerance, const VertexFilter* accept = nullptr,
                     unsigned threads = 0);

/**
 * Contact pairing. A sample of object A within `contact_distance` of another object B's surface
 * (or inside B's solid) sits where the two surfaces meet or overlap; there the Voronoi cells of
 * interleaved samples of A and B stand on end and reach through both solids, however dense the
 * sampling. `contact_distance` below is the pair's (contacts.of), offset = offset_ratio x it. Where
 * the two surfaces face each other (outward normals more than 135 degrees apart, the nearest point
 * of B along that direction), the sample p and the nearest point q of B become a mirrored pair
 * about their midpoint c along the contact normal n (the mean of A's normal and B's reversed): an A
 * sample at c - offset n, a B sample at c + offset n. Mirrored pairs have the contact (or, sunk,
 * the middle of the overlap) as their bisector. Surfaces meeting at an angle (a box's side and the
 * table it stands on) have no common direction to mirror across: a sample there lies on the other
 * object's surface and would own a Voronoi cell reaching into it, so it slides along its own
 * surface away from the other object to just beyond the contact distance, or is dropped where it
 * cannot; the IBS there is the angle's bisector, resolved to the contact distance by the samples
 * around (and by refinement). Point sets carry no normals: their contact samples are dropped.
 * Applies to samples [from, size); appended samples get origin -1.
 */
struct ContactResult {
  std::size_t paired = 0;  ///< samples replaced by a mirrored pair
  std::size_t moved = 0;   ///< contact samples slid out of the contact
  std::size_t dropped = 0; ///< contact samples that could not be mirrored nor moved, removed
};
ContactResult pairContactSamples(pcl::PointCloud<pcl::PointXYZL>& samples,
                                 std::vector<std::int64_t>& origin, std::size_t from,
                                 const ObjectSurfaces& surfaces, const PairContacts& contacts,
                                 float offset_ratio, unsigned threads = 0);

/**
 * Coincident samples of different objects (closer than `radius`) have no bisector, and Qhull
 * would keep one of them at random. Rule, independent of input order: each such cluster goes
 * to the object that owns most of the 8 nearest samples outside it (ties: the lower label); its
 * first sample of that object is kept, every other sample of the cluster is removed and
 * recorded as (removed origin, kept origin). Returns the number removed.
 */
std::size_t resolveCoincidentSamples(pcl::PointCloud<pcl::PointXYZL>& samples,
                                     std::vector<std::int64_t>& origin, float radius,
                                     std::vector<std::pair<std::int64_t, std::int64_t>>& mapping);

} // namespace detail
} // namespace ibs
} // namespace pcl
