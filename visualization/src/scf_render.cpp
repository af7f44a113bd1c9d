#include <pcl/ibs/visualization/scf_render.h>

#include <pcl/ibs/visualization/offscreen_view.h>
#include <pcl/ibs/visualization/scene_view.h>
#include <pcl/ibs/visualization/synthesis_render.h>

#include <pcl/ibs/scene.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace ibs {
namespace {

/** The 2nd and 98th percentiles of the finite values of row k: a few extreme points (next to
 * a surface) would otherwise take the whole colour range. */
std::pair<float, float> range(const Eigen::MatrixXf& signatures, Eigen::Index k) {
  std::vector<float> v;
  for (Eigen::Index i = 0; i < signatures.cols(); ++i)
    if (std::isfinite(signatures(k, i)))
      v.push_back(signatures(k, i));
  if (v.empty())
    return {0.f, 1.f};
  std::sort(v.begin(), v.end());
  const float lo = v[v.size() * 2 / 100], hi = v[v.size() * 98 / 100];
  return {lo, hi > lo ? hi : lo + 1e-6f};
}

/** Red (t = 0) through yellow and green to blue (t = 1). */
void colour(float t, std::uint8_t& r, std::uint8_t& g, std::uint8_t& b) {
  cv::Mat1b in(1, 1, static_cast<std::uint8_t>(255.f * (1.f - std::clamp(t, 0.f, 1.f))));
  cv::Mat3b out;
  cv::applyColorMap(in, out, cv::COLORMAP_JET); // JET runs blue -> red, hence 1 - t
  b = out(0, 0)[0];
  g = out(0, 0)[1];
  r = out(0, 0)[2];
}

} // namespace

void renderSCF(const pcl::ibs::Scene& objects, const pcl::ibs::ShapeCoverage::Points& points,
               const Eigen::MatrixXf& signatures, const std::vector<std::string>& dimensions,
               const Eigen::Vector3f& up_axis, int size, const std::string& png) {
  requireDisplay();
  Eigen::AlignedBox3f box = pcl::ibs::sceneBounds(objects);
  for (const auto& p : points)
    box.extend(p);
  // The section plane: vertical, its normal the horizontal axis least aligned with up.
  const Eigen::Vector3f up = up_axis.normalized();
  Eigen::Index axis = 0;
  (Eigen::Vector3f::Ones() - up.cwiseAbs()).maxCoeff(&axis);
  const Eigen::Vector3f view =
      (Eigen::Vector3f::Unit(axis) - up * up[axis]).normalized(); // toward the camera
  const float half_slab = 0.04f * box.sizes().norm();
  const float centre = view.dot(box.center());
  const Lighting lighting{(view + up).normalized(), view};
  std::vector<cv::Mat> panels;
  for (std::size_t k = 0; k < dimensions.size(); ++k) {
    auto viewer = offscreenViewer(size, size);
    setLighting(*viewer, lighting);
    const double pixel = frameBox(*viewer, box, up, view);
    for (std::size_t i = 0; i < objects.objects.size(); ++i)
      addObject(*viewer, objects.objects[i], objectColour(i), lighting, pixel,
                "object" + std::to_string(i));
    const auto [lo, hi] = range(signatures, static_cast<Eigen::Index>(k));
    auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
    for (std::size_t i = 0; i < points.size(); ++i) {
      const float v = signatures(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(i));
      if (!std::isfinite(v) || std::abs(view.dot(points[i]) - centre) > half_slab)
        continue;
      pcl::PointXYZRGB p;
      p.getVector3fMap() = points[i];
      colour((v - lo) / (hi - lo), p.r, p.g, p.b);
      cloud->push_back(p);
    }
    viewer->addPointCloud<pcl::PointXYZRGB>(cloud, "scf");
    viewer->setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_POINT_SIZE, 5,
                                             "scf");
    cv::Mat image = grabImage(*viewer);
    cv::putText(image, dimensions[k], {10, 28}, cv::FONT_HERSHEY_SIMPLEX, 0.8, {0, 0, 0}, 2,
                cv::LINE_AA);
    panels.push_back(image);
  }
  writeSheet(panels, png);
}

} // namespace ibs
} // namespace pcl
