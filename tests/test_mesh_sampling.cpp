// MeshSampling and CloudThinning on inputs whose answers are known: sample counts against the
// target, samples on their source triangles, per-face density against face area, and thinning
// that keeps original points at a guaranteed spacing.
#include <pcl/conversions.h>
#include <pcl/filters/uniform_sampling.h>
#include <pcl/ibs/filters/cloud_thinning.h>
#include <pcl/ibs/filters/mesh_sampling.h>
#include <pcl/ibs/primitives.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <tuple>

namespace prim = pcl::ibs::primitives;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;
using Thinning = pcl::ibs::CloudThinning<pcl::PointXYZ>;

namespace {

pcl::PolygonMesh::ConstPtr shared(const pcl::PolygonMesh& m) {
  return pcl::PolygonMesh::ConstPtr(new pcl::PolygonMesh(m));
}

bool sample(const pcl::PolygonMesh& mesh, std::size_t n, unsigned seed, Cloud& out,
            std::vector<std::uint32_t>* source = nullptr) {
  pcl::ibs::MeshSampling s;
  s.setInputMesh(shared(mesh));
  s.setTargetSamples(n);
  s.setSeed(seed);
  if (source)
    return s.filter(out, *source);
  return s.filter(out);
}

/** Distance from p to triangle abc's plane, and whether its projection is inside (barycentric
 * coordinates >= -tol). */
std::pair<double, bool> onTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                   const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                   double tol = 1e-6) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double area2 = n.norm();
  const double dist = std::abs(n.dot(p - a)) / area2;
  const double wa = n.dot((b - p).cross(c - p)) / (area2 * area2);
  const double wb = n.dot((c - p).cross(a - p)) / (area2 * area2);
  const double wc = 1.0 - wa - wb;
  return {dist, wa >= -tol && wb >= -tol && wc >= -tol};
}

/** Every sample lies on (a fan triangle of) the polygon it says it came from. */
void expectOnSourcePolygons(const pcl::PolygonMesh& mesh, const Cloud& samples,
                            const std::vector<std::uint32_t>& source) {
  Cloud v;
  pcl::fromPCLPointCloud2(mesh.cloud, v);
  ASSERT_EQ(samples.size(), source.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    ASSERT_LT(source[i], mesh.polygons.size());
    const auto& idx = mesh.polygons[source[i]].vertices;
    const Eigen::Vector3d p = samples[i].getVector3fMap().cast<double>();
    bool inside = false;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 1; k + 1 < idx.size(); ++k) {
      const auto [d, in] = onTriangle(p, v[idx[0]].getVector3fMap().cast<double>(),
                                      v[idx[k]].getVector3fMap().cast<double>(),
                                      v[idx[k + 1]].getVector3fMap().cast<double>());
      if (in) {
        inside = true;
        best = std::min(best, d);
      }
    }
    EXPECT_TRUE(inside) << "sample " << i;
    EXPECT_LT(best, 1e-5) << "sample " << i;
  }
}

/** A 1 x 2 x 3 box as 6 quads (one polygon per face), to exercise fan triangulation. */
pcl::PolygonMesh quadBox() {
  const auto tri = prim::makeBox(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 2, 3));
  pcl::PolygonMesh quads;
  quads.cloud = tri.cloud;
  // makeBox emits each face as two triangles (a, b, c), (a, c, d).
  for (std::size_t f = 0; f < 6; ++f) {
    const auto& t0 = tri.polygons[2 * f].vertices;
    const auto& t1 = tri.polygons[2 * f + 1].vertices;
    pcl::Vertices q;
    q.vertices = {t0[0], t0[1], t0[2], t1[2]};
    quads.polygons.push_back(q);
  }
  return quads;
}

Cloud::Ptr tiltedPlaneScan(int width, int height, float step) {
  // An organized "scan" of the plane z = 0.3 x + 0.2 y with dropouts, as a depth sensor gives.
  Cloud::Ptr cloud(new Cloud(width, height));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int r = 0; r < height; ++r)
    for (int c = 0; c < width; ++c) {
      auto& p = (*cloud)(c, r);
      const float x = c * step, y = r * step;
      p = pcl::PointXYZ(x, y, 0.3f * x + 0.2f * y);
      if ((r * width + c) % 7 == 3 || r == height / 2)
        p.x = p.y = p.z = nan;
    }
  (*cloud)(0, 1).x = std::numeric_limits<float>::infinity();
  cloud->is_dense = false;
  return cloud;
}

double minPairwiseDistance(const Cloud::ConstPtr& cloud) {
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(cloud);
  pcl::Indices nn(2);
  std::vector<float> d(2);
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : *cloud) {
    tree.nearestKSearch(p, 2, nn, d);
    best = std::min(best, std::sqrt(static_cast<double>(d[1])));
  }
  return best;
}

} // namespace

// ---------------------------------------------------------------------------------------------
// MeshSampling

TEST(MeshSampling, CountWithinTenPercentOfTarget) {
  const std::vector<std::pair<const char*, pcl::PolygonMesh>> meshes = {
      {"box", prim::makeBox(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 2, 3))},
      {"sphere", prim::makeSphere(Eigen::Vector3f(1, 1, 1), 0.5f)},
      {"cylinder",
       prim::makeCylinder(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitY(), 0.3f, 2.f)},
      {"tube", prim::makeTube(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ(), 0.2f, 0.3f, 1.f)},
      {"torus", prim::makeTorus(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ(), 1.f, 0.1f)},
      {"quad box", quadBox()}};
  for (const auto& [name, mesh] : meshes)
    for (const std::size_t n : {200u, 2000u, 20000u}) {
      Cloud out;
      ASSERT_TRUE(sample(mesh, n, 1, out)) << name;
      EXPECT_NEAR(static_cast<double>(out.size()), static_cast<double>(n), 0.1 * n)
          << name << " target " << n;
      // Systematic allocation makes it exact up to the last slot.
      EXPECT_LE(std::abs(static_cast<double>(out.size()) - static_cast<double>(n)), 1.0) << name;
      EXPECT_EQ(out.width, out.size());
      EXPECT_TRUE(out.is_dense);
    }
}

TEST(MeshSampling, SpacingModeGivesAreaOverTargetTriangle) {
  const auto box = prim::makeBox(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 1, 1));
  pcl::ibs::MeshSampling s;
  s.setInputMesh(shared(box));
  s.setTargetSamples(10); // overridden by the later setSpacing
  const float h = 0.05f;
  s.setSpacing(h);
  Cloud out;
  ASSERT_TRUE(s.filter(out));
  const double expected = 6.0 / (std::sqrt(3.0) / 4.0 * h * h);
  EXPECT_NEAR(static_cast<double>(out.size()), expected, 0.02 * expected);
  EXPECT_FLOAT_EQ(s.getEffectiveSpacing(), h);
  // Every point of the surface is near a sample: no holes wider than the target triangle.
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  Cloud::Ptr samples(new Cloud(out));
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(samples);
  pcl::Indices nn(1);
  std::vector<float> d(1);
  double worst = 0.0;
  for (int i = 0; i < 3000; ++i) {
    pcl::PointXYZ p(u(rng), u(rng), u(rng));
    (&p.x)[i % 3] = static_cast<float>((i / 3) % 2); // onto a face
    tree.nearestKSearch(p, 1, nn, d);
    worst = std::max(worst, std::sqrt(static_cast<double>(d[0])));
  }
  EXPECT_LT(worst, 1.5 * h);
}

TEST(MeshSampling, SameSeedSameSamplesDifferentSeedDifferentSamples) {
  // 20480 triangles, each far smaller than the target triangle for 2000 samples: every sample is
  // a seeded draw.
  const auto sphere = prim::makeSphere(Eigen::Vector3f::Zero(), 1.f, 5);
  Cloud a, b, c;
  ASSERT_TRUE(sample(sphere, 2000, 42, a));
  ASSERT_TRUE(sample(sphere, 2000, 42, b));
  ASSERT_TRUE(sample(sphere, 2000, 43, c));
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_EQ(a[i].getVector3fMap(), b[i].getVector3fMap());
  std::set<std::tuple<float, float, float>> in_a;
  for (const auto& p : a)
    in_a.emplace(p.x, p.y, p.z);
  std::size_t shared_points = 0;
  for (const auto& p : c)
    shared_points += in_a.count({p.x, p.y, p.z});
  EXPECT_LT(shared_points, c.size() / 2);
}

TEST(MeshSampling, SamplesLieOnTheirSourcePolygons) {
  const auto torus = prim::makeTorus(Eigen::Vector3f(1, 2, 3), Eigen::Vector3f(1, 0, 1), 1.f, 0.3f);
  const auto sphere = prim::makeSphere(Eigen::Vector3f::Zero(), 1.f, 4);
  for (const auto& mesh : {torus, sphere, quadBox()}) {
    Cloud out;
    std::vector<std::uint32_t> source;
    ASSERT_TRUE(sample(mesh, 3000, 5, out, &source));
    expectOnSourcePolygons(mesh, out, source);
  }
}

TEST(MeshSampling, SamplesPerBoxFaceProportionalToFaceArea) {
  // Faces 1x2, 1x3, 2x3 (two each): the same density on all, whatever the triangles' shape.
  for (const bool quads : {false, true}) {
    const auto box =
        quads ? quadBox() : prim::makeBox(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 2, 3));
    const std::size_t n = 6000;
    Cloud out;
    std::vector<std::uint32_t> source;
    ASSERT_TRUE(sample(box, n, 3, out, &source));
    const std::size_t per_face = quads ? 1 : 2;
    std::vector<double> count(6, 0.0);
    for (const auto s : source)
      count[s / per_face] += 1.0;
    const auto face = [&](std::size_t f) {
      pcl::PolygonMesh one;
      one.cloud = box.cloud;
      for (std::size_t k = 0; k < per_face; ++k)
        one.polygons.push_back(box.polygons[f * per_face + k]);
      return prim::surfaceArea(one);
    };
    for (std::size_t f = 0; f < 6; ++f) {
      // Each triangle gets floor or ceil of its exact share area / target_area.
      const double expected = face(f) / 22.0 * n;
      EXPECT_NEAR(count[f], expected, 2.0) << "face " << f << (quads ? " (quads)" : "");
    }
  }
}

TEST(MeshSampling, DenseMeshIsNotOversampled) {
  // A sphere of 327680 tiny triangles and one of 80 large ones give the same count.
  const auto fine = prim::makeSphere(Eigen::Vector3f::Zero(), 1.f, 7);
  const auto coarse = prim::makeSphere(Eigen::Vector3f::Zero(), 1.f, 1);
  Cloud a, b;
  ASSERT_TRUE(sample(fine, 1000, 9, a));
  ASSERT_TRUE(sample(coarse, 1000, 9, b));
  EXPECT_NEAR(static_cast<double>(a.size()), 1000.0, 100.0);
  EXPECT_NEAR(static_cast<double>(b.size()), 1000.0, 100.0);
}

TEST(MeshSampling, SkipsNanAndDegenerateTriangles) {
  auto box = prim::makeBox(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 1, 1));
  Cloud v;
  pcl::fromPCLPointCloud2(box.cloud, v);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  v.push_back({nan, 0.f, 0.f});
  v.push_back({5.f, 5.f, 5.f});
  pcl::toPCLPointCloud2(v, box.cloud);
  pcl::Vertices with_nan, degenerate, out_of_range;
  with_nan.vertices = {0, 1, 8};
  degenerate.vertices = {9, 9, 9};
  out_of_range.vertices = {0, 1, 1000};
  box.polygons.push_back(with_nan);
  box.polygons.push_back(degenerate);
  box.polygons.push_back(out_of_range);
  Cloud out;
  std::vector<std::uint32_t> source;
  ASSERT_TRUE(sample(box, 1200, 1, out, &source));
  EXPECT_NEAR(static_cast<double>(out.size()), 1200.0, 120.0);
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_TRUE(std::isfinite(out[i].x) && std::isfinite(out[i].y) && std::isfinite(out[i].z));
    EXPECT_LT(source[i], 12u);
  }
}

TEST(MeshSampling, AcceptsAnyCloudTypeWithXYZ) {
  const auto box = prim::makeBox(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 1, 1));
  Cloud v;
  pcl::fromPCLPointCloud2(box.cloud, v);
  pcl::PointCloud<pcl::PointXYZRGBNormal> rich;
  for (const auto& p : v) {
    pcl::PointXYZRGBNormal q;
    q.x = p.x;
    q.y = p.y;
    q.z = p.z;
    rich.push_back(q);
  }
  pcl::PolygonMesh mesh = box;
  pcl::toPCLPointCloud2(rich, mesh.cloud);
  Cloud out;
  std::vector<std::uint32_t> source;
  ASSERT_TRUE(sample(mesh, 600, 1, out, &source));
  EXPECT_NEAR(static_cast<double>(out.size()), 600.0, 60.0);
  expectOnSourcePolygons(box, out, source);

  // No x, y, z at all: refused.
  pcl::PointCloud<pcl::Normal> normals(8, 1);
  pcl::toPCLPointCloud2(normals, mesh.cloud);
  EXPECT_FALSE(sample(mesh, 600, 1, out));
  EXPECT_TRUE(out.empty());
}

TEST(MeshSampling, EmptyOrZeroAreaMeshFails) {
  Cloud out;
  out.push_back({1, 2, 3}); // must be cleared
  EXPECT_FALSE(sample(pcl::PolygonMesh(), 100, 0, out));
  EXPECT_TRUE(out.empty());

  pcl::ibs::MeshSampling s; // no input at all
  EXPECT_FALSE(s.filter(out));

  // Three collinear points: polygons, but no area.
  Cloud line;
  line.push_back({0, 0, 0});
  line.push_back({1, 0, 0});
  line.push_back({2, 0, 0});
  pcl::PolygonMesh flat;
  pcl::toPCLPointCloud2(line, flat.cloud);
  pcl::Vertices t;
  t.vertices = {0, 1, 2};
  flat.polygons.push_back(t);
  std::vector<std::uint32_t> source{7};
  s.setInputMesh(shared(flat));
  EXPECT_FALSE(s.filter(out, source));
  EXPECT_TRUE(out.empty());
  EXPECT_TRUE(source.empty());

  // Bad settings.
  const auto box = prim::makeBox(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 1, 1));
  EXPECT_FALSE(sample(box, 0, 0, out));
  s.setInputMesh(shared(box));
  s.setSpacing(-1.f);
  EXPECT_FALSE(s.filter(out));
  s.setSpacing(1e-6f); // 1e13 samples: refused rather than attempted
  EXPECT_FALSE(s.filter(out));
}

// ---------------------------------------------------------------------------------------------
// CloudThinning

TEST(CloudThinning, KeepsOriginalPointsAtGuaranteedSpacing) {
  const auto scan = tiltedPlaneScan(160, 120, 0.01f);
  std::set<std::tuple<float, float, float>> input;
  for (const auto& p : *scan)
    input.emplace(p.x, p.y, p.z);

  const float leaf = 0.05f;
  Thinning t;
  t.setInputCloud(scan);
  t.setSpacing(leaf);
  Cloud::Ptr out(new Cloud);
  t.filter(*out);
  ASSERT_FALSE(out->empty());
  ASSERT_GT(out->size(), 100u);
  for (const auto& p : *out) {
    ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z));
    EXPECT_TRUE(input.count({p.x, p.y, p.z})) << "not an input point";
  }
  EXPECT_TRUE(out->is_dense);
  EXPECT_GE(minPairwiseDistance(out), 0.5 * leaf);

  // Coverage: every finite input point is within a voxel diagonal (its voxel's representative)
  // plus the separation radius (which that representative may have been dropped for).
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(out);
  pcl::Indices nn(1);
  std::vector<float> d(1);
  for (const auto& p : *scan) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      continue;
    tree.nearestKSearch(p, 1, nn, d);
    EXPECT_LE(std::sqrt(d[0]), (std::sqrt(3.f) + 0.5f) * leaf);
  }
}

TEST(CloudThinning, WithoutSeparationPassItIsUniformSampling) {
  const auto scan = tiltedPlaneScan(160, 120, 0.01f);
  const float leaf = 0.05f;
  Thinning t;
  t.setInputCloud(scan);
  t.setSpacing(leaf);
  t.setMinSeparationRatio(0.f);
  Cloud raw, separated;
  t.filter(raw);
  ASSERT_FALSE(raw.empty());
  t.setMinSeparationRatio(0.5f);
  t.filter(separated);
  ASSERT_FALSE(separated.empty());

  pcl::UniformSampling<pcl::PointXYZ> us;
  us.setInputCloud(scan);
  us.setRadiusSearch(leaf);
  Cloud reference;
  us.filter(reference);
  EXPECT_EQ(raw.size(), reference.size());
  // One point per voxel, and the separation pass only removes.
  std::set<std::tuple<int, int, int>> voxels;
  const float inv = 1.f / leaf; // UniformSampling's own voxel arithmetic

  std::set<std::tuple<float, float, float>> kept;
  for (const auto& p : raw) {
    EXPECT_TRUE(voxels
                    .emplace(static_cast<int>(std::floor(p.x * inv)),
                             static_cast<int>(std::floor(p.y * inv)),
                             static_cast<int>(std::floor(p.z * inv)))
                    .second);
    kept.emplace(p.x, p.y, p.z);
  }
  EXPECT_LT(separated.size(), raw.size()); // a tilted plane clips voxel corners
  for (const auto& p : separated)
    EXPECT_TRUE(kept.count({p.x, p.y, p.z}));
}

TEST(CloudThinning, TargetCountHonoured) {
  const auto scan = tiltedPlaneScan(160, 120, 0.01f);
  for (const std::size_t n : {150u, 600u, 2500u}) {
    Thinning t;
    t.setInputCloud(scan);
    t.setSpacing(0.2f); // overridden by the later target
    t.setTargetSamples(n);
    Cloud out;
    t.filter(out);
    ASSERT_FALSE(out.empty());
    EXPECT_NEAR(static_cast<double>(out.size()), static_cast<double>(n), 0.1 * n);
    EXPECT_GT(t.getEffectiveSpacing(), 0.f);
  }
  // Asking for more than there is gives every finite point.
  std::size_t finite = 0;
  for (const auto& p : *scan)
    finite += std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
  Thinning t;
  t.setInputCloud(scan);
  t.setTargetSamples(scan->size());
  Cloud out;
  t.filter(out);
  ASSERT_FALSE(out.empty());
  EXPECT_EQ(out.size(), finite);
}

TEST(CloudThinning, AllNanFails) {
  Cloud::Ptr nans(new Cloud(10, 10));
  for (auto& p : *nans)
    p.x = p.y = p.z = std::numeric_limits<float>::quiet_NaN();
  nans->is_dense = false;
  Thinning t;
  t.setInputCloud(nans);
  t.setSpacing(0.1f);
  Cloud out;
  out.push_back({1, 2, 3});
  t.filter(out);
  EXPECT_TRUE(out.empty());
  t.setTargetSamples(5);
  out.push_back({1, 2, 3});
  t.filter(out);
  EXPECT_TRUE(out.empty());
  EXPECT_TRUE(std::isnan(Thinning::estimateSpacing(*nans)));

  Thinning none; // no input
  out.push_back({1, 2, 3});
  none.filter(out);
  EXPECT_TRUE(out.empty());
}

TEST(CloudThinning, RefusesLeafThatWouldOverflowVoxelIndices) {
  Cloud::Ptr far(new Cloud);
  far->push_back({0, 0, 0});
  far->push_back({1000, 1000, 1000});
  Thinning t;
  t.setInputCloud(far);
  t.setSpacing(1e-3f); // 1e18 voxels
  Cloud out;
  t.filter(out);
  EXPECT_TRUE(out.empty());
}

TEST(CloudThinning, EstimateSpacingIsTheGridStep) {
  const auto scan = tiltedPlaneScan(40, 30, 0.02f);
  // Along x the step is 0.02 * sqrt(1 + 0.3^2), along y 0.02 * sqrt(1 + 0.2^2): the smaller one
  // is the nearest neighbour of almost every point.
  const float spacing = Thinning::estimateSpacing(*scan);
  EXPECT_NEAR(spacing, 0.02f * std::sqrt(1.04f), 1e-5f);
}
