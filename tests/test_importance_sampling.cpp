// Importance sampling on the IBS (thesis 3.4.2, eq. 3.1-3.3): exactly N samples, on the IBS
// polygons of the selected pair, with normals toward the reference object, weights that follow
// the area, angle and (1 - d/D)^n terms (checked on hand-built meshes with known triangles),
// seeded reproducibility, and a PCD round trip that keeps every field.
#include <pcl/ibs/filters/ibs_importance_sampling.h>
#include <pcl/ibs/filters/scene_sampler.h>
#include <pcl/ibs/interaction_bisector_surface.h>
#include <pcl/ibs/primitives.h>
#include <pcl/io/pcd_io.h>

#include "ibs_fixtures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {
using Cloud = pcl::PointCloud<pcl::PointXYZL>;
using Samples = pcl::PointCloud<pcl::ibs::IBSSample>;
using pcl::ibs::IBSImportanceSampling;
using V = Eigen::Vector3f;

using pcl_ibs_test::addPoint;

// ---- two parallel planar grids: the IBS between them is the plane z = gap / 2 ------------------

constexpr float kGap = 0.5f;

struct PlanarIBS {
  pcl::ibs::IBSMesh ibs;
  Cloud::ConstPtr samples;
};

/** Object 1: an n x n grid on z = 0; object 2: the same grid on z = kGap. Mirror-symmetric about
 * z = kGap / 2, so every point of that plane is equidistant from both objects and the whole
 * IBS(1, 2) lies on it. */
const PlanarIBS& planarIBS() {
  static const PlanarIBS r = [] {
    auto cloud = std::make_shared<Cloud>();
    const int n = 12;
    const float h = 0.1f;
    for (std::uint32_t label = 1; label <= 2; ++label)
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          addPoint(*cloud, h * i, h * j, label == 1 ? 0.f : kGap, label);
    pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
    ibs.setInputCloud(cloud);
    pcl::PolygonMesh mesh;
    ibs.reconstruct(mesh);
    return PlanarIBS{ibs.getIBS(), ibs.getSamples()};
  }();
  return r;
}

IBSImportanceSampling planarSampler(std::uint32_t reference, std::size_t n, unsigned seed = 1) {
  const auto& p = planarIBS();
  IBSImportanceSampling s;
  s.setInputIBS(p.ibs);
  s.setInputSamples(p.samples);
  s.setReferenceObject(reference);
  s.setOtherObject(reference == 1 ? 2 : 1);
  s.setTargetSamples(n);
  s.setSeed(seed);
  return s;
}

/** p lies in the plane of convex polygon k and inside all of its edges (tolerance tol). */
bool onPolygon(const pcl::ibs::IBSMesh& ibs, std::size_t k, const V& p, float tol) {
  const auto& idx = ibs.polygons[k].vertices;
  const V n = ibs.normal(k);
  const V c = ibs.centroid(k);
  if (std::abs(n.dot(p - c)) > tol)
    return false;
  for (std::size_t i = 0; i < idx.size(); ++i) {
    const V a = ibs.vertices[idx[i]].getVector3fMap();
    const V b = ibs.vertices[idx[(i + 1) % idx.size()]].getVector3fMap();
    if ((b - a).norm() < 1e-6f)
      continue; // a (near-)duplicate vertex: its edge has no direction to test against
    const V inward = n.cross(b - a).normalized(); // polygon winds counter-clockwise about n
    if (inward.dot(p - a) < -tol)
      return false;
  }
  return true;
}

std::string debugPolygon(const pcl::ibs::IBSMesh& ibs, std::size_t k, const V& p) {
  std::ostringstream o;
  const auto& idx = ibs.polygons[k].vertices;
  const V n = ibs.normal(k);
  const V c = ibs.centroid(k);
  o << "poly " << k << " n=" << n.transpose() << " area=" << ibs.info[k].area
    << " plane=" << n.dot(p - c) << "\n";
  for (std::size_t i = 0; i < idx.size(); ++i) {
    const V a = ibs.vertices[idx[i]].getVector3fMap();
    const V b = ibs.vertices[idx[(i + 1) % idx.size()]].getVector3fMap();
    o << "  v " << a.transpose() << " off-plane " << n.dot(a - c) << " edge "
      << n.cross(b - a).normalized().dot(p - a) << "\n";
  }
  return o.str();
}

TEST(ImportanceSampling, PlanarIBSLiesOnTheMidPlane) {
  const auto& p = planarIBS();
  const auto polys = p.ibs.polygonsOfPair(1, 2);
  ASSERT_FALSE(polys.empty());
  for (const auto k : polys)
    for (const auto v : p.ibs.polygons[k].vertices)
      ASSERT_NEAR(p.ibs.vertices[v].z, 0.5f * kGap, 1e-4f) << "the test scene is not what it seems";
}

TEST(ImportanceSampling, DrawsExactlyNSamplesOnTheSelectedPair) {
  const auto& p = planarIBS();
  for (const std::size_t n : {1u, 7u, 1000u, 4096u}) {
    SCOPED_TRACE("N = " + std::to_string(n));
    auto sampler = planarSampler(1, n);
    Samples out;
    std::vector<std::uint32_t> source;
    ASSERT_TRUE(sampler.filter(out, source));
    ASSERT_EQ(out.size(), n);
    ASSERT_EQ(source.size(), n);
    EXPECT_EQ(out.width, n);
    EXPECT_EQ(out.height, 1u);
    for (std::size_t i = 0; i < out.size(); ++i) {
      const auto& s = out[i];
      const V q = s.getVector3fMap();
      EXPECT_NEAR(s.z, 0.5f * kGap, 1e-4f);
      // Reference object 1 lies at z = 0, below the IBS: the normal is -z.
      EXPECT_NEAR(s.normal_x, 0.f, 1e-5f);
      EXPECT_NEAR(s.normal_y, 0.f, 1e-5f);
      EXPECT_NEAR(s.normal_z, -1.f, 1e-5f);
      EXPECT_EQ(s.label_a, 1u);
      EXPECT_EQ(s.label_b, 2u);
      EXPECT_GT(s.weight, 0.f);
      // The nearest points of both grids are 0.25 below and above.
      EXPECT_GE(s.distance, 0.5f * kGap - 1e-5f);
      ASSERT_LT(source[i], p.ibs.size());
      const auto& info = p.ibs.info[source[i]];
      EXPECT_EQ(std::make_pair(info.label_a, info.label_b), std::make_pair(1u, 2u));
      EXPECT_TRUE(onPolygon(p.ibs, source[i], q, 1e-4f)) << "sample " << i << " off its polygon";
      const V sa = (*p.samples)[info.sample_a].getVector3fMap();
      const V sb = (*p.samples)[info.sample_b].getVector3fMap();
      EXPECT_NEAR(s.distance, (q - sa).norm(), 1e-5f);
      EXPECT_NEAR(s.distance, (q - sb).norm(), 1e-4f);
    }
    // Triangle weights are normalised, and each triangle gets floor or ceil of N w.
    double sum = 0.0;
    std::size_t drawn = 0;
    for (const auto& t : sampler.getTriangles()) {
      sum += t.weight;
      drawn += t.samples;
      const double expected = static_cast<double>(n) * t.weight;
      EXPECT_GE(static_cast<double>(t.samples), std::floor(expected) - 1e-9);
      EXPECT_LE(static_cast<double>(t.samples), std::ceil(expected) + 1e-9);
    }
    EXPECT_NEAR(sum, 1.0, 1e-9);
    EXPECT_EQ(drawn, n);
  }
}

TEST(ImportanceSampling, SwappingTheReferenceFlipsTheNormals) {
  auto sampler = planarSampler(2, 500);
  Samples out;
  ASSERT_TRUE(sampler.filter(out));
  ASSERT_EQ(out.size(), 500u);
  for (const auto& s : out) {
    EXPECT_NEAR(s.normal_z, 1.f, 1e-5f); // object 2 is above
    EXPECT_EQ(s.label_a, 2u);            // the reference, though IBSMesh stores it as label_b
    EXPECT_EQ(s.label_b, 1u);
    EXPECT_GE(s.distance, 0.5f * kGap - 1e-5f);
  }
  // Without an other object the selection is every polygon of object 2: the same pair here.
  sampler.clearOtherObject();
  Samples all;
  ASSERT_TRUE(sampler.filter(all));
  ASSERT_EQ(all.size(), out.size());
  for (std::size_t i = 0; i < all.size(); ++i)
    EXPECT_TRUE(all[i].getVector3fMap() == out[i].getVector3fMap());
}

TEST(ImportanceSampling, SeededAndReproducible) {
  Samples a, b, c;
  auto s1 = planarSampler(1, 300, 7);
  auto s2 = planarSampler(1, 300, 7);
  auto s3 = planarSampler(1, 300, 8);
  ASSERT_TRUE(s1.filter(a));
  ASSERT_TRUE(s2.filter(b));
  ASSERT_TRUE(s3.filter(c));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_TRUE(a[i].getVector3fMap() == b[i].getVector3fMap());
    EXPECT_EQ(a[i].weight, b[i].weight);
  }
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    differ += (a[i].getVector3fMap() - c[i].getVector3fMap()).norm() > 1e-6f;
  EXPECT_GT(differ, a.size() / 2) << "another seed should move the samples";
  // Running the same sampler twice gives the same result too (no state carried over).
  Samples again;
  ASSERT_TRUE(s1.filter(again));
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_TRUE(a[i].getVector3fMap() == again[i].getVector3fMap());
}

TEST(ImportanceSampling, PcdRoundTripKeepsEveryField) {
  auto sampler = planarSampler(2, 64);
  Samples out;
  ASSERT_TRUE(sampler.filter(out));
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("ibs_samples_" + std::to_string(::getpid()) + ".pcd"))
                               .string();
  ASSERT_EQ(pcl::io::savePCDFileBinary(path, out), 0);
  Samples back;
  ASSERT_EQ(pcl::io::loadPCDFile(path, back), 0);
  pcl::PCLPointCloud2 blob;
  ASSERT_EQ(pcl::io::loadPCDFile(path, blob), 0);
  std::filesystem::remove(path);
  for (const char* f : {"x", "y", "z", "normal_x", "normal_y", "normal_z", "label_a", "label_b",
                        "weight", "distance"}) {
    const auto it = std::find_if(blob.fields.begin(), blob.fields.end(),
                                 [&](const pcl::PCLPointField& pf) { return pf.name == f; });
    EXPECT_NE(it, blob.fields.end()) << "field " << f << " not saved";
  }
  ASSERT_EQ(back.size(), out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(back[i].x, out[i].x);
    EXPECT_EQ(back[i].y, out[i].y);
    EXPECT_EQ(back[i].z, out[i].z);
    EXPECT_EQ(back[i].normal_x, out[i].normal_x);
    EXPECT_EQ(back[i].normal_y, out[i].normal_y);
    EXPECT_EQ(back[i].normal_z, out[i].normal_z);
    EXPECT_EQ(back[i].label_a, out[i].label_a);
    EXPECT_EQ(back[i].label_b, out[i].label_b);
    EXPECT_EQ(back[i].weight, out[i].weight);
    EXPECT_EQ(back[i].distance, out[i].distance);
  }
  EXPECT_EQ(back[0].label_a, 2u);
  EXPECT_EQ(back[0].label_b, 1u);
}

// ---- hand-built IBS meshes with known triangles ------------------------------------------------

/** Equilateral triangle in the plane z = 0 with centroid c and circumradius r: area
 * 3 sqrt(3) / 4 r^2. Added as one polygon between objects 1 and 2 whose generating samples are
 * sample_a (object 1) and sample_b (object 2). ccw: counter-clockwise seen from +z. */
void addTriangle(pcl::ibs::IBSMesh& m, const V& c, float r, std::uint32_t sample_a,
                 std::uint32_t sample_b, bool ccw = true) {
  const auto base = static_cast<pcl::index_t>(m.vertices.size());
  for (int i = 0; i < 3; ++i) {
    const double phi = 2.0 * M_PI * i / 3.0;
    m.vertices.push_back(pcl::PointXYZ(c.x() + r * static_cast<float>(std::cos(phi)),
                                       c.y() + r * static_cast<float>(std::sin(phi)), c.z()));
  }
  pcl::Vertices poly;
  poly.vertices =
      ccw ? pcl::Indices{base, base + 1, base + 2} : pcl::Indices{base, base + 2, base + 1};
  m.polygons.push_back(poly);
  pcl::ibs::IBSPolygon info;
  info.label_a = 1;
  info.label_b = 2;
  info.sample_a = sample_a;
  info.sample_b = sample_b;
  info.area = static_cast<float>(3.0 * std::sqrt(3.0) / 4.0 * r * r);
  m.info.push_back(info);
}

/** Mirrored sample pair about z = 0 at (x, y, -+h): object 1 below, object 2 above. Returns the
 * index of the first. */
std::uint32_t addPair(Cloud& c, float x, float y, float h) {
  const auto i = static_cast<std::uint32_t>(c.size());
  addPoint(c, x, y, -h, 1);
  addPoint(c, x, y, h, 2);
  return i;
}

std::map<std::size_t, std::size_t> countPerPolygon(const std::vector<std::uint32_t>& source) {
  std::map<std::size_t, std::size_t> counts;
  for (const auto k : source)
    ++counts[k];
  return counts;
}

TEST(ImportanceSampling, AngleWeightFollowsEquation32) {
  // One sample pair at (0, 0, -+1). Polygon 0 is centred above it (alpha = 0), polygon 1 is
  // offset by 0.5 (alpha = atan(0.5) = 26.57 deg, W_angle = 1 - alpha/45 = 0.4097), polygon 2 by
  // 1.5 (alpha = 56.3 deg >= 45: W_angle = 0), polygon 3 by 1.05 (alpha = 46.4 deg, just past the
  // cut-off: 0) and polygon 4 by 0.95 (alpha = 43.5 deg, just inside: W_angle = 0.0327).
  auto samples = std::make_shared<Cloud>();
  const auto s = addPair(*samples, 0, 0, 1.f);
  addPoint(*samples, 10, 10, 10, 3); // widens the scene; D is set explicitly anyway
  pcl::ibs::IBSMesh m;
  const float r = 0.1f;
  addTriangle(m, V(0, 0, 0), r, s, s + 1);
  addTriangle(m, V(0.5f, 0, 0), r, s, s + 1, false); // reversed winding: must not matter
  addTriangle(m, V(0, 1.5f, 0), r, s, s + 1);
  addTriangle(m, V(1.05f, 0, 0), r, s, s + 1);
  addTriangle(m, V(0, -0.95f, 0), r, s, s + 1);

  IBSImportanceSampling sampler;
  sampler.setInputIBS(std::make_shared<const pcl::ibs::IBSMesh>(m));
  sampler.setInputSamples(samples);
  sampler.setReferenceObject(1);
  sampler.setSceneDiagonal(2000.f); // D = 1000: (1 - d/D)^20 nearly 1, known exactly below
  sampler.setTargetSamples(100000);
  Samples out;
  std::vector<std::uint32_t> source;
  ASSERT_TRUE(sampler.filter(out, source));
  ASSERT_EQ(out.size(), 100000u);

  const auto& tri = sampler.getTriangles();
  ASSERT_EQ(tri.size(), 5u);
  const double area = 3.0 * std::sqrt(3.0) / 4.0 * r * r;
  const double offsets[5] = {0.0, 0.5, 1.5, 1.05, 0.95};
  double raw[5];
  for (int k = 0; k < 5; ++k) {
    const double d = std::sqrt(1.0 + offsets[k] * offsets[k]);
    const double alpha = std::atan(offsets[k]) * 180.0 / M_PI;
    const double w_angle = alpha < 45.0 ? 1.0 - alpha / 45.0 : 0.0;
    raw[k] = area * std::pow(1.0 - d / 1000.0, 20.0) * w_angle;
    EXPECT_NEAR(tri[k].area, area, 1e-6 * area) << k;
    EXPECT_NEAR(tri[k].distance, d, 1e-6) << k;
    EXPECT_NEAR(tri[k].angle_degrees, alpha, 1e-3) << k;
    EXPECT_NEAR(tri[k].weight_distance, std::pow(1.0 - d / 1000.0, 20.0), 1e-9) << k;
    EXPECT_NEAR(tri[k].weight_angle, w_angle, 1e-4) << k;
    EXPECT_NEAR(tri[k].raw_weight, raw[k], 1e-4 * area) << k;
    EXPECT_NEAR(tri[k].normal.z(), -1.f, 1e-6f) << "toward object 1, whatever the winding";
  }
  EXPECT_NEAR(tri[1].weight_angle, 0.40966, 1e-4);
  EXPECT_EQ(tri[2].weight_angle, 0.0);
  EXPECT_EQ(tri[3].weight_angle, 0.0) << "just past 45 deg gets nothing";
  EXPECT_NEAR(tri[4].weight_angle, 1.0 - std::atan(0.95) * 180.0 / M_PI / 45.0, 1e-4);
  EXPECT_GT(tri[4].weight_angle, 0.03);

  auto counts = countPerPolygon(source);
  EXPECT_EQ(counts[2], 0u) << "a triangle seen at more than 45 deg gets no samples";
  EXPECT_EQ(counts[3], 0u);
  EXPECT_EQ(counts[0] + counts[1] + counts[4], 100000u);
  const double total = raw[0] + raw[1] + raw[4];
  for (const int k : {0, 1, 4}) // floor or ceil of N w
    EXPECT_NEAR(static_cast<double>(counts[k]), 100000.0 * raw[k] / total, 1.0 + 1e-6) << k;
  EXPECT_NEAR(static_cast<double>(counts[1]) / static_cast<double>(counts[0]), raw[1] / raw[0],
              1e-3);
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_NEAR(out[i].normal_z, -1.f, 1e-6f);
    EXPECT_NEAR(out[i].z, 0.f, 1e-6f);
    EXPECT_FLOAT_EQ(out[i].weight, static_cast<float>(raw[source[i]] / total));
    // Distance to the generating sample, which on the bisector is also that to object 2's.
    const V q = out[i].getVector3fMap();
    EXPECT_NEAR(out[i].distance, (q - V(0, 0, -1)).norm(), 1e-5f);
    EXPECT_NEAR(out[i].distance, (q - V(0, 0, 1)).norm(), 1e-5f);
    EXPECT_GE(out[i].distance, 1.f - 1e-6f);
  }

  // The same mesh seen from object 2: same angles and weights, normals flip, labels swap.
  sampler.setReferenceObject(2);
  Samples flipped;
  ASSERT_TRUE(sampler.filter(flipped));
  ASSERT_EQ(flipped.size(), 100000u);
  for (const auto& q : flipped) {
    EXPECT_NEAR(q.normal_z, 1.f, 1e-6f);
    EXPECT_EQ(q.label_a, 2u);
    EXPECT_EQ(q.label_b, 1u);
  }
}

TEST(ImportanceSampling, SceneDistanceFalloffFollowsEquation33) {
  // Two equal triangles, each right above its own sample pair (alpha = 0), at d1 = 1 and d2 = 2
  // from it; D = 10. The count ratio must be ((1 - d1/D) / (1 - d2/D))^n.
  auto samples = std::make_shared<Cloud>();
  const auto s1 = addPair(*samples, 0, 0, 1.f);
  const auto s2 = addPair(*samples, 5, 0, 2.f);
  const auto s3 = addPair(*samples, -5, 0, 12.f); // d3 = 12 > D: clamped to weight 0
  pcl::ibs::IBSMesh m;
  addTriangle(m, V(0, 0, 0), 0.2f, s1, s1 + 1);
  addTriangle(m, V(5, 0, 0), 0.2f, s2, s2 + 1);
  addTriangle(m, V(-5, 0, 0), 0.2f, s3, s3 + 1);

  const std::size_t n = 200000;
  for (const float exponent : {20.f, 1.f, 3.5f}) {
    SCOPED_TRACE("n = " + std::to_string(exponent));
    IBSImportanceSampling sampler;
    sampler.setInputIBS(m);
    sampler.setInputSamples(samples);
    sampler.setReferenceObject(1);
    sampler.setSceneDiagonal(20.f);
    sampler.setExponent(exponent);
    sampler.setTargetSamples(n);
    Samples out;
    std::vector<std::uint32_t> source;
    ASSERT_TRUE(sampler.filter(out, source));
    ASSERT_EQ(out.size(), n);
    EXPECT_FLOAT_EQ(sampler.getEffectiveSceneDiagonal(), 20.f);
    auto counts = countPerPolygon(source);
    EXPECT_EQ(counts[2], 0u) << "farther than D from its sample";
    const double expected = std::pow(0.9 / 0.8, static_cast<double>(exponent));
    const double ratio = static_cast<double>(counts[0]) / static_cast<double>(counts[1]);
    EXPECT_NEAR(ratio, expected, 2e-3 * expected);
    for (std::size_t i = 0; i < out.size(); ++i) {
      const float d_expected = source[i] == 0 ? 1.f : 2.f;
      EXPECT_GE(out[i].distance, d_expected - 1e-5f);
      EXPECT_LE(out[i].distance, std::sqrt(d_expected * d_expected + 0.04f) + 1e-5f);
    }
  }
  // 1.125^20 = 10.55: the near triangle dominates with the thesis's exponent.
  EXPECT_NEAR(std::pow(1.125, 20.0), 10.55, 0.01);
}

TEST(ImportanceSampling, APolygonWeighsTheSameFromWhicheverCornerItIsListed) {
  // One IBS face, an irregular convex hexagon in z = 0 to one side of its sample pair (0, 0,
  // -+0.3), listed from each of its six corners and in both windings, as two engines (or one engine
  // on a turned copy of the scene) may list the same face. Its weight is the face's: every listing
  // must weigh the same. A fan from the first corner gives triangles whose centres, and so the
  // steep (1 - d / D)^20 and angle terms, depend on the listing.
  auto samples = std::make_shared<Cloud>();
  const auto s = addPair(*samples, 0, 0, 0.3f);
  const std::array<V, 6> corners = {V(0.05f, -0.2f, 0), V(0.45f, -0.3f, 0), V(0.7f, 0.0f, 0),
                                    V(0.6f, 0.35f, 0),  V(0.2f, 0.4f, 0),   V(0.0f, 0.1f, 0)};
  std::vector<double> weights;
  for (int reversed = 0; reversed < 2; ++reversed)
    for (int first = 0; first < 6; ++first) {
      pcl::ibs::IBSMesh m;
      for (const auto& c : corners)
        m.vertices.push_back(pcl::PointXYZ(c.x(), c.y(), c.z()));
      pcl::Vertices poly;
      for (int k = 0; k < 6; ++k) {
        const int i = (first + (reversed ? -k : k) + 6) % 6;
        poly.vertices.push_back(static_cast<pcl::index_t>(i));
      }
      m.polygons.push_back(poly);
      pcl::ibs::IBSPolygon info;
      info.label_a = 1;
      info.label_b = 2;
      info.sample_a = s;
      info.sample_b = s + 1;
      m.info.push_back(info);
      IBSImportanceSampling sampler;
      sampler.setInputIBS(m);
      sampler.setInputSamples(samples);
      sampler.setReferenceObject(1);
      sampler.setSceneDiagonal(2.f); // D = 1: the falloff is steep across the face
      ASSERT_TRUE(sampler.weigh());
      double w = 0.0, area = 0.0;
      for (const auto& t : sampler.getTriangles()) {
        w += t.raw_weight;
        area += t.area;
      }
      EXPECT_GT(w, 0.0);
      // The triangles tile the face, whichever way it is listed (shoelace area: 0.3575).
      EXPECT_NEAR(area, 0.3575, 1e-6);
      weights.push_back(w);
    }
  for (const double w : weights)
    EXPECT_NEAR(w, weights.front(), 1e-9 * weights.front());
}

TEST(ImportanceSampling, SceneDiagonalDefaultsToTheSamplesBoundingBox) {
  auto samples = std::make_shared<Cloud>();
  const auto s = addPair(*samples, 0, 0, 1.f);
  addPoint(*samples, 3, 4, 0, 3); // box [0, 3] x [0, 4] x [-1, 1]: diagonal sqrt(9 + 16 + 4)
  pcl::ibs::IBSMesh m;
  addTriangle(m, V(0, 0, 0), 0.1f, s, s + 1);
  IBSImportanceSampling sampler;
  sampler.setInputIBS(m);
  sampler.setInputSamples(samples);
  sampler.setReferenceObject(1);
  sampler.setTargetSamples(10);
  Samples out;
  ASSERT_TRUE(sampler.filter(out));
  EXPECT_FLOAT_EQ(sampler.getEffectiveSceneDiagonal(), std::sqrt(29.f));
  const double D = 0.5 * std::sqrt(29.0);
  EXPECT_NEAR(sampler.getTriangles()[0].weight_distance, std::pow(1.0 - 1.0 / D, 20.0), 1e-7);
  EXPECT_FLOAT_EQ(out[0].weight, 1.f) << "a single triangle carries all the weight";
}

TEST(ImportanceSampling, UniformInsideEachTriangle) {
  // One triangle: its 4 midpoint sub-triangles (the 3 corners and the middle) have a quarter of
  // its area each, so each must get a quarter of the samples.
  auto samples = std::make_shared<Cloud>();
  const auto s = addPair(*samples, 0, 0, 1.f);
  pcl::ibs::IBSMesh m;
  addTriangle(m, V(0, 0, 0), 0.3f, s, s + 1);
  IBSImportanceSampling sampler;
  sampler.setInputIBS(m);
  sampler.setInputSamples(samples);
  sampler.setReferenceObject(1);
  sampler.setSceneDiagonal(100.f);
  const std::size_t n = 40000;
  sampler.setTargetSamples(n);
  sampler.setSeed(3);
  Samples out;
  ASSERT_TRUE(sampler.filter(out));
  ASSERT_EQ(out.size(), n);
  const Eigen::Vector2f a = m.vertices[0].getVector3fMap().head<2>();
  const Eigen::Vector2f b = m.vertices[1].getVector3fMap().head<2>();
  const Eigen::Vector2f c = m.vertices[2].getVector3fMap().head<2>();
  Eigen::Matrix2f e;
  e << b - a, c - a;
  const Eigen::Matrix2f inv = e.inverse();
  std::array<std::size_t, 4> region{}; // corner a, corner b, corner c, middle
  for (const auto& q : out) {
    const Eigen::Vector2f lb = inv * (Eigen::Vector2f(q.x, q.y) - a); // weights of b and c
    const float wa = 1.f - lb.x() - lb.y(), wb = lb.x(), wc = lb.y();
    ASSERT_GE(std::min({wa, wb, wc}), -1e-5f) << "sample outside its triangle";
    ++region[wa > 0.5f ? 0 : wb > 0.5f ? 1 : wc > 0.5f ? 2 : 3];
  }
  for (int k = 0; k < 4; ++k) // binomial sd sqrt(3/16 / n) = 0.0022
    EXPECT_NEAR(static_cast<double>(region[k]) / n, 0.25, 0.012) << "region " << k;
}

// ---- bad input: PCL_ERROR, empty output, false -------------------------------------------------

TEST(ImportanceSampling, RejectsBadInput) {
  auto samples = std::make_shared<Cloud>();
  const auto s = addPair(*samples, 0, 0, 1.f);
  addPoint(*samples, 4, 4, 4, 3); // the pair alone spans D = 1 = d: weight 0
  pcl::ibs::IBSMesh m;
  addTriangle(m, V(0, 0, 0), 0.1f, s, s + 1);
  auto good = [&] {
    IBSImportanceSampling g;
    g.setInputIBS(m);
    g.setInputSamples(samples);
    g.setReferenceObject(1);
    g.setTargetSamples(5);
    return g;
  };
  auto fails = [](IBSImportanceSampling& sampler) {
    Samples out;
    out.push_back(pcl::ibs::IBSSample{}); // must be cleared
    std::vector<std::uint32_t> source{7};
    const bool ok = sampler.filter(out, source);
    return !ok && out.empty() && source.empty() && sampler.getTriangles().empty();
  };
  {
    auto g = good();
    Samples out;
    ASSERT_TRUE(g.filter(out)) << "the baseline must work, or the cases below prove nothing";
    EXPECT_EQ(out.size(), 5u);
  }
  {
    IBSImportanceSampling g;
    g.setInputSamples(samples);
    g.setReferenceObject(1);
    EXPECT_TRUE(fails(g)) << "no IBS";
  }
  {
    auto g = good();
    g.setInputIBS(pcl::ibs::IBSMesh{});
    EXPECT_TRUE(fails(g)) << "empty IBS";
  }
  {
    auto g = good();
    g.setInputSamples(nullptr);
    EXPECT_TRUE(fails(g)) << "no samples";
  }
  {
    IBSImportanceSampling g;
    g.setInputIBS(m);
    g.setInputSamples(samples);
    EXPECT_TRUE(fails(g)) << "no reference object";
  }
  {
    auto g = good();
    g.setOtherObject(1);
    EXPECT_TRUE(fails(g)) << "other == reference";
  }
  {
    auto g = good();
    g.setOtherObject(3);
    EXPECT_TRUE(fails(g)) << "no polygon between 1 and 3";
  }
  {
    auto g = good();
    g.setReferenceObject(4);
    EXPECT_TRUE(fails(g)) << "object 4 has no IBS";
  }
  {
    auto g = good();
    g.setTargetSamples(0);
    EXPECT_TRUE(fails(g)) << "N = 0";
  }
  {
    auto g = good();
    g.setExponent(-1.f);
    EXPECT_TRUE(fails(g)) << "negative exponent";
  }
  {
    auto g = good();
    g.setMaxAngle(0.f);
    EXPECT_TRUE(fails(g)) << "zero max angle";
  }
  {
    auto g = good();
    g.setSceneDiagonal(std::numeric_limits<float>::quiet_NaN());
    EXPECT_TRUE(fails(g)) << "NaN diagonal";
  }
  {
    auto g = good();
    auto few = std::make_shared<Cloud>();
    addPoint(*few, 0, 0, -1, 1);
    g.setInputSamples(few);
    EXPECT_TRUE(fails(g)) << "sample index out of range";
  }
  {
    auto g = good();
    auto wrong = std::make_shared<Cloud>(*samples);
    (*wrong)[0].label = 2;
    g.setInputSamples(wrong);
    EXPECT_TRUE(fails(g)) << "samples with other labels than the IBS says";
  }
  {
    auto bad = m;
    bad.polygons[0].vertices[1] = 99;
    auto g = good();
    g.setInputIBS(bad);
    EXPECT_TRUE(fails(g)) << "vertex index out of range";
  }
  {
    pcl::ibs::IBSMesh oblique; // every triangle at more than 45 degrees: all weights 0
    addTriangle(oblique, V(3, 0, 0), 0.1f, s, s + 1);
    auto g = good();
    g.setInputIBS(oblique);
    EXPECT_TRUE(fails(g)) << "all weights zero";
  }
  {
    pcl::ibs::IBSMesh far; // farther than D from its sample: all weights 0
    addTriangle(far, V(0, 0, 0), 0.1f, s, s + 1);
    auto g = good();
    g.setInputIBS(far);
    g.setSceneDiagonal(1.5f); // D = 0.75 < d = 1
    EXPECT_TRUE(fails(g)) << "all triangles beyond D";
  }
}

// ---- a real IBS: a ball inside a closed box ---------------------------------------------------

struct BallInBox {
  pcl::ibs::IBSMesh ibs;
  Cloud::ConstPtr samples;
};

const V kBallCentre(0.05f, -0.03f, 0.02f);

const BallInBox& ballInBox() {
  static const BallInBox r = [] {
    namespace prim = pcl::ibs::primitives;
    pcl::ibs::Scene scene;
    scene.objects.resize(2);
    scene.objects[0].name = "ball";
    scene.objects[0].label = 1;
    scene.objects[0].mesh.reset(new pcl::PolygonMesh(prim::makeSphere(kBallCentre, 0.25f, 3)));
    scene.objects[1].name = "box";
    scene.objects[1].label = 2;
    scene.objects[1].mesh.reset(new pcl::PolygonMesh(
        prim::makeBoxShell(V(-0.6f, -0.6f, -0.6f), V(0.6f, 0.6f, 0.6f), 0.1f)));
    const auto r = pcl_ibs_test::sceneIBS(scene, 1500, 3, 4);
    return BallInBox{r.ibs, r.samples};
  }();
  return r;
}

TEST(ImportanceSampling, BallInBoxNormalsPointAtTheBall) {
  const auto& b = ballInBox();
  ASSERT_FALSE(b.ibs.polygonsOfPair(1, 2).empty());
  IBSImportanceSampling sampler;
  sampler.setInputIBS(b.ibs);
  sampler.setInputSamples(b.samples);
  sampler.setReferenceObject(1);
  sampler.setTargetSamples(2000);
  sampler.setSeed(11);
  Samples out;
  std::vector<std::uint32_t> source;
  ASSERT_TRUE(sampler.filter(out, source));
  ASSERT_EQ(out.size(), 2000u);

  // Brute-force nearest sample: the sample's distance is the distance to the nearest object
  // sample, as the polygon is a Voronoi face of its generating pair.
  std::size_t inward = 0;
  for (std::size_t i = 0; i < out.size(); ++i) {
    const auto& s = out[i];
    const V p = s.getVector3fMap();
    const V n(s.normal_x, s.normal_y, s.normal_z);
    EXPECT_NEAR(n.norm(), 1.f, 1e-5f);
    EXPECT_EQ(s.label_a, 1u);
    EXPECT_EQ(s.label_b, 2u);
    inward += n.dot(kBallCentre - p) > 0.f;
    EXPECT_GT(n.dot(kBallCentre - p), 0.f) << "sample " << i << " at " << p.transpose();
    // The IBS polygon winds from label_a (the ball, 1) toward label_b: our normal is its flip.
    const auto k = source[i];
    EXPECT_EQ(b.ibs.info[k].label_a, 1u);
    EXPECT_LT(n.dot(b.ibs.normal(k)), 0.f);
    EXPECT_TRUE(onPolygon(b.ibs, k, p, 1e-4f)) << debugPolygon(b.ibs, k, p);
    float nearest = std::numeric_limits<float>::infinity();
    for (const auto& q : *b.samples)
      nearest = std::min(nearest, (q.getVector3fMap() - p).norm());
    EXPECT_NEAR(s.distance, nearest, 1e-4f + 1e-3f * nearest);
    // Between the ball (radius 0.25) and the cavity wall (at 0.5 from the origin) the IBS keeps
    // a positive distance from both.
    EXPECT_GT(s.distance, 0.05f);
    EXPECT_LT(s.distance, 0.4f);
  }
  EXPECT_EQ(inward, out.size());
  // ... and they spread over the IBS (not a few odd polygons): 2000 samples on about 3500
  // polygons reach well over a thousand of them.
  EXPECT_GT(countPerPolygon(source).size(), 500u);

  // With the box as reference, every normal points away from the ball.
  sampler.setReferenceObject(2);
  Samples outward;
  ASSERT_TRUE(sampler.filter(outward));
  ASSERT_EQ(outward.size(), 2000u);
  for (const auto& s : outward) {
    EXPECT_EQ(s.label_a, 2u);
    EXPECT_EQ(s.label_b, 1u);
    EXPECT_LT(V(s.normal_x, s.normal_y, s.normal_z).dot(kBallCentre - s.getVector3fMap()), 0.f);
  }
}

TEST(ImportanceSampling, BallInBoxSamplesConcentrateNearTheObjects) {
  // Eq. 3.1 favours the parts of the IBS close to the objects and facing them: the mean sample
  // distance must be below the area-weighted mean distance of the same IBS (what uniform
  // sampling would give).
  const auto& b = ballInBox();
  IBSImportanceSampling sampler;
  sampler.setInputIBS(b.ibs);
  sampler.setInputSamples(b.samples);
  sampler.setReferenceObject(1);
  sampler.setTargetSamples(4096);
  Samples out;
  ASSERT_TRUE(sampler.filter(out));
  double mean = 0.0;
  for (const auto& s : out)
    mean += s.distance;
  mean /= static_cast<double>(out.size());
  double area = 0.0, uniform = 0.0;
  for (const auto& t : sampler.getTriangles()) {
    area += t.area;
    uniform += t.area * t.distance;
  }
  uniform /= area;
  EXPECT_LT(mean, uniform);
}

} // namespace
