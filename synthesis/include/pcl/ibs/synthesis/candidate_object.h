#pragma once
/**
 * \file candidate_object.h
 * A new object offered to replace an example object, in its own file frame, with what every
 * match against the example needs computed once (thesis 6.4.1: "done in advance during the
 * feature extraction stage"): its open-space samples and their SCF about its up axis, a kd-tree
 * over those signatures, its distance field for DF-ICP, and its solid for the penetration check.
 */
#include <pcl/PolygonMesh.h>
#include <pcl/ibs/features/signature_types.h>
#include <pcl/ibs/filters/mesh_inside_test.h>
#include <pcl/ibs/filters/seen_surface.h>
#include <pcl/ibs/object_surface.h>
#include <pcl/ibs/registration/distance_field_icp.h>
#include <pcl/ibs/synthesis/outside_cells.h>
#include <pcl/ibs/synthesis/synthesis_parameters.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** The open space around a candidate, described (its own frame). */
struct CandidateOpenSpace {
  /** Samples with a usable SCF, and their signatures. */
  pcl::PointCloud<pcl::PointXYZ>::Ptr points{new pcl::PointCloud<pcl::PointXYZ>};
  /** The SCF of each point. */
  pcl::PointCloud<SCFSignature>::Ptr signatures{new pcl::PointCloud<SCFSignature>};
  pcl::KdTreeFLANN<SCFSignature> signature_tree; ///< over signatures
  /** Spacing of the samples over the object's diagonal (OpenSpaceSampling's effective spacing). */
  float relative_spacing = 0.f;
  double sampling_ms = 0.0; ///< sampling the open space
  double scf_ms = 0.0;      ///< their SCF
};

/** The candidate's surface for the penetration check (its own frame). */
struct CandidateSolid {
  /** Watertight meshes (closed, or closed but for non-manifold edges) have the inside rays
   * find; open ones the inside of their winding number (params.penetrate_open_meshes), or none. */
  MeshInsideTest inside;
  /** Where `inside` is known to say outside without its rays (outside_cells.h). */
  OutsideCells outside;
  ObjectSurface::ConstPtr surface;        ///< nearest points on the mesh
  pcl::PointCloud<pcl::PointXYZ> samples; ///< params.penetration_samples on its surface
  /** Per sample, the unit normal of the surface there (its own frame): what faces up, the
   * level layer an object can rest on (combination_adjustment.h). */
  std::vector<Eigen::Vector3f> normals;
};

/** \brief A new object offered to synthesis: its mesh, up axis, and (computed once, cached) its
 * open space with its SCF, its solid and its distance-field ICP. */
class CandidateObject {
public:
  using Ptr = std::shared_ptr<CandidateObject>;               ///< shared pointer
  using ConstPtr = std::shared_ptr<const CandidateObject>;    ///< shared pointer to const
  using ICP = DistanceFieldICP<pcl::PointXYZ, pcl::PointXYZ>; ///< the refinement it uses

  /** `id` names it in results (its file path, say); `up` is its up axis in its own frame.
   * \throws std::runtime_error (one line) on a mesh without usable triangles or a zero up. */
  CandidateObject(std::string id, pcl::PolygonMesh::ConstPtr mesh, const Eigen::Vector3f& up);

  /** \brief Its name in results. \return the id given */
  const std::string& id() const { return id_; }
  /** \brief Its mesh. \return the mesh given */
  const pcl::PolygonMesh::ConstPtr& mesh() const { return mesh_; }
  /** \brief Its up axis in its own frame. \return unit */
  const Eigen::Vector3f& up() const { return up_; }
  /** Bounding-box diagonal in its own units. */
  float diagonal() const { return diagonal_; }
  /** Extent along its up axis in its own units (heightAlong). */
  float height() const { return height_; }
  /** Its file's unit in metres, when known (SynthesisParameters::ScalePrior::RealSize).
   * \param metres metres per unit of its file; 0: unknown (the default) */
  void setMetresPerUnit(float metres) { metres_per_unit_ = metres; }
  /** \return setMetresPerUnit's value (0: unknown) */
  float metresPerUnit() const { return metres_per_unit_; }

  /** An object of a scan (its mesh and up in the scan's frame): open-space samples are kept
   * only where that scan saw free space (ScanFreeSpace::isSeenFree within `tolerance`). Before
   * the first openSpace(); drops a cached open space. */
  void setSeenFreeSpace(const ScanFreeSpace::ConstPtr& free_space, float tolerance) {
    free_space_ = free_space;
    free_space_tolerance_ = tolerance;
    open_space_.reset();
  }
  /** Open-space samples openSpace() dropped as unseen (0 without setSeenFreeSpace). */
  std::size_t unseenOpenSpaceSamples() const { return unseen_samples_; }

  /** Open space out to margin_factor x its diagonal, sampled and described at the first call;
   * later calls with the same margin return the cache.
   * \throws std::runtime_error (one line) when sampling or the SCF fails. */
  const CandidateOpenSpace& openSpace(float margin_factor, const SynthesisParameters& params);
  /** openSpace(margin_factor, ...) would return the cache. */
  bool hasOpenSpace(float margin_factor) const {
    return open_space_ && open_space_margin_ == margin_factor;
  }
  /** Built at the first call (params.penetration_samples on its surface). */
  const CandidateSolid& solid(const SynthesisParameters& params);
  /** The same with params.final_penetration_samples: the final check of the ranked results. */
  const CandidateSolid& denseSolid(const SynthesisParameters& params);
  /** DF-ICP with this object as its target (the distance field is kept between aligns). */
  ICP& icp() { return icp_; }

private:
  std::string id_;
  pcl::PolygonMesh::ConstPtr mesh_;
  Eigen::Vector3f up_;
  float diagonal_ = 0.f;
  float height_ = 0.f;
  float metres_per_unit_ = 0.f;
  std::unique_ptr<CandidateOpenSpace> open_space_;
  float open_space_margin_ = 0.f;
  std::unique_ptr<CandidateSolid> makeSolid(const SynthesisParameters& params,
                                            std::size_t samples) const;
  std::unique_ptr<CandidateSolid> solid_, dense_solid_;
  ICP icp_;
  ScanFreeSpace::ConstPtr free_space_;
  float free_space_tolerance_ = 0.f;
  std::size_t unseen_samples_ = 0;
};

} // namespace ibs
} // namespace pcl
