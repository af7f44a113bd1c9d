// The visualization module's parts that need no display, on inputs whose pictures and files
// follow from their coordinates: a planar cut of two boxes (the IBS's trace on the mid plane),
// the IBS polygons a render shows (near ones, in the box, by area), the .vtk and .ply the
// viewer opens (fields, what --min-weight keeps), a line plot's curve where its data is.
#include "ibs_fixtures.h"
#include "scratch_dir.h"

#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/visualization/ibs_render.h>
#include <pcl/ibs/visualization/ibs_view_io.h>
#include <pcl/ibs/visualization/line_plot.h>
#include <pcl/ibs/visualization/offscreen_view.h>
#include <pcl/ibs/visualization/section_picture.h>
#include <pcl/io/vtk_lib_io.h>

#include <opencv2/imgcodecs.hpp>

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkPolyDataReader.h>
#include <vtkSmartPointer.h>

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace {

using V = Eigen::Vector3f;
namespace prim = pcl::ibs::primitives;

// Boxes [0,1]^3 and [2,3]x[0,1]^2: their IBS is the plane x = 1.5 between the facing faces.
pcl::ibs::Scene twoBoxes() {
  pcl::ibs::Scene scene;
  scene.objects = {pcl_ibs_test::meshObject("left", 1, prim::makeBox(V(0, 0, 0), V(1, 1, 1))),
                   pcl_ibs_test::meshObject("right", 2, prim::makeBox(V(2, 0, 0), V(3, 1, 1)))};
  return scene;
}

pcl::ibs::SceneIBS twoBoxesIBS() {
  pcl::ibs::SceneIBSParameters params;
  params.sampling.samples_per_object = 600;
  params.ibs.max_refinement_rounds = 0;
  return pcl::ibs::computeSceneIBS(twoBoxes(), params);
}

TEST(Visualization, ATriangleCrossingThePlaneIsCutWhereItsEdgesCrossIt) {
  std::array<V, 2> seg;
  ASSERT_TRUE(pcl::ibs::cutTriangle(V(0, -1, 0), V(2, 1, 0), V(0, 1, 2), 1, 0.f, seg));
  // Edge (0,-1,0)-(2,1,0) crosses y = 0 at (1,0,0); edge (0,1,2)-(0,-1,0) at (0,0,1).
  const std::set<std::pair<float, float>> ends = {{seg[0].x(), seg[0].z()},
                                                  {seg[1].x(), seg[1].z()}};
  EXPECT_EQ(ends, (std::set<std::pair<float, float>>{{1.f, 0.f}, {0.f, 1.f}}));
  EXPECT_FALSE(pcl::ibs::cutTriangle(V(0, 1, 0), V(1, 2, 0), V(0, 3, 1), 1, 0.f, seg));
}

TEST(Visualization, TheSectionOfTwoBoxesShowsTheIBSOnTheMidPlane) {
  const pcl::ibs::Scene scene = twoBoxes();
  const pcl::ibs::SceneIBS ibs = twoBoxesIBS();
  pcl::ibs::SectionParameters params; // normal y, through the scene's centre
  params.width = 300;                 // 100 pixels a unit: x = 1.5 is column 150
  const cv::Mat image = pcl::ibs::drawSection(scene, ibs, params);
  ASSERT_EQ(image.cols, 300);
  ASSERT_EQ(image.rows, 100 + 40); // z in [0, 1] and the caption's band
  std::size_t green = 0;
  for (int row = 20; row <= 80; ++row) // z from 0.2 to 0.8, between the facing faces
    for (int col = 0; col < image.cols; ++col) {
      const cv::Vec3b c = image.at<cv::Vec3b>(row, col);
      if (c[1] > c[0] + 40 && c[1] > c[2] + 40) { // the IBS's green
        EXPECT_NEAR(col, 150, 3) << "row " << row;
        ++green;
      }
    }
  EXPECT_GE(green, 55u); // a trace on (nearly) every row
}

/** Four triangles on x = 1.5: pair 1-2 (area 0.5) and pair 1-3 (area 0.125) 0.5 from their
 * objects; pair 2-3 1.6 away (its weight a vanishing share of theirs); pair 1-2 again, far above
 * the boxes (outside the crop box). */
pcl::ibs::PairedIBS handMadeIBS() {
  pcl::ibs::PairedIBS ibs;
  const auto tri = [&](const V& a, const V& b, const V& c, pcl::ibs::ObjectPair pair, float d) {
    const auto first = static_cast<pcl::index_t>(ibs.vertices.size());
    for (const V& p : {a, b, c})
      ibs.vertices.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    pcl::Vertices v;
    v.vertices = {first, first + 1, first + 2};
    ibs.polygons.push_back(v);
    ibs.pair.push_back(pair);
    ibs.distance.push_back(d);
  };
  tri(V(1.5f, 0, 0), V(1.5f, 1, 0), V(1.5f, 0, 1), {1, 2}, 0.5f);       // area 0.5
  tri(V(1.5f, 0, 0), V(1.5f, 0.5f, 0), V(1.5f, 0, 0.5f), {1, 3}, 0.5f); // area 0.125
  tri(V(1.5f, 0, 0), V(1.5f, 1, 0), V(1.5f, 0, 1), {2, 3}, 1.6f);       // far from both
  tri(V(1.5f, 0, 5), V(1.5f, 1, 5), V(1.5f, 0, 6), {1, 2}, 0.5f);       // outside the box
  return ibs;
}

TEST(Visualization, ARenderShowsTheNearPolygonsInTheBoxLargestPairFirst) {
  const pcl::ibs::PairedIBS ibs = handMadeIBS();
  pcl::ibs::IBSRenderParameters params; // min_weight 0.2, crop 0.05
  const pcl::ibs::ShownIBS shown = pcl::ibs::selectShownIBS(ibs, twoBoxes(), params);
  ASSERT_EQ(shown.pairs.size(), 2u);
  EXPECT_EQ(shown.pairs[0].first, (pcl::ibs::ObjectPair{1, 2}));
  EXPECT_EQ(shown.pairs[0].second, std::vector<std::size_t>{0});
  EXPECT_EQ(shown.pairs[1].first, (pcl::ibs::ObjectPair{1, 3}));
  // The frame holds each shown polygon's ball of radius d about its centre.
  EXPECT_TRUE(shown.bounds.contains(V(1.5f - 0.5f + 1e-3f, 1.f / 3, 1.f / 3)));
  params.crop = -1; // no box: the far-up polygon is shown too
  EXPECT_EQ(pcl::ibs::selectShownIBS(ibs, twoBoxes(), params).pairs[0].second.size(), 2u);
  params.min_weight = 0; // every finite polygon
  std::size_t all = 0;
  for (const auto& [pair, polygons] : pcl::ibs::selectShownIBS(ibs, twoBoxes(), params).pairs)
    all += polygons.size();
  EXPECT_EQ(all, 4u);
}

TEST(Visualization, TheViewerFilesCarryTheirFieldsAndTheVtkKeepsTheNearPart) {
  const pcl::ibs::SceneIBS computed = twoBoxesIBS();
  const pcl::ibs::IBSMesh& ibs = computed.surface->getIBS();
  ASSERT_FALSE(ibs.polygons.empty());
  pcl_ibs_test::ScratchDir dir("viewer_files");
  const std::string ply = (dir.path() / "ibs.ply").string(),
                    all = (dir.path() / "all.vtk").string(),
                    near = (dir.path() / "near.VTK").string();
  pcl::ibs::IBSViewParameters view;
  view.half_diagonal = 0.5 * pcl::ibs::sceneBounds(twoBoxes()).diagonal().norm();
  ASSERT_TRUE(pcl::ibs::saveColouredIBS(ibs, ply, view));
  pcl::PolygonMesh back;
  ASSERT_GT(pcl::io::loadPolygonFile(ply, back), 0);
  EXPECT_EQ(back.polygons.size(), ibs.size()); // the PLY is always the whole surface

  const auto read = [](const std::string& path) {
    auto reader = vtkSmartPointer<vtkPolyDataReader>::New();
    reader->SetFileName(path.c_str());
    reader->Update();
    vtkSmartPointer<vtkPolyData> data = reader->GetOutput();
    return data;
  };
  view.min_weight = 0.0;
  ASSERT_TRUE(pcl::ibs::saveColouredIBS(ibs, all, view));
  const auto whole = read(all);
  EXPECT_EQ(static_cast<std::size_t>(whole->GetNumberOfPolys()), ibs.size());
  for (const char* field : {"pair", "label_a", "label_b", "weight", "distance"})
    ASSERT_NE(whole->GetPointData()->GetArray(field), nullptr) << field;
  double range[2];
  whole->GetPointData()->GetArray("weight")->GetRange(range);
  EXPECT_NEAR(range[1], 1.0, 1e-6); // relative to the IBS's largest
  whole->GetPointData()->GetArray("label_a")->GetRange(range);
  EXPECT_EQ(range[0], 1.0);
  EXPECT_EQ(range[1], 1.0);

  view.min_weight = 0.2; // an upper-case .VTK is a .vtk too
  ASSERT_TRUE(pcl::ibs::saveColouredIBS(ibs, near, view));
  const auto kept = read(near);
  EXPECT_GT(kept->GetNumberOfPolys(), 0);
  EXPECT_LT(kept->GetNumberOfPolys(), whole->GetNumberOfPolys());
  kept->GetPointData()->GetArray("weight")->GetRange(range);
  EXPECT_GE(range[0], 0.2 - 1e-6);
}

TEST(Visualization, PaletteColoursDifferAndExtensionsIgnoreCase) {
  std::set<std::uint32_t> seen;
  for (std::size_t k = 0; k < 12; ++k)
    seen.insert(pcl::ibs::paletteColour(k));
  EXPECT_EQ(seen.size(), 12u);
  EXPECT_TRUE(pcl::ibs::hasExtension("a/B.PLY", ".ply"));
  EXPECT_FALSE(pcl::ibs::hasExtension("ply", ".ply"));
  EXPECT_FALSE(pcl::ibs::hasExtension("a.ply.png", ".ply"));
}

TEST(Visualization, CroppingKeepsThePolygonsInsideTheBox) {
  const pcl::PolygonMesh mesh = prim::makeBox(V(0, 0, 0), V(1, 1, 1));
  EXPECT_EQ(pcl::ibs::cropped(mesh, Eigen::AlignedBox3f(V(-1, -1, -1), V(2, 2, 2))).polygons.size(),
            mesh.polygons.size());
  // The face x = 0 only (its corners lie in a thin slab about it).
  const auto face = pcl::ibs::cropped(mesh, Eigen::AlignedBox3f(V(-0.1f, -1, -1), V(0.1f, 2, 2)));
  EXPECT_EQ(face.polygons.size(), 2u);
  const V view = pcl::ibs::defaultViewDirection(V::UnitZ());
  EXPECT_NEAR(view.norm(), 1.f, 1e-6f);
  EXPECT_GT(view.z(), 0.f); // raised: the camera looks down
}

TEST(Visualization, ALinePlotDrawsItsCurveWhereTheDataIs) {
  pcl_ibs_test::ScratchDir dir("line_plot");
  pcl::ibs::LinePlot plot;
  plot.title = "y = x";
  plot.series.push_back({"identity", {0.0, 1.0}, {0.0, 1.0}, false});
  const std::string png = (dir.path() / "plot.png").string();
  pcl::ibs::writeLinePlot(plot, png, 760, 520);
  const cv::Mat image = cv::imread(png);
  ASSERT_EQ(image.cols, 760);
  ASSERT_EQ(image.rows, 520);
  // The plot area runs from x = 70 to 760 - 220 and from y = 520 - 60 up to 50: (0.5, 0.5) is
  // pixel (305, 255); the first series is red.
  bool red = false;
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const cv::Vec3b c = image.at<cv::Vec3b>(255 + dy, 305 + dx);
      red = red || (c[2] > 180 && c[1] < 90 && c[0] < 90);
    }
  EXPECT_TRUE(red);
  const cv::Vec3b off = image.at<cv::Vec3b>(120, 400); // (0.71, 0.83): off the line, blank
  EXPECT_GT(off[1], 200);
}

} // namespace
