// Procedural meshes against closed-form geometry: area and volume against the formulas (within
// bounds that follow from the discretisation), closedness, orientation and Euler characteristic.
#include <pcl/conversions.h>
#include <pcl/ibs/primitives.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <utility>

namespace prim = pcl::ibs::primitives;

namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<Eigen::Vector3d> verticesOf(const pcl::PolygonMesh& mesh) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(mesh.cloud, cloud);
  std::vector<Eigen::Vector3d> v;
  for (const auto& p : cloud)
    v.push_back(p.getVector3fMap().cast<double>());
  return v;
}

/** Every polygon a triangle, every directed edge used once and its reverse once: a closed,
 * consistently oriented 2-manifold-with-shared-vertices. */
::testing::AssertionResult closedAndOriented(const pcl::PolygonMesh& mesh) {
  const std::size_t nv = mesh.cloud.width * mesh.cloud.height;
  std::map<std::pair<int, int>, int> directed;
  for (const auto& poly : mesh.polygons) {
    if (poly.vertices.size() != 3)
      return ::testing::AssertionFailure() << "non-triangle polygon";
    for (int k = 0; k < 3; ++k) {
      const int a = poly.vertices[k], b = poly.vertices[(k + 1) % 3];
      if (a < 0 || b < 0 || static_cast<std::size_t>(a) >= nv || static_cast<std::size_t>(b) >= nv)
        return ::testing::AssertionFailure() << "index out of range";
      if (a == b)
        return ::testing::AssertionFailure() << "degenerate triangle";
      ++directed[{a, b}];
    }
  }
  for (const auto& [edge, count] : directed) {
    if (count != 1)
      return ::testing::AssertionFailure()
             << "edge " << edge.first << "-" << edge.second << " used " << count << " times";
    const auto rev = directed.find({edge.second, edge.first});
    if (rev == directed.end() || rev->second != 1)
      return ::testing::AssertionFailure()
             << "edge " << edge.first << "-" << edge.second << " has no opposite";
  }
  return ::testing::AssertionSuccess();
}

std::size_t undirectedEdges(const pcl::PolygonMesh& mesh) {
  std::set<std::pair<int, int>> edges;
  for (const auto& poly : mesh.polygons)
    for (std::size_t k = 0; k < poly.vertices.size(); ++k) {
      const int a = poly.vertices[k], b = poly.vertices[(k + 1) % poly.vertices.size()];
      edges.emplace(std::min(a, b), std::max(a, b));
    }
  return edges.size();
}

long euler(const pcl::PolygonMesh& mesh) {
  return static_cast<long>(mesh.cloud.width * mesh.cloud.height) -
         static_cast<long>(undirectedEdges(mesh)) + static_cast<long>(mesh.polygons.size());
}

/** Divergence theorem: sum over triangles of p0 . (p1 x p2) / 6; positive for outward winding. */
double signedVolume(const pcl::PolygonMesh& mesh) {
  const auto v = verticesOf(mesh);
  double vol = 0.0;
  for (const auto& poly : mesh.polygons)
    vol += v[poly.vertices[0]].dot(v[poly.vertices[1]].cross(v[poly.vertices[2]])) / 6.0;
  return vol;
}

/** No two vertices at the same place: the mesh shares vertices rather than being a soup. */
bool verticesUnique(const pcl::PolygonMesh& mesh) {
  std::set<std::tuple<float, float, float>> seen;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(mesh.cloud, cloud);
  for (const auto& p : cloud)
    if (!seen.emplace(p.x, p.y, p.z).second)
      return false;
  return true;
}

/** Smallest distance from c to the plane of any triangle: the radius of a ball the (convex)
 * mesh contains. */
double inradius(const pcl::PolygonMesh& mesh, const Eigen::Vector3d& c) {
  const auto v = verticesOf(mesh);
  double r = 1e300;
  for (const auto& poly : mesh.polygons) {
    const Eigen::Vector3d a = v[poly.vertices[0]], b = v[poly.vertices[1]], d = v[poly.vertices[2]];
    const Eigen::Vector3d n = (b - a).cross(d - a).normalized();
    r = std::min(r, std::abs(n.dot(c - a)));
  }
  return r;
}

} // namespace

TEST(Primitives, BoxAreaVolumeTopology) {
  const Eigen::Vector3f lo(-0.5f, 1.f, 2.f), hi(0.5f, 3.f, 5.f); // 1 x 2 x 3
  const auto box = prim::makeBox(lo, hi);
  EXPECT_EQ(box.cloud.width * box.cloud.height, 8u);
  EXPECT_EQ(box.polygons.size(), 12u);
  EXPECT_TRUE(closedAndOriented(box));
  EXPECT_TRUE(verticesUnique(box));
  EXPECT_EQ(euler(box), 2);
  EXPECT_NEAR(prim::surfaceArea(box), 2.0 * (1 * 2 + 2 * 3 + 3 * 1), 1e-5);
  EXPECT_NEAR(signedVolume(box), 6.0, 1e-5);
}

TEST(Primitives, BoxShellIsTwoSpheresEnclosingACavity) {
  const Eigen::Vector3f lo(0.f, 0.f, 0.f), hi(2.f, 3.f, 4.f);
  const float wall = 0.25f;
  const auto shell = prim::makeBoxShell(lo, hi, wall);
  EXPECT_TRUE(closedAndOriented(shell));
  EXPECT_TRUE(verticesUnique(shell));
  EXPECT_EQ(euler(shell), 4);
  const double outer_area = 2.0 * (2 * 3 + 3 * 4 + 4 * 2);
  const double inner_area = 2.0 * (1.5 * 2.5 + 2.5 * 3.5 + 3.5 * 1.5);
  EXPECT_NEAR(prim::surfaceArea(shell), outer_area + inner_area, 1e-4);
  // The solid is the wall: outer volume minus the cavity (the inner surface winds inwards).
  EXPECT_NEAR(signedVolume(shell), 24.0 - 1.5 * 2.5 * 3.5, 1e-4);
  EXPECT_TRUE(prim::makeBoxShell(lo, hi, 1.0f).polygons.empty()); // no cavity left
  EXPECT_TRUE(prim::makeBoxShell(lo, hi, 0.f).polygons.empty());
}

TEST(Primitives, SphereIsClosedAndConvergesToTheFormula) {
  const Eigen::Vector3f c(1.f, -2.f, 0.5f);
  const double r = 0.7;
  double previous_error = 1e300;
  for (int s = 0; s <= 4; ++s) {
    const auto sphere = prim::makeSphere(c, static_cast<float>(r), s);
    EXPECT_EQ(sphere.polygons.size(), 20u * (1u << (2 * s)));
    EXPECT_TRUE(closedAndOriented(sphere));
    EXPECT_TRUE(verticesUnique(sphere));
    EXPECT_EQ(euler(sphere), 2);
    for (const auto& v : verticesOf(sphere))
      EXPECT_NEAR((v - c.cast<double>()).norm(), r, 1e-6);
    // Convex and between the inscribed ball and the circumscribed one (its vertices are on the
    // sphere), so its area and volume lie between theirs.
    const double ri = inradius(sphere, c.cast<double>());
    const double area = prim::surfaceArea(sphere), vol = signedVolume(sphere);
    EXPECT_LE(area, 4 * kPi * r * r);
    EXPECT_GE(area, 4 * kPi * ri * ri);
    EXPECT_LE(vol, 4.0 / 3.0 * kPi * r * r * r);
    EXPECT_GE(vol, 4.0 / 3.0 * kPi * ri * ri * ri);
    const double error = 1.0 - area / (4 * kPi * r * r);
    EXPECT_LT(error, previous_error * 0.35) << "subdivision " << s; // O(h^2): ~4x per level
    previous_error = error;
  }
  const auto default_sphere = prim::makeSphere(c, static_cast<float>(r));
  EXPECT_NEAR(prim::surfaceArea(default_sphere), 4 * kPi * r * r, 0.01 * 4 * kPi * r * r);
  EXPECT_TRUE(prim::makeSphere(c, 0.f).polygons.empty());
  EXPECT_TRUE(prim::makeSphere(c, 1.f, -1).polygons.empty());
}

TEST(Primitives, CylinderMatchesPrismAndCircleFormulas) {
  const Eigen::Vector3f base(0.2f, 0.1f, -0.3f);
  const Eigen::Vector3f axis = Eigen::Vector3f(1.f, 2.f, 2.f).normalized();
  const double r = 0.4, h = 1.5;
  const int n = 48;
  const auto cyl = prim::makeCylinder(base, axis, static_cast<float>(r), static_cast<float>(h), n);
  EXPECT_TRUE(closedAndOriented(cyl));
  EXPECT_TRUE(verticesUnique(cyl));
  EXPECT_EQ(euler(cyl), 2);
  // The regular n-gon prism inscribed in the cylinder, exactly.
  const double side = n * 2 * r * std::sin(kPi / n) * h;
  const double cap = 0.5 * n * r * r * std::sin(2 * kPi / n);
  EXPECT_NEAR(prim::surfaceArea(cyl), side + 2 * cap, 1e-4);
  EXPECT_NEAR(signedVolume(cyl), cap * h, 1e-4);
  // It contains the cylinder of radius r cos(pi/n) and is inside that of radius r.
  const auto area = [h](double rho) { return 2 * kPi * rho * h + 2 * kPi * rho * rho; };
  const double ri = r * std::cos(kPi / n);
  EXPECT_LE(prim::surfaceArea(cyl), area(r));
  EXPECT_GE(prim::surfaceArea(cyl), area(ri));
  EXPECT_LE(signedVolume(cyl), kPi * r * r * h);
  EXPECT_GE(signedVolume(cyl), kPi * ri * ri * h);
  // Every rim vertex is at distance r from the axis line, between the two cap planes.
  const auto v = verticesOf(cyl);
  const Eigen::Vector3d b = base.cast<double>(), a = axis.cast<double>();
  for (const auto& p : v) {
    const double along = (p - b).dot(a);
    const double radial = ((p - b) - along * a).norm();
    EXPECT_TRUE(std::abs(radial - r) < 1e-5 || radial < 1e-5);
    EXPECT_TRUE(std::abs(along) < 1e-5 || std::abs(along - h) < 1e-5);
  }
}

TEST(Primitives, UncappedCylinderIsAnOpenAnnulus) {
  const int n = 24;
  const auto open =
      prim::makeCylinder(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ(), 1.f, 2.f, n, false);
  EXPECT_FALSE(closedAndOriented(open));
  EXPECT_EQ(euler(open), 0);
  EXPECT_NEAR(prim::surfaceArea(open), n * 2 * std::sin(kPi / n) * 2.0, 1e-4);
}

TEST(Primitives, TubeIsAClosedGenusOneSolid) {
  const double ri = 0.3, ro = 0.5, h = 1.2;
  const int n = 64;
  const auto tube =
      prim::makeTube(Eigen::Vector3f(0.f, 0.f, 1.f), Eigen::Vector3f::UnitX(),
                     static_cast<float>(ri), static_cast<float>(ro), static_cast<float>(h), n);
  EXPECT_TRUE(closedAndOriented(tube));
  EXPECT_TRUE(verticesUnique(tube));
  EXPECT_EQ(euler(tube), 0);
  // Inscribed polygons on both walls and annuli, exactly.
  const double chord = 2 * std::sin(kPi / n), wedge = 0.5 * std::sin(2 * kPi / n);
  const double exact_area = n * chord * (ro + ri) * h + 2 * n * wedge * (ro * ro - ri * ri);
  EXPECT_NEAR(prim::surfaceArea(tube), exact_area, 1e-4);
  EXPECT_NEAR(signedVolume(tube), n * wedge * (ro * ro - ri * ri) * h, 1e-4);
  // And the continuous formulas within the O((pi/n)^2) discretisation error.
  const double area = 2 * kPi * (ro + ri) * h + 2 * kPi * (ro * ro - ri * ri);
  const double tol = std::pow(2 * kPi / n, 2) / 6; // 1 - sin(x)/x <= x^2/6, x = 2 pi / n
  EXPECT_NEAR(prim::surfaceArea(tube) / area, 1.0, tol);
  EXPECT_NEAR(signedVolume(tube) / (kPi * (ro * ro - ri * ri) * h), 1.0, tol);
  EXPECT_TRUE(prim::makeTube(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ(), 0.5f, 0.5f, 1.f)
                  .polygons.empty());
}

TEST(Primitives, TorusIsAClosedGenusOneSurfaceNearTheFormula) {
  const Eigen::Vector3f c(0.5f, 0.5f, 0.5f);
  const Eigen::Vector3f axis = Eigen::Vector3f(0.f, 1.f, 1.f).normalized();
  const double R = 1.0, r = 0.25;
  double previous_error = 1e300;
  for (int refine = 1; refine <= 2; ++refine) {
    const auto torus = prim::makeTorus(c, axis, static_cast<float>(R), static_cast<float>(r),
                                       48 * refine, 24 * refine);
    EXPECT_TRUE(closedAndOriented(torus));
    EXPECT_TRUE(verticesUnique(torus));
    EXPECT_EQ(euler(torus), 0);
    // Every vertex is at distance r from the core circle.
    const Eigen::Vector3d cc = c.cast<double>(), a = axis.cast<double>();
    for (const auto& p : verticesOf(torus)) {
      const double along = (p - cc).dot(a);
      const double radial = ((p - cc) - along * a).norm();
      EXPECT_NEAR(std::hypot(radial - R, along), r, 1e-5);
    }
    const double area = prim::surfaceArea(torus), vol = signedVolume(torus);
    const double exact_area = 4 * kPi * kPi * R * r, exact_vol = 2 * kPi * kPi * R * r * r;
    // Chords fall short of arcs by sin(x)/x >= 1 - x^2/6, x = pi/segments, in each direction
    // (the quads' slant between rings of different radius adds a term of the same order, hence
    // the 1.5); the inscribed polygons' areas (cross-section, and the swept centroid path) by
    // the same with x = 2 pi/segments.
    const double n = 48.0 * refine, m = 24.0 * refine;
    const double tol = (std::pow(kPi / n, 2) + std::pow(kPi / m, 2)) / 6;
    const double vol_tol = (std::pow(2 * kPi / n, 2) + std::pow(2 * kPi / m, 2)) / 6;
    EXPECT_LT(area, exact_area);
    EXPECT_GT(area / exact_area, 1.0 - 1.5 * tol);
    EXPECT_GT(vol, 0.0);
    EXPECT_LT(vol, exact_vol);
    EXPECT_GT(vol / exact_vol, 1.0 - 1.1 * vol_tol);
    const double error = 1.0 - area / exact_area;
    EXPECT_LT(error, previous_error * 0.3);
    previous_error = error;
  }
  EXPECT_TRUE(prim::makeTorus(c, axis, 0.2f, 0.3f).polygons.empty());
  EXPECT_TRUE(prim::makeTorus(c, Eigen::Vector3f::Zero(), 1.f, 0.3f).polygons.empty());
}

TEST(Primitives, MergeConcatenatesAndReindexes) {
  const auto box = prim::makeBox(Eigen::Vector3f(-3, -3, -3), Eigen::Vector3f(-2, -2, -2));
  const auto torus = prim::makeTorus(Eigen::Vector3f::Zero(), Eigen::Vector3f::UnitZ(), 1.f, 0.2f);
  const auto tube =
      prim::makeTube(Eigen::Vector3f(3, 0, 0), Eigen::Vector3f::UnitZ(), 0.2f, 0.4f, 1.f);
  const auto merged = prim::merge({box, torus, tube});
  EXPECT_EQ(merged.cloud.width * merged.cloud.height,
            box.cloud.width + torus.cloud.width + tube.cloud.width);
  EXPECT_EQ(merged.polygons.size(),
            box.polygons.size() + torus.polygons.size() + tube.polygons.size());
  EXPECT_TRUE(closedAndOriented(merged));
  EXPECT_EQ(euler(merged), 2 + 0 + 0);
  EXPECT_NEAR(prim::surfaceArea(merged),
              prim::surfaceArea(box) + prim::surfaceArea(torus) + prim::surfaceArea(tube), 1e-4);
  EXPECT_NEAR(signedVolume(merged), signedVolume(box) + signedVolume(torus) + signedVolume(tube),
              1e-4);
  EXPECT_TRUE(prim::merge({}).polygons.empty());
}

TEST(Primitives, FlipTurnsASolidIntoTheWallOfACavity) {
  // A closed can: a capped 48-gon prism with a smaller one flipped inside it. The solid is the
  // wall, so its volume is the difference of the two prisms' (n/2) r^2 sin(2 pi / n) h.
  const int n = 48;
  const auto outer =
      prim::makeCylinder(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f::UnitZ(), 1.f, 2.f, n, true);
  const auto inner =
      prim::makeCylinder(Eigen::Vector3f(0, 0, 0.5f), Eigen::Vector3f::UnitZ(), 0.5f, 1.f, n, true);
  const auto can = prim::merge({outer, prim::flip(inner)});
  EXPECT_TRUE(closedAndOriented(can));
  EXPECT_EQ(euler(can), 4); // two spheres
  const double prism = 0.5 * n * std::sin(2 * kPi / n);
  EXPECT_NEAR(signedVolume(can), prism * (1.0 * 2.0 - 0.25 * 1.0), 1e-5);
  EXPECT_NEAR(prim::surfaceArea(can), prim::surfaceArea(outer) + prim::surfaceArea(inner), 1e-5);

  // Alone, a flipped box has the box's volume negated; flipping twice gives the mesh back.
  const auto box = prim::makeBox(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 2, 3));
  EXPECT_NEAR(signedVolume(prim::flip(box)), -6.0, 1e-5);
  const auto twice = prim::flip(prim::flip(box));
  ASSERT_EQ(twice.polygons.size(), box.polygons.size());
  for (std::size_t i = 0; i < box.polygons.size(); ++i)
    EXPECT_EQ(twice.polygons[i].vertices, box.polygons[i].vertices);
}

TEST(Primitives, TransformKeepsAreaVolumeAndOutwardWinding) {
  const auto box = prim::makeBox(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 2, 3));
  Eigen::Affine3f rigid = Eigen::Affine3f::Identity();
  rigid.translate(Eigen::Vector3f(5, -1, 2));
  rigid.rotate(Eigen::AngleAxisf(0.7f, Eigen::Vector3f(1, 1, 0).normalized()));
  const auto moved = prim::transform(box, rigid);
  EXPECT_TRUE(closedAndOriented(moved));
  EXPECT_NEAR(prim::surfaceArea(moved), 22.0, 1e-4);
  EXPECT_NEAR(signedVolume(moved), 6.0, 1e-4);

  // A mirror would wind triangles inwards; transform() reverses them back.
  Eigen::Affine3f mirror = Eigen::Affine3f(Eigen::Scaling(Eigen::Vector3f(-1.f, 1.f, 1.f)));
  const auto mirrored = prim::transform(box, mirror);
  EXPECT_TRUE(closedAndOriented(mirrored));
  EXPECT_NEAR(signedVolume(mirrored), 6.0, 1e-4);

  // Uniform scale s: area s^2, volume s^3.
  const auto scaled = prim::transform(box, Eigen::Affine3f(Eigen::Scaling(2.f)));
  EXPECT_NEAR(prim::surfaceArea(scaled), 88.0, 1e-3);
  EXPECT_NEAR(signedVolume(scaled), 48.0, 1e-3);
}

TEST(Primitives, SurfaceAreaFanTriangulatesPolygons) {
  // A unit square as one quad, and a regular hexagon of side 1 as one polygon.
  pcl::PointCloud<pcl::PointXYZ> pts;
  pts.push_back({0, 0, 0});
  pts.push_back({1, 0, 0});
  pts.push_back({1, 1, 0});
  pts.push_back({0, 1, 0});
  for (int k = 0; k < 6; ++k)
    pts.push_back({static_cast<float>(5 + std::cos(k * kPi / 3)),
                   static_cast<float>(std::sin(k * kPi / 3)), 0.f});
  pcl::PolygonMesh mesh;
  pcl::toPCLPointCloud2(pts, mesh.cloud);
  pcl::Vertices quad, hex, bad;
  quad.vertices = {0, 1, 2, 3};
  hex.vertices = {4, 5, 6, 7, 8, 9};
  bad.vertices = {0, 1, 99}; // out of range: skipped, not a crash
  mesh.polygons = {quad, hex, bad};
  EXPECT_NEAR(prim::surfaceArea(mesh), 1.0 + 1.5 * std::sqrt(3.0), 1e-5);
  EXPECT_EQ(prim::surfaceArea(pcl::PolygonMesh()), 0.0);
}
