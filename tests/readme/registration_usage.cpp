// docs/registration.md's registration snippet, verbatim between the snippet comments, then a
// check of what it returns on shapes whose answer is known from their construction.
// tests/consumer compiles and runs this file against the installed package.
// <snippet:registration>
#include <pcl/common/io.h>
#include <pcl/ibs/point_types.h>
#include <pcl/ibs/registration/distance_field_icp.h>
#include <pcl/ibs/registration/geometric_hashing.h>

#include <stdexcept>
#include <vector>

using Cloud = pcl::PointCloud<pcl::PointXYZ>;

// Where `part` (a partial copy of `whole` at any position, orientation and scale) lies on
// `whole`: geometric hashing, votes only between points whose features (any type with a
// pcl::PointRepresentation: SCF, FPFH, ...) are closer than `feature_distance`.
template <typename Feature>
Eigen::Matrix4f locatePart(const Cloud::ConstPtr& part,
                           const pcl::PointCloud<Feature>& part_features,
                           const Cloud::ConstPtr& whole,
                           const pcl::PointCloud<Feature>& whole_features, float feature_distance) {
  pcl::ibs::GeometricHashingRegistration<pcl::PointXYZ, pcl::PointXYZ> hashing;
  hashing.setInputSource(part);
  hashing.setInputTarget(whole); // hashed once, reused while the target is the same
  hashing.setSourceFeatures(part_features);
  hashing.setTargetFeatures(whole_features);
  hashing.setFeatureDistanceThreshold(feature_distance);
  hashing.setSeed(1); // the sampled bases: same seed, same result
  Cloud aligned;
  hashing.align(aligned); // `part` moved onto `whole`
  if (!hashing.hasConverged())
    throw std::runtime_error(hashing.getLastError());
  return hashing.getFinalTransformation(); // rotation, uniform scale, translation
}

// Refines a pose of IBS samples next to a new object so each keeps the distance it had from the
// example's object (thesis 6.4.2), from a guess such as locatePart's (its scale is kept).
Eigen::Matrix4f keepDistances(const pcl::PointCloud<pcl::ibs::IBSSample>& samples,
                              const pcl::PolygonMesh& object, const Eigen::Matrix4f& guess,
                              double& mean_distance_error) {
  auto points = pcl::make_shared<Cloud>();
  pcl::copyPointCloud(samples, *points);
  std::vector<float> distances; // d_original
  for (const auto& s : samples)
    distances.push_back(s.distance);
  pcl::ibs::DistanceFieldICP<pcl::PointXYZ, pcl::PointXYZ> icp;
  icp.setInputSource(points);
  icp.setOriginalDistances(distances);
  icp.setInputTargetMesh(object); // exact point-triangle distances
  Cloud aligned;
  icp.align(aligned, guess);
  if (!icp.hasConverged())
    throw std::runtime_error(icp.getLastError());
  mean_distance_error = icp.getMeanDistanceError(); // getDistanceFieldError(): their sum (eq. 6.2)
  return icp.getFinalTransformation();
}
// </snippet:registration>

#include <pcl/common/transforms.h>
#include <pcl/ibs/primitives.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace {

// An L of two boxes: no rotation maps it onto itself, so its pose is unique.
const Eigen::AlignedBox3f kBoxes[2] = {
    Eigen::AlignedBox3f(Eigen::Vector3f(0.f, 0.f, 0.f), Eigen::Vector3f(2.f, 1.f, 0.5f)),
    Eigen::AlignedBox3f(Eigen::Vector3f(0.f, 0.f, 0.5f), Eigen::Vector3f(0.6f, 1.f, 1.5f))};

/** Distance from q (outside the L) to it: the nearer box's, in closed form. */
float distanceToL(const Eigen::Vector3f& q) {
  float d = std::numeric_limits<float>::infinity();
  for (const auto& box : kBoxes)
    d = std::min(d, box.exteriorDistance(q));
  return d;
}

/** n random points on the L's surface (faces of either box, those inside the other dropped). */
Cloud::Ptr surfacePoints(std::size_t n, std::mt19937& rng) {
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  auto out = pcl::make_shared<Cloud>();
  while (out->size() < n) {
    const auto& box = kBoxes[unit(rng) < 0.6f ? 0 : 1];
    Eigen::Vector3f p =
        box.min() + box.sizes().cwiseProduct(Eigen::Vector3f(unit(rng), unit(rng), unit(rng)));
    const int axis = static_cast<int>(3 * unit(rng)) % 3;
    p[axis] = unit(rng) < 0.5f ? box.min()[axis] : box.max()[axis];
    if (distanceToL(p + 1e-3f * (p - box.center()).normalized()) > 0.f) // on the outside
      out->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  return out;
}

/** A feature that depends only on where a point is on the L (its distance from the L's centre
 * over the L's size), so it is the same for both clouds whatever their pose and scale. */
pcl::PointCloud<pcl::FPFHSignature33> featuresOf(const Cloud& l_frame_points) {
  pcl::PointCloud<pcl::FPFHSignature33> out;
  for (const auto& p : l_frame_points) {
    pcl::FPFHSignature33 f;
    std::fill(std::begin(f.histogram), std::end(f.histogram), 0.f);
    f.histogram[0] = 100.f * (p.getVector3fMap() - Eigen::Vector3f(0.7f, 0.5f, 0.5f)).norm();
    out.push_back(f);
  }
  return out;
}

double placementError(const Cloud& points, const Eigen::Matrix4f& a, const Eigen::Matrix4f& b) {
  double worst = 0.;
  for (const auto& p : points)
    worst = std::max<double>(worst, (a * p.getVector4fMap() - b * p.getVector4fMap()).norm());
  return worst;
}

} // namespace

bool readmeRegistrationWorks() try {
  std::mt19937 rng(3);
  // locatePart: the 70 % of a second sampling with x < 1.2, rotated 70 degrees, scaled 1.8 and
  // moved; it must come back onto the L (largest misplacement under 5 % of the L's 2.6 size).
  const Cloud::Ptr whole = surfacePoints(300, rng);
  const Cloud::Ptr second = surfacePoints(300, rng);
  Cloud::Ptr part = pcl::make_shared<Cloud>();
  for (const auto& p : *second)
    if (p.x < 1.2f)
      part->push_back(p);
  const auto part_features = featuresOf(*part);
  Eigen::Affine3f move = Eigen::Translation3f(3.f, -1.f, 2.f) *
                         Eigen::AngleAxisf(1.2f, Eigen::Vector3f(1.f, 2.f, 0.5f).normalized()) *
                         Eigen::Scaling(1.8f);
  pcl::transformPointCloud(*part, *part, move);
  const Eigen::Matrix4f located = locatePart(part, part_features, whole, featuresOf(*whole), 5.f);
  const double located_error = placementError(*part, located, move.inverse().matrix());

  // keepDistances: IBS samples 0.1-0.4 off the L (distance in closed form), the guess the true
  // pose (scale 0.5) turned by 8 degrees; it must find the pose again (error under 1 %).
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  auto samples = pcl::make_shared<pcl::PointCloud<pcl::ibs::IBSSample>>();
  while (samples->size() < 200) {
    const Eigen::Vector3f q(-0.4f + 2.8f * unit(rng), -0.4f + 1.8f * unit(rng),
                            -0.4f + 2.3f * unit(rng));
    const float d = distanceToL(q);
    if (d < 0.1f || d > 0.4f)
      continue;
    pcl::ibs::IBSSample s{};
    s.x = q.x();
    s.y = q.y();
    s.z = q.z();
    s.distance = 2.f * d; // in the samples' frame, twice the L's scale
    samples->push_back(s);
  }
  const Eigen::Affine3f truth(Eigen::Scaling(0.5f));
  pcl::transformPointCloud(*samples, *samples, Eigen::Affine3f(truth.inverse()));
  const Eigen::Affine3f guess =
      Eigen::AngleAxisf(0.14f, Eigen::Vector3f(0.3f, 1.f, 0.2f).normalized()) * truth;
  const pcl::PolygonMesh l_mesh = pcl::ibs::primitives::merge(
      {pcl::ibs::primitives::makeBox(kBoxes[0].min(), kBoxes[0].max()),
       pcl::ibs::primitives::makeBox(kBoxes[1].min(), kBoxes[1].max())});
  double mean_error = 0.;
  const Eigen::Matrix4f kept = keepDistances(*samples, l_mesh, guess.matrix(), mean_error);
  Cloud sample_points;
  pcl::copyPointCloud(*samples, sample_points);
  const double kept_error = placementError(sample_points, kept, truth.matrix());

  std::printf("consumer: registration snippet: part located within %.4f (L size 2.6), distances "
              "kept within %.5f (mean distance error %.6f)\n",
              located_error, kept_error, mean_error);
  return located_error < 0.13 && kept_error < 0.026;
} catch (const std::exception& e) {
  std::printf("consumer: registration snippet failed: %s\n", e.what());
  return false;
}
