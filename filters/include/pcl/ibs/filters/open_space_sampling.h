#pragma once
/**
 * \file open_space_sampling.h
 * pcl::ibs::OpenSpaceSampling: query points in the open space around an object or a set of
 * objects (thesis 6.3, fig. 6.10: the shape coverage feature is computed at points in a volume
 * surrounding the chair), for the SCF and the synthesis built on it (ch. 6.4).
 *
 * \code
 * pcl::ibs::OpenSpaceSampling sampler;
 * sampler.setInputMesh(chair);          // or setInputCloud(scan); addInput* for a set of objects
 * sampler.setTargetSamples(2000);       // or setSpacing(h)
 * pcl::PointCloud<pcl::PointXYZ> points;
 * if (!sampler.filter(points))
 *   std::cerr << sampler.getLastError() << "\n";
 * \endcode
 */
#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/**
 * Points p of the open space around the objects: with d(p) the distance from p to the nearest
 * object's surface (exact point-to-triangle distance for a mesh, distance to the nearest point
 * for a cloud, pcl::ibs::ObjectSurface),
 *
 *   clearance <= d(p) <= margin, and p inside no closed mesh (pcl::ibs::MeshInsideTest).
 *
 * margin and clearance are fractions of D, the diagonal of the objects' joint bounding box
 * (defaults kDefaultMarginFactor and kDefaultClearanceFactor), or set in the objects' units. A
 * mesh that is not closed (pcl::ibs::analyseClosure: an edge of one triangle, or of more than
 * two, after welding) and a cloud have no inside: only the clearance keeps points off them,
 * unless setOpenMeshesByWindingNumber gives open meshes the inside of their winding number.
 *
 * Layouts:
 * - BlueNoise (default): a pool of uniform random points in the bounding box grown by the
 *   margin (std::mt19937, seeded), the valid ones kept; then exactly N of them by weighted
 *   sample elimination (pool 5 N, Yuksel 2015), or, by spacing h, Poisson-disk dart throwing
 *   over a pool of 10 per h^3 of open space (no two points closer than h).
 * - Grid: nodes of a cubic lattice of step h whose origin is shifted by a seeded random offset
 *   within one cell; with a target N, the coarsest step tried that gives at least N valid nodes
 *   (about 1.1 N), thinned to exactly N by the same sample elimination.
 * Same inputs, settings and seed, same points, whatever the number of threads.
 *
 * This is not a pcl::Filter: its input is a set of objects, not the cloud it outputs; like
 * pcl::Filter it offers filter(out) and leaves out empty on failure.
 */
class OpenSpaceSampling {
public:
  using Ptr = std::shared_ptr<OpenSpaceSampling>;            ///< shared pointer
  using ConstPtr = std::shared_ptr<const OpenSpaceSampling>; ///< shared pointer to const
  using Cloud = pcl::PointCloud<pcl::PointXYZ>; ///< an object as points, and the output

  /** \brief How the samples are laid out (see the class description). */
  enum class Layout { BlueNoise, Grid };

  /** The open space reaches a quarter of D out from the surfaces: the IBS of an interacting
   * object lies well within it (the importance weights of eq. 3.3 fall below 1 % at 0.1 x the
   * scene's diagonal, which is at least D). */
  static constexpr float kDefaultMarginFactor = 0.25f;
  /** No point closer to a surface than 2 % of D: there the VDF of eq. 6.1 only sees the plane
   * next to it, and mesh approximation or scan noise decide where the surface is. */
  static constexpr float kDefaultClearanceFactor = 0.02f;
  /** More output points than this is refused: a spacing typo, not a job. */
  static constexpr std::size_t kMaxSamples = 1000000;

  OpenSpaceSampling();
  ~OpenSpaceSampling();

  /** The objects: meshes and clouds, any number of each (at least one object). */
  void setInputMesh(const pcl::PolygonMesh::ConstPtr& mesh);
  /** \brief The objects are this one cloud (earlier inputs cleared). \param cloud its points */
  void setInputCloud(const Cloud::ConstPtr& cloud);
  /** \brief One more object, a mesh. \param mesh the object */
  void addInputMesh(const pcl::PolygonMesh::ConstPtr& mesh);
  /** \brief One more object, a cloud. \param cloud the object */
  void addInputCloud(const Cloud::ConstPtr& cloud);
  /** \brief No objects. */
  void clearInputs();

  /** \brief Blue noise (default) or a seeded lattice. \param layout the layout */
  void setLayout(Layout layout) { layout_ = layout; }
  /** \brief The value set by setLayout. \return it */
  Layout getLayout() const { return layout_; }

  /** Exactly n points (default 2000); overrides an earlier setSpacing. */
  void setTargetSamples(std::size_t n);
  /** \brief The value set by setTargetSamples. \return it */
  std::size_t getTargetSamples() const { return target_samples_; }
  /** Points h apart (grid step, or the Poisson-disk radius); overrides setTargetSamples. */
  void setSpacing(float h);
  /** \brief The value set by setSpacing. \return it */
  float getSpacing() const { return spacing_; }

  /** margin = factor x D; overrides an earlier setMargin. */
  void setMarginFactor(float factor);
  /** \brief The value set by setMarginFactor. \return it */
  float getMarginFactor() const { return margin_factor_; }
  /** margin in the objects' units; overrides setMarginFactor. */
  void setMargin(float margin);
  /** clearance = factor x D; overrides an earlier setClearance. */
  void setClearanceFactor(float factor);
  /** \brief The value set by setClearanceFactor. \return it */
  float getClearanceFactor() const { return clearance_factor_; }
  /** clearance in the objects' units; overrides setClearanceFactor. */
  void setClearance(float clearance);

  /** Give a mesh that is not closed the inside its generalized winding number bounds
   * (MeshInsideTest::setOpenMeshesByWindingNumber, |w| > 1/2; closed but non-manifold meshes
   * the inside of their rays) and keep points out of it (default false: no inside). A desk
   * modelled as panels with holes (a drawer pedestal whose fronts are separate open boxes) is
   * hollow to the clearance test alone: half its bounding box was "open space", and there the
   * SCF sees walls on every side, as under a desk's top. */
  void setOpenMeshesByWindingNumber(bool use) { open_by_winding_ = use; }
  /** \brief The value set by setOpenMeshesByWindingNumber. \return it */
  bool getOpenMeshesByWindingNumber() const { return open_by_winding_; }

  /** \brief Seed of the sampling: the same seed gives the same points on any number of threads.
   * \param seed the seed */
  void setSeed(unsigned seed) { seed_ = seed; }
  /** \brief The value set by setSeed. \return it */
  unsigned getSeed() const { return seed_; }
  /** Threads for the per-point tests (0: all cores). */
  void setNumberOfThreads(unsigned threads) { threads_ = threads; }

  /**
   * Sample. False (PCL_ERROR, getLastError) with out empty on no object, an object that cannot
   * be used (empty mesh, no finite point), bad settings (N = 0, h <= 0, a negative clearance,
   * clearance >= margin), or too little open space for the points asked for.
   */
  bool filter(Cloud& out);

  /** Why the last filter() failed; empty after a success. */
  const std::string& getLastError() const { return error_; }
  /** D, margin, clearance and spacing (grid step, Poisson radius, or the packing radius r_max
   * of the elimination) of the last successful filter(). */
  float getDiagonal() const { return diagonal_; }
  /** \brief The margin the last filter() used. \return metres */
  float getEffectiveMargin() const { return effective_margin_; }
  /** \brief The clearance the last filter() used. \return metres */
  float getEffectiveClearance() const { return effective_clearance_; }
  /** \brief The spacing the last filter() used. \return metres */
  float getEffectiveSpacing() const { return effective_spacing_; }
  /** Per input object, in the order added, whether the last filter() treated it as a closed
   * solid (meshes that pass analyseClosure; never clouds; an open mesh given an inside by
   * setOpenMeshesByWindingNumber is not closed, though points are kept out of it). */
  const std::vector<bool>& getClosedInputs() const { return closed_inputs_; }

private:
  struct Input {
    pcl::PolygonMesh::ConstPtr mesh;
    Cloud::ConstPtr cloud;
  };
  struct Objects;

  bool fail(const std::string& why);
  bool validSettings();
  bool prepareObjects(Objects& objects);
  bool sampleBlueNoise(const Objects& objects, Cloud& out);
  bool sampleGrid(const Objects& objects, Cloud& out);

  std::vector<Input> inputs_;
  Layout layout_ = Layout::BlueNoise;
  std::size_t target_samples_ = 2000;
  float spacing_ = 0.f;
  bool use_spacing_ = false;
  float margin_factor_ = kDefaultMarginFactor;
  float margin_ = 0.f;
  bool absolute_margin_ = false;
  float clearance_factor_ = kDefaultClearanceFactor;
  float clearance_ = 0.f;
  bool absolute_clearance_ = false;
  unsigned seed_ = 0;
  unsigned threads_ = 0;
  bool open_by_winding_ = false;

  std::string error_;
  float diagonal_ = 0.f;
  float effective_margin_ = 0.f;
  float effective_clearance_ = 0.f;
  float effective_spacing_ = 0.f;
  std::vector<bool> closed_inputs_;
};

} // namespace ibs
} // namespace pcl
