// Synthesis from a labelled Kinect scan (scan_example.h): mOSD test16's box on a box, the seen
// surfaces as meshes, the table as the floor; new boxes of other proportions synthesized into it
// must rest on each other (checked on their placed vertices, not by the synthesis's own
// measures), and the bottom box on the table. The scan's evidence: seen surfaces, free space.
#include "support/test_paths.h"

#include <pcl/common/common.h>
#include <pcl/conversions.h>
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/synthesis/object_fitting.h>
#include <pcl/ibs/synthesis/scan_example.h>
#include <pcl/ibs/synthesis/scene_synthesis.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace {

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

const std::string& scanPath() {
  static const std::string path = pcl_ibs_test::dataDir() + "/scans/mosd_test16.pcd";
  return path;
}

/** mosd_test16 (mOSD "stacked boxes"): three boxes stacked on the table; the file's labels
 * 20-29 are the flat bottom box (object 2, 6 cm tall, on the table), 30-39 the box on it
 * (object 3, from 7 to 27 cm above the table). */
pcl::ibs::ScanExampleParameters boxOnBox() {
  pcl::ibs::ScanExampleParameters params;
  params.load.label_scheme = pcl::ibs::LabelScheme::MOSD;
  params.support_label = 1;
  params.objects = {{"top", 3}, {"bottom", 2}};
  return params;
}

const pcl::ibs::ScanExample& example() {
  static const pcl::ibs::ScanExample scan = pcl::ibs::loadScanExample(scanPath(), boxOnBox());
  return scan;
}

/** A box of the given size standing on z = 0, centred on the z axis. */
pcl::PolygonMesh::Ptr box(float x, float y, float z) {
  return std::make_shared<pcl::PolygonMesh>(pcl::ibs::primitives::makeBox(
      Eigen::Vector3f(-x / 2, -y / 2, 0.f), Eigen::Vector3f(x / 2, y / 2, z)));
}

/** The 8 corners of a placed box: its mesh's vertices mapped into the scene. */
std::vector<Eigen::Vector3f> placedCorners(const pcl::PolygonMesh& mesh,
                                           const Eigen::Matrix4f& placement) {
  Cloud vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  std::vector<Eigen::Vector3f> out;
  for (const auto& v : vertices)
    out.push_back((placement * v.getVector3fMap().homogeneous()).head<3>());
  return out;
}

/** A placed box as its frame: centre, three unit axes, half sizes (a similarity keeps it a box). */
struct PlacedBox {
  Eigen::Vector3f centre;
  Eigen::Matrix3f axes; // columns
  Eigen::Vector3f half;
  bool contains(const Eigen::Vector3f& p, float margin) const {
    const Eigen::Vector3f local = axes.transpose() * (p - centre);
    return (local.cwiseAbs() - half).maxCoeff() < -margin;
  }
};

PlacedBox placedBox(const Eigen::Vector3f& size, const Eigen::Matrix4f& placement) {
  const Eigen::Matrix3f linear = placement.topLeftCorner<3, 3>();
  const float scale = std::cbrt(linear.determinant());
  PlacedBox b;
  b.axes = linear / scale;
  b.half = size * scale / 2;
  b.centre = (placement * Eigen::Vector4f(0, 0, size.z() / 2, 1)).head<3>();
  return b;
}

float lowest(const std::vector<Eigen::Vector3f>& corners, const Eigen::Vector3f& up) {
  float h = std::numeric_limits<float>::infinity();
  for (const auto& c : corners)
    h = std::min(h, up.dot(c));
  return h;
}

float highest(const std::vector<Eigen::Vector3f>& corners, const Eigen::Vector3f& up) {
  float h = -std::numeric_limits<float>::infinity();
  for (const auto& c : corners)
    h = std::max(h, up.dot(c));
  return h;
}

TEST(ScanExample, SeenSurfacesTheTableAndTheFreeSpaceOfTest16) {
  const auto& scan = example();
  ASSERT_EQ(scan.scene.objects.size(), 2u);
  // Up is the table's normal toward the boxes: the boxes' points are above the table's plane.
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GT(scan.seen[i]->polygons.size(), scan.pixels[i])
        << "most pixels of a box are joined into triangles (two a pixel)";
  }
  // The bottom box stands on the table, the top box 6-8 cm above it (on the bottom box).
  EXPECT_NEAR(scan.evidence.lowest[1], scan.evidence.floor_height, 0.01f);
  EXPECT_GT(scan.evidence.lowest[0] - scan.evidence.floor_height, 0.05f);
  EXPECT_LT(scan.evidence.lowest[0] - scan.evidence.floor_height, 0.09f);
  // A Kinect's focal length is about 525 pixels at 640 x 480.
  std::printf("camera: fx %.1f fy %.1f cx %.1f cy %.1f, fit RMS %.3f px\n",
              scan.evidence.free_space->fx(), scan.evidence.free_space->fy(),
              scan.evidence.free_space->cx(), scan.evidence.free_space->cy(),
              scan.evidence.free_space->fitError());
  EXPECT_NEAR(scan.evidence.free_space->fx(), 525.f, 30.f);
  EXPECT_LT(scan.evidence.free_space->fitError(), 0.5f);
  // Free space: the sensor side of a seen point is free, 3 cm behind it is not.
  const Eigen::Vector3f up = scan.scene.up;
  Cloud top;
  pcl::fromPCLPointCloud2(scan.seen[0]->cloud, top);
  std::size_t in_front = 0, behind = 0;
  for (std::size_t i = 0; i < top.size(); i += 50) {
    const Eigen::Vector3f p = top[i].getVector3fMap();
    in_front += scan.evidence.free_space->isSeenFree(p * 0.97f, 0.005f);
    behind += scan.evidence.free_space->isSeenFree(p + 0.03f * p.normalized(), 0.005f);
  }
  EXPECT_GT(in_front, (top.size() / 50) * 9 / 10);
  EXPECT_EQ(behind, 0u);
  // The table's slab faces up at the floor's height.
  Cloud slab;
  pcl::fromPCLPointCloud2(scan.support->cloud, slab);
  float high = -1e9f;
  for (const auto& v : slab)
    high = std::max(high, up.dot(v.getVector3fMap()));
  EXPECT_NEAR(high, scan.evidence.floor_height, 1e-4f);
}

TEST(ScanSynthesis, NewBoxesRestOnEachOtherAndOnTheTable) {
  pcl::ibs::SynthesisParameters params;
  params.threads = 0;
  pcl::ibs::SceneSynthesis synthesis;
  synthesis.setParameters(params);
  synthesis.setExample(example());
  const auto& prepared = synthesis.getExample();
  for (const auto& o : prepared.objects)
    std::printf("%s: %zu feature points (%zu unseen), on floor %d\n", o.name.c_str(),
                o.feature_points->size(), o.unseen_feature_points, o.on_floor);
  ASSERT_FALSE(prepared.objects[0].on_floor);
  ASSERT_TRUE(prepared.objects[1].on_floor);
  // New boxes of other proportions than the example's (the hull of its bottom box is about
  // 26 x 19 x 6 cm, of its top box 3.5 x 5 x 21 cm): a wider and a flatter bottom, two tops.
  const Eigen::Vector3f bottom_sizes[] = {{0.30f, 0.20f, 0.08f}, {0.40f, 0.30f, 0.05f}};
  const Eigen::Vector3f top_sizes[] = {{0.10f, 0.08f, 0.16f}, {0.14f, 0.06f, 0.22f}};
  std::vector<Eigen::Vector3f> sizes;
  const Eigen::Vector3f z = Eigen::Vector3f::UnitZ();
  for (const auto& s : top_sizes) {
    synthesis.addCandidate(
        "top", std::make_shared<pcl::ibs::CandidateObject>("top_" + std::to_string(sizes.size()),
                                                           box(s.x(), s.y(), s.z()), z));
    sizes.push_back(s);
  }
  for (const auto& s : bottom_sizes) {
    synthesis.addCandidate(
        "bottom", std::make_shared<pcl::ibs::CandidateObject>(
                      "bottom_" + std::to_string(sizes.size()), box(s.x(), s.y(), s.z()), z));
    sizes.push_back(s);
  }
  const pcl::ibs::SynthesisResult result = synthesis.compute();
  for (const auto& r : result.rejected)
    std::printf("rejected %s: %s\n", r.objects.front().c_str(), r.reason.c_str());
  ASSERT_FALSE(result.scenes.empty());
  const Eigen::Vector3f up = example().scene.up;
  const float floor = example().evidence.floor_height;
  for (const auto& scene : result.scenes) {
    const auto& top = result.fits[scene.fits[0]];
    const auto& bottom = result.fits[scene.fits[1]];
    const Eigen::Vector3f top_size = sizes[std::stoi(top.candidate.substr(4))];
    const Eigen::Vector3f bottom_size = sizes[std::stoi(bottom.candidate.substr(7))];
    const auto top_corners =
        placedCorners(*box(top_size.x(), top_size.y(), top_size.z()), scene.placements[0]);
    const auto bottom_corners =
        placedCorners(*box(bottom_size.x(), bottom_size.y(), bottom_size.z()), scene.placements[1]);
    const PlacedBox top_box = placedBox(top_size, scene.placements[0]);
    const PlacedBox bottom_box = placedBox(bottom_size, scene.placements[1]);
    const float gap = lowest(top_corners, up) - highest(bottom_corners, up);
    const float on_table = lowest(bottom_corners, up) - floor;
    // Footprint: the top box's centre, dropped onto the bottom box's top, inside it.
    const Eigen::Vector3f dropped =
        top_box.centre - up.dot(top_box.centre - bottom_box.centre) * up;
    const bool over = bottom_box.contains(dropped, 0.f);
    std::size_t inside = 0;
    for (const auto& c : top_corners)
      inside += bottom_box.contains(c, 0.005f);
    for (const auto& c : bottom_corners)
      inside += top_box.contains(c, 0.005f);
    // Tolerance: a few spacings of the surface samples synthesis placed the box by
    // (SynthesisParameters::penetration_samples on the top box, scaled into the scene).
    const float scale = std::cbrt(scene.placements[0].topLeftCorner<3, 3>().determinant());
    const float area =
        2.f * scale * scale *
        (top_size.x() * top_size.y() + top_size.y() * top_size.z() + top_size.z() * top_size.x());
    const float spacing = std::sqrt(area / params.penetration_samples);
    std::printf("rank %zu score %.3f %s on %s: gap %.4f, bottom above table %.4f, over %d, "
                "inside %zu, tilt %.1f, scale %.2f %.2f (spacing %.4f)\n",
                scene.rank, scene.score, top.candidate.c_str(), bottom.candidate.c_str(), gap,
                on_table, over, inside, scene.tilt_degrees, top.scale, bottom.scale, spacing);
    EXPECT_LE(std::abs(gap), 3 * spacing) << "the top box's lowest face on the bottom's top";
    EXPECT_LE(std::abs(on_table), 3 * spacing) << "the bottom box on the table's plane";
    EXPECT_TRUE(over) << "the top box's centre over the bottom box's top";
    EXPECT_EQ(inside, 0u) << "no corner of one box inside the other";
    EXPECT_LE(scene.tilt_degrees, params.upright_degrees);
  }
}

TEST(ScanSynthesis, BoxesOfOtherScansAsNewObjects) {
  // New objects that are themselves scans: mosd_learn17's two stacked boxes (label 2 on the
  // table, 3 on it), each its convex hull in its own scan's frame, up its table's normal.
  const std::string learn17 = pcl_ibs_test::dataDir() + "/scans/mosd_learn17.pcd";
  pcl::ibs::SynthesisParameters params;
  pcl::ibs::SceneSynthesis synthesis;
  synthesis.setParameters(params);
  synthesis.setExample(example());
  std::vector<pcl::ibs::ScanObject> objects;
  std::vector<pcl::ibs::CandidateObject::Ptr> candidates;
  for (const std::uint32_t label : {3u, 2u}) {
    objects.push_back(pcl::ibs::loadScanObject(learn17, label, boxOnBox()));
    candidates.push_back(std::make_shared<pcl::ibs::CandidateObject>(
        "learn17_" + std::to_string(label), objects.back().mesh, objects.back().up));
    candidates.back()->setSeenFreeSpace(objects.back().free_space,
                                        objects.back().free_space_tolerance);
  }
  synthesis.addCandidate("top", candidates[0]);
  synthesis.addCandidate("bottom", candidates[1]);
  const pcl::ibs::SynthesisResult result = synthesis.compute();
  for (const auto& r : result.rejected)
    std::printf("rejected %s: %s\n", r.objects.front().c_str(), r.reason.c_str());
  ASSERT_EQ(result.scenes.size(), 1u);
  // Open space only where learn17's sensor saw free space: some samples were dropped, and
  // every kept one is in front of what the sensor saw.
  const float margin = pcl::ibs::openSpaceMarginFor(synthesis.getExample());
  for (std::size_t i = 0; i < 2; ++i) {
    auto& candidate = *candidates[i];
    EXPECT_GT(candidate.unseenOpenSpaceSamples(), 0u);
    ASSERT_TRUE(candidate.hasOpenSpace(margin)); // the synthesis's own samples, not new ones
    const auto& open = candidate.openSpace(margin, params);
    for (const auto& p : *open.points)
      ASSERT_TRUE(
          objects[i].free_space->isSeenFree(p.getVector3fMap(), objects[i].free_space_tolerance));
    std::printf("%s: %zu open-space samples kept, %zu unseen dropped\n", candidate.id().c_str(),
                open.points->size(), candidate.unseenOpenSpaceSamples());
  }
  // The result, judged on its placed hulls: the top's lowest point on the bottom's surface
  // under it (within 3 of the top's surface sample spacings), the bottom's on the table, no
  // vertex of one inside the other (the oracle's inside test is not used: the boxes' hulls are
  // convex, so a point is inside when it is behind every face).
  const auto& scene = result.scenes.front();
  const Eigen::Vector3f up = example().scene.up;
  Cloud top, bottom;
  pcl::fromPCLPointCloud2(objects[0].mesh->cloud, top);
  pcl::fromPCLPointCloud2(objects[1].mesh->cloud, bottom);
  auto placed = [](const Cloud& c, const Eigen::Matrix4f& m) {
    std::vector<Eigen::Vector3f> out;
    for (const auto& v : c)
      out.push_back((m * v.getVector3fMap().homogeneous()).head<3>());
    return out;
  };
  const auto top_v = placed(top, scene.placements[0]),
             bottom_v = placed(bottom, scene.placements[1]);
  const float scale = std::cbrt(scene.placements[0].topLeftCorner<3, 3>().determinant());
  const float spacing =
      scale * std::sqrt(static_cast<float>(pcl::ibs::primitives::surfaceArea(*objects[0].mesh)) /
                        params.penetration_samples);
  EXPECT_LE(std::abs(lowest(bottom_v, up) - example().evidence.floor_height), 3 * spacing);
  // The bottom's highest vertex under the top's lowest vertices' plan-view extent.
  const float top_low = lowest(top_v, up);
  EXPECT_LE(top_low - highest(bottom_v, up), 3 * spacing) << "the top is not above the bottom";
  EXPECT_GE(top_low - highest(bottom_v, up), -0.5f * (highest(top_v, up) - top_low))
      << "the top sinks into the bottom";
  auto insideHull = [](const pcl::PolygonMesh& mesh, const std::vector<Eigen::Vector3f>& v,
                       const Eigen::Vector3f& q) {
    for (const auto& polygon : mesh.polygons) {
      const Eigen::Vector3f a = v[polygon.vertices[0]], b = v[polygon.vertices[1]],
                            c = v[polygon.vertices[2]];
      if ((b - a).cross(c - a).normalized().dot(q - a) > -0.003f)
        return false; // outside (or within 3 mm of) this face
    }
    return true;
  };
  std::size_t inside = 0;
  for (const auto& q : top_v)
    inside += insideHull(*objects[1].mesh, bottom_v, q);
  for (const auto& q : bottom_v)
    inside += insideHull(*objects[0].mesh, top_v, q);
  EXPECT_EQ(inside, 0u);
  EXPECT_LE(scene.tilt_degrees, params.upright_degrees);
}

TEST(ScanExample, BadInputIsOneClearError) {
  auto params = boxOnBox();
  params.objects = {{"top", 3}, {"missing", 9}};
  EXPECT_THROW(pcl::ibs::loadScanExample(scanPath(), params), pcl::ibs::SceneError);
  params.objects = {{"top", 3}, {"table", 1}}; // the support is the floor, not an object
  EXPECT_THROW(pcl::ibs::loadScanExample(scanPath(), params), pcl::ibs::SceneError);
  params.objects = {{"top", 3}};
  EXPECT_THROW(pcl::ibs::loadScanExample(scanPath(), params), pcl::ibs::SceneError);
  // A scene file is no scan: its grid is missing.
  params = boxOnBox();
  EXPECT_THROW(pcl::ibs::loadScanExample(
                   pcl_ibs_test::sourceDir() + "/data/scenes/chair_under_desk.json", params),
               pcl::ibs::SceneError);
}

} // namespace
