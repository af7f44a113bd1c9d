#pragma once
#include <pcl/common/io.h>
#include <pcl/conversions.h>
#include <pcl/ibs/interaction_bisector_surface.h>

#include <cmath>

namespace pcl {
namespace ibs {
namespace detail {
/** Finite points of a labelled cloud (optionally only the given indices) as PointXYZL, with
 * their positions in the source. */
template <typename PointT>
void finiteLabelled(const pcl::PointCloud<PointT>& cloud, const pcl::Indices* indices,
                    pcl::PointCloud<pcl::PointXYZL>& out, pcl::Indices& source) {
  out.clear();
  source.clear();
  const std::size_t n = indices ? indices->size() : cloud.size();
  out.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = indices ? (*indices)[k] : static_cast<pcl::index_t>(k);
    const PointT& p = cloud[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      continue;
    pcl::PointXYZL q;
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    q.label = p.label;
    out.push_back(q);
    source.push_back(i);
  }
}
} // namespace detail

template <typename PointInT>
bool InteractionBisectorSurface<PointInT>::computeSurface() {
  ibs_ = IBSMesh();
  report_ = RefinementReport();
  stats_ = BisectorStats();
  samples_.reset(new PointCloudIn);
  pcl::PointCloud<pcl::PointXYZL> samples, reference;
  pcl::Indices sample_source, reference_source;
  detail::finiteLabelled(*input_, indices_.get(), samples, sample_source);
  if (reference_)
    detail::finiteLabelled(*reference_, nullptr, reference, reference_source);
  std::vector<std::size_t> added;
  std::string error;
  if (!computeIBS(samples, reference.empty() ? nullptr : &reference, params_, ibs_, report_, added,
                  &stats_, &error)) {
    PCL_ERROR("[pcl::ibs::%s::reconstruct] %s\n", getClassName().c_str(), error.c_str());
    ibs_ = IBSMesh();
    return false;
  }
  samples_->reserve(sample_source.size() + added.size());
  for (const auto i : sample_source)
    samples_->push_back((*input_)[i]);
  for (const auto r : added)
    samples_->push_back((*reference_)[reference_source[r]]);
  return true;
}

template <typename PointInT>
void InteractionBisectorSurface<PointInT>::performReconstruction(pcl::PolygonMesh& output) {
  if (!computeSurface()) {
    output.cloud = pcl::PCLPointCloud2();
    output.polygons.clear();
    return;
  }
  const auto header = output.header;
  output = ibs_.toPolygonMesh();
  output.header = header;
  output.cloud.header = header;
}

template <typename PointInT>
void InteractionBisectorSurface<PointInT>::performReconstruction(
    PointCloudIn& points, std::vector<pcl::Vertices>& polygons) {
  points.clear();
  polygons.clear();
  if (!computeSurface())
    return;
  points.resize(ibs_.vertices.size());
  for (std::size_t i = 0; i < ibs_.vertices.size(); ++i) {
    PointInT p;
    p.x = ibs_.vertices[i].x;
    p.y = ibs_.vertices[i].y;
    p.z = ibs_.vertices[i].z;
    points[i] = p;
  }
  polygons = ibs_.polygons;
}

} // namespace ibs
} // namespace pcl
