#include "registration_fixtures.h"
#include "test_paths.h"

#include <pcl/common/io.h>
#include <pcl/common/transforms.h>
#include <pcl/features/fpfh.h>
#include <pcl/ibs/filters/mesh_sampling.h>
#include <pcl/io/vtk_lib_io.h>
#include <pcl/search/kdtree.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pcl_ibs_test {
namespace {

using Features = pcl::PointCloud<pcl::FPFHSignature33>;

/** A dense sampling of the bunny with normals, the surface FPFH is computed on. */
const pcl::PointCloud<pcl::PointNormal>::ConstPtr& denseBunny() {
  static const pcl::PointCloud<pcl::PointNormal>::ConstPtr dense(
      new pcl::PointCloud<pcl::PointNormal>(sampleWithNormals(bunnyMesh(), 4000, 99)));
  return dense;
}

/** FPFH of the dense surface, computed once. */
const Features& denseFPFH() {
  static const Features features = [] {
    pcl::FPFHEstimation<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> fpfh;
    fpfh.setInputCloud(denseBunny());
    fpfh.setInputNormals(denseBunny());
    fpfh.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
    fpfh.setRadiusSearch(0.1f * diameterOf(*denseBunny()));
    Features out;
    fpfh.compute(out);
    return out;
  }();
  return features;
}

/** The feature at each of `at` (points in the bunny's own frame): the FPFH of the nearest dense
 * surface point. */
Features fpfhAt(const pcl::PointCloud<pcl::PointNormal>& at) {
  static const auto tree = [] {
    auto t = pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>();
    t->setInputCloud(denseBunny());
    return t;
  }();
  Features out;
  pcl::Indices nn;
  std::vector<float> sqr;
  for (const auto& p : at) {
    tree->nearestKSearch(p, 1, nn, sqr);
    out.push_back(denseFPFH()[nn[0]]);
  }
  return out;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr xyzOf(const pcl::PointCloud<pcl::PointNormal>& in) {
  auto out = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::copyPointCloud(in, *out);
  return out;
}

} // namespace

const pcl::PolygonMesh& bunnyMesh() {
  static const pcl::PolygonMesh mesh = [] {
    pcl::PolygonMesh m;
    // (test_paths.h needs the test executables' definitions; the data root is the support's too)
    const std::string path = pcl_ibs_test::dataDir() + "/meshes/classic/stanford-bunny.obj";
    if (pcl::io::loadPolygonFile(path, m) == 0 || m.polygons.empty())
      throw std::runtime_error("cannot load " + path);
    return m;
  }();
  return mesh;
}

pcl::PointCloud<pcl::PointNormal> sampleWithNormals(const pcl::PolygonMesh& mesh, std::size_t n,
                                                    unsigned seed) {
  pcl::ibs::MeshSampling sampling;
  sampling.setInputMesh(pcl::make_shared<pcl::PolygonMesh>(mesh));
  sampling.setTargetSamples(n);
  sampling.setSeed(seed);
  pcl::PointCloud<pcl::PointXYZ> points;
  std::vector<std::uint32_t> polygon;
  if (!sampling.filter(points, polygon))
    throw std::runtime_error("mesh sampling failed");
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  pcl::PointCloud<pcl::PointNormal> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const auto& v = mesh.polygons[polygon[i]].vertices;
    const Eigen::Vector3f a = vertices[v[0]].getVector3fMap(), b = vertices[v[1]].getVector3fMap(),
                          c = vertices[v[2]].getVector3fMap();
    pcl::PointNormal p;
    p.getVector3fMap() = points[i].getVector3fMap();
    p.getNormalVector3fMap() = (b - a).cross(c - a).normalized();
    out.push_back(p);
  }
  return out;
}

float diameterOf(const pcl::PointCloud<pcl::PointNormal>& cloud) {
  Eigen::AlignedBox3f box;
  for (const auto& p : cloud)
    box.extend(p.getVector3fMap());
  return box.diagonal().norm();
}

Eigen::Matrix4f randomSimilarity(std::mt19937& rng, float min_scale, float max_scale,
                                 float max_translation) {
  std::normal_distribution<float> gauss;
  const Eigen::Quaternionf q =
      Eigen::Quaternionf(gauss(rng), gauss(rng), gauss(rng), gauss(rng)).normalized();
  std::uniform_real_distribution<float> log_scale(std::log(min_scale), std::log(max_scale));
  std::uniform_real_distribution<float> shift(-max_translation, max_translation);
  Eigen::Matrix4f t = Eigen::Matrix4f::Identity();
  t.topLeftCorner<3, 3>() = std::exp(log_scale(rng)) * q.toRotationMatrix();
  t.topRightCorner<3, 1>() = Eigen::Vector3f(shift(rng), shift(rng), shift(rng));
  return t;
}

std::vector<bool> belowRandomPlane(const pcl::PointCloud<pcl::PointNormal>& cloud, float fraction,
                                   std::mt19937& rng) {
  std::normal_distribution<float> gauss;
  const Eigen::Vector3f normal = Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)).normalized();
  std::vector<float> heights;
  for (const auto& p : cloud)
    heights.push_back(normal.dot(p.getVector3fMap()));
  std::vector<float> sorted = heights;
  const auto at = static_cast<std::size_t>(fraction * (sorted.size() - 1));
  std::nth_element(sorted.begin(), sorted.begin() + at, sorted.end());
  std::vector<bool> below(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i)
    below[i] = heights[i] <= sorted[at];
  return below;
}

double placementRms(const pcl::PointCloud<pcl::PointXYZ>& cloud, std::size_t n,
                    const Eigen::Matrix4f& found, const Eigen::Matrix4f& truth) {
  double sum = 0.;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector4f p = cloud[i].getVector4fMap();
    sum += (found * p - truth * p).head<3>().squaredNorm();
  }
  return n ? std::sqrt(sum / n) : 0.;
}

double scaleOf(const Eigen::Matrix4f& t) {
  return std::cbrt(std::abs(t.topLeftCorner<3, 3>().determinant()));
}

double rotationErrorDeg(const Eigen::Matrix4f& a, const Eigen::Matrix4f& b) {
  const Eigen::Matrix3d ra = a.topLeftCorner<3, 3>().cast<double>() / scaleOf(a);
  const Eigen::Matrix3d rb = b.topLeftCorner<3, 3>().cast<double>() / scaleOf(b);
  return Eigen::AngleAxisd(ra.transpose() * rb).angle() * 180.0 / M_PI;
}

BunnyTrial makeBunnyTrial(unsigned seed, std::size_t source_samples) {
  std::mt19937 rng(seed);
  BunnyTrial trial;
  const auto target = sampleWithNormals(bunnyMesh(), 200, 2 * seed + 1);
  const auto all = sampleWithNormals(bunnyMesh(), source_samples, 2 * seed + 2);
  const float diameter = diameterOf(target);
  trial.target = xyzOf(target);
  trial.diameter = diameter;
  trial.target_features = fpfhAt(target);

  std::normal_distribution<float> gauss;
  const std::vector<bool> part_of = belowRandomPlane(all, 0.7f, rng);
  pcl::PointCloud<pcl::PointNormal> part, feature_points;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (part_of[i]) {
      auto p = all[i];
      feature_points.push_back(p);
      p.getVector3fMap() += 0.003f * diameter * Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng));
      part.push_back(p);
    }
  trial.true_points = part.size();
  Eigen::AlignedBox3f box;
  for (const auto& p : target)
    box.extend(p.getVector3fMap());
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  std::uniform_int_distribution<std::size_t> any_point(0, denseBunny()->size() - 1);
  const std::size_t outliers = part.size() / 4; // 20 % of the source
  for (std::size_t i = 0; i < outliers; ++i) {
    pcl::PointNormal p;
    p.getVector3fMap() =
        box.min() + box.sizes().cwiseProduct(Eigen::Vector3f(unit(rng), unit(rng), unit(rng)));
    part.push_back(p);
    feature_points.push_back((*denseBunny())[any_point(rng)]);
  }
  trial.source_features = fpfhAt(feature_points);

  const Eigen::Matrix4f move = randomSimilarity(rng, 0.5f, 2.f, diameter);
  trial.source = xyzOf(part);
  pcl::transformPointCloud(*trial.source, *trial.source, move);
  trial.truth = move.inverse();
  return trial;
}

double placementError(const BunnyTrial& trial, const Eigen::Matrix4f& found) {
  return placementRms(*trial.source, trial.true_points, found, trial.truth);
}

pcl::ibs::GeometricHashingRegistration<pcl::PointXYZ, pcl::PointXYZ>::Ptr
bunnyHashing(const BunnyTrial& trial) {
  auto reg =
      pcl::make_shared<pcl::ibs::GeometricHashingRegistration<pcl::PointXYZ, pcl::PointXYZ>>();
  reg->setInputSource(trial.source);
  reg->setInputTarget(trial.target);
  reg->setSourceFeatures(trial.source_features);
  reg->setTargetFeatures(trial.target_features);
  reg->setFeatureDistanceThreshold(kBunnyFeatureDistance);
  reg->setSeed(7);
  return reg;
}

const pcl::ibs::ObjectSurface& bunnySurface() {
  static const auto surface = pcl::ibs::ObjectSurface::fromMesh(bunnyMesh());
  return *surface;
}

DistanceTrial makeDistanceTrial(unsigned seed, float max_deg, float max_shift,
                                float outlier_fraction) {
  using Cloud = pcl::PointCloud<pcl::PointXYZ>;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  std::normal_distribution<float> gauss;
  const auto surface = sampleWithNormals(bunnyMesh(), 240, seed);
  DistanceTrial trial;
  trial.diameter = diameterOf(surface);
  const std::vector<bool> part_of = belowRandomPlane(surface, 0.6f, rng);
  Cloud object_frame;
  for (std::size_t i = 0; i < surface.size(); ++i)
    if (part_of[i]) {
      const Eigen::Vector3f q = surface[i].getVector3fMap() + (0.02f + 0.1f * unit(rng)) *
                                                                  trial.diameter *
                                                                  surface[i].getNormalVector3fMap();
      object_frame.push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
      trial.original.push_back(bunnySurface().nearest(q).distance);
    }
  trial.true_points = object_frame.size();
  const auto outliers = static_cast<std::size_t>(outlier_fraction * trial.true_points);
  for (std::size_t i = 0; i < outliers; ++i) {
    object_frame.push_back(object_frame[i]);
    trial.original.push_back(0.15f * trial.diameter * unit(rng));
  }

  trial.truth = randomSimilarity(rng, 0.5f, 2.f, trial.diameter);
  trial.source = pcl::make_shared<Cloud>();
  pcl::transformPointCloud(object_frame, *trial.source, Eigen::Matrix4f(trial.truth.inverse()));
  const float s = static_cast<float>(scaleOf(trial.truth));
  for (float& d : trial.original)
    d /= s;

  const Eigen::Vector3f axis = Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)).normalized();
  const Eigen::Vector3f centre = bunnySurface().bounds().center();
  Eigen::Affine3f perturb = Eigen::Translation3f(centre) *
                            Eigen::AngleAxisf(max_deg * unit(rng) * float(M_PI) / 180.f, axis) *
                            Eigen::Translation3f(-centre);
  const Eigen::Vector3f shift = Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)).normalized();
  perturb.pretranslate(max_shift * unit(rng) * trial.diameter * shift);
  trial.guess = perturb.matrix() * trial.truth;
  return trial;
}

double placementError(const DistanceTrial& trial, const Eigen::Matrix4f& found) {
  return placementRms(*trial.source, trial.true_points, found, trial.truth) / trial.diameter;
}

} // namespace pcl_ibs_test
