#pragma once
/**
 * \file cloud_thinning.h
 * Thinning a raw scan (organized or not, with NaNs) to a uniform spacing while keeping original
 * points, so a Kinect cloud can stand in for a sampled mesh in the IBS: the Voronoi diagram wants
 * roughly even samples, and measured points keep the scan's own geometry.
 */
#include <pcl/pcl_macros.h>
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
 */
class CloudThinning {
public:
  using Ptr = std::shared_ptr<CloudThinning>;
  using ConstPtr = std::shared_ptr<const CloudThinning>;
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;

  CloudThinning() = default;

  void setInputCloud(const Cloud::ConstPtr& cloud) { input_ = cloud; }
  const Cloud::ConstPtr& getInputCloud() const { return input_; }

  /** Voxel edge length; overrides an earlier setTargetSamples. */
  void setSpacing(float leaf) {
    spacing_ = leaf;
    use_spacing_ = true;
  }
  float getSpacing() const { return spacing_; }

  /** Aim for n points (within about 5%; all finite points if there are fewer); overrides an
   * earlier setSpacing. */
  void setTargetSamples(std::size_t n) {
    target_samples_ = n;
    use_spacing_ = false;
  }
  std::size_t getTargetSamples() const { return target_samples_; }

  /** Minimum distance between output points as a fraction of the leaf; 0 disables the pass. */
  void setMinSeparationRatio(float ratio) { min_separation_ratio_ = ratio; }
  float getMinSeparationRatio() const { return min_separation_ratio_; }

  /** The leaf used by the last successful filter() call (0 if the whole cloud was kept). */
  float getEffectiveSpacing() const { return effective_spacing_; }

  /** Thin the cloud. False (and an empty cloud) if there is no finite point or bad settings. */
  bool filter(Cloud& out);

  /** Median distance from each finite point to its nearest other point; NaN if fewer than two. */
  static float estimateSpacing(const Cloud& cloud);

private:
  /** One thinning pass at the given leaf over the finite points. */
  void thin(const Cloud::ConstPtr& finite, float leaf, Cloud& out) const;

  Cloud::ConstPtr input_;
  float spacing_ = 0.f;
  std::size_t target_samples_ = 10000;
  bool use_spacing_ = false;
  float min_separation_ratio_ = 0.5f;
  float effective_spacing_ = 0.f;
};

} // namespace ibs
} // namespace pcl
