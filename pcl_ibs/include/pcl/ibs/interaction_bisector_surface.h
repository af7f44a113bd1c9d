#pragma once
/**
 * \file interaction_bisector_surface.h
 * pcl::ibs::InteractionBisectorSurface: the IBS of a labelled point cloud (thesis ch. 3), as a
 * PCL surface reconstruction.
 *
 * \code
 * pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
 * ibs.setInputCloud(samples);          // one label per object
 * ibs.setObjectSurfaces(surfaces);     // optional: meshes / dense points per label -> refinement
 * ibs.setReferenceCloud(dense_points); // optional: raw scan points (a cheap pre-pass; they are
 *                                      // the surfaces when none are given)
 * pcl::PolygonMesh mesh;
 * ibs.reconstruct(mesh);               // pcl::io::savePLYFile("ibs.ply", mesh)
 * const pcl::ibs::IBSMesh& detail = ibs.getIBS(); // object / sample pair of every polygon
 * auto chair_desk = detail.polygonsOfPair(1, 2);
 * \endcode
 */
#include <pcl/ibs/ibs_computation.h>
#include <pcl/ibs/ibs_mesh.h>
#include <pcl/surface/reconstruction.h>

namespace pcl {
namespace ibs {

template <typename PointInT>
class InteractionBisectorSurface : public pcl::SurfaceReconstruction<PointInT> {
public:
  using Ptr = shared_ptr<InteractionBisectorSurface<PointInT>>;
  using ConstPtr = shared_ptr<const InteractionBisectorSurface<PointInT>>;
  using PointCloudIn = pcl::PointCloud<PointInT>;
  using PointCloudInConstPtr = typename PointCloudIn::ConstPtr;
  using PointCloudInPtr = typename PointCloudIn::Ptr;

  using pcl::SurfaceReconstruction<PointInT>::input_;
  using pcl::SurfaceReconstruction<PointInT>::indices_;

  InteractionBisectorSurface() { this->check_tree_ = false; }

  /** As SurfaceReconstruction's, which reads the input's header before checking there is an
   * input (a crash without setInputCloud): here that is a PCL_ERROR and an empty output. Call
   * these on this class, not through a pcl::SurfaceReconstruction pointer, to get the check. */
  void reconstruct(pcl::PolygonMesh& output) {
    if (hasInput(output.polygons))
      pcl::SurfaceReconstruction<PointInT>::reconstruct(output);
    else
      output.cloud = pcl::PCLPointCloud2();
  }
  void reconstruct(PointCloudIn& points, std::vector<pcl::Vertices>& polygons) {
    if (hasInput(polygons))
      pcl::SurfaceReconstruction<PointInT>::reconstruct(points, polygons);
    else
      points.clear();
  }

  /** Every parameter at once (the setters below change one each); defaults in IBSParameters. */
  void setParameters(const IBSParameters& params) { params_ = params; }
  const IBSParameters& getParameters() const { return params_; }

  /** Bounding sphere diameter as a multiple of the scene's AABB diagonal (default 1.5). */
  void setBoundingSphereScale(float scale) { params_.bounding_sphere_scale = scale; }
  float getBoundingSphereScale() const { return params_.bounding_sphere_scale; }

  /** Samples on the bounding sphere; 0 (default) chooses max(256, samples / 8). */
  void setBoundingSphereSamples(std::size_t n) { params_.bounding_sphere_samples = n; }
  std::size_t getBoundingSphereSamples() const { return params_.bounding_sphere_samples; }

  /** Dense points of the same objects (raw scan points, or a dense mesh sampling), with the
   * same labels. Penetrations are looked for against them, and new samples drawn from them. */
  void setReferenceCloud(const PointCloudInConstPtr& reference) { reference_ = reference; }
  PointCloudInConstPtr getReferenceCloud() const { return reference_; }

  /** The objects' true surfaces by label (ObjectSurface::fromMesh / fromPoints). Every IBS
   * vertex is tested against them and refinement adds samples where it fails; see
   * RefinementReport. Without them, the reference cloud's points serve as the surfaces. */
  void setObjectSurfaces(const ObjectSurfaces& surfaces) { surfaces_ = surfaces; }
  const ObjectSurfaces& getObjectSurfaces() const { return surfaces_; }

  /** Legacy: contact distance as a fraction of the scene diagonal (default 0: off, the contact
   * distance follows the sample spacing); see IBSParameters::contact_distance. */
  void setContactDistance(float fraction) { params_.contact_distance = fraction; }
  float getContactDistance() const { return params_.contact_distance; }

  /** Contact distance in sample spacings of the finer object of a pair (default 0.5). */
  void setContactSpacingRatio(float ratio) { params_.contact_spacing_ratio = ratio; }
  float getContactSpacingRatio() const { return params_.contact_spacing_ratio; }

  /** An absolute contact distance in scene units (default 0: from the sample spacing). */
  void setContactLength(float length) { params_.contact_length = length; }
  float getContactLength() const { return params_.contact_length; }

  /** Relative tolerance of the surface test (default 0.1 of a vertex's sample distance); see
   * IBSParameters::relative_tolerance. */
  void setRelativeTolerance(float fraction) { params_.relative_tolerance = fraction; }
  float getRelativeTolerance() const { return params_.relative_tolerance; }

  /** Refinement adds at most this many samples per input sample (default 2). */
  void setMaxAddedRatio(float ratio) { params_.max_added_ratio = ratio; }
  float getMaxAddedRatio() const { return params_.max_added_ratio; }

  /** \brief The program under every Voronoi diagram of this IBS (IBSParameters::engine): Qhull,
   * the thesis's, or CGAL's exact-predicate Delaunay triangulation, the same IBS in general
   * position and faster (docs/speed.md, both measured on the same points).
   * \param engine VoronoiEngine::Qhull or VoronoiEngine::CGAL */
  void setBackend(VoronoiEngine engine) { params_.engine = engine; }
  /** \return the engine reconstruct() will use */
  VoronoiEngine getBackend() const { return params_.engine; }

  /** \brief Threads of one reconstruct (IBSParameters::threads); the IBS is the same on any.
   * \param threads 0 (default): every core; more than 1 extracts the polygons in parallel
   * (CGAL's parallel triangulation only with setParallelTriangulation) */
  void setNumberOfThreads(unsigned threads) { params_.threads = threads; }
  /** \return the thread count reconstruct() will use (0: every core) */
  unsigned getNumberOfThreads() const { return params_.threads; }
  /** \brief With more than one thread, CGAL's Parallel_tag triangulation (default off; see
   * IBSParameters::parallel_triangulation). \param on whether to use it */
  void setParallelTriangulation(bool on) { params_.parallel_triangulation = on; }
  /** \return whether more than one thread triangulates with CGAL's Parallel_tag */
  bool getParallelTriangulation() const { return params_.parallel_triangulation; }

  /** Refinement rounds at most (default 8); 0 turns refinement off (the IBS is still tested). */
  void setMaxRefinementRounds(unsigned rounds) { params_.max_refinement_rounds = rounds; }
  unsigned getMaxRefinementRounds() const { return params_.max_refinement_rounds; }

  /** The last IBS with its per-polygon provenance. */
  const IBSMesh& getIBS() const { return ibs_; }
  /** The samples the last IBS was computed from (polygon sample indices refer to these): the
   * input's finite points (contact pairs moved), then refinement's additions, with every field
   * of the point they came from. */
  PointCloudInConstPtr getSamples() const { return samples_; }
  /** Per sample of getSamples(): its index in the input cloud, or -1 for a point refinement
   * added (a reference point, a surface point, a contact pair's partner). */
  const pcl::Indices& getSampleInputIndices() const { return sample_input_; }
  const RefinementReport& getRefinementReport() const { return report_; }
  /** Why the last reconstruct left its output empty, in one line (PCL_ERROR printed the same);
   * empty after a success. reconstruct stops before computing anything without an input cloud,
   * so that case is reported from the input itself. */
  std::string getLastError() const {
    if (!input_ || input_->empty())
      return "no input cloud (setInputCloud with labelled points)";
    return error_;
  }
  const BisectorStats& getBisectorStats() const { return stats_; }

protected:
  std::string getClassName() const override { return "InteractionBisectorSurface"; }

  /** Output: the IBS vertices (xyz) and polygons. */
  void performReconstruction(pcl::PolygonMesh& output) override;
  /** Output: the IBS vertices (xyz; other fields zero) and polygons. */
  void performReconstruction(PointCloudIn& points, std::vector<pcl::Vertices>& polygons) override;

private:
  /** False (PCL_ERROR, polygons cleared) when there is no input cloud. */
  bool hasInput(std::vector<pcl::Vertices>& polygons) const {
    if (input_)
      return true;
    PCL_ERROR("[pcl::ibs::%s::reconstruct] No input cloud (setInputCloud).\n",
              getClassName().c_str());
    polygons.clear();
    return false;
  }

  /** Shared by both outputs; false (after PCL_ERROR) leaves the IBS empty. */
  bool computeSurface();

  IBSParameters params_;
  ObjectSurfaces surfaces_;
  PointCloudInConstPtr reference_;
  pcl::Indices sample_input_;
  PointCloudInPtr samples_;
  IBSMesh ibs_;
  RefinementReport report_;
  BisectorStats stats_;
  std::string error_;
};

} // namespace ibs
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl/ibs/impl/interaction_bisector_surface.hpp>
#endif
