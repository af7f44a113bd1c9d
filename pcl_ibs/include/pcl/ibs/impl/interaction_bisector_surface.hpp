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
  sample_input_.clear();
  pcl::PointCloud<pcl::PointXYZL> samples, reference;
  pcl::Indices sample_source, reference_source;
  detail::finiteLabelled(*input_, indices_.get(), samples, sample_source);
  if (reference_)
    detail::finiteLabelled(*reference_, nullptr, reference, reference_source);
  IBSResult result = computeIBS(samples, reference.empty() ? nullptr : &reference,
                                surfaces_.empty() ? nullptr : &surfaces_, params_);
  error_ = result.error;
  if (!result.ok()) {
    PCL_ERROR("[pcl::ibs::%s::reconstruct] %s\n", getClassName().c_str(), error_.c_str());
    return false;
  }
  ibs_ = std::move(result.mesh);
  report_ = std::move(result.refinement);
  stats_ = result.bisector;
  // Each final sample keeps every field of the point it came from; only xyz (contact pairs
  // move) and, for new points, the label are set from the result.
  samples_->reserve(result.samples.size());
  sample_input_.reserve(result.samples.size());
  for (std::size_t i = 0; i < result.samples.size(); ++i) {
    const std::int64_t o = result.sample_origin[i];
    PointInT p;
    if (o >= 0)
      p = (*input_)[sample_source[static_cast<std::size_t>(o)]];
    else if (o <= -2)
      p = (*reference_)[reference_source[static_cast<std::size_t>(-o - 2)]];
    p.x = result.samples[i].x;
    p.y = result.samples[i].y;
    p.z = result.samples[i].z;
    p.label = result.samples[i].label;
    samples_->push_back(p);
    sample_input_.push_back(o >= 0 ? sample_source[static_cast<std::size_t>(o)] : -1);
  }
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
