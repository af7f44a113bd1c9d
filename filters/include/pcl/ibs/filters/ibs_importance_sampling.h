#pragma once
/**
 * \file ibs_importance_sampling.h
 * pcl::ibs::IBSImportanceSampling: weighted samples on the IBS of one object against the others
 * (thesis 3.4.2, eq. 3.1-3.3), the points the IBS features are computed at.
 *
 * \code
 * pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
 * ibs.setInputCloud(samples);
 * pcl::PolygonMesh mesh;
 * ibs.reconstruct(mesh);
 *
 * pcl::ibs::IBSImportanceSampling sampler;
 * sampler.setInputIBS(ibs.getIBS());        // copies; or pass a shared_ptr<const IBSMesh>
 * sampler.setInputSamples(ibs.getSamples()); // the samples the IBS was computed from
 * sampler.setReferenceObject(1);             // normals point toward object 1
 * sampler.setOtherObject(2);                 // optional: only IBS(1, 2)
 * sampler.setTargetSamples(200);
 * pcl::PointCloud<pcl::ibs::IBSSample> points;
 * if (sampler.filter(points))
 *   pcl::io::savePCDFileBinary("ibs_samples.pcd", points); // pcl_viewer colours by weight etc.
 * \endcode
 */
#include <pcl/ibs/ibs_mesh.h>
#include <pcl/ibs/point_types.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <random>
#include <vector>

namespace pcl {
namespace ibs {

/**
 * Importance sampling of the IBS between a reference object a and another object b (or every
 * other object), thesis 3.4.2.
 *
 * Each selected IBS polygon is cut into triangles from the mean of its corners (IBS polygons are
 * Voronoi faces, hence convex): n triangles for n > 3 corners, a triangle as it is. A fan from
 * the first corner would make the weights depend on which corner an engine lists first: on the
 * boxes of TwoCopies (test_relation_retrieval) one pair's W moved by 5-14 % between a scene and
 * its turned copy, and by as much between the engines (docs/speed.md). Every triangle T gets the
 * weight of eq. 3.1-3.3,
 *
 *   W(T) = area(T) * (1 - d / D)^n * W_angle(alpha),
 *   W_angle = 1 - alpha / max_angle  if alpha < max_angle, else 0,
 *
 * where s_a is the polygon's generating sample on the reference object, d = |centre(T) - s_a|
 * (centre = centroid), D = d_diag / 2 with d_diag the diagonal of the scene's bounding box,
 * (1 - d / D) is clamped at 0 for d > D, n = 20 and max_angle = 45 degrees by default, and alpha
 * is the angle between v = s_a - centre(T) and the unit normal of T oriented toward s_a (the
 * reference object's side), so 0 <= alpha <= 90 degrees. The normal is T's own geometric normal;
 * its orientation is taken from s_a rather than from the polygon's winding, so it is right for
 * any mesh (on an IBS from InteractionBisectorSurface, whose polygons wind from label_a toward
 * label_b, it is the polygon normal flipped whenever the reference is the polygon's label_a).
 * Triangles with zero area or non-finite vertices get W = 0.
 *
 * The weights are normalised over all selected triangles (they sum to 1), and exactly N samples
 * are drawn in all: triangle i gets floor(N w_i) or ceil(N w_i) of them, by systematic sampling of
 * the cumulative weights with one random offset (so the expected count is N w_i exactly, and a
 * triangle with W = 0 never gets a sample). Each sample is uniform inside its triangle. All
 * randomness comes from one std::mt19937 seeded with setSeed(): same input and seed, same
 * samples.
 *
 * Output fields (pcl::ibs::IBSSample): xyz; normal = the unit normal of T pointing toward the
 * reference object; label_a = the reference object, label_b = the polygon's other object
 * (whatever order IBSMesh stores them in); weight = the normalised W(T) of the sample's triangle
 * (summed over all selected triangles, not over the samples, the weights give 1); distance =
 * |sample - s_a|, the distance to the generating sample on the reference object (equal to that
 * to s_b, as the sample lies on their bisector, and the distance to the nearest sample of any
 * object, as the polygon is a Voronoi face).
 *
 * This is not a pcl::Filter: its input is a mesh with provenance and its output another point
 * type; like pcl::Filter it offers filter(out) and leaves out empty on failure.
 */
class IBSImportanceSampling {
public:
  using Ptr = std::shared_ptr<IBSImportanceSampling>;            ///< shared pointer
  using ConstPtr = std::shared_ptr<const IBSImportanceSampling>; ///< shared pointer to const
  using SampleCloud = pcl::PointCloud<pcl::PointXYZL>;           ///< the IBS's labelled samples
  using OutputCloud = pcl::PointCloud<IBSSample>;                ///< the importance samples

  /** More samples than this is refused (about 2.4 GB of IBSSample): a typo, not a job. */
  static constexpr std::size_t kMaxSamples = 50000000;

  /** One triangle of the last filter() call, with the terms of its weight. */
  struct WeightedTriangle {
    std::size_t polygon = 0;   ///< index into the IBS polygons
    Eigen::Vector3f v0;        ///< corner (the polygon's centre, or vertex 0 of a triangle)
    Eigen::Vector3f v1;        ///< corner (polygon vertex i)
    Eigen::Vector3f v2;        ///< corner (polygon vertex i + 1)
    Eigen::Vector3f normal;    ///< unit, toward the reference object (0 if none)
    std::uint32_t label_b = 0; ///< the polygon's other object
    std::uint32_t reference_sample = 0; ///< index of s_a in the samples
    double area = 0.0;                  ///< W_area
    double distance = 0.0;              ///< d = |centre - s_a|
    double angle_degrees = 0.0;         ///< alpha
    double weight_distance = 0.0;       ///< (1 - d / D)^n
    double weight_angle = 0.0;          ///< W_angle
    double raw_weight = 0.0;            ///< W(T), eq. 3.1
    double weight = 0.0;                ///< W(T) / sum of W over all triangles
    std::size_t samples = 0;            ///< samples drawn on it
  };

  IBSImportanceSampling() = default;

  /** The IBS to sample, shared (not copied). */
  void setInputIBS(const std::shared_ptr<const IBSMesh>& ibs) { ibs_ = ibs; }
  /** The IBS to sample, copied (convenient with InteractionBisectorSurface::getIBS()). */
  void setInputIBS(const IBSMesh& ibs) { ibs_ = std::make_shared<const IBSMesh>(ibs); }
  /** \brief The value set by setInputIBS. \return it */
  const std::shared_ptr<const IBSMesh>& getInputIBS() const { return ibs_; }

  /** The samples the IBS was computed from (InteractionBisectorSurface::getSamples(), which
   * includes refinement's additions): IBSPolygon::sample_a / sample_b index into them. */
  void setInputSamples(const SampleCloud::ConstPtr& samples) { samples_ = samples; }
  /** \brief The value set by setInputSamples. \return it */
  const SampleCloud::ConstPtr& getInputSamples() const { return samples_; }

  /** Label of the reference object a: samples' normals point toward it. Required. */
  void setReferenceObject(std::uint32_t label_a) {
    reference_ = label_a;
    has_reference_ = true;
  }
  /** \brief The value set by setReferenceObject. \return it */
  std::uint32_t getReferenceObject() const { return reference_; }
  /** \brief Whether setReferenceObject was called. \return true once it was */
  bool hasReferenceObject() const { return has_reference_; }

  /** Restrict to IBS(a, b). Without it, every polygon between a and any other object. */
  void setOtherObject(std::uint32_t label_b) {
    other_ = label_b;
    has_other_ = true;
  }
  /** \brief Back to sampling the reference's IBS with every other object. */
  void clearOtherObject() { has_other_ = false; }
  /** \brief The value set by setOtherObject. \return it */
  std::uint32_t getOtherObject() const { return other_; }
  /** \brief Whether an other object is set. \return true after setOtherObject */
  bool hasOtherObject() const { return has_other_; }

  /** d_diag of eq. 3.3 (D = d_diag / 2). 0 (default): the diagonal of the axis-aligned bounding
   * box of all input samples, i.e. of the whole scene, every object included. */
  void setSceneDiagonal(float diagonal) { scene_diagonal_ = diagonal; }
  /** \brief The value set by setSceneDiagonal. \return it */
  float getSceneDiagonal() const { return scene_diagonal_; }
  /** The d_diag the last successful filter() used. */
  float getEffectiveSceneDiagonal() const { return effective_diagonal_; }

  /** Exponent n of eq. 3.3 (thesis: 20); must be finite and >= 0 (0: no distance falloff). */
  void setExponent(float n) { exponent_ = n; }
  /** \brief The value set by setExponent. \return it */
  float getExponent() const { return exponent_; }

  /** Angle (degrees) at which W_angle of eq. 3.2 reaches 0 (thesis: 45); in (0, 90]. */
  void setMaxAngle(float degrees) { max_angle_ = degrees; }
  /** \brief The value set by setMaxAngle. \return it */
  float getMaxAngle() const { return max_angle_; }

  /** N: exactly this many samples are drawn (default 200, the thesis's count per IBS in 6.3). */
  void setTargetSamples(std::size_t n) { target_samples_ = n; }
  /** \brief The value set by setTargetSamples. \return it */
  std::size_t getTargetSamples() const { return target_samples_; }

  /** Seed of the std::mt19937 behind the allocation offset and the in-triangle positions. */
  void setSeed(unsigned seed) { seed_ = seed; }
  /** \brief The value set by setSeed. \return it */
  unsigned getSeed() const { return seed_; }

  /** Draw the samples. False (after PCL_ERROR) with out empty on missing or inconsistent input,
   * bad parameters, no polygon between the objects, or all weights 0. */
  bool filter(OutputCloud& out);
  /** Weigh the selected triangles (eq. 3.1-3.3) without drawing samples: getTriangles() then
   * holds every triangle with its raw and normalised weight (samples 0). What the weight of an
   * IBS subset needs (the closeness of thesis 4.2.2) without the noise of a sample count.
   * Fails as filter() does. */
  bool weigh();

  /** As filter(out), also giving for each sample the index of the IBS polygon it lies on. */
  bool filter(OutputCloud& out, std::vector<std::uint32_t>& source_polygon);

  /** Every triangle of the last filter() call (empty after a failure), in polygon order. */
  const std::vector<WeightedTriangle>& getTriangles() const { return triangles_; }

private:
  /** Inputs present and parameters in range (else PCL_ERROR). */
  bool validInput() const;
  /** d_diag: the set one, or the samples' bounding box diagonal; 0 (after PCL_ERROR) if none. */
  double sceneDiagonal() const;
  /** The polygons of IBS(a, b), or of IBS(a, *) without an other object. */
  std::vector<std::size_t> selectPolygons() const;
  /** Polygon k's samples are those it was computed from and its vertex indices in range. */
  bool polygonConsistent(std::size_t k) const;
  /** triangles_ of the selected polygons with their eq. 3.1-3.3 terms; false (after PCL_ERROR)
   * on inconsistent input or all weights 0. */
  bool weighTriangles(const std::vector<std::size_t>& selected, double half_diagonal,
                      double& total);
  /** Input checks, d_diag, the selected polygons and their weighed triangles_ (summing to
   * total); false (after PCL_ERROR, triangles_ empty) where filter() fails before sampling. */
  bool weighSelected(double& total);
  /** Normalised weights and exactly target_samples_ samples over triangles_. */
  bool allocateSamples(double total, std::mt19937& rng);
  /** The allocated samples, uniform inside their triangles. */
  void drawSamples(std::mt19937& rng, OutputCloud& out,
                   std::vector<std::uint32_t>& source_polygon) const;

  std::shared_ptr<const IBSMesh> ibs_;
  SampleCloud::ConstPtr samples_;
  std::uint32_t reference_ = 0;
  bool has_reference_ = false;
  std::uint32_t other_ = 0;
  bool has_other_ = false;
  float scene_diagonal_ = 0.f;
  float effective_diagonal_ = 0.f;
  float exponent_ = 20.f;
  float max_angle_ = 45.f;
  std::size_t target_samples_ = 200;
  unsigned seed_ = 0;
  std::vector<WeightedTriangle> triangles_;
};

} // namespace ibs
} // namespace pcl
