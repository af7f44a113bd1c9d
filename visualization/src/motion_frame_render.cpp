#include <pcl/ibs/visualization/motion_frame_render.h>
#include <pcl/ibs/visualization/offscreen_view.h>
#include <pcl/ibs/visualization/scene_view.h>

#include <pcl/common/transforms.h>
#include <pcl/conversions.h>
#include <pcl/ibs/motion/forward_kinematics.h>

#include <cstdio>
#include <map>

namespace pcl {
namespace ibs {

cv::Mat renderMotionFrame(const Clip& clip, const BodyModel& body, const FrameIBS& f,
                          const MotionFrameRenderParameters& params) {
  requireDisplay();
  const int level = params.level;
  // The body and the objects as scene objects, placed at the frame.
  JointFrames joints;
  jointFrames(clip.motion, f.frame, clip.pose, joints);
  std::vector<SceneObject> shown;
  pcl::PointCloud<pcl::PointNormal> posed;
  body.pose(joints, posed);
  SceneObject person;
  person.name = "body";
  person.cloud.reset(new pcl::PointCloud<pcl::PointXYZ>);
  pcl::copyPointCloud(posed, *person.cloud);
  shown.push_back(person);
  Eigen::AlignedBox3f bounds;
  for (const auto& p : *person.cloud)
    bounds.extend(p.getVector3fMap());
  for (std::size_t i = 0; i < clip.objects.size(); ++i) {
    const ClipObject& o = clip.objects[i];
    const Eigen::Affine3f pose(clip.objectPose(i, f.frame, joints).matrix());
    SceneObject s;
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
  auto viewer = offscreenViewer(params.width, params.height);
  enableTranslucency(*viewer);
  setLighting(*viewer, lighting);
  std::vector<LegendEntry> legend;
  for (std::size_t i = 1; i < shown.size(); ++i)
    legend.push_back({shown[i].name, objectColour(i)});
  std::size_t k = 0;
  for (const auto& [region, polygons] : by_region) {
    char text[160];
    std::snprintf(text, sizeof text, "IBS of %s (V %.2f)",
                  body.regionName(level - 1, static_cast<std::size_t>(region)).c_str(),
                  f.V.level[level - 1][region]);
    legend.push_back({text, pairColour(k++)});
  }
  const int legend_width = addLegend(*viewer, legend, params.height);
  const double pixel = frameBox(*viewer, bounds, up, view, 1.1, legend_width);
  addObject(*viewer, shown[0], Colour{0.75, 0.75, 0.75}, lighting, pixel, "body");
  for (std::size_t i = 1; i < shown.size(); ++i)
    addObject(*viewer, shown[i], objectColour(i), lighting, pixel, "object" + std::to_string(i));
  k = 0;
  // A region whose polygons all reach beyond the crop has nothing left to draw; addTranslucentMesh
  // then adds nothing (an empty mesh gave PCLVisualizer no actor: the segfault of issue 19).
  for (const auto& [region, polygons] : by_region)
    addTranslucentMesh(*viewer, cropped(f.ibs->toPolygonMesh(polygons), crop), pairColour(k++),
                       0.75, "ibs" + std::to_string(region));
  return grabImage(*viewer);
}

} // namespace ibs
} // namespace pcl
