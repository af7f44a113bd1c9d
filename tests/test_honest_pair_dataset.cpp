// The honest pair generator (honest_pair_dataset.h) does what it claims, checked on the geometry
// it writes: hard-negative twins share their bounding boxes and differ in the relation they were
// built to differ in (seen by rays or by pulling the rings apart, not by the generator's rules);
// mirrored twins are the same meshes swapped; every class has pairs, real meshes appear in every
// class but interlocked, and the parameters cross the thesis generator's gaps.
#include <pcl/ibs/generators/honest_pair_dataset.h>
#include <pcl/ibs/ray_caster.h>

#include "honest_pairs.h"
#include "test_paths.h"

#include <pcl/common/common.h>
#include <pcl/conversions.h>

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <set>

namespace {

using pcl::ibs::PairSample;
using Box = Eigen::AlignedBox3f;

Box boxOf(const pcl::PolygonMesh& m) {
  pcl::PointCloud<pcl::PointXYZ> c;
  pcl::fromPCLPointCloud2(m.cloud, c);
  Eigen::Vector4f lo, hi;
  pcl::getMinMax3D(c, lo, hi);
  return Box(lo.head<3>(), hi.head<3>());
}
const pcl::PolygonMesh& meshA(const PairSample& p) {
  return *p.scene.objects[0].mesh;
}
const pcl::PolygonMesh& meshB(const PairSample& p) {
  return *p.scene.objects[1].mesh;
}
bool sameBox(const Box& x, const Box& y, float tol = 1e-6f) {
  return (x.min() - y.min()).cwiseAbs().maxCoeff() <= tol &&
         (x.max() - y.max()).cwiseAbs().maxCoeff() <= tol;
}

/** Distance a ray from `origin` along `dir` travels before it hits the mesh (inf: it escapes). */
float castOn(const pcl::PolygonMesh& mesh, const Eigen::Vector3f& origin,
             const Eigen::Vector3f& dir) {
  pcl::ibs::RayCaster caster;
  EXPECT_TRUE(caster.setMesh(mesh)) << caster.getLastError();
  return caster.cast(origin, dir);
}

/** How many of 36 horizontal rays from `origin` escape the mesh. */
int horizontalEscapes(const pcl::PolygonMesh& mesh, const Eigen::Vector3f& origin) {
  pcl::ibs::RayCaster caster;
  EXPECT_TRUE(caster.setMesh(mesh));
  int escapes = 0;
  for (int k = 0; k < 36; ++k) {
    const float t = 2.f * static_cast<float>(M_PI) * k / 36;
    escapes += std::isinf(caster.cast(origin, Eigen::Vector3f(std::cos(t), std::sin(t), 0)));
  }
  return escapes;
}

/** A torus mesh's core circle, measured from its vertices: centre, plane normal (the least
 * spread direction), core radius and tube radius. */
struct Circle {
  Eigen::Vector3f centre, normal;
  float radius = 0, tube = 0;
};
Circle circleOf(const pcl::PolygonMesh& m) {
  pcl::PointCloud<pcl::PointXYZ> c;
  pcl::fromPCLPointCloud2(m.cloud, c);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : c)
    mean += p.getVector3fMap().cast<double>();
  mean /= static_cast<double>(c.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const auto& p : c) {
    const Eigen::Vector3d d = p.getVector3fMap().cast<double>() - mean;
    cov += d * d.transpose();
  }
  Circle out;
  out.centre = mean.cast<float>();
  out.normal =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(0).cast<float>();
  float lo = std::numeric_limits<float>::max(), hi = 0;
  for (const auto& p : c) {
    const Eigen::Vector3f d = p.getVector3fMap() - out.centre;
    const float in_plane = (d - d.dot(out.normal) * out.normal).norm();
    lo = std::min(lo, in_plane);
    hi = std::max(hi, in_plane);
  }
  out.radius = (lo + hi) / 2;
  out.tube = (hi - lo) / 2;
  return out;
}

/** Whether ring b, moved away from a's centre along the horizontal line through both centres
 * until it is clear of a's box, comes within its tube radius of a vertex of a (a's mesh is fine
 * enough that its vertices stand for its surface). */
bool collidesWhenPulledOut(const pcl::PolygonMesh& a, const pcl::PolygonMesh& b) {
  const Circle ring = circleOf(b);
  const Eigen::Vector3f from = boxOf(a).center();
  Eigen::Vector3f dir = ring.centre - from;
  dir.z() = 0;
  dir.normalize();
  pcl::PointCloud<pcl::PointXYZ> va;
  pcl::fromPCLPointCloud2(a.cloud, va);
  const float travel = boxOf(a).sizes().norm() + 2 * ring.radius;
  for (float t = 0; t <= travel; t += ring.tube / 4) {
    const Eigen::Vector3f c = ring.centre + t * dir;
    for (const auto& p : va) {
      const Eigen::Vector3f d = p.getVector3fMap() - c;
      const float h = d.dot(ring.normal);
      const float r = (d - h * ring.normal).norm() - ring.radius;
      if (std::sqrt(r * r + h * h) < ring.tube)
        return true;
    }
  }
  return false;
}

std::vector<PairSample> generate(std::size_t count, std::size_t hard, unsigned seed) {
  return pcl_ibs_test::honestPairs(count, hard, seed);
}

/** The pairs of each hard group that are a w.r.t. b as built (the first of each twin). */
std::map<std::string, std::vector<const PairSample*>> hardGroups(const std::vector<PairSample>& s) {
  std::map<std::string, std::vector<const PairSample*>> out;
  for (std::size_t i = 0; i < s.size(); i += 2)
    if (!s[i].hard.empty())
      out[s[i].group].push_back(&s[i]);
  return out;
}

TEST(HonestPairDataset, TwinsAreTheSameMeshesSwappedWithMirroredClasses) {
  const auto pairs = generate(60, 4, 3);
  ASSERT_EQ(pairs.size() % 2, 0u);
  for (std::size_t i = 0; i < pairs.size(); i += 2) {
    const PairSample &p = pairs[i], &q = pairs[i + 1];
    EXPECT_EQ(p.group, q.group);
    EXPECT_EQ(q.class_id, pcl::ibs::mirroredClass(p.class_id)) << p.id;
    EXPECT_TRUE(sameBox(boxOf(meshA(p)), boxOf(meshB(q)), 0.f)) << p.id;
    EXPECT_TRUE(sameBox(boxOf(meshB(p)), boxOf(meshA(q)), 0.f)) << p.id;
    EXPECT_EQ(meshA(p).polygons.size(), meshB(q).polygons.size()) << p.id;
  }
  // A group is a twin pair (plain) or a hard group of 4 pairs; no group id is reused.
  std::map<std::string, int> sizes;
  for (const auto& p : pairs)
    ++sizes[p.group];
  for (const auto& [g, n] : sizes)
    EXPECT_TRUE(n == 2 || n == 4) << g << " has " << n << " pairs";
}

TEST(HonestPairDataset, HardNegativeTwinsShareBoxesAndDifferInTheirRelation) {
  const auto pairs = generate(2, 8, 5); // two groups of each kind
  const auto groups = hardGroups(pairs);
  std::set<std::string> kinds;
  for (const auto& [name, g] : groups) {
    ASSERT_EQ(g.size(), 2u) << name;
    const PairSample &x = *g[0], &y = *g[1];
    const std::string kind = x.hard;
    kinds.insert(kind);
    EXPECT_NE(x.class_id, y.class_id) << name;
    const Box ax = boxOf(meshA(x)), ay = boxOf(meshA(y)), bx = boxOf(meshB(x)),
              by = boxOf(meshB(y));
    EXPECT_TRUE(sameBox(bx, by)) << name << " " << kind << ": b's boxes differ";
    EXPECT_TRUE(sameBox(ax, ay)) << name << " " << kind << ": a's boxes differ";

    const Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
    if (kind == "lid" || kind == "cutout") {
      // Straight up from just above a's top: the lid (the table top) stops the ray; the open box
      // (the cut-out) lets it out.
      const Eigen::Vector3f o(ax.center().x(), ax.center().y(), ax.max().z() + 1e-4f);
      EXPECT_TRUE(std::isfinite(castOn(meshB(x), o, up))) << name << ": no lid above a";
      EXPECT_TRUE(std::isinf(castOn(meshB(y), o, up))) << name << ": a covered in the twin";
    } else if (kind == "ring") {
      // From the pole's axis at the ring's mid height: the ring blocks every horizontal
      // direction around the pole through it, and not around the pole beside it.
      const float z = bx.center().z();
      EXPECT_EQ(horizontalEscapes(meshB(x), Eigen::Vector3f(ax.center().x(), ax.center().y(), z)),
                0)
          << name;
      EXPECT_GT(horizontalEscapes(meshB(y), Eigen::Vector3f(ay.center().x(), ay.center().y(), z)),
                0)
          << name;
      // The pole can leave the cut ring: rays from its axis and its two flanks, at three heights
      // across the ring's tube, along the horizontal direction away from the ring's centre,
      // escape the cut ring and hit the closed one.
      Eigen::Vector3f out = ay.center() - by.center();
      out.z() = 0;
      out.normalize();
      const Eigen::Vector3f side = Eigen::Vector3f::UnitZ().cross(out);
      const float rho = ay.sizes().x() / 2 * 0.999f, tube = by.sizes().z();
      for (float h : {0.25f, 0.5f, 0.75f})
        for (float f : {-1.f, 0.f, 1.f}) {
          const Eigen::Vector3f o(ay.center().x(), ay.center().y(), by.min().z() + h * tube);
          EXPECT_TRUE(std::isinf(castOn(meshB(y), o + f * rho * side, out)))
              << name << ": the cut ring holds the pole";
          EXPECT_TRUE(std::isfinite(castOn(meshB(x), o + f * rho * side, out)))
              << name << ": the closed ring lets the pole out";
        }
    } else if (kind == "link") {
      // The standing ring pulled straight out along the line from the flat ring's centre to its
      // own: it must hit the closed ring on the way and pass the cut one.
      EXPECT_TRUE(collidesWhenPulledOut(meshA(x), meshB(x))) << name << ": not linked";
      EXPECT_FALSE(collidesWhenPulledOut(meshA(y), meshB(y))) << name << ": cut ring caught";
    }
  }
  EXPECT_EQ(kinds, (std::set<std::string>{"cutout", "lid", "link", "ring"}));
}

TEST(HonestPairDataset, HardGroupShapesAlsoOccurInPlainPairsUnderSeveralRelations) {
  // A hard group's distinctive shape (cut torus, holed table, open or closed box) seen only in
  // its group would let a classifier learn the shape instead of the relation.
  const auto pairs = generate(300, 8, 9);
  std::set<std::string> hard_shapes;
  std::map<std::string, std::set<int>> plain_relations; // unordered: min(class, mirrored)
  for (const auto& p : pairs)
    for (const std::string& shape : {p.shape_a, p.shape_b}) {
      if (shape.empty())
        continue;
      if (!p.hard.empty())
        hard_shapes.insert(shape);
      else
        plain_relations[shape].insert(std::min(p.class_id, pcl::ibs::mirroredClass(p.class_id)));
    }
  EXPECT_EQ(hard_shapes,
            (std::set<std::string>{"closed_box", "cut_torus", "holed_table", "open_box"}));
  for (const auto& shape : hard_shapes)
    EXPECT_GE(plain_relations[shape].size(), 2u) << shape << " in plain pairs";
  // The plain pairs' shapes are what their tags say: a cut torus keeps the closed torus's box
  // but leaves a horizontal ray from its centre out through the gap; a holed table lets a ray
  // up through its top.
  int checked = 0;
  for (const auto& p : pairs) {
    if (!p.hard.empty() || p.shape_a.empty())
      continue;
    const Box b = boxOf(meshA(p));
    const Eigen::Vector3f c = b.center();
    if (p.shape_a == "cut_torus") {
      EXPECT_GT(horizontalEscapes(meshA(p), c), 0) << p.id;
      ++checked;
    } else if (p.shape_a == "holed_table") {
      const Eigen::Vector3f below(c.x(), c.y(), b.max().z() - b.sizes().z() * 0.2f);
      EXPECT_TRUE(std::isinf(castOn(meshA(p), below, Eigen::Vector3f::UnitZ()))) << p.id;
      ++checked;
    }
  }
  EXPECT_GT(checked, 0);
}

TEST(HonestPairDataset, ClassesHaveRealMeshesAndCrossTheThesisGaps) {
  const auto pairs = generate(500, 0, 7);
  std::map<int, int> count, real;
  bool similar_above_112 = false, higher_below_17 = false, touching = false, sunk = false,
       loose_below_25 = false;
  for (const auto& p : pairs) {
    ++count[p.class_id];
    real[p.class_id] += p.family != "primitive";
    const Box a = boxOf(meshA(p)), b = boxOf(meshB(p));
    const float ratio = a.sizes().z() / b.sizes().z();
    const float gap = (a.min().z() - b.max().z()) / a.sizes().z();
    // The thesis generator draws "similar" in 0.88-1.12 and "higher" in 1.7-3.0.
    similar_above_112 |= p.class_id == 6 && ratio > 1.15f;
    higher_below_17 |= p.class_id == 9 && ratio < 1.6f;
    // ... "on top" at gaps of 0.5-2 % and "loosely above" at 25-80 % (of the larger size; here
    // of a's height, the honest rule's unit, which is smaller).
    touching |= p.class_id == 13 && std::abs(gap) < 1e-6f;
    sunk |= p.class_id == 13 && gap < -1e-3f;
    loose_below_25 |= p.class_id == 11 && gap < 0.2f;
  }
  for (int c = 1; c <= 16; ++c) {
    EXPECT_GE(count[c], 10) << "class " << c;
    if (c != 5) {
      EXPECT_GE(real[c], 1) << "class " << c << " has no real mesh";
    }
  }
  EXPECT_TRUE(similar_above_112);
  EXPECT_TRUE(higher_below_17);
  EXPECT_TRUE(touching);
  EXPECT_TRUE(sunk);
  EXPECT_TRUE(loose_below_25);
}

TEST(HonestPairDataset, EveryPairRecordsTheSourcesOfBothObjects) {
  const auto pairs = generate(80, 8, 4);
  std::size_t both_real = 0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const PairSample& p = pairs[i];
    for (const std::string& s : {p.source_a, p.source_b}) {
      ASSERT_FALSE(s.empty()) << p.id;
      if (s != "primitive") { // a real mesh file of the shared folder, as category/name
        EXPECT_TRUE(
            std::filesystem::is_regular_file(pcl_ibs_test::dataDir() + "/meshes/" + s + ".obj"))
            << p.id << ": " << s;
      }
    }
    both_real += p.source_a != "primitive" && p.source_b != "primitive";
    // The family is the folder of one of its real objects ("primitive" without any); a pair
    // and its mirrored twin share it.
    auto folder = [](const std::string& src) { return src.substr(0, src.find('/')); };
    if (p.source_a == "primitive" && p.source_b == "primitive") {
      EXPECT_EQ(p.family, "primitive") << p.id;
    } else
      EXPECT_TRUE(p.family != "primitive" &&
                  (p.family == folder(p.source_a) || p.family == folder(p.source_b)))
          << p.id;
    if (i % 2 == 1) {
      EXPECT_EQ(p.family, pairs[i - 1].family) << p.id;
    }
    // The mirrored twin (the next pair of an even index) swaps the objects and their sources.
    if (i % 2 == 0) {
      EXPECT_EQ(pairs[i + 1].source_a, p.source_b);
      EXPECT_EQ(pairs[i + 1].source_b, p.source_a);
    }
  }
  EXPECT_GT(both_real, 0u) << "side by side and over-top pairs can hold two real meshes";
  // index.json keeps them.
  const auto dir = std::filesystem::temp_directory_path() / "pcl_ibs_test_sources";
  std::filesystem::remove_all(dir);
  pcl::ibs::writePairDataset(pairs, dir.string(), "honest");
  const auto index = pcl::ibs::readPairIndex(dir.string());
  ASSERT_EQ(index.pairs.size(), pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    EXPECT_EQ(index.pairs[i].source_a, pairs[i].source_a);
    EXPECT_EQ(index.pairs[i].source_b, pairs[i].source_b);
  }
  std::filesystem::remove_all(dir);
}

TEST(HonestPairDataset, SameSeedSameData) {
  const auto x = generate(40, 4, 9), y = generate(40, 4, 9);
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(x[i].class_id, y[i].class_id);
    EXPECT_EQ(meshA(x[i]).cloud.data, meshA(y[i]).cloud.data);
    EXPECT_EQ(meshB(x[i]).cloud.data, meshB(y[i]).cloud.data);
  }
}

} // namespace
