// docs/scf.md's SCF snippet, verbatim between the snippet comments (test_readme_snippets checks
// that), then the consumer's check of what it returns where the answer is known.
// <snippet:scf>
#include <pcl/ibs/features/scf.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <stdexcept>
#include <vector>

using Signatures = pcl::PointCloud<pcl::ibs::SCFSignature>;

// The shape coverage feature of query points around an object: 400 rays per point (B = 10),
// the thesis's |a_lm| for l < 4.
Signatures shapeCoverage(const pcl::PolygonMesh& object,
                         const pcl::PointCloud<pcl::PointXYZ>::Ptr& points) {
  pcl::ibs::SCFEstimation<pcl::PointXYZ> scf;
  if (!scf.setSurfaceMesh(object)) // or setSurfaceCloud(scan), setRayCaster(shared caster)
    throw std::runtime_error(scf.getFailureReason());
  scf.setInputCloud(points);
  Signatures signatures;
  scf.compute(signatures); // signatures[i] describes (*points)[i]
  return signatures;
}

// The query point whose surroundings look most like those of `probe`, by its SCF.
int mostSimilar(const Signatures::Ptr& signatures, const pcl::ibs::SCFSignature& probe) {
  pcl::KdTreeFLANN<pcl::ibs::SCFSignature> tree; // all 10 dimensions
  tree.setInputCloud(signatures);
  std::vector<int> nearest(1);
  std::vector<float> squared_distance(1);
  tree.nearestKSearch(probe, 1, nearest, squared_distance);
  return nearest[0];
}
// </snippet:scf>

#include <pcl/ibs/primitives.h>

#include <cmath>
#include <cstdio>

// At the centre of a closed sphere every ray sees the wall at the radius: VDF = 1 everywhere, so
// a_00 = sqrt(4 pi) and the rest vanish; points elsewhere are told apart from it by their SCF.
bool readmeScfWorks() {
  const auto sphere = pcl::ibs::primitives::makeSphere({0.f, 0.f, 0.f}, 1.f, 5);
  auto points = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const float x : {0.f, 0.5f, 0.8f, 2.f})
    points->push_back(pcl::PointXYZ(x, 0.f, 0.f));
  const auto signatures = std::make_shared<Signatures>(shapeCoverage(sphere, points));
  const float a00 = (*signatures)[0].histogram[0], expected = 2.f * std::sqrt(3.14159265f);
  const int found = mostSimilar(signatures, (*signatures)[2]);
  std::printf("consumer: SCF at the sphere's centre a_00 = %.4f (sqrt(4 pi) = %.4f), the point "
              "most like point 2 is %d\n",
              a00, expected, found);
  return signatures->size() == 4 && std::abs(a00 - expected) < 2e-3f * expected && found == 2;
}
