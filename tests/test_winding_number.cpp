// The generalized winding number (filters/winding_number.h) against answers known in closed form:
// a closed box (1 inside, 0 outside, -1 turned inside out), the box without its top (the solid
// angle of the missing square gives w along the axis exactly), a lone sheet (no inside), a box
// with triangles wound the wrong way; and a real open mesh, the desk, whose top and knee space
// are known from its coordinates. MeshInsideTest's winding rule for open meshes is checked on it.
#include <pcl/ibs/filters/mesh_closure.h>
#include <pcl/ibs/filters/mesh_inside_test.h>
#include <pcl/ibs/filters/winding_number.h>
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/scene_io.h>

#include <pcl/conversions.h>

#include <gtest/gtest.h>

#include "test_paths.h"

#include <cmath>
#include <random>

namespace {

using pcl::ibs::WindingNumber;
using V = Eigen::Vector3f;
namespace prim = pcl::ibs::primitives;

/** The unit box without its two triangles at z = 1 (an open box, five walls). */
pcl::PolygonMesh openBox() {
  pcl::PolygonMesh box = prim::makeBox(V::Zero(), V::Ones());
  pcl::PointCloud<pcl::PointXYZ> v;
  pcl::fromPCLPointCloud2(box.cloud, v);
  std::vector<pcl::Vertices> kept;
  for (const auto& p : box.polygons) {
    bool top = true;
    for (const auto i : p.vertices)
      top = top && v[i].z == 1.f;
    if (!top)
      kept.push_back(p);
  }
  box.polygons = kept;
  return box;
}

TEST(WindingNumber, ClosedBoxIsOneInsideZeroOutsideMinusOneInsideOut) {
  const pcl::PolygonMesh box = prim::makeBox(V::Zero(), V::Ones());
  WindingNumber w;
  ASSERT_TRUE(w.setMesh(box));
  EXPECT_EQ(w.getFlippedTriangles(), 0u) << "a consistently wound box is left as it is";
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.02f, 0.98f), far(-1.f, 2.f);
  for (int i = 0; i < 200; ++i) {
    const V inside(u(rng), u(rng), u(rng));
    EXPECT_NEAR(w.compute(inside), 1.0, 1e-9);
    V outside(far(rng), far(rng), far(rng));
    if ((outside.array() > 0.f).all() && (outside.array() < 1.f).all())
      outside.x() += 1.5f;
    EXPECT_NEAR(w.compute(outside), 0.0, 1e-9) << outside.transpose();
    EXPECT_FALSE(w.isInside(outside));
  }
  WindingNumber flipped;
  ASSERT_TRUE(flipped.setMesh(prim::flip(box)));
  EXPECT_NEAR(flipped.compute(V::Constant(0.5f)), -1.0, 1e-9);
  EXPECT_TRUE(flipped.isInside(V::Constant(0.5f))) << "inside out, it still has an inside";
}

TEST(WindingNumber, OpenBoxFollowsTheSolidAngleOfItsMissingTop) {
  // Below the centre of the missing unit square, at distance d, the square subtends
  // 4 asin(1 / (1 + 4 d^2)); the five walls subtend the rest of the sphere.
  WindingNumber w;
  ASSERT_TRUE(w.setMesh(openBox()));
  for (const float d : {0.01f, 0.1f, 0.25f, 0.5f, 0.9f, 0.99f}) {
    const double expected = 1.0 - std::asin(1.0 / (1.0 + 4.0 * d * d)) / M_PI;
    EXPECT_NEAR(w.compute(V(0.5f, 0.5f, 1.f - d)), expected, 1e-6) << "depth " << d;
    EXPECT_TRUE(w.isInside(V(0.5f, 0.5f, 1.f - d))) << "w > 1/2 all along the axis";
  }
  EXPECT_NEAR(w.compute(V::Constant(0.5f)), 5.0 / 6.0, 1e-9) << "five of six faces";
  // Above the opening the walls are seen from outside: under a hemisphere (summed, not
  // decided by the bounding box as isInside would).
  EXPECT_LT(std::abs(w.compute(V(0.5f, 0.5f, 1.01f))), 0.5);
  // Rays cannot decide it: MeshInsideTest finds no inside unless told to use the winding rule.
  pcl::ibs::MeshInsideTest rays;
  ASSERT_TRUE(rays.setMesh(openBox()));
  EXPECT_FALSE(rays.hasInside());
  EXPECT_FALSE(rays.isInside(V::Constant(0.5f)));
  rays.setOpenMeshesByWindingNumber(true);
  EXPECT_TRUE(rays.byWindingNumber());
  EXPECT_TRUE(rays.isInside(V::Constant(0.5f)));
}

TEST(WindingNumber, LoneSheetHasNoInside) {
  // The box's bottom face alone: from either side it subtends less than a hemisphere.
  pcl::PolygonMesh sheet = openBox();
  pcl::PointCloud<pcl::PointXYZ> v;
  pcl::fromPCLPointCloud2(sheet.cloud, v);
  std::vector<pcl::Vertices> bottom;
  for (const auto& p : sheet.polygons)
    if (v[p.vertices[0]].z == 0.f && v[p.vertices[1]].z == 0.f && v[p.vertices[2]].z == 0.f)
      bottom.push_back(p);
  ASSERT_EQ(bottom.size(), 2u);
  sheet.polygons = bottom;
  WindingNumber w;
  ASSERT_TRUE(w.setMesh(sheet));
  for (float x = 0.05f; x < 1.f; x += 0.1f)
    for (float z : {-0.01f, -1e-4f, 1e-4f, 0.01f}) {
      EXPECT_LT(std::abs(w.compute(V(x, 0.5f, z))), 0.5) << x << " " << z;
      EXPECT_FALSE(w.isInside(V(x, 0.5f, z)));
    }
}

TEST(WindingNumber, WrongWoundTrianglesAreTurnedToAgreeWithTheirPatch) {
  pcl::PolygonMesh box = prim::makeBox(V::Zero(), V::Ones());
  for (const int i : {0, 5, 7}) // three of twelve triangles wound backwards
    std::swap(box.polygons[i].vertices[1], box.polygons[i].vertices[2]);
  ASSERT_GT(pcl::ibs::analyseClosure(box).misoriented_edges, 0u);
  WindingNumber w;
  ASSERT_TRUE(w.setMesh(box));
  EXPECT_EQ(w.getFlippedTriangles(), 3u) << "the minority is turned, not the majority";
  EXPECT_NEAR(w.compute(V::Constant(0.5f)), 1.0, 1e-9);
  EXPECT_NEAR(w.compute(V(0.5f, 0.5f, 1.5f)), 0.0, 1e-9);
}

TEST(WindingNumber, EmptyMeshIsRefused) {
  WindingNumber w;
  EXPECT_FALSE(w.setMesh(pcl::PolygonMesh()));
  EXPECT_FALSE(w.getLastError().empty());
  EXPECT_EQ(w.compute(V::Zero()), 0.0);
  EXPECT_FALSE(w.isInside(V::Zero()));
}

TEST(WindingNumber, OpenDeskHasItsTopAndNotItsKneeSpace) {
  // desk.obj has 48 boundary edges (panels without their undersides): rays find no inside. Its
  // top is the slab -0.01 <= y <= 0.01 over x in [-0.7, 0.7]; the knee space, right of the
  // drawers, is empty (both read from the file's coordinates and its render).
  const auto desk = pcl::ibs::loadMesh(pcl_ibs_test::dataDir() + "/meshes/furniture/desk.obj");
  ASSERT_TRUE(desk);
  const auto closure = pcl::ibs::analyseClosure(*desk);
  ASSERT_GT(closure.boundary_edges, 0u);
  pcl::ibs::MeshInsideTest inside;
  ASSERT_TRUE(inside.setMesh(*desk));
  inside.setOpenMeshesByWindingNumber(true);
  ASSERT_TRUE(inside.byWindingNumber());
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> x(-0.65f, 0.65f), y(-0.006f, 0.006f), z(-0.28f, 0.3f);
  std::uniform_real_distribution<float> kx(0.05f, 0.45f), ky(-0.6f, -0.1f), kz(-0.2f, 0.2f);
  int top = 0, knee = 0;
  for (int i = 0; i < 300; ++i) {
    top += inside.isInside(V(x(rng), y(rng), z(rng)));
    knee += inside.isInside(V(kx(rng), ky(rng), kz(rng)));
  }
  EXPECT_EQ(top, 300) << "points in the desk's top";
  EXPECT_EQ(knee, 0) << "points in the knee space";
  for (const float below : {0.005f, 0.01f, 0.05f}) // under the top, over the knee space
    EXPECT_FALSE(inside.isInside(V(0.25f, -0.01f - below, 0.f))) << below << " under the top";
}

} // namespace
