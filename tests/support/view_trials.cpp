#include "view_trials.h"
#include "test_paths.h"

#include "registration_fixtures.h"

#include <pcl/common/transforms.h>
#include <pcl/features/fpfh_omp.h>
#include <pcl/features/normal_3d_omp.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/io/vtk_lib_io.h>
#include <pcl/search/kdtree.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <mutex>
#include <random>
#include <stdexcept>

namespace pcl_ibs_test {

const pcl::PolygonMesh& sharedMesh(const std::string& relative_path) {
  static std::map<std::string, pcl::PolygonMesh> meshes;
  static std::mutex guard;
  const std::lock_guard<std::mutex> lock(guard);
  auto it = meshes.find(relative_path);
  if (it == meshes.end()) {
    pcl::PolygonMesh m;
    const std::string path = pcl_ibs_test::dataDir() + "/meshes/" + relative_path;
    if (pcl::io::loadPolygonFile(path, m) == 0 || m.polygons.empty())
      throw std::runtime_error("cannot load " + path);
    it = meshes.emplace(relative_path, std::move(m)).first;
  }
  return it->second;
}

float diagonalOf(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  Eigen::AlignedBox3f box;
  for (const auto& p : cloud)
    box.extend(p.getVector3fMap());
  return box.diagonal().norm();
}

DescribedCloud describe(const pcl::PointCloud<pcl::PointXYZ>& raw, float leaf,
                        const Eigen::Vector3f& viewpoint, bool outward) {
  DescribedCloud out;
  out.leaf = leaf;
  auto filtered = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(raw.makeShared());
  grid.setLeafSize(leaf, leaf, leaf);
  grid.filter(*filtered);

  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::PointNormal> normals;
  normals.setInputCloud(filtered);
  normals.setRadiusSearch(2.f * leaf);
  normals.setViewPoint(viewpoint.x(), viewpoint.y(), viewpoint.z());
  auto with_normals = pcl::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  normals.compute(*with_normals);
  // Points whose radius held too few neighbours get NaN normals: a user drops them.
  out.points = pcl::make_shared<pcl::PointCloud<pcl::PointNormal>>();
  for (std::size_t i = 0; i < filtered->size(); ++i) {
    pcl::PointNormal p = (*with_normals)[i];
    p.getVector3fMap() = (*filtered)[i].getVector3fMap();
    if (!p.getNormalVector3fMap().allFinite())
      continue;
    if (outward)
      p.getNormalVector3fMap() *= -1.f;
    out.points->push_back(p);
  }

  pcl::FPFHEstimationOMP<pcl::PointNormal, pcl::PointNormal, pcl::FPFHSignature33> fpfh;
  fpfh.setInputCloud(out.points);
  fpfh.setInputNormals(out.points);
  fpfh.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointNormal>>());
  fpfh.setRadiusSearch(5.f * leaf);
  out.features = pcl::make_shared<pcl::PointCloud<pcl::FPFHSignature33>>();
  fpfh.compute(*out.features);
  return out;
}

ViewTrial makeViewTrial(const pcl::PolygonMesh& mesh, unsigned seed,
                        const ViewTrialOptions& options) {
  std::mt19937 rng(seed);
  std::normal_distribution<float> gauss;
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  ViewTrial trial;

  // The model: the whole surface, in its own frame.
  const auto model = sampleWithNormals(mesh, options.surface_samples, 3 * seed + 1);
  pcl::PointCloud<pcl::PointXYZ> model_points;
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  for (const auto& p : model) {
    model_points.push_back(pcl::PointXYZ(p.x, p.y, p.z));
    centroid += p.getVector3fMap();
  }
  centroid /= static_cast<float>(model.size());
  trial.diagonal = diagonalOf(model_points);
  const float target_leaf = trial.diagonal / options.voxels_per_diagonal;
  // Normals toward the centroid, then flipped: outward on a closed, roughly convex model.
  trial.target = describe(model_points, target_leaf, centroid, true);

  // The scan: an independent sampling, the seen_fraction of it nearest a sensor looking along a
  // random direction (the side a scan sees; by position, not by mesh normals, whose winding the
  // furniture meshes mix).
  const auto scan = sampleWithNormals(mesh, options.surface_samples, 3 * seed + 2);
  const Eigen::Vector3f view = Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)).normalized();
  std::vector<float> facing;
  for (const auto& p : scan)
    facing.push_back((p.getVector3fMap() - centroid).dot(view));
  std::vector<float> sorted = facing;
  const auto cut = static_cast<std::size_t>((1.f - options.seen_fraction) * (sorted.size() - 1));
  std::nth_element(sorted.begin(), sorted.begin() + cut, sorted.end());
  pcl::PointCloud<pcl::PointXYZ> seen;
  for (std::size_t i = 0; i < scan.size(); ++i)
    if (facing[i] >= sorted[cut]) {
      trial.seen_centroid += scan[i].getVector3fMap();
      const Eigen::Vector3f q =
          scan[i].getVector3fMap() +
          options.noise * trial.diagonal * Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng));
      seen.push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
    }
  trial.seen_centroid /= static_cast<float>(seen.size());
  Eigen::AlignedBox3f box;
  for (const auto& p : seen)
    box.extend(p.getVector3fMap());
  const auto outliers = static_cast<std::size_t>(options.outlier_fraction * seen.size());
  for (std::size_t i = 0; i < outliers; ++i) {
    const Eigen::Vector3f q =
        box.min() + box.sizes().cwiseProduct(Eigen::Vector3f(unit(rng), unit(rng), unit(rng)));
    seen.push_back(pcl::PointXYZ(q.x(), q.y(), q.z()));
  }
  const Eigen::Matrix4f move =
      randomSimilarity(rng, options.min_scale, options.max_scale, trial.diagonal);
  pcl::PointCloud<pcl::PointXYZ> moved;
  pcl::transformPointCloud(seen, moved, move);
  trial.truth = move.inverse();
  const Eigen::Vector3f sensor =
      (move * (trial.seen_centroid + 3.f * trial.diagonal * view).homogeneous()).head<3>();
  trial.known_unit = options.min_scale == 1.f && options.max_scale == 1.f;
  const float source_leaf =
      trial.known_unit ? target_leaf : diagonalOf(moved) / options.voxels_per_diagonal;
  trial.source = describe(moved, source_leaf, sensor, false);
  return trial;
}

PoseError poseError(const ViewTrial& trial, const Eigen::Matrix4f& found) {
  PoseError e;
  e.rotation_deg = rotationErrorDeg(found, trial.truth);
  e.scale_ratio = scaleOf(found) / scaleOf(trial.truth);
  const Eigen::Vector4f c = trial.truth.inverse() * trial.seen_centroid.homogeneous();
  e.translation = ((found * c).head<3>() - trial.seen_centroid).norm() / trial.target.leaf;
  return e;
}

void setUpForFeaturesOfEachCloud(
    pcl::ibs::GeometricHashingRegistration<pcl::PointNormal, pcl::PointNormal>& reg) {
  reg.setFeatureNeighbours(5);
  reg.setSeededCandidates(5);
  reg.setFeatureGatedVerification(false);
  reg.setCoverageScore(true);
  reg.setBasisNeighbours(200);
  reg.setShapeTolerance(0.1f);
  reg.setMaximumIterations(2000);
  reg.setVerifiedCandidates(12);
}

} // namespace pcl_ibs_test
