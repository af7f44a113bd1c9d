// The IBS of scenes beyond one pair, and of inputs that break naive Voronoi code: Betti numbers
// of pairs and groups in a three-object scene, two linked rings, coincident samples of two
// objects, the label value PCL's segmenters use for "invalid", and a check that no IBS face is
// missing (every short segment whose ends lie in different objects' Voronoi regions crosses the
// IBS) -- not only that the faces present are genuine.
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/interaction_bisector_surface.h>
#include <pcl/ibs/primitives.h>

#include "ibs_fixtures.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

namespace {

using pcl_ibs_test::meshObject;
namespace prim = pcl::ibs::primitives;
using V = Eigen::Vector3f;
using Cloud = pcl::PointCloud<pcl::PointXYZL>;
using pcl::ibs::BettiNumbers;

std::string str(const BettiNumbers& b) {
  return "(" + std::to_string(b.b0) + "," + std::to_string(b.b1) + "," + std::to_string(b.b2) + ")";
}

// A ball A inside a closed hollow box, a ball B outside it. IBS(A, box) closes around A
// (1,0,1); IBS(B, box) is an open sheet (1,0,0); A and B never face each other (the box's
// region lies between them everywhere), so IBS(A, B) is empty; the group IBS({A, B}, {box}) is
// the two together, (2,0,1), and so is the whole IBS.
TEST(SceneTopology, PairsAndGroupsOfThreeObjects) {
  pcl::ibs::Scene s;
  s.objects = {meshObject("box", 1, prim::makeBoxShell(V(-1, -1, -1), V(1, 1, 1), 0.1f)),
               meshObject("inner_ball", 2, prim::makeSphere(V(0, 0, 0), 0.5f, 3)),
               meshObject("outer_ball", 3, prim::makeSphere(V(2.2f, 0, 0), 0.5f, 3))};
  const auto r = pcl_ibs_test::sceneIBS(s, 2500, 5, 8);
  ASSERT_FALSE(r.ibs.empty());
  const auto inner = pcl::ibs::computeBettiNumbers(r.ibs, r.ibs.polygonsOfPair(1, 2));
  const auto outer = pcl::ibs::computeBettiNumbers(r.ibs, r.ibs.polygonsOfPair(1, 3));
  EXPECT_EQ(inner, (BettiNumbers{1, 0, 1})) << str(inner);
  EXPECT_EQ(outer, (BettiNumbers{1, 0, 0})) << str(outer);
  EXPECT_TRUE(r.ibs.polygonsOfPair(2, 3).empty());
  const auto group = pcl::ibs::computeBettiNumbers(r.ibs, r.ibs.polygonsBetween({2, 3}, {1}));
  EXPECT_EQ(group, (BettiNumbers{2, 0, 1})) << str(group);
  EXPECT_EQ(pcl::ibs::computeBettiNumbers(r.ibs), group);
}

// Two linked rings. Their regions are the two solid tori of a Heegaard splitting of space, so
// the surface between them is a torus; the trimming sphere's region cuts one disk out of it.
// A torus minus a disk: one component, two independent loops, no cavity.
TEST(SceneTopology, LinkedRingsGiveAPuncturedTorus) {
  pcl::ibs::Scene s;
  s.objects = {meshObject("ring_a", 1, prim::makeTorus(V(0, 0, 0), V(0, 0, 1), 1.f, 0.15f)),
               meshObject("ring_b", 2, prim::makeTorus(V(1, 0, 0), V(0, 1, 0), 1.f, 0.15f))};
  const auto r = pcl_ibs_test::sceneIBS(s, 3000, 5, 8);
  const auto b = pcl::ibs::computeBettiNumbers(r.ibs, r.ibs.polygonsOfPair(1, 2));
  EXPECT_EQ(b, (BettiNumbers{1, 2, 0})) << str(b);
  // The same rings unlinked (b moved off so it no longer passes through a): one sheet.
  s.objects[1] = meshObject("ring_b", 2, prim::makeTorus(V(2.6f, 0, 0), V(0, 1, 0), 1.f, 0.15f));
  const auto apart = pcl_ibs_test::sceneIBS(s, 3000, 5, 8);
  const auto c = pcl::ibs::computeBettiNumbers(apart.ibs, apart.ibs.polygonsOfPair(1, 2));
  EXPECT_EQ(c, (BettiNumbers{1, 0, 0})) << str(c);
}

/** Two balls of samples, and copies of five of ball 2's samples labelled as ball 1. */
Cloud ballsWithCoincidentCopies(bool copies_first) {
  Cloud balls, copies;
  const double g = M_PI * (3.0 - std::sqrt(5.0));
  for (std::uint32_t label : {1u, 2u})
    for (int i = 0; i < 600; ++i) {
      const double z = 1.0 - 2.0 * (i + 0.5) / 600, rr = std::sqrt(1.0 - z * z);
      const float cx = label == 1 ? -1.2f : 1.2f;
      pcl_ibs_test::addPoint(balls, cx + float(rr * std::cos(g * i)), float(rr * std::sin(g * i)),
                             float(z), label);
      if (label == 2 && i % 97 == 0 && copies.size() < 5)
        pcl_ibs_test::addPoint(copies, balls.back().x, balls.back().y, balls.back().z, 1);
    }
  Cloud out = copies_first ? copies : balls;
  out += copies_first ? balls : copies;
  return out;
}

/** The IBS of labelled samples alone (no surfaces: nothing to refine against). */
pcl::ibs::IBSMesh plainIBS(const Cloud& c) {
  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
  ibs.setInputCloud(std::make_shared<Cloud>(c));
  pcl::PolygonMesh mesh;
  ibs.reconstruct(mesh);
  return ibs.getIBS();
}

// Coincident samples of two objects have no bisector; a rule decides (the cluster goes to the
// object owning most of its neighbours), whatever the input order, and the IBS stays one sheet.
TEST(SceneTopology, CoincidentSamplesOfTwoObjectsAreDecidedByRule) {
  for (bool copies_first : {false, true}) {
    SCOPED_TRACE(copies_first ? "copies first" : "copies last");
    pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
    ibs.setInputCloud(std::make_shared<Cloud>(ballsWithCoincidentCopies(copies_first)));
    pcl::PolygonMesh mesh;
    ibs.reconstruct(mesh);
    const auto& s = ibs.getIBS();
    const auto b = pcl::ibs::computeBettiNumbers(s, s.polygonsOfPair(1, 2));
    EXPECT_EQ(b, (BettiNumbers{1, 0, 0})) << str(b);
    EXPECT_EQ(ibs.getRefinementReport().coincident_removed, 5u);
    EXPECT_EQ(ibs.getRefinementReport().coincident.size(), 5u);
    EXPECT_EQ(ibs.getSamples()->size(), 1200u);
  }
}

// 0xFFFFFFFF is what PCL's segmenters write for "no label"; here it is an object like any other.
TEST(SceneTopology, TheLargestLabelValueIsAnObject) {
  Cloud c = ballsWithCoincidentCopies(false);
  c.resize(1200); // no copies
  for (auto& p : c)
    if (p.label == 2)
      p.label = std::numeric_limits<std::uint32_t>::max();
  const auto s = plainIBS(c);
  ASSERT_FALSE(s.empty());
  const auto polys = s.polygonsOfPair(1, std::numeric_limits<std::uint32_t>::max());
  EXPECT_EQ(polys.size(), s.size());
  EXPECT_EQ(pcl::ibs::computeBettiNumbers(s, polys), (BettiNumbers{1, 0, 0}));
}

// The samples the IBS reports carry their index in the input cloud, also through setIndices
// and NaN points (organized Kinect clouds keep NaNs in place).
TEST(SceneTopology, SamplesMapToTheirIndexInTheInputCloud) {
  Cloud c = ballsWithCoincidentCopies(false);
  c.resize(1200);
  pcl::PointXYZL nan;
  nan.x = nan.y = nan.z = std::numeric_limits<float>::quiet_NaN();
  c.insert(c.begin() + 10, nan);
  auto cloud = std::make_shared<Cloud>(c);
  pcl::IndicesPtr indices(new pcl::Indices);
  for (int i = 0; i < static_cast<int>(c.size()); i += 2) // every other point, NaN at 10 too
    indices->push_back(i);
  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
  ibs.setInputCloud(cloud);
  ibs.setIndices(indices);
  pcl::PolygonMesh mesh;
  ibs.reconstruct(mesh);
  ASSERT_FALSE(ibs.getIBS().empty());
  const auto& map = ibs.getSampleInputIndices();
  ASSERT_EQ(map.size(), ibs.getSamples()->size());
  EXPECT_EQ(map.size(), indices->size() - 1) << "the NaN point is not a sample";
  for (std::size_t i = 0; i < map.size(); ++i) {
    ASSERT_GE(map[i], 0);
    EXPECT_EQ(map[i] % 2, 0) << "only the given indices";
    EXPECT_EQ((*ibs.getSamples())[i].getVector3fMap(), c[map[i]].getVector3fMap());
  }
}

/** Does the segment pq cross one of the IBS's polygons (fan-triangulated)? */
bool crossesIBS(const pcl::ibs::IBSMesh& ibs, const V& p, const V& q) {
  const V d = q - p;
  for (const auto& poly : ibs.polygons) {
    const auto& v = poly.vertices;
    for (std::size_t k = 1; k + 1 < v.size(); ++k) {
      const V a = ibs.vertices[v[0]].getVector3fMap(), b = ibs.vertices[v[k]].getVector3fMap(),
              c = ibs.vertices[v[k + 1]].getVector3fMap();
      const V e1 = b - a, e2 = c - a, h = d.cross(e2);
      const float det = e1.dot(h);
      if (std::abs(det) < 1e-12f)
        continue;
      const V s = p - a;
      const float u = s.dot(h) / det;
      const V qv = s.cross(e1);
      const float w = d.dot(qv) / det, t = e2.dot(qv) / det;
      if (u >= 0.f && w >= 0.f && u + w <= 1.f && t >= 0.f && t <= 1.f)
        return true;
    }
  }
  return false;
}

// Completeness: a point's object is the label of its nearest sample (brute force). A short
// segment whose ends belong to different objects must cross the IBS somewhere -- if a face
// were missing, the two regions would connect through the hole.
TEST(SceneTopology, NoFaceBetweenTwoObjectsIsMissing) {
  Cloud c = ballsWithCoincidentCopies(false);
  c.resize(1200);
  const auto ibs = plainIBS(c);
  ASSERT_FALSE(ibs.empty());
  auto owner = [&](const V& x) {
    float best = std::numeric_limits<float>::infinity();
    std::uint32_t label = 0;
    for (const auto& p : c)
      if (const float d = (p.getVector3fMap() - x).squaredNorm(); d < best)
        best = d, label = p.label;
    return label;
  };
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  int checked = 0;
  for (int trial = 0; trial < 4000 && checked < 150; ++trial) {
    // Near the bisector plane x = 0, inside the trimming sphere.
    const V p(0.3f * u(rng), 1.5f * u(rng), 1.5f * u(rng));
    const V q = p + 0.2f * V(u(rng), u(rng), u(rng));
    if (owner(p) == owner(q))
      continue;
    ++checked;
    EXPECT_TRUE(crossesIBS(ibs, p, q)) << "segment " << p.transpose() << " -> " << q.transpose();
  }
  EXPECT_GE(checked, 100);
}

} // namespace
