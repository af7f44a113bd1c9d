// pcl_ibs section: a planar cut through a scene and its IBS, drawn to a PNG. Where a 3-D render
// hides whether the IBS dips into an object, the cut shows it: the objects' outlines (meshes cut
// exactly, clouds as the points near the plane) and the IBS's trace in one flat picture.
#include "commands.h"
#include "options.h"
#include "scene_pipeline.h"

#include <pcl/conversions.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <array>
#include <sstream>

namespace pcl_ibs_cli {
namespace {

const char* kUsageFormat =
    "usage: pcl_ibs section SCENE --output CUT.png [options]\n\n"
    "Computes the IBS of SCENE and draws its cut by a plane: objects in colour (mesh outlines,\n"
    "or the cloud points within half a contact distance of the plane), the IBS in green.\n\n"
    "options:\n"
    "  --normal x|y|z            the plane's normal axis (default y)\n"
    "  --at V                    the plane's offset along it (default: the scene's centre)\n"
    "  --window x0,y0,x1,y1      the part of the plane to draw, in its two other axes (default:\n"
    "                            the scene's extent)\n"
    "  --size PX                 image width in pixels (default 1200)\n"
    "  --title TEXT              a caption in the image\n"
    "%s";

using V3 = Eigen::Vector3f;

/** The segment where triangle abc crosses the plane x[axis] = at, if it does. */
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

const cv::Scalar kColours[] = {{200, 120, 40}, {40, 120, 220}, {60, 60, 200},
                               {160, 60, 160}, {40, 160, 200}, {120, 120, 120}};

int section(const Options& opt) {
  auto run = parseSceneOptions(opt);
  const std::string output = opt.get("output");
  if (output.empty())
    throw UsageError("--output CUT.png is required");
  if (output.size() < 4 || output.substr(output.size() - 4) != ".png")
    throw UsageError("--output '" + output + "' must end in .png");
  checkWritableOutput(output, opt.has("overwrite"));
  const std::string normal = opt.get("normal", "y");
  if (normal != "x" && normal != "y" && normal != "z")
    throw UsageError("--normal is x, y or z, not '" + normal + "'");
  // The picture's axes: the other two in order, so with normal y, x runs right and z up.
  const int axis = normal[0] - 'x', u_axis = axis == 0 ? 1 : 0, v_axis = axis == 2 ? 1 : 2;
  const int width = static_cast<int>(opt.getCount("size", 1200, 10000));
  // Every option is checked before the (long) IBS computation.
  std::array<double, 4> window{};
  if (opt.has("window")) {
    std::istringstream in(opt.get("window"));
    char comma = 0;
    if (!(in >> window[0] >> comma >> window[1] >> comma >> window[2] >> comma >> window[3]) ||
        !(window[2] > window[0]) || !(window[3] > window[1]))
      throw UsageError("--window is x0,y0,x1,y1 with x1 > x0 and y1 > y0");
  }
  const bool at_given = opt.has("at");
  const double at_value = at_given ? opt.getNumber("at", 0.0) : 0.0;

  Progress progress(opt);
  computeSceneIBS(*run, progress);
  const Eigen::AlignedBox3f box = pcl::ibs::sceneBounds(run->scene);
  const float at = static_cast<float>(at_given ? at_value : box.center()[axis]);
  std::array<double, 4> win = {box.min()[u_axis], box.min()[v_axis], box.max()[u_axis],
                               box.max()[v_axis]};
  if (opt.has("window"))
    win = window;
  const double scale = width / (win[2] - win[0]);
  const int height = std::max(10, static_cast<int>((win[3] - win[1]) * scale));
  cv::Mat image(height + 40, width, CV_8UC3, cv::Scalar(255, 255, 255));
  auto px = [&](const V3& p) {
    return cv::Point2d((p[u_axis] - win[0]) * scale, height - (p[v_axis] - win[1]) * scale);
  };
  std::array<V3, 2> seg;
  const float slab = 0.5f * run->ibs().getRefinementReport().contact_distance;
  for (std::size_t k = 0; k < run->scene.objects.size(); ++k) {
    const auto& o = run->scene.objects[k];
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
  const pcl::ibs::IBSMesh& ibs = run->ibs().getIBS();
  for (const auto& poly : ibs.polygons)
    for (std::size_t i = 1; i + 1 < poly.vertices.size(); ++i)
      if (cutTriangle(ibs.vertices[poly.vertices[0]].getVector3fMap(),
                      ibs.vertices[poly.vertices[i]].getVector3fMap(),
                      ibs.vertices[poly.vertices[i + 1]].getVector3fMap(), axis, at, seg))
        cv::line(image, px(seg[0]), px(seg[1]), cv::Scalar(40, 170, 40), 1, cv::LINE_AA);
  const auto& r = run->ibs().getRefinementReport();
  const std::string caption = opt.get("title", "") + (opt.has("title") ? "   " : "") +
                              "penetrations left " + std::to_string(r.penetrations_left) +
                              ", rounds " + std::to_string(r.rounds);
  cv::putText(image, caption, cv::Point(10, height + 28), cv::FONT_HERSHEY_SIMPLEX, 0.7,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  if (!cv::imwrite(output, image))
    throw std::runtime_error("cannot write '" + output + "'");
  progress.done("section", output);
  return 0;
}

} // namespace

int runSection(int argc, char** argv) {
  static const std::string usage = sceneUsage(kUsageFormat);
  std::set<std::string> valued = sceneValuedOptions();
  valued.insert({"output", "normal", "at", "window", "size", "title"});
  return runCommand("section", usage.c_str(), argc, argv, valued, sceneFlagOptions(), section);
}

} // namespace pcl_ibs_cli
