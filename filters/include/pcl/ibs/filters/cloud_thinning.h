#pragma once
/**
 * \file cloud_thinning.h
 * Thinning a raw scan (organized or not, with NaNs) to a uniform spacing while keeping original
 * points, so a Kinect cloud can stand in for a sampled mesh in the IBS: the Voronoi diagram wants
 * roughly even samples, and measured points keep the scan's own geometry.
 *
 * \code
 * pcl::ibs::CloudThinning<pcl::PointXYZRGB> thinning;
 * thinning.setInputCloud(scan);       // organized or not, NaNs allowed
 * thinning.setTargetSamples(2000);    // or setSpacing(0.01f)
 * pcl::PointCloud<pcl::PointXYZRGB> thinned;
 * thinning.filter(thinned);           // copies of input points, colours included
 * \endcode
 */
#include <pcl/filters/filter_indices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <cstddef>
#include <memory>

namespace pcl {
namespace ibs {

/**
 * Non-finite points are dropped, then pcl::UniformSampling keeps, per voxel of edge `leaf`, the
 * input point nearest the voxel centre. Two such points in neighbouring voxels can still be
 * arbitrarily close where the surface only clips a voxel's corner, so a second pass drops any
 * point closer than min_separation_ratio * leaf to one already kept (in UniformSampling's output
 * order). With a target count the leaf is found by bisection on a log scale.
 *
 * As a pcl::FilterIndices it selects input points: filter(cloud) gives copies of them with every
 * field of PointT (RGB, label, normal), filter(indices) their indices, in output order (points
 * nearest their voxel centre first). Only the points of setIndices() are considered;
 * setNegative(true) gives the finite considered points that thinning drops; setKeepOrganized(true)
 * returns the input with the xyz of every removed point set to the user filter value (NaN by
 * default), as pcl::FilterIndices documents; getRemovedIndices() (with extract_removed_indices)
 * lists the considered points not in the output, non-finite ones included.
 *
 * On failure (no input, no finite point, bad settings) it prints PCL_ERROR and gives an empty
 * output; getEffectiveSpacing() is then 0.
 */
template <typename PointT>
class CloudThinning : public pcl::FilterIndices<PointT> {
protected:
  using pcl::FilterIndices<PointT>::filter_name_;
  using pcl::FilterIndices<PointT>::input_;
  using pcl::FilterIndices<PointT>::indices_;
  using pcl::FilterIndices<PointT>::removed_indices_;
  using pcl::FilterIndices<PointT>::extract_removed_indices_;
  using pcl::FilterIndices<PointT>::negative_;
  using pcl::FilterIndices<PointT>::keep_organized_;
  using pcl::FilterIndices<PointT>::user_filter_value_;
  using pcl::FilterIndices<PointT>::getClassName;

public:
  using Ptr = std::shared_ptr<CloudThinning<PointT>>; ///< shared pointer
  using ConstPtr = std::shared_ptr<const CloudThinning<PointT>>; ///< shared pointer to const
  using PointCloud = pcl::PointCloud<PointT>; ///< input and output cloud type

  /** \brief A thinning filter. \param extract_removed_indices keep the indices it removes, as
   * pcl::FilterIndices does */
  explicit CloudThinning(bool extract_removed_indices = false)
      : pcl::FilterIndices<PointT>(extract_removed_indices) {
    filter_name_ = "CloudThinning";
  }

  /** Voxel edge length; overrides an earlier setTargetSamples. */
  void setSpacing(float leaf) {
    spacing_ = leaf;
    use_spacing_ = true;
  }
  /** \brief The value set by setSpacing. \return it */
  float getSpacing() const { return spacing_; }

  /** Aim for n points (within about 5%; all finite points if there are fewer); overrides an
   * earlier setSpacing. */
  void setTargetSamples(std::size_t n) {
    target_samples_ = n;
    use_spacing_ = false;
  }
  /** \brief The value set by setTargetSamples. \return it */
  std::size_t getTargetSamples() const { return target_samples_; }

  /** Minimum distance between output points as a fraction of the leaf; 0 disables the pass. */
  void setMinSeparationRatio(float ratio) { min_separation_ratio_ = ratio; }
  /** \brief The value set by setMinSeparationRatio. \return it */
  float getMinSeparationRatio() const { return min_separation_ratio_; }

  /** The leaf used by the last successful filter() call (0 if every finite point was kept). */
  float getEffectiveSpacing() const { return effective_spacing_; }

  /** As pcl::Filter::filter, but also empties the output when there is no input (the base leaves
   * it untouched after initCompute's PCL_ERROR). */
  void filter(PointCloud& output) {
    if (!input_)
      output.clear();
    pcl::FilterIndices<PointT>::filter(output);
  }
  /** As pcl::FilterIndices::filter, emptying the indices when there is no input. */
  void filter(pcl::Indices& indices) {
    if (!input_)
      indices.clear();
    pcl::FilterIndices<PointT>::filter(indices);
  }

  /** Median distance from each finite point to its nearest other point; NaN if fewer than two. */
  static float estimateSpacing(const PointCloud& cloud);

protected:
  /** The kept input indices, in output order (the negative: the finite dropped ones). */
  void applyFilter(pcl::Indices& indices) override;
  /** Copies of the selected points (is_dense, height 1), or the input with the removed points'
   * xyz set to the user filter value when keep_organized. */
  void applyFilter(PointCloud& output) override;

private:
  /** The thinned selection of `finite` (indices into input_): positive, in output order. */
  bool thinIndices(const pcl::Indices& finite, pcl::Indices& kept);

  float spacing_ = 0.f;
  std::size_t target_samples_ = 10000;
  bool use_spacing_ = false;
  float min_separation_ratio_ = 0.5f;
  float effective_spacing_ = 0.f;
};

} // namespace ibs
} // namespace pcl

#ifdef PCL_NO_PRECOMPILE
#include <pcl/ibs/filters/impl/cloud_thinning.hpp>
#endif
