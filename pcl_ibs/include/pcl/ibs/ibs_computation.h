#pragma once
/**
 * \file ibs_computation.h
 * The non-template engine behind InteractionBisectorSurface: bounding sphere (thesis 3.2),
 * surface-tested refinement with contact pairing, and the Voronoi bisector, on labelled xyz
 * points.
 */
#include <pcl/ibs/ibs_mesh.h>
#include <pcl/ibs/object_surface.h>
#include <pcl/ibs/voronoi_bisector.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <map>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

struct IBSParameters {
  /// Bounding sphere diameter as a multiple of the samples' AABB diagonal (thesis: 1.5).
  float bounding_sphere_scale = 1.5f;
  /// Samples on the bounding sphere; 0 picks max(256, object samples / 8).
  std::size_t bounding_sphere_samples = 0;
  /// Refinement rounds at most (thesis: "a threshold"; its example needed 4). A round adds
  /// samples where the surface test failed and tests what they changed (a local Voronoi
  /// diagram, so rounds are cheap); the whole IBS is tested first and last. Contacts between
  /// surfaces at an angle converge geometrically and take 5 to 7 rounds to reach the spacing
  /// floor, hence 8. 0 turns refinement off (the IBS is still tested when surfaces are given).
  unsigned max_refinement_rounds = 8;
  /// Contact distance of a pair of objects, as a multiple of their sample spacing (the median
  /// distance from a sample to its nearest sample of the same object; the finer of the two
  /// objects'). Surfaces nearer than this are in contact: where they face each other their
  /// samples are paired across the contact (its bisector is the contact itself); where they
  /// meet at an angle the samples on the other object's surface are slid away or dropped.
  /// Refinement never puts two samples of an object nearer than half of it. Below about half
  /// the sample spacing, the samples alone cannot tell two surfaces apart, hence 0.5. Not in
  /// the thesis (its IBS has no contact rule); it follows the sampling, never the scene's size,
  /// so a cup 3 cm above a shelf in a 20 m room is not in contact (docs/contact.md).
  float contact_spacing_ratio = 0.5f;
  /// An absolute contact distance in scene units for every pair; 0 (default): from the sample
  /// spacing (contact_spacing_ratio).
  float contact_length = 0.f;
  /// Legacy: the contact distance as a fraction of the samples' bounding-box diagonal, the
  /// rule before the spacing one (2e-3 then). 0 (default): off. Kept so model files that
  /// store it reproduce their descriptors; it scales with the scene, which is wrong for a
  /// small object in a large scene, so new code should leave it 0.
  float contact_distance = 0.f;
  /// Inside the contact band (a vertex within band_ratio x the pair's contact distance of every
  /// object it separates), a vertex is tested against the true surfaces: |d_A - d_B| (signed
  /// distances, negative inside a solid) must not exceed this multiple of the pair's contact
  /// distance. Everywhere, a vertex deeper than half of that inside a solid is an offender,
  /// except inside the overlap of the two solids it separates (a sunk object), where the
  /// bisector test decides.
  float bisector_tolerance_ratio = 1.0f;
  /// Width of the contact band, as a multiple of the pair's contact distance.
  float contact_band_ratio = 2.0f;
  /// The surface test allows an IBS vertex to be nearer to a surface than to its sites by the
  /// contact distance or this fraction of its site distance, whichever is larger. Far from the
  /// objects a bisector of samples is off by about spacing^2 / (8 r) without passing through
  /// anything; a penetrating vertex is off by most of r. 0 makes the test absolute.
  float relative_tolerance = 0.1f;
  /// Refinement adds at most this many samples per input sample (all rounds together).
  float max_added_ratio = 2.0f;
  /// Rounds of the reference-point pre-pass before the first Voronoi diagram (the old rule: a
  /// reference point whose nearest sample is another object's becomes a sample). Off: the
  /// surface rounds find the same places and more, and the IBS benchmark measured the refined
  /// cup on a table at 3.1-3.9x the Delaunay of its final points without it, 3.8-4.2x with 4.
  unsigned reference_rounds = 0;
  /// The program under every Voronoi diagram (the full ones and refinement's local ones).
  /// Qhull is the thesis's; CGAL gives the same IBS in general position, faster (see
  /// VoronoiEngine), and its refinement grows one triangulation. The default is CGAL unless
  /// the environment says otherwise (defaultVoronoiEngine).
  VoronoiEngine engine = defaultVoronoiEngine();
  /// Threads of one IBS (0: every core, std::thread::hardware_concurrency): the surface test
  /// and contact pairing of refinement and, on CGAL, the extraction of the polygons. The IBS
  /// is the same on any count (test_parallel_ibs).
  unsigned threads = 0;
  /// On CGAL with more than one thread: triangulate with CGAL's Parallel_tag (TBB, when the
  /// library was built with it) instead of the sequential triangulation. Off: on this 2-core
  /// machine under load it took 2x the CPU and 2-4x the wall of the sequential one
  /// (docs/speed.md). The IBS is the same either way.
  bool parallel_triangulation = false;
};

/** One test of the surface during refinement: of the whole IBS (the first and the last), or of
 * the part of it that a round's new samples changed (the local diagrams in between). */
struct RefinementRound {
  bool whole_ibs = true;              ///< false: only the vertices near this round's new samples
  std::size_t offending_vertices = 0; ///< IBS vertices failing the surface test
  float max_excess = 0.f;        ///< largest (site distance - surface distance) among them, metres
  std::size_t inside = 0;        ///< offending vertices inside a closed mesh's solid
  float max_depth = 0.f;         ///< the deepest of those below the surface
  std::size_t samples_added = 0; ///< samples added after this test (0 for the last IBS)
};

/**
 * What refinement did. A *penetration* is an IBS vertex that fails the surface test: it is
 * nearer to the true surface of some object (a mesh: exact point-triangle distance; a cloud:
 * its reference points) than to the two samples it bisects, by more than the contact distance
 * or relative_tolerance of that sample distance, whichever is larger -- so the IBS there lies
 * inside or beyond that object. A vertex within the contact band of every object it separates
 * (IBSParameters::contact_band_ratio) is tested against both true surfaces instead: it is one
 * when |d_A - d_B| exceeds the pair's bisector tolerance. A vertex inside a solid is one
 * wherever it is (see inside_solid_left).
 */
struct RefinementReport {
  bool checked = false;          ///< false when no surface (meshes or reference points) was given
  unsigned rounds = 0;           ///< rounds that added samples
  std::size_t input_samples = 0; ///< finite samples given
  std::size_t samples_added = 0; ///< all samples refinement added (every kind below)
  std::size_t reference_promoted = 0; ///< reference points made samples by the pre-pass
  std::size_t contact_paired = 0;     ///< samples replaced by a mirrored pair across a contact
  std::size_t contact_moved = 0;      ///< samples slid out of an angle contact
  std::size_t contact_dropped = 0;    ///< contact samples neither mirrored nor moved (clouds)
  std::size_t coincident_removed = 0; ///< coincident samples of different objects removed
  /// (removed, kept) sample origins of the coincidence rule (see IBSResult::sample_origin).
  std::vector<std::pair<std::int64_t, std::int64_t>> coincident;
  std::size_t penetrations_initial = 0; ///< penetrations of the first IBS
  std::size_t penetrations_left = 0;    ///< penetrations of the returned IBS
  float max_excess_left = 0.f;          ///< their largest excess, metres
  /// Vertices of the returned IBS deeper than half their bisector tolerance inside a solid
  /// (a closed mesh) other than the overlap of the two they separate; never exempt, and
  /// counted in penetrations_left too.
  std::size_t inside_solid_left = 0;
  float max_inside_depth_left = 0.f; ///< the deepest of those, scene units
  /// The smallest contact distance of any pair, scene units (the per-pair values below).
  float contact_distance = 0.f;
  float contact_distance_max = 0.f; ///< the largest of any pair, scene units
  /// How the contact distance was set: "sample spacing", "absolute" or "scene diagonal".
  std::string contact_rule;
  /// One pair of objects' contact distance and the bisector tolerance of its band.
  struct PairContact {
    std::uint32_t label_a = 0, label_b = 0;
    float contact_distance = 0.f;   ///< scene units
    float bisector_tolerance = 0.f; ///< |d_A - d_B| allowed in its band, scene units
  };
  std::vector<PairContact> contact_pairs; ///< every pair of labels, label_a < label_b
  /// Per object label its sample spacing (median nearest-sample distance of its input
  /// samples; 0 when it has fewer than 2 distinct samples).
  std::map<std::uint32_t, float> sample_spacing;
  std::vector<RefinementRound> per_round; ///< one per test, the returned IBS's last
  double milliseconds = 0.0;              ///< time refining (the final Voronoi run excluded)
  /// Where the whole computation's wall time went, every diagram and round together (ms):
  /// triangulating (Qhull, or CGAL's building and insertions), extracting the polygons and
  /// regions, testing vertices against the surfaces (and carrying the last tests over), and
  /// the coincidence rule; the rest of milliseconds + the final diagram's is sampling the
  /// candidates, contact pairing and copying.
  double triangulation_ms = 0.0;
  double extraction_ms = 0.0;   ///< see triangulation_ms
  double surface_test_ms = 0.0; ///< see triangulation_ms
  double coincident_ms = 0.0;   ///< see triangulation_ms
};

/** Everything one IBS computation gives. */
struct IBSResult {
  IBSMesh mesh;
  /// The samples the IBS was computed from; polygon sample indices refer to these.
  pcl::PointCloud<pcl::PointXYZL> samples;
  /// Per sample where it came from: input index i (>= 0), reference index r as -(r + 2), or -1
  /// for a point refinement placed (a surface point, a contact pair's partner).
  std::vector<std::int64_t> sample_origin;
  RefinementReport refinement;
  BisectorStats bisector;
  std::string error; ///< one line; empty on success
  bool ok() const { return error.empty(); }
};

/** Fibonacci-lattice samples of the trimming sphere around the samples' bounding box. */
std::vector<Eigen::Vector3d> boundingSphereSamples(const pcl::PointCloud<pcl::PointXYZL>& samples,
                                                   float diameter_scale, std::size_t count);

/**
 * The IBS of labelled samples (finite xyz). With surfaces (per label: mesh or dense points), or
 * failing that a reference cloud (its points become each object's surface), the IBS is refined
 * and tested against them; see RefinementReport for what is measured.
 */
IBSResult computeIBS(const pcl::PointCloud<pcl::PointXYZL>& samples,
                     const pcl::PointCloud<pcl::PointXYZL>* reference,
                     const ObjectSurfaces* surfaces, const IBSParameters& params);

} // namespace ibs
} // namespace pcl
