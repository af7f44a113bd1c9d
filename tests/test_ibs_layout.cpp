// The layout part (features/ibs_layout.h): known samples land in known zone x direction and
// distance bins; on a real IBS it tells a box under a table top from the same box under a hole
// cut in the top (the cutout hard group of the honest benchmark); and it is opt-in: without it
// the descriptors are those of thesis 3.4 bit for bit, with it no other part changes.
#include <pcl/ibs/analysis/relation_extraction.h>
#include <pcl/ibs/features/ibs_layout.h>
#include <pcl/ibs/features/relation_descriptor.h>
#include <pcl/ibs/primitives.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numeric>

namespace {

using pcl::ibs::IBSSample;
namespace prim = pcl::ibs::primitives;

IBSSample sample(float z, const Eigen::Vector3f& normal, float distance) {
  IBSSample s;
  s.x = 0.3f;
  s.y = -0.2f;
  s.z = z;
  s.normal_x = normal.x();
  s.normal_y = normal.y();
  s.normal_z = normal.z();
  s.distance = distance;
  return s;
}

int zoneBin(int zone, int direction) {
  return zone * pcl::ibs::kLayoutDirectionBins + direction;
}
int distanceBin(int k) {
  return pcl::ibs::kLayoutZones * pcl::ibs::kLayoutDirectionBins + k;
}

TEST(IBSLayout, KnownSamplesLandInKnownBins) {
  // Reference object spans heights [0, 1]; distance range 1.
  pcl::PointCloud<IBSSample> samples;
  samples.push_back(sample(1.5f, {0, 0, -2}, 0.25f)); // above, reference below it: theta = pi
  samples.push_back(sample(-0.5f, {0, 0, 1}, 0.05f)); // below, reference above: theta = 0
  samples.push_back(sample(0.5f, {1, 0, 0}, 0.95f));  // beside, horizontal: theta = pi / 2
  samples.push_back(sample(0.5f, {0, 1, 0}, 3.0f));   // beside; beyond the range: last bin
  std::vector<float> h;
  ASSERT_TRUE(pcl::ibs::ibsLayoutHistogram(samples, Eigen::Vector3f::UnitZ(), 0.f, 1.f, 1.f, h));
  ASSERT_EQ(h.size(), static_cast<std::size_t>(pcl::ibs::kLayoutSize));
  EXPECT_FLOAT_EQ(h[zoneBin(2, 4)], 0.25f);
  EXPECT_FLOAT_EQ(h[zoneBin(0, 0)], 0.25f);
  EXPECT_FLOAT_EQ(h[zoneBin(1, 2)], 0.5f);
  EXPECT_FLOAT_EQ(h[distanceBin(1)], 0.25f);
  EXPECT_FLOAT_EQ(h[distanceBin(0)], 0.25f);
  EXPECT_FLOAT_EQ(h[distanceBin(4)], 0.5f);
  // Each half sums to 1.
  const float zones = std::accumulate(h.begin(), h.begin() + distanceBin(0), 0.f);
  const float distances = std::accumulate(h.begin() + distanceBin(0), h.end(), 0.f);
  EXPECT_NEAR(zones, 1.f, 1e-6f);
  EXPECT_NEAR(distances, 1.f, 1e-6f);
}

TEST(IBSLayout, UpAxisIsAParameter) {
  // The same sample, up = +x: its height 0.3 is above an extent [-1, 0.2], and its normal
  // (-1, 0, 0) points against up.
  pcl::PointCloud<IBSSample> samples;
  samples.push_back(sample(5.f, {-1, 0, 0}, 0.1f));
  std::vector<float> h;
  ASSERT_TRUE(pcl::ibs::ibsLayoutHistogram(samples, Eigen::Vector3f::UnitX(), -1.f, 0.2f, 1.f, h));
  EXPECT_FLOAT_EQ(h[zoneBin(2, 4)], 1.f);
}

TEST(IBSLayout, BadSamplesAreSkippedAndBadInputRefused) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  pcl::PointCloud<IBSSample> samples;
  samples.push_back(sample(nan, {0, 0, 1}, 0.1f));
  samples.push_back(sample(0.5f, {0, 0, 0}, 0.1f));
  samples.push_back(sample(0.5f, {0, 0, 1}, nan));
  std::vector<float> h = {1.f};
  EXPECT_FALSE(pcl::ibs::ibsLayoutHistogram(samples, Eigen::Vector3f::UnitZ(), 0.f, 1.f, 1.f, h));
  EXPECT_TRUE(h.empty());
  samples.push_back(sample(2.f, {0, 0, -1}, 0.1f));
  ASSERT_TRUE(pcl::ibs::ibsLayoutHistogram(samples, Eigen::Vector3f::UnitZ(), 0.f, 1.f, 1.f, h));
  EXPECT_FLOAT_EQ(h[zoneBin(2, 4)], 1.f); // the one usable sample
  EXPECT_FALSE(pcl::ibs::ibsLayoutHistogram(samples, Eigen::Vector3f::UnitZ(), 1.f, 0.f, 1.f, h));
  EXPECT_FALSE(pcl::ibs::ibsLayoutHistogram(samples, Eigen::Vector3f::UnitZ(), 0.f, 1.f, 0.f, h));
  EXPECT_FALSE(pcl::ibs::ibsLayoutHistogram(samples, Eigen::Vector3f::Zero(), 0.f, 1.f, 1.f, h));
}

/** A 0.4 m cube on the floor under a 1.2 x 1.2 m top 0.1 m above it, on four legs; with
 * `hole`, a 0.8 x 0.8 m hole is cut in the top over the cube (the top is a frame). The two
 * objects' bounding boxes are the same either way. */
pcl::ibs::Scene boxUnderTop(bool hole) {
  using V = Eigen::Vector3f;
  const float top = 0.5f, thick = 0.05f, half = 0.6f, leg = 0.06f, h = 0.4f;
  std::vector<pcl::PolygonMesh> table;
  for (float sx : {-1.f, 1.f})
    for (float sy : {-1.f, 1.f})
      table.push_back(
          prim::makeBox(V(sx * half - (sx > 0 ? leg : 0), sy * half - (sy > 0 ? leg : 0), 0),
                        V(sx * half + (sx < 0 ? leg : 0), sy * half + (sy < 0 ? leg : 0), top)));
  if (hole) {
    const float in = 0.4f; // the hole's half width
    table.push_back(prim::makeBox(V(-half, -half, top), V(half, -in, top + thick)));
    table.push_back(prim::makeBox(V(-half, in, top), V(half, half, top + thick)));
    table.push_back(prim::makeBox(V(-half, -in, top), V(-in, in, top + thick)));
    table.push_back(prim::makeBox(V(in, -in, top), V(half, in, top + thick)));
  } else {
    table.push_back(prim::makeBox(V(-half, -half, top), V(half, half, top + thick)));
  }
  pcl::ibs::Scene scene;
  scene.up = V::UnitZ();
  pcl::ibs::SceneObject a, b;
  a.name = "a";
  a.label = 1;
  a.mesh =
      std::make_shared<pcl::PolygonMesh>(prim::makeBox(V(-h / 2, -h / 2, 0), V(h / 2, h / 2, h)));
  b.name = "b";
  b.label = 2;
  b.mesh = std::make_shared<pcl::PolygonMesh>(prim::merge(table));
  scene.objects = {a, b};
  return scene;
}

pcl::ibs::PairDescriptionParameters withLayout(std::size_t n) {
  pcl::ibs::PairDescriptionParameters p;
  p.sampling.samples_per_object = 600;
  p.relation.ibs_samples = 300;
  p.relation.layout_samples = n;
  return p;
}

/** Share of the layout's samples above the reference with the normal within 36 degrees of
 * straight down (the reference under them). */
float coveredShare(const pcl::ibs::RelationDescriptor& d) {
  return d.layout.at(zoneBin(2, pcl::ibs::kLayoutDirectionBins - 1));
}

TEST(IBSLayout, SeesTheTopOverABoxThatAHoleTakesAway) {
  // Under the solid top the IBS over the cube is a flat sheet halfway up the 0.1 m gap, normals
  // straight down: a large share of the IBS above the cube faces straight down. Under the hole
  // the nearest material above is the frame's inner edge, 0.2 m beyond the cube's edges and 0.1 m
  // up, so the IBS over the cube rises into the hole as a cap whose normals tilt towards the
  // edges (and its centre is far from both objects): that share drops.
  const auto plate = pcl::ibs::describeScenePair(boxUnderTop(false), 1, 2, withLayout(500));
  const auto frame = pcl::ibs::describeScenePair(boxUnderTop(true), 1, 2, withLayout(500));
  ASSERT_EQ(plate.layout.size(), static_cast<std::size_t>(pcl::ibs::kLayoutSize));
  ASSERT_EQ(frame.layout.size(), plate.layout.size());
  EXPECT_GT(coveredShare(plate), coveredShare(frame) + 0.1f)
      << "plate " << coveredShare(plate) << ", frame " << coveredShare(frame);
}

TEST(IBSLayout, IsOptInAndChangesNoOtherPart) {
  const pcl::ibs::Scene scene = boxUnderTop(false);
  const auto without = pcl::ibs::describeScenePair(scene, 1, 2, withLayout(0));
  const auto with = pcl::ibs::describeScenePair(scene, 1, 2, withLayout(200));
  EXPECT_TRUE(without.layout.empty());
  EXPECT_EQ(with.layout.size(), static_cast<std::size_t>(pcl::ibs::kLayoutSize));
  EXPECT_EQ(with.shape, without.shape);
  EXPECT_EQ(with.direction, without.direction);
  EXPECT_EQ(with.distance, without.distance);
  EXPECT_EQ(with.betti, without.betti);
  EXPECT_EQ(with.dis, without.dis);
  // The key of the default parameters does not name the option (caches and models made without
  // it stay valid); a model file carries it and reads it back.
  EXPECT_EQ(pcl::ibs::parametersKey(withLayout(0)).find("layout"), std::string::npos);
  const auto kv = pcl::ibs::toKeyValues(withLayout(200));
  EXPECT_EQ(kv.at("layout_samples"), "200");
  EXPECT_EQ(pcl::ibs::descriptionFromKeyValues(kv).relation.layout_samples, 200u);
}

TEST(IBSLayout, FeatureSetsPutThePartsInOrder) {
  pcl::ibs::RelationDescriptor d;
  d.shape.assign(250, 0.1f);
  d.direction.assign(10, 0.2f);
  d.distance.assign(10, 0.3f);
  d.betti = {1.f, 0.f};
  d.layout.assign(pcl::ibs::kLayoutSize, 0.4f);
  d.box.assign(16, 0.5f);
  using pcl::ibs::FeatureSet;
  for (FeatureSet set :
       {FeatureSet::PDIL, FeatureSet::PDDBL, FeatureSet::PDDBBOX, FeatureSet::PDDBLBOX}) {
    const auto v = pcl::ibs::concatenate(d, set);
    EXPECT_EQ(v.size(), pcl::ibs::featureSetSize(set)) << pcl::ibs::toString(set);
    FeatureSet parsed;
    ASSERT_TRUE(pcl::ibs::parseFeatureSet(pcl::ibs::toString(set), parsed));
    EXPECT_EQ(parsed, set);
  }
  EXPECT_EQ(pcl::ibs::featureSetSize(FeatureSet::PDIL), 280u);
  EXPECT_EQ(pcl::ibs::featureSetSize(FeatureSet::PDDBLBOX), 308u);
  const auto v = pcl::ibs::concatenate(d, FeatureSet::PDDBLBOX);
  EXPECT_FLOAT_EQ(v[271], 0.f);  // Betti b2
  EXPECT_FLOAT_EQ(v[272], 0.4f); // layout first ...
  EXPECT_FLOAT_EQ(v[292], 0.5f); // ... then the box
  // A set that needs the layout part refuses a descriptor without it.
  d.layout.clear();
  EXPECT_TRUE(pcl::ibs::concatenate(d, FeatureSet::PDDBL).empty());
  EXPECT_EQ(pcl::ibs::concatenate(d, FeatureSet::PDDBBOX).size(), 288u);
}

} // namespace
