// The frame of two oriented points (oriented_pair.h): what a similarity must leave unchanged
// (the pair angles) and what pairToPair must reproduce (the similarity itself), on pairs whose
// image under a known similarity is computed independently of the frame code.
#include <pcl/ibs/registration/oriented_pair.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <random>

namespace {

struct Similarity {
  float scale;
  Eigen::Matrix3f rotation;
  Eigen::Vector3f translation;
  Eigen::Vector3f point(const Eigen::Vector3f& p) const {
    return scale * rotation * p + translation;
  }
};

Similarity randomSimilarity(std::mt19937& rng) {
  std::normal_distribution<float> gauss;
  std::uniform_real_distribution<float> scale(0.3f, 3.f);
  const Eigen::Quaternionf q(gauss(rng), gauss(rng), gauss(rng), gauss(rng));
  return {scale(rng), q.normalized().toRotationMatrix(),
          Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng))};
}

} // namespace

TEST(OrientedPair, AnglesSurviveASimilarityAndPairToPairRecoversIt) {
  std::mt19937 rng(11);
  std::normal_distribution<float> gauss;
  int checked = 0;
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3f p(gauss(rng), gauss(rng), gauss(rng)),
        q(gauss(rng), gauss(rng), gauss(rng));
    const Eigen::Vector3f np = Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)).normalized(),
                          nq = Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)).normalized();
    pcl::ibs::OrientedPair a;
    if (!pcl::ibs::makeOrientedPair(0, 1, p, np, q, nq, a))
      continue; // normals along the pair: no frame, checked below
    const Similarity s = randomSimilarity(rng);
    pcl::ibs::OrientedPair b;
    ASSERT_TRUE(pcl::ibs::makeOrientedPair(0, 1, s.point(p), s.rotation * np, s.point(q),
                                           s.rotation * nq, b));
    EXPECT_LT((a.angles - b.angles).cwiseAbs().maxCoeff(), 1e-4f);
    EXPECT_TRUE(pcl::ibs::similarPairs(a, b, 1e-3f));
    EXPECT_NEAR(b.length / a.length, s.scale, 1e-3f * s.scale);
    const Eigen::Matrix4f t = pcl::ibs::pairToPair(a, b);
    // Any point, not only the pair's, goes where the similarity takes it.
    const Eigen::Vector3f x(gauss(rng), gauss(rng), gauss(rng));
    const Eigen::Vector3f mapped = t.topLeftCorner<3, 3>() * x + t.topRightCorner<3, 1>();
    EXPECT_LT((mapped - s.point(x)).norm(), 1e-3f * (1.f + s.point(x).norm()));
    ++checked;
  }
  EXPECT_GT(checked, 150); // most random pairs have a frame
}

TEST(OrientedPair, RefusesPairsWithoutAFrame) {
  pcl::ibs::OrientedPair pair;
  const Eigen::Vector3f o(0, 0, 0), x(1, 0, 0), z(0, 0, 1);
  EXPECT_FALSE(pcl::ibs::makeOrientedPair(0, 1, o, z, o, z, pair));  // coincident points
  EXPECT_FALSE(pcl::ibs::makeOrientedPair(0, 1, o, x, x, x, pair));  // normals along the pair
  EXPECT_FALSE(pcl::ibs::makeOrientedPair(0, 1, o, z, x, -z, pair)); // normals cancel across it
  const Eigen::Vector3f nan(std::nanf(""), 0, 0);
  EXPECT_FALSE(pcl::ibs::makeOrientedPair(0, 1, o, nan, x, z, pair));
  EXPECT_TRUE(pcl::ibs::makeOrientedPair(0, 1, o, z, x, z, pair));
}
