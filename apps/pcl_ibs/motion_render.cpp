// pcl_ibs motion render: one frame of a clip as fig. 5.8 shows it, the body (its capsule
// samples), the objects and the IBS between them coloured by the body region each polygon's body
// sample belongs to. The IBS is pcl::ibs::MotionIBS::compute; this file draws it.
#include "motion_commands.h"
#include "offscreen_view.h"
#include "scene_view.h"

#include <pcl/common/transforms.h>
#include <pcl/conversions.h>
#include <pcl/ibs/motion/motion_ibs.h>

#include <opencv2/imgcodecs.hpp>

#include <filesystem>
#include <map>

namespace pcl_ibs_cli {

const char* kMotionRenderUsage =
    "usage: pcl_ibs motion render CLIP.json --frame F --output F.png [options]\n\n"
    "Frame F of an interaction clip as fig. 5.8 shows it: the character's body (its capsule\n"
    "samples), the objects, and the IBS between body and objects, each polygon in the colour\n"
    "of the body region its body sample belongs to at --level (legend: region and its share\n"
    "of V^level). Needs a display: run under xvfb-run.\n\n"
    "options:\n"
    "  --frame F                 the frame (required)\n"
    "  --output F.png            the picture (required)\n"
    "  --level L                 region level 1..5 (2, 6, 14, 28, 38 regions; default 2)\n"
    "  --body-samples N          body samples (default 3000)\n"
    "  --object-samples N        samples per object (default 1000)\n"
    "  --refinement-rounds R     IBS refinement rounds (default 0)\n"
    "  --width W, --height H     picture size (default 1000 x 800)\n"
    "  --overwrite               replace an existing output\n";

int motionRender(const Options& opt) {
  if (opt.positional().size() != 1)
    throw UsageError("expected exactly one CLIP.json (see --help)");
  const std::string output = opt.get("output");
  if (output.empty() || !opt.has("frame"))
    throw UsageError("--frame F and --output F.png are required (see --help)");
  checkWritableOutput(output, opt.has("overwrite"));
  const std::size_t frame = opt.getCount("frame", 0, 100000000UL);
  const int level = static_cast<int>(opt.getCount("level", 2, pcl::ibs::kBodyLevels));
  if (level < 1)
    throw UsageError("--level takes 1 .. 5");
  const int width = static_cast<int>(opt.getCount("width", 1000, 8000));
  const int height = static_cast<int>(opt.getCount("height", 800, 8000));
  pcl::ibs::BodyModelParameters body_params;
  body_params.samples = opt.getCount("body-samples", body_params.samples, 10000000UL);
  pcl::ibs::MotionIBSParameters params;
  params.object_samples = opt.getCount("object-samples", params.object_samples, 10000000UL);
  params.ibs.max_refinement_rounds =
      static_cast<unsigned>(opt.getCount("refinement-rounds", 0, 100));
  params.shape_samples = 0;

  const auto clip = std::make_shared<const pcl::ibs::Clip>(pcl::ibs::loadClip(opt.positional()[0]));
  if (frame >= clip->motion.frameCount())
    throw UsageError("--frame " + std::to_string(frame) + ": the clip has " +
                     std::to_string(clip->motion.frameCount()) + " frames");
  const auto body =
      std::make_shared<const pcl::ibs::BodyModel>(clip->motion.skeleton, clip->pose, body_params);
  const pcl::ibs::MotionIBS ibs(clip, body, params);
  const pcl::ibs::FrameIBS f = ibs.compute(frame);
  requireDisplay();

  // The body and the objects as scene objects, placed at the frame.
  pcl::ibs::JointFrames joints;
  pcl::ibs::jointFrames(clip->motion, frame, clip->pose, joints);
  std::vector<pcl::ibs::SceneObject> shown;
  pcl::PointCloud<pcl::PointNormal> posed;
  body->pose(joints, posed);
  pcl::ibs::SceneObject person;
  person.name = "body";
  person.cloud.reset(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::copyPointCloud(posed, *person.cloud);
  shown.push_back(person);
  Eigen::AlignedBox3f bounds;
  for (const auto& p : *person.cloud)
    bounds.extend(p.getVector3fMap());
  for (std::size_t i = 0; i < clip->objects.size(); ++i) {
    const pcl::ibs::ClipObject& o = clip->objects[i];
    const Eigen::Affine3f pose(clip->objectPose(i, frame, joints).matrix());
    pcl::ibs::SceneObject s;
    s.name = o.name;
    if (o.mesh) {
      s.mesh.reset(new pcl::PolygonMesh(*o.mesh));
      pcl::PointCloud<pcl::PointXYZ> v;
      pcl::fromPCLPointCloud2(o.mesh->cloud, v);
      pcl::transformPointCloud(v, v, pose);
      pcl::toPCLPointCloud2(v, s.mesh->cloud);
      for (const auto& p : v)
        bounds.extend(p.getVector3fMap());
    } else {
      s.cloud.reset(new pcl::PointCloud<pcl::PointXYZ>);
      pcl::transformPointCloud(*o.cloud, *s.cloud, pose);
      for (const auto& p : *s.cloud)
        bounds.extend(p.getVector3fMap());
    }
    shown.push_back(s);
  }
  // The body's IBS polygons grouped by region.
  std::map<int, std::vector<std::size_t>> by_region;
  for (std::size_t p = 0; p < f.polygon_regions.size(); ++p)
    if (f.polygon_regions[p][level - 1] >= 0)
      by_region[f.polygon_regions[p][level - 1]].push_back(p);
  const Eigen::Vector3f margin = Eigen::Vector3f::Constant(0.1f);
  const Eigen::AlignedBox3f crop(bounds.min() - margin, bounds.max() + margin);

  const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  const Eigen::Vector3f view = defaultViewDirection(up);
  const Lighting lighting{(view + up).normalized(), view};
  auto viewer = offscreenViewer(width, height);
  enableTranslucency(*viewer);
  setLighting(*viewer, lighting);
  std::vector<LegendEntry> legend;
  for (std::size_t i = 1; i < shown.size(); ++i)
    legend.push_back({shown[i].name, objectColour(i)});
  std::size_t k = 0;
  for (const auto& [region, polygons] : by_region) {
    char text[160];
    std::snprintf(text, sizeof text, "IBS of %s (V %.2f)",
                  body->regionName(level - 1, static_cast<std::size_t>(region)).c_str(),
                  f.V.level[level - 1][region]);
    legend.push_back({text, pairColour(k++)});
  }
  const int legend_width = addLegend(*viewer, legend, height);
  const double pixel = frameBox(*viewer, bounds, up, view, 1.1, legend_width);
  addObject(*viewer, shown[0], Colour{0.75, 0.75, 0.75}, lighting, pixel, "body");
  for (std::size_t i = 1; i < shown.size(); ++i)
    addObject(*viewer, shown[i], objectColour(i), lighting, pixel, "object" + std::to_string(i));
  k = 0;
  for (const auto& [region, polygons] : by_region)
    addTranslucentMesh(*viewer, cropped(f.ibs->toPolygonMesh(polygons), crop), pairColour(k++),
                       0.75, "ibs" + std::to_string(region));
  if (!cv::imwrite(output, grabImage(*viewer)))
    throw std::runtime_error("cannot write '" + output + "'");
  return 0;
}

} // namespace pcl_ibs_cli
