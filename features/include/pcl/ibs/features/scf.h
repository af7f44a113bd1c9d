#pragma once
/**
 * \file scf.h
 * SCFEstimation: the shape coverage feature (thesis 6.3) as a pcl::Feature, one signature per
 * query point, used the way pcl::FPFHEstimation is:
 *
 *   pcl::ibs::SCFEstimation<pcl::PointXYZ> scf;
 *   scf.setSurfaceMesh(chair);          // or setSurfaceCloud(scan), setRayCaster(caster)
 *   scf.setInputCloud(open_space);      // the query points
 *   pcl::PointCloud<pcl::ibs::SCFSignature> signatures;
 *   scf.compute(signatures);            // signatures[i] describes open_space[indices[i]]
 *
 * What the values are and what they are invariant to: shape_coverage.h. No search method or
 * k / radius: the rays see the whole object(s), not a neighbourhood. The output's point type
 * must hold exactly the signature's values in a float array `histogram` (SCFSignature: 10, the
 * defaults of both variants; pcl::Histogram<N> for other L).
 *
 * Failures: bad input (no input or object, an invalid parameter, an output type of the wrong
 * size) gives PCL_ERROR and an empty output; a query point without an SCF (on a surface, not
 * finite) gets NaN and makes the output not dense. getFailureReason() says why either way.
 */
#include <pcl/ibs/features/shape_coverage.h>
#include <pcl/ibs/features/signature_types.h>
#include <pcl/ibs/ray_caster.h>

#include <pcl/PolygonMesh.h>
#include <pcl/features/feature.h>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief The shape coverage feature (thesis 6.3) of every input point, as a pcl::Feature:
 * 2B x 2B rays from the point, their volume diameter function and its spherical harmonics.
 * \tparam PointInT the query points' type \tparam PointOutT SCFSignature or any 10-float type */
template <typename PointInT, typename PointOutT = SCFSignature>
class SCFEstimation : public pcl::Feature<PointInT, PointOutT> {
public:
  using Ptr = std::shared_ptr<SCFEstimation<PointInT, PointOutT>>; ///< shared pointer
  using ConstPtr = std::shared_ptr<const SCFEstimation<PointInT, PointOutT>>; ///< shared pointer to const
  using PointCloudOut = typename pcl::Feature<PointInT, PointOutT>::PointCloudOut; ///< the output cloud type

  SCFEstimation() { this->feature_name_ = "SCFEstimation"; }

  /** The rays hit this mesh (replaces the objects set so far). False if it cannot be ray cast
   * (RayCaster::setMesh's reason in getFailureReason). */
  bool setSurfaceMesh(const pcl::PolygonMesh& mesh);
  /** The rays hit these points, spheres of `radius` (0: from their spacing, RayCaster). */
  bool setSurfaceCloud(const pcl::PointCloud<pcl::PointXYZ>& cloud, float radius = 0.f);
  /** The rays hit this prepared object (shared, e.g. by every SCF of a synthesis run). */
  void setRayCaster(const RayCaster::ConstPtr& caster) { casters_ = {caster}; }
  /** One more object; the nearest surface over all of them counts. */
  void addRayCaster(const RayCaster::ConstPtr& caster) { casters_.push_back(caster); }

  /** B of the 2B x 2B ray grid (default 10: 400 rays per point). */
  void setBandwidth(int bandwidth) { parameters_.bandwidth = bandwidth; }
  /** \brief The value set by setBandwidth. \return it */
  int getBandwidth() const { return parameters_.bandwidth; }
  /** L: degrees l < L (0, the default: 4 for PoleMagnitudes, 10 for DegreeEnergies). */
  void setDegrees(int degrees) { parameters_.degrees = degrees; }
  /** \brief The value set by setDegrees. \return it */
  int getDegrees() const { return parameters_.degrees; }
  /** PoleMagnitudes (the thesis, default) or the rotation-invariant DegreeEnergies. */
  void setVariant(SCFVariant variant) { parameters_.variant = variant; }
  /** \brief The value set by setVariant. \return it */
  SCFVariant getVariant() const { return parameters_.variant; }
  /** The pole of the ray grid (default +z; the scene's up for PoleMagnitudes' invariance). */
  void setPoleAxis(const Eigen::Vector3f& pole) { parameters_.pole = pole; }
  /** Threads casting rays (0, the default: all cores). */
  void setNumberOfThreads(unsigned threads) { parameters_.threads = threads; }

  /** Per output point, what its signature means (last compute). */
  const std::vector<SCFPointStatus>& getPointStatus() const { return status_; }
  /** Time spent casting and transforming in the last compute. */
  const SCFTimings& getTimings() const { return engine_.getTimings(); }
  /** Why the last compute gave an empty or not dense output; empty if every point has an SCF. */
  const std::string& getFailureReason() const { return failure_reason_; }

protected:
  using pcl::Feature<PointInT, PointOutT>::input_;
  using pcl::Feature<PointInT, PointOutT>::indices_;
  using pcl::Feature<PointInT, PointOutT>::getClassName;

  /** PCLBase's checks, the objects and the parameters; no search structure is built. */
  bool initCompute() override;
  /** \brief Computes the signatures (pcl::Feature). \param output the signatures */
  void computeFeature(PointCloudOut& output) override;

private:
  bool reject(const std::string& why);

  SCFParameters parameters_;
  std::vector<RayCaster::ConstPtr> casters_;
  ShapeCoverage engine_;
  std::vector<SCFPointStatus> status_;
  std::string failure_reason_;
};

} // namespace ibs
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl/ibs/features/impl/scf.hpp>
#endif
