// The PCL contracts of the descriptor estimators and their signature point types, exercised the
// way PCL's own tests exercise pcl::VFHEstimation (test/features/test_pfh_estimation.cpp): one
// output point, setIndices equal to describing the extracted subset, NaN + is_dense = false for
// a set that cannot be described, PCD round trips, and pcl::KdTreeFLANN over descriptors of
// scenes whose relation is known from their construction.
#include "canonical_scenes.h"
#include "ibs_fixtures.h"
#include "scratch_dir.h"
#include "test_paths.h"

#include <pcl/ibs/features/ibs_histograms.h>
#include <pcl/ibs/features/ibs_shape.h>
#include <pcl/ibs/features/relation_descriptor.h>
#include <pcl/ibs/features/signature_types.h>
#include <pcl/ibs/filters/ibs_importance_sampling.h>

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <sstream>
#include <type_traits>

namespace {

using pcl::ibs::IBSSample;
using SampleCloud = pcl::PointCloud<IBSSample>;
using pcl::ibs::RelationSignature274;

IBSSample sample(const Eigen::Vector3f& p, const Eigen::Vector3f& n, float distance) {
  IBSSample s;
  s.getVector3fMap() = p;
  s.getNormalVector3fMap() = n;
  s.data_n[3] = 0.f;
  s.label_a = 1;
  s.label_b = 2;
  s.weight = 1.f;
  s.distance = distance;
  return s;
}

/** Two parts that differ in every descriptor: a curved sheet (indices [0, 150), normals mostly
 * up, distances around 0.1) and a vertical plane (the rest: normals along x, distance 0.4). */
SampleCloud::Ptr twoPartCloud() {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  auto c = std::make_shared<SampleCloud>();
  for (int k = 0; k < 150; ++k) {
    const float x = u(rng), y = u(rng);
    const Eigen::Vector3f n(-0.6f * std::cos(3 * x), 0.3f * y, 1.f);
    c->push_back(sample(Eigen::Vector3f(x, y, 0.2f * std::sin(3 * x)), n.normalized(),
                        0.1f + 0.05f * u(rng)));
  }
  for (int k = 0; k < 80; ++k)
    c->push_back(sample(Eigen::Vector3f(2.f, u(rng), u(rng)), Eigen::Vector3f::UnitX(), 0.4f));
  c->width = static_cast<std::uint32_t>(c->size());
  c->height = 1;
  return c;
}

template <typename Signature>
std::vector<float> values(const Signature& s) {
  return std::vector<float>(s.histogram, s.histogram + Signature::descriptorSize());
}

bool sameBits(const std::vector<float>& a, const std::vector<float>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

/** An estimator of each kind, set up on `cloud`; the relation one needs the labels and range. */
template <typename Estimator>
void prepare(Estimator& est, const SampleCloud::ConstPtr& cloud) {
  est.setInputCloud(cloud);
}
void prepare(pcl::ibs::IBSDistanceEstimation<IBSSample>& est, const SampleCloud::ConstPtr& cloud) {
  est.setInputCloud(cloud);
  est.setMaxDistance(0.5f);
}
void prepare(pcl::ibs::RelationDescriptorEstimation& est, const SampleCloud::ConstPtr& cloud) {
  est.setInputCloud(cloud);
  est.setLabels(1, 2);
  est.setDiagonal(1.f);
}

template <typename Estimator>
class WholeSetContract : public ::testing::Test {};
using Estimators = ::testing::Types<
    pcl::ibs::IBSShapeEstimation<IBSSample>, pcl::ibs::IBSDirectionEstimation<IBSSample>,
    pcl::ibs::IBSDistanceEstimation<IBSSample>, pcl::ibs::RelationDescriptorEstimation>;
TYPED_TEST_SUITE(WholeSetContract, Estimators);

TYPED_TEST(WholeSetContract, OnePointAndSetIndicesEqualsTheExtractedSubset) {
  const auto cloud = twoPartCloud();
  auto sheet = std::make_shared<pcl::Indices>();
  for (int k = 0; k < 150; k += 2) // every other sample of the sheet, none of the plane
    sheet->push_back(k);

  TypeParam whole;
  prepare(whole, cloud);
  typename TypeParam::PointCloudOut all;
  whole.compute(all);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all.width, 1u);
  EXPECT_EQ(all.height, 1u);

  TypeParam restricted;
  prepare(restricted, cloud);
  restricted.setIndices(sheet);
  typename TypeParam::PointCloudOut by_indices;
  restricted.compute(by_indices);
  ASSERT_EQ(by_indices.size(), 1u);

  // The independent route: copy the subset out, describe all of it.
  auto subset = std::make_shared<SampleCloud>();
  pcl::copyPointCloud(*cloud, *sheet, *subset);
  TypeParam extracted;
  prepare(extracted, subset);
  typename TypeParam::PointCloudOut by_copy;
  extracted.compute(by_copy);
  ASSERT_EQ(by_copy.size(), 1u);

  EXPECT_TRUE(sameBits(values(by_indices[0]), values(by_copy[0])));
  EXPECT_FALSE(sameBits(values(by_indices[0]), values(all[0])))
      << "the plane must change the descriptor, or the indices test nothing";
  // Every part but Betti and DIS (no IBS or objects given: NaN by contract) is finite.
  constexpr bool is_relation =
      std::is_same<TypeParam, pcl::ibs::RelationDescriptorEstimation>::value;
  EXPECT_EQ(by_copy.is_dense, !is_relation);
}

TYPED_TEST(WholeSetContract, NoInputGivesEmptyOutputAndAReason) {
  TypeParam est;
  typename TypeParam::PointCloudOut out;
  out.resize(3);
  est.compute(out);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(out.width * out.height, 0u);
  EXPECT_FALSE(est.getFailureReason().empty());

  prepare(est, std::make_shared<SampleCloud>()); // empty cloud
  est.compute(out);
  EXPECT_TRUE(out.empty());
}

TYPED_TEST(WholeSetContract, ASetThatCannotBeDescribedIsNaNAndNotDense) {
  // Five copies of one sample with a zero normal and a negative distance: no pair feature, no
  // normal, no distance, and (for the relation) no Betti or DIS either.
  auto degenerate = std::make_shared<SampleCloud>();
  for (int k = 0; k < 5; ++k)
    degenerate->push_back(sample(Eigen::Vector3f(1, 2, 3), Eigen::Vector3f::Zero(), -1.f));
  TypeParam est;
  prepare(est, degenerate);
  typename TypeParam::PointCloudOut out;
  est.compute(out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_FALSE(out.is_dense);
  for (float v : values(out[0]))
    EXPECT_TRUE(std::isnan(v));
  EXPECT_FALSE(est.getFailureReason().empty());
}

TEST(DISContract, OnePointAndSetIndicesRestrictTheReferenceObject) {
  // Object a: a unit cube's corners plus a far point at z = 10; b: the cube 3 higher. Without
  // the far point (indices) a's box centre is at z = 0.5 and b's at 3.5: height 3, as for the
  // copied subset; with it a's box spans z in [0, 10], centre 5: height 1.5.
  auto a = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int k = 0; k < 8; ++k)
    a->push_back(pcl::PointXYZ(k & 1, (k >> 1) & 1, (k >> 2) & 1));
  auto b = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : *a)
    b->push_back(pcl::PointXYZ(p.x, p.y, p.z + 3.f));
  a->push_back(pcl::PointXYZ(0.5f, 0.5f, 10.f));
  auto cube = std::make_shared<pcl::Indices>(pcl::Indices{0, 1, 2, 3, 4, 5, 6, 7});
  pcl::ibs::DISEstimation<pcl::PointXYZ> dis;
  dis.setInputObjects(a, b);
  pcl::PointCloud<pcl::ibs::DISSignature2> all, by_indices, by_copy;
  dis.compute(all);
  dis.setIndices(cube);
  dis.compute(by_indices);
  auto subset = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pcl::copyPointCloud(*a, *cube, *subset);
  pcl::ibs::DISEstimation<pcl::PointXYZ> copied;
  copied.setInputObjects(subset, b);
  copied.compute(by_copy);
  ASSERT_EQ(all.size(), 1u);
  ASSERT_EQ(by_indices.size(), 1u);
  ASSERT_EQ(by_copy.size(), 1u);
  EXPECT_TRUE(sameBits(values(by_indices[0]), values(by_copy[0])));
  EXPECT_FLOAT_EQ(by_indices[0].histogram[0], 3.f);
  EXPECT_FLOAT_EQ(all[0].histogram[0], 1.5f);
  EXPECT_TRUE(all.is_dense);
}

// ----------------------------------------------------------------------------------------------
// Point types

template <typename Signature>
class SignatureType : public ::testing::Test {};
using Signatures =
    ::testing::Types<pcl::ibs::IBSShapeSignature250, pcl::ibs::IBSDirectionSignature10,
                     pcl::ibs::IBSDistanceSignature10, pcl::ibs::DISSignature2,
                     pcl::ibs::SCFSignature, RelationSignature274>;
TYPED_TEST_SUITE(SignatureType, Signatures);

TYPED_TEST(SignatureType, KdTreesSeeEveryDimension) {
  const pcl::DefaultPointRepresentation<TypeParam> representation;
  EXPECT_EQ(representation.getNumberOfDimensions(), TypeParam::descriptorSize());
  const auto fields = pcl::getFields<TypeParam>();
  ASSERT_EQ(fields.size(), 1u);
  EXPECT_EQ(fields[0].count, static_cast<pcl::uindex_t>(TypeParam::descriptorSize()));
  // Two points that differ only in the last float must be apart in the representation.
  TypeParam a, b;
  b.histogram[TypeParam::descriptorSize() - 1] = 1.f;
  std::vector<float> va(TypeParam::descriptorSize()), vb(TypeParam::descriptorSize());
  representation.vectorize(a, va);
  representation.vectorize(b, vb);
  EXPECT_NE(va, vb);
}

TYPED_TEST(SignatureType, PCDRoundTripKeepsEveryFloat) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  pcl::PointCloud<TypeParam> cloud;
  for (int p = 0; p < 4; ++p) {
    TypeParam s;
    for (int k = 0; k < TypeParam::descriptorSize(); ++k)
      s.histogram[k] = u(rng) * std::pow(10.f, static_cast<float>(k % 9 - 4));
    cloud.push_back(s);
  }
  cloud[1].histogram[0] = std::numeric_limits<float>::quiet_NaN(); // an undescribed point
  cloud.is_dense = false;
  pcl_ibs_test::ScratchDir dir("pcl_ibs_signature_pcd");
  for (bool compressed : {false, true}) {
    const std::string file = (dir.path() / "sig.pcd").string();
    ASSERT_EQ(compressed ? pcl::io::savePCDFileBinaryCompressed(file, cloud)
                         : pcl::io::savePCDFileBinary(file, cloud),
              0);
    pcl::PointCloud<TypeParam> loaded;
    ASSERT_EQ(pcl::io::loadPCDFile(file, loaded), 0);
    ASSERT_EQ(loaded.size(), cloud.size());
    for (std::size_t p = 0; p < cloud.size(); ++p)
      EXPECT_TRUE(sameBits(values(loaded[p]), values(cloud[p]))) << "point " << p;
  }
}

TYPED_TEST(SignatureType, PrintsEveryValueAsPclSignaturesDo) {
  TypeParam s;
  s.histogram[0] = 0.5f;
  s.histogram[TypeParam::descriptorSize() - 1] = 2.f;
  std::ostringstream os;
  os << s;
  const std::string text = os.str();
  EXPECT_EQ(text.rfind("(0.5, ", 0), 0u) << text.substr(0, 20);
  EXPECT_EQ(text.substr(text.size() - 4), ", 2)");
  EXPECT_EQ(std::count(text.begin(), text.end(), ','), TypeParam::descriptorSize() - 1);
}

TEST(RelationSignature, PartsViewRoundTripAndFeatureSetsAreSlices) {
  RelationSignature274 s;
  for (int k = 0; k < RelationSignature274::descriptorSize(); ++k)
    s.histogram[k] = static_cast<float>(k);
  const auto d = pcl::ibs::toRelationDescriptor(s, 3, 4);
  EXPECT_EQ(d.reference, 3u);
  EXPECT_EQ(d.other, 4u);
  EXPECT_EQ(d.direction.front(), 250.f);
  EXPECT_EQ(d.distance.front(), 260.f);
  EXPECT_EQ(d.betti, (std::vector<float>{270.f, 271.f}));
  EXPECT_EQ(d.dis, (std::vector<float>{272.f, 273.f}));
  RelationSignature274 back;
  ASSERT_TRUE(pcl::ibs::toSignature(d, back));
  EXPECT_TRUE(sameBits(values(back), values(s)));
  using FS = pcl::ibs::FeatureSet;
  for (FS set : {FS::P, FS::PDI, FS::PDD, FS::PDDB, FS::DIS}) {
    const auto slice = pcl::ibs::featureSetSlice(set);
    const std::vector<float> expected(s.histogram + slice.offset,
                                      s.histogram + slice.offset + slice.size);
    EXPECT_EQ(pcl::ibs::concatenate(d, set), expected) << pcl::ibs::toString(set);
  }
  auto short_part = d;
  short_part.direction.pop_back();
  EXPECT_FALSE(pcl::ibs::toSignature(short_part, back));
  EXPECT_TRUE(std::isnan(back.histogram[RelationSignature274::kDirectionOffset]));
}

// ----------------------------------------------------------------------------------------------
// A database of relation descriptors searched with pcl::KdTreeFLANN

/** The relation of object 1 w.r.t. object 2 of a scene: IBS, importance samples, the Feature. */
RelationSignature274 relationOf(const pcl::ibs::Scene& scene, unsigned seed) {
  const auto r = pcl_ibs_test::sceneIBS(scene, 500, seed, 4);
  auto ibs = std::make_shared<const pcl::ibs::IBSMesh>(r.ibs);
  pcl::ibs::IBSImportanceSampling sampling;
  sampling.setInputIBS(ibs);
  sampling.setInputSamples(r.samples);
  sampling.setReferenceObject(1);
  sampling.setOtherObject(2);
  sampling.setTargetSamples(300);
  sampling.setSeed(seed);
  auto samples = std::make_shared<SampleCloud>();
  EXPECT_TRUE(sampling.filter(*samples));
  auto a = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  auto b = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : *r.samples)
    (p.label == 1 ? a : b)->push_back(pcl::PointXYZ(p.x, p.y, p.z));
  pcl::ibs::RelationDescriptorEstimation relation;
  relation.setInputCloud(samples);
  relation.setIBS(ibs);
  relation.setObjects(a, b);
  relation.setLabels(1, 2);
  relation.setUpAxis(scene.up);
  pcl::PointCloud<RelationSignature274> out;
  relation.compute(out);
  EXPECT_EQ(out.size(), 1u);
  EXPECT_TRUE(out.is_dense) << relation.getFailureReason();
  return out.empty() ? RelationSignature274() : out[0];
}

TEST(RelationDatabase, NearestNeighbourIsItselfAndTheMovedResampledSceneFindsItsOriginal) {
  // The canonical scenes differ in topology (Betti numbers) and in how the objects face each
  // other. A scene turned about the up axis and moved, then sampled with another seed, is the
  // same relation: every part of the descriptor is invariant to that motion (shape: rigid;
  // direction: measured from up; distance, Betti, DIS: metric), so only sampling noise separates
  // it from its original, much less than what separates two different scenes.
  const auto scenes = pcl_ibs_test::allCanonicalScenes();
  ASSERT_GE(scenes.size(), 4u);
  pcl_ibs_test::ScratchDir dir("pcl_ibs_relation_database");
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    pcl::PointCloud<RelationSignature274> one;
    one.push_back(relationOf(scenes[i].scene, 1));
    ASSERT_EQ(pcl::io::savePCDFileBinary((dir.path() / (std::to_string(i) + ".pcd")).string(), one),
              0);
  }
  auto database = std::make_shared<pcl::PointCloud<RelationSignature274>>();
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    pcl::PointCloud<RelationSignature274> one;
    ASSERT_EQ(pcl::io::loadPCDFile((dir.path() / (std::to_string(i) + ".pcd")).string(), one), 0);
    *database += one;
  }
  pcl::KdTreeFLANN<RelationSignature274> tree;
  tree.setInputCloud(database);
  ASSERT_EQ(tree.getInputCloud()->size(), scenes.size());

  const Eigen::Affine3f motion =
      Eigen::Translation3f(0.7f, -1.2f, 0.3f) * Eigen::AngleAxisf(0.9f, Eigen::Vector3f::UnitZ());
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    ASSERT_TRUE(scenes[i].scene.up.isApprox(Eigen::Vector3f::UnitZ())) << scenes[i].name;
    pcl::Indices nearest(1);
    std::vector<float> squared(1);
    ASSERT_EQ(tree.nearestKSearch((*database)[i], 1, nearest, squared), 1);
    EXPECT_EQ(nearest[0], static_cast<int>(i)) << scenes[i].name;
    EXPECT_EQ(squared[0], 0.f);

    const RelationSignature274 moved =
        relationOf(pcl_ibs_test::transformed(scenes[i].scene, motion), 2);
    ASSERT_EQ(tree.nearestKSearch(moved, 2, nearest, squared), 2);
    EXPECT_EQ(nearest[0], static_cast<int>(i))
        << scenes[i].name << " moved was nearest to " << scenes[nearest[0]].name;
    EXPECT_GT(squared[0], 0.f) << "resampled: not bit-identical";
    EXPECT_LT(squared[0], 0.5f * squared[1]) << scenes[i].name << ": the original must be clearly "
                                             << "nearer than any other scene";
  }
}

} // namespace
