#include <pcl/ibs/visualization/section_picture.h>

#include <pcl/conversions.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace ibs {

namespace {

using V3 = Eigen::Vector3f;

const cv::Scalar kColours[] = {{200, 120, 40}, {40, 120, 220}, {60, 60, 200},
                               {160, 60, 160}, {40, 160, 200}, {120, 120, 120}};

} // namespace

bool cutTriangle(const V3& a, const V3& b, const V3& c, int axis, float at,
                 std::array<V3, 2>& out) {
  const std::array<V3, 3> p = {a, b, c};
  int n = 0;
  for (int i = 0; i < 3 && n < 2; ++i) {
    const V3 &u = p[i], &w = p[(i + 1) % 3];
    const float du = u[axis] - at, dw = w[axis] - at;
    if ((du < 0.f) != (dw < 0.f))
      out[n++] = u + (w - u) * (du / (du - dw));
  }
  return n == 2;
}

cv::Mat drawSection(const pcl::ibs::Scene& scene, const SceneIBS& result,
                    const SectionParameters& params) {
  const int axis = params.axis, u_axis = axis == 0 ? 1 : 0, v_axis = axis == 2 ? 1 : 2;
  const Eigen::AlignedBox3f box = pcl::ibs::sceneBounds(scene);
  const float at = params.at ? *params.at : box.center()[axis];
  std::array<double, 4> win = {box.min()[u_axis], box.min()[v_axis], box.max()[u_axis],
                               box.max()[v_axis]};
  if (params.window)
    win = *params.window;
  const int width = params.width;
  const double scale = width / (win[2] - win[0]);
  const int height = std::max(10, static_cast<int>((win[3] - win[1]) * scale));
  cv::Mat image(height + 40, width, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](const V3& p) {
    return cv::Point2d((p[u_axis] - win[0]) * scale, height - (p[v_axis] - win[1]) * scale);
  };
  std::array<V3, 2> seg;
  const auto& report = result.surface->getRefinementReport();
  const float slab = 0.5f * report.contact_distance;
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const auto& o = scene.objects[k];
    const cv::Scalar colour = kColours[k % 6];
    if (o.mesh) {
      pcl::PointCloud<pcl::PointXYZ> v;
      pcl::fromPCLPointCloud2(o.mesh->cloud, v);
      for (const auto& poly : o.mesh->polygons)
        for (std::size_t i = 1; i + 1 < poly.vertices.size(); ++i)
          if (cutTriangle(v[poly.vertices[0]].getVector3fMap(),
                          v[poly.vertices[i]].getVector3fMap(),
                          v[poly.vertices[i + 1]].getVector3fMap(), axis, at, seg))
            cv::line(image, px(seg[0]), px(seg[1]), colour, 2, cv::LINE_AA);
    } else if (o.cloud) {
      for (const auto& p : *o.cloud)
        if (std::abs(p.getVector3fMap()[axis] - at) <= std::max(slab, 1e-4f))
          cv::circle(image, px(p.getVector3fMap()), 1, colour, cv::FILLED);
    }
  }
  const IBSMesh& ibs = result.surface->getIBS();
  for (const auto& poly : ibs.polygons)
    for (std::size_t i = 1; i + 1 < poly.vertices.size(); ++i)
      if (cutTriangle(ibs.vertices[poly.vertices[0]].getVector3fMap(),
                      ibs.vertices[poly.vertices[i]].getVector3fMap(),
                      ibs.vertices[poly.vertices[i + 1]].getVector3fMap(), axis, at, seg))
        cv::line(image, px(seg[0]), px(seg[1]), cv::Scalar(40, 170, 40), 1, cv::LINE_AA);
  const std::string caption = (params.title ? *params.title + "   " : std::string()) +
                              "penetrations left " + std::to_string(report.penetrations_left) +
                              ", rounds " + std::to_string(report.rounds);
  cv::putText(image, caption, cv::Point(10, height + 28), cv::FONT_HERSHEY_SIMPLEX, 0.7,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  return image;
}

} // namespace ibs
} // namespace pcl
