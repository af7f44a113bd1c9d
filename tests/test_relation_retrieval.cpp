// Relationship-based retrieval (thesis 4.3): the similarity measures' own properties, the
// precision-recall bookkeeping on hand-counted lists, and retrieval on procedural scenes whose
// objects' contexts are known by construction.
#include <pcl/ibs/analysis/relation_extraction.h>
#include <pcl/ibs/analysis/relation_retrieval.h>
#include <pcl/ibs/analysis/retrieval_evaluation.h>
#include <pcl/ibs/analysis/scene_contexts.h>

#include "stacked_scenes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace {

using pcl::ibs::RelationDescriptor;
using pcl::ibs::RetrievalMeasure;
using pcl::ibs::RetrievalParameters;

/** A histogram of n bins with all its mass in bin k. */
std::vector<float> spike(std::size_t n, std::size_t k) {
  std::vector<float> h(n, 0.f);
  h[k] = 1.f;
  return h;
}

RelationDescriptor descriptor(std::size_t direction_bin, std::size_t distance_bin, float b1) {
  RelationDescriptor d;
  d.shape.assign(250, 0.f);
  d.shape[0] = 1.f; // mean histogram: all in bin 0
  d.direction = spike(10, direction_bin);
  d.distance = spike(10, distance_bin);
  d.betti = {b1, 0.f};
  d.dis = {0.1f, 0.5f};
  d.box.assign(16, 0.f);
  return d;
}

TEST(RelationSimilarity, ExtremesOfEquation45) {
  const pcl::ibs::FeatureRanges ranges{{1.f, 1.f}, std::vector<float>(16, 1.f)};
  RetrievalParameters p;
  p.weighting = pcl::ibs::PartWeighting::Fixed; // the thesis's a, b, c
  const auto f = descriptor(0, 0, 0);
  EXPECT_DOUBLE_EQ(pcl::ibs::relationSimilarity(f, f, p, ranges), 1.0);
  // Direction and distance entirely apart: d_geo = b + c = 0.9.
  const auto g = descriptor(9, 9, 0);
  EXPECT_NEAR(pcl::ibs::relationSimilarity(f, g, p, ranges), 0.1, 1e-6);
  EXPECT_NEAR(pcl::ibs::relationSimilarity(g, f, p, ranges), 0.1, 1e-6);
  // Betti numbers differ: ignored with w = 0, a veto with w = 1.
  const auto h = descriptor(0, 0, 1);
  EXPECT_DOUBLE_EQ(pcl::ibs::relationSimilarity(f, h, p, ranges), 1.0);
  p.betti_switch = 1;
  EXPECT_DOUBLE_EQ(pcl::ibs::relationSimilarity(f, h, p, ranges), 0.0);
}

TEST(RelationSimilarity, EarthMoverDirectionCostsASplitAcrossTheHalfPiEdgeByHowFarItMoves) {
  // Bins of [0, pi] 18 degrees wide: horizontal normals (a contact from the side) sit on the
  // edge between bins 4 and 5, so sampling noise alone splits them; normals straight up (a
  // contact from below) are bin 0. Direction alone (a = c = 0, b = 1): s_sr = 1 - d_dir.
  const pcl::ibs::FeatureRanges ranges{{1.f, 1.f}, std::vector<float>(16, 1.f)};
  RetrievalParameters p;
  p.weighting = pcl::ibs::PartWeighting::Fixed;
  p.a = 0.f;
  p.b = 1.f;
  p.c = 0.f;
  const auto side = descriptor(5, 0, 0), below = descriptor(0, 0, 0);
  auto split = side;
  split.direction[4] = split.direction[5] = 0.5f;
  // L1: the split is half as far as a contact from below is from one from the side.
  EXPECT_NEAR(pcl::ibs::relationSimilarity(side, split, p, ranges), 0.5, 1e-6);
  EXPECT_NEAR(pcl::ibs::relationSimilarity(side, below, p, ranges), 0.0, 1e-6);
  // Earth mover's: half the mass moved one bin of nine, against all of it five bins.
  p.direction_distance = pcl::ibs::HistogramDistance::EarthMover;
  EXPECT_NEAR(pcl::ibs::relationSimilarity(side, split, p, ranges), 1.0 - 0.5 / 9, 1e-6);
  EXPECT_NEAR(pcl::ibs::relationSimilarity(side, below, p, ranges), 1.0 - 5.0 / 9, 1e-6);
  EXPECT_NEAR(pcl::ibs::relationSimilarity(below, descriptor(9, 0, 0), p, ranges), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(pcl::ibs::relationSimilarity(split, split, p, ranges), 1.0);
}

TEST(RelationSimilarity, BaselinesUseTheDatabaseSpread) {
  const pcl::ibs::FeatureRanges ranges{{0.2f, 1.0f}, std::vector<float>(16, 1.f)};
  RetrievalParameters p;
  p.measure = RetrievalMeasure::DIS;
  auto f = descriptor(0, 0, 0), g = f;
  g.dis = {0.2f, 0.5f}; // height differs by half the spread, radial the same: 1 - 0.25
  EXPECT_NEAR(pcl::ibs::relationSimilarity(f, g, p, ranges), 0.75, 1e-6);
  RetrievalMeasure m;
  EXPECT_TRUE(pcl::ibs::parseRetrievalMeasure("BOX", m));
  EXPECT_EQ(m, RetrievalMeasure::Box);
  EXPECT_FALSE(pcl::ibs::parseRetrievalMeasure("boxes", m));
}

/** A scene of one relation per descriptor and one object per profile (indices into them). */
pcl::ibs::SceneContexts profiles(const std::vector<RelationDescriptor>& relations,
                                 const std::vector<std::vector<std::size_t>>& objects) {
  pcl::ibs::SceneContexts s;
  for (const auto& r : relations)
    s.relations.push_back({{1}, {2}, r});
  for (const auto& p : objects) {
    pcl::ibs::ObjectContext o;
    o.profile = {p};
    s.objects.push_back(o);
  }
  return s;
}

TEST(RelationKernel, PowerWeighsHowAlikeNotHowMany) {
  // f and g: directions opposite, distances equal, so s_sr(f, g) = 1 - b = 0.6.
  const auto f = descriptor(0, 0, 0), g = descriptor(9, 0, 0);
  const pcl::ibs::FeatureRanges ranges{{1.f, 1.f}, std::vector<float>(16, 1.f)};
  RetrievalParameters p;
  p.depth = 1;
  ASSERT_NEAR(pcl::ibs::relationSimilarity(f, g, p, ranges), 0.6, 1e-6);
  // Query A = {f, f} (say two cushions on it); B = {f, f, f} (the same relation, once more);
  // C = {g, g} (another relation, as many times).
  const auto s = profiles({f, g}, {{0, 0}, {0, 0, 0}, {1, 1}});
  const auto score = [&](std::size_t o) {
    return pcl::ibs::objectSimilarity(s, 0, s, o, p, ranges);
  };
  // Eq. 4.8 (p = 1): B scores 6 / 9 and C 4 x 0.6 / 4: the unlike profile of the same size is
  // within 0.07 of the like one.
  p.kernel_power = 1.0;
  EXPECT_NEAR(score(1), 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(score(2), 0.6, 1e-6);
  // s_sr^16: B keeps 2/3 (its pairs are alike, s_sr = 1), C falls to 0.6^16.
  p.kernel_power = 16.0;
  EXPECT_NEAR(score(1), 2.0 / 3.0, 1e-9);
  EXPECT_NEAR(score(2), std::pow(0.6, 16.0), 1e-6);
}

TEST(RelationKernel, BestMatchScoresAProfileByTheKindsOfRelationsNotTheirCount) {
  // The same three profiles as above: A = {f, f}, B = {f, f, f}, C = {g, g}, s_sr(f, g) = 0.6.
  const auto f = descriptor(0, 0, 0), g = descriptor(9, 0, 0);
  const pcl::ibs::FeatureRanges ranges{{1.f, 1.f}, std::vector<float>(16, 1.f)};
  RetrievalParameters p;
  p.depth = 1;
  p.kernel = pcl::ibs::ProfileKernel::BestMatch;
  const auto s = profiles({f, g}, {{0, 0}, {0, 0, 0}, {1, 1}, {0, 1}});
  const auto score = [&](std::size_t a, std::size_t b) {
    return pcl::ibs::objectSimilarity(s, a, s, b, p, ranges);
  };
  for (const double power : {1.0, 4.0}) {
    p.kernel_power = power;
    // Every relation of A has its like in B and back: 1, where the sum's normalisation gives
    // 2/3 for one relation more.
    EXPECT_NEAR(score(0, 1), 1.0, 1e-9);
    // Nothing of C is like A: each best match is s_sr(f, g)^p.
    EXPECT_NEAR(score(0, 2), std::pow(0.6, power), 1e-6);
    // D = {f, g} against A: from A's side each f finds f (1); from D's side f finds 1 and g
    // finds 0.6^p; the mean of the two sides.
    EXPECT_NEAR(score(0, 3), 0.5 * (1.0 + 0.5 * (1.0 + std::pow(0.6, power))), 1e-6);
    EXPECT_NEAR(score(3, 0), score(0, 3), 1e-12); // symmetric
  }
  pcl::ibs::ProfileKernel k;
  EXPECT_TRUE(pcl::ibs::parseProfileKernel("Match", k));
  EXPECT_EQ(k, pcl::ibs::ProfileKernel::BestMatch);
  EXPECT_TRUE(pcl::ibs::parseProfileKernel("sum", k));
  EXPECT_EQ(k, pcl::ibs::ProfileKernel::Sum);
  EXPECT_FALSE(pcl::ibs::parseProfileKernel("max", k));
}

/** A cushion (label 1) resting on a support (2) that rests on a floor (3): the cushion's
 * relation with the support, the support's with the cushion (the reverse) and with what
 * `below` describes. */
pcl::ibs::SceneContexts cushionOn(const RelationDescriptor& below) {
  pcl::ibs::SceneContexts s;
  s.relations.push_back({{1}, {2}, descriptor(0, 0, 0)}); // the cushion on its support
  s.relations.push_back({{2}, {1}, descriptor(9, 0, 0)}); // the support under the cushion
  s.relations.push_back({{2}, {3}, below});
  s.objects.push_back({1, "cushion", {{0}}});
  s.objects.push_back({2, "support", {{1, 2}}});
  s.objects.push_back({3, "floor", {}});
  return s;
}

TEST(RelationKernel, ContextTellsApartLikeRelationsWithUnlikeSupports) {
  // Three cushions whose own relation (flat, from above) is the same; the first two rest on
  // supports that relate alike to what holds them (a sofa: direction bin 5), the third on one
  // that relates otherwise (a bed: bin 2). Without context the three tie; with it the cushion
  // on the other sofa comes first.
  const std::vector<pcl::ibs::SceneContexts> database = {cushionOn(descriptor(5, 0, 0)),
                                                         cushionOn(descriptor(5, 0, 0)),
                                                         cushionOn(descriptor(2, 0, 0))};
  EXPECT_EQ(pcl::ibs::contextProfile(database[0], 0), (std::vector<std::size_t>{1, 2}));
  EXPECT_TRUE(pcl::ibs::contextProfile(database[0], 2).empty()); // no depth-1 profile
  const pcl::ibs::FeatureRanges ranges{{1.f, 1.f}, std::vector<float>(16, 1.f)};
  RetrievalParameters p;
  p.weighting = pcl::ibs::PartWeighting::Fixed;
  p.context_weight = 0.0; // the thesis's s_all
  const auto score = [&](std::size_t scene) {
    return pcl::ibs::objectSimilarity(database[0], 0, database[scene], 0, p, ranges);
  };
  EXPECT_DOUBLE_EQ(score(1), 1.0);
  EXPECT_DOUBLE_EQ(score(2), 1.0);
  p.context_weight = 0.5;
  EXPECT_DOUBLE_EQ(score(1), 1.5);
  EXPECT_LT(score(2), 1.5 - 0.1);
  EXPECT_GT(score(2), 1.0); // the reverse relation is alike, so the context is not all unlike
  const auto ranked = pcl::ibs::retrieve(database, 0, 0, p, ranges);
  ASSERT_FALSE(ranked.empty());
  EXPECT_EQ(ranked[0].scene, 1u);
  EXPECT_EQ(ranked[0].object, 0u);
}

TEST(RelationSimilarity, ThePfhPartIsTheThesisWhole250Values) {
  // Same mean histogram (all in bin 0), deviations apart: f has 0.2 in the first deviation bin,
  // g 0.2 in the second. Over the 250 values sum |f - g| = 0.4 and sum f + sum g = 2.4, so the
  // PFH distance is 1/6 and, with a = 0.1 and the other parts equal, s_sr = 1 - 0.1 / 6. Over
  // the 125 means alone the two are the same.
  auto f = descriptor(0, 0, 0), g = f;
  f.shape[125] = 0.2f;
  g.shape[126] = 0.2f;
  const pcl::ibs::FeatureRanges ranges{{1.f, 1.f}, std::vector<float>(16, 1.f)};
  RetrievalParameters p;
  p.weighting = pcl::ibs::PartWeighting::Fixed;
  p.shape_deviation = true;
  EXPECT_NEAR(pcl::ibs::relationSimilarity(f, g, p, ranges), 1.0 - 0.1 / 6.0, 1e-6);
  p.shape_deviation = false;
  EXPECT_DOUBLE_EQ(pcl::ibs::relationSimilarity(f, g, p, ranges), 1.0);
  // Means apart (bin 0 against bin 1), deviations equal: the means' half L1 is 1; over the 250
  // values sum |f - h| = 2 of a norm 2.4 (the shared deviations count in it), 5/6.
  auto h = f;
  h.shape[0] = 0.f;
  h.shape[1] = 1.f;
  p.shape_deviation = true;
  EXPECT_NEAR(pcl::ibs::relationSimilarity(f, h, p, ranges), 1.0 - 0.1 * 5.0 / 6.0, 1e-6);
  p.shape_deviation = false;
  EXPECT_NEAR(pcl::ibs::relationSimilarity(f, h, p, ranges), 0.9, 1e-6);
}

TEST(RelationKernel, InverseVarianceWeightsFromTheDatabase) {
  // Three relations whose half-L1 distances are, over the pairs (01, 02, 12): PFH 0, 1, 1;
  // direction 1, 1, 0; distance 0.5, 0.5, 0. Variances 2/9, 2/9 and 1/18, so the weights
  // (1 / variance, normalised) are 1/6, 1/6 and 2/3.
  auto r0 = descriptor(0, 0, 0), r1 = descriptor(1, 0, 0), r2 = descriptor(1, 0, 0);
  r2.shape[0] = 0.f;
  r2.shape[1] = 1.f;
  r1.distance = r2.distance = {0.5f, 0.5f, 0, 0, 0, 0, 0, 0, 0, 0};
  const std::vector<pcl::ibs::SceneContexts> db{profiles({r0, r1, r2}, {{0}, {1}, {2}})};
  RetrievalParameters few;
  few.variance_min_relations = 3; // the scheme itself, on three relations
  const auto ranges = pcl::ibs::featureRanges(db, few);
  EXPECT_NEAR(ranges.parts[0], 1.0 / 6.0, 1e-9);
  EXPECT_NEAR(ranges.parts[1], 1.0 / 6.0, 1e-9);
  EXPECT_NEAR(ranges.parts[2], 2.0 / 3.0, 1e-9);
  // s_sr(r0, r1) with those weights: d_geo = 0 / 6 + 1 / 6 + 0.5 x 2/3 = 0.5; fixed: 0.65.
  RetrievalParameters p;
  p.weighting = pcl::ibs::PartWeighting::InverseVariance;
  EXPECT_NEAR(pcl::ibs::relationSimilarity(r0, r1, p, ranges), 0.5, 1e-6);
  p.weighting = pcl::ibs::PartWeighting::Fixed;
  EXPECT_NEAR(pcl::ibs::relationSimilarity(r0, r1, p, ranges), 1.0 - 0.4 - 0.5 * 0.5, 1e-6);
  // Under the default minimum (30 relations) three relations are too few to weigh by: the
  // thesis's a, b, c.
  const auto too_few = pcl::ibs::featureRanges(db).parts;
  EXPECT_DOUBLE_EQ(too_few[0], 0.1);
  EXPECT_DOUBLE_EQ(too_few[1], 0.4);
  EXPECT_DOUBLE_EQ(too_few[2], 0.5);
  // A part that never varies has no inverse variance: the thesis's a, b, c.
  const std::vector<pcl::ibs::SceneContexts> same{profiles({r0, r0, r0}, {{0}, {1}, {2}})};
  const auto fixed = pcl::ibs::featureRanges(same, few).parts;
  EXPECT_DOUBLE_EQ(fixed[0], 0.1);
  EXPECT_DOUBLE_EQ(fixed[2], 0.5);
  pcl::ibs::PartWeighting w;
  EXPECT_TRUE(pcl::ibs::parsePartWeighting("Variance", w));
  EXPECT_EQ(w, pcl::ibs::PartWeighting::InverseVariance);
  EXPECT_FALSE(pcl::ibs::parsePartWeighting("ivw", w));
}

TEST(PrecisionRecall, HandCountedList) {
  // Relevant at ranks 1, 3, 4 of 5, out of 4 relevant in the database.
  const auto pr = pcl::ibs::precisionRecall({true, false, true, true, false}, 4);
  ASSERT_EQ(pr.precision.size(), 5u);
  EXPECT_DOUBLE_EQ(pr.precision[2], 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(pr.recall[3], 0.75);
  // Recall 0.5 is first reached at rank 3 (2/3), later precision is 3/4 at rank 4: the
  // interpolated precision is the larger.
  EXPECT_DOUBLE_EQ(pcl::ibs::precisionAtRecall(pr, 0.5), 0.75);
  EXPECT_DOUBLE_EQ(pcl::ibs::precisionAtRecall(pr, 1.0), 0.0); // never reached
  const auto curve = pcl::ibs::interpolatedCurve(pr);
  ASSERT_EQ(curve.size(), 21u);
  for (std::size_t k = 1; k < curve.size(); ++k)
    EXPECT_LE(curve[k], curve[k - 1]);
}

/** The scene's contexts with the library's defaults but for the depth-1 profile. */
pcl::ibs::SceneContexts
contextsOf(const pcl::ibs::Scene& scene, const std::string& name,
           pcl::ibs::LocalProfile profile = pcl::ibs::SceneContextParameters().local_profile) {
  pcl::ibs::SceneContextParameters p;
  p.local_profile = profile;
  p.hierarchy.description.sampling.samples_per_object = 600;
  p.hierarchy.description.relation.ibs_samples = 400;
  pcl::ibs::SceneHierarchy builder;
  builder.setParameters(p.hierarchy);
  return pcl::ibs::describeContexts(scene, builder.compute(scene), name, p);
}

TEST(SceneContexts, ProfilesFollowTheCommunities) {
  const auto c =
      contextsOf(pcl_ibs_test::twoTablesWithStacks(), "a", pcl::ibs::LocalProfile::Siblings);
  ASSERT_EQ(c.objects.size(), 5u);
  // Every object joins its table's community at depth 1, and each depth-1 relation is of the
  // object itself (its C_1 = {o}) with respect to a member of that community.
  for (const auto& o : c.objects) {
    ASSERT_FALSE(o.profile.empty()) << o.name;
    EXPECT_FALSE(o.profile[0].empty()) << o.name;
    for (const auto r : o.profile[0])
      EXPECT_EQ(c.relations.at(r).from, std::vector<std::uint32_t>{o.label});
  }
}

TEST(SceneContexts, NeighboursProfileHoldsEveryObjectItRestsOnOrCarries) {
  // LocalProfile::Neighbours (eq. 4.9 at level 1): the depth-1 profile is o's relation with
  // each object it shares a real part of its IBS with, one object at a time. In
  // twoTablesWithStacks each resting pair (table_a / box_a1, box_a1 / box_a2, table_b / box_b1)
  // is in contact, so each side of it holds a relation with the other alone; and the middle
  // box of the stack, between the table under it and the box on it, relates to both, whatever
  // the hierarchy joined it to first. Deeper profiles stay the siblings'.
  const pcl::ibs::Scene scene = pcl_ibs_test::twoTablesWithStacks();
  pcl::ibs::SceneContextParameters p;
  p.hierarchy.description.sampling.samples_per_object = 600;
  p.hierarchy.description.relation.ibs_samples = 400;
  pcl::ibs::SceneHierarchy builder;
  builder.setParameters(p.hierarchy);
  const auto hierarchy = builder.compute(scene);
  p.local_profile = pcl::ibs::LocalProfile::Siblings;
  const auto siblings = pcl::ibs::describeContexts(scene, hierarchy, "a", p);
  p.local_profile = pcl::ibs::LocalProfile::Neighbours;
  const auto neighbours = pcl::ibs::describeContexts(scene, hierarchy, "a", p);
  ASSERT_EQ(neighbours.objects.size(), 5u);
  auto partners = [&](std::uint32_t label) {
    std::set<std::uint32_t> out;
    for (const auto& o : neighbours.objects)
      if (o.label == label && !o.profile.empty())
        for (const auto r : o.profile[0]) {
          const auto& rel = neighbours.relations.at(r);
          EXPECT_EQ(rel.from, std::vector<std::uint32_t>{label});
          EXPECT_EQ(rel.to.size(), 1u); // one object at a time
          out.insert(rel.to.front());
        }
    return out;
  };
  for (const auto& [lower, upper] : pcl_ibs_test::twoTablesResting()) {
    EXPECT_EQ(partners(lower).count(upper), 1u) << lower << " carries " << upper;
    EXPECT_EQ(partners(upper).count(lower), 1u) << upper << " rests on " << lower;
  }
  EXPECT_TRUE(partners(2).count(1) && partners(2).count(3));
  for (std::size_t i = 0; i < siblings.objects.size(); ++i) {
    const auto& a = siblings.objects[i].profile;
    const auto& b = neighbours.objects[i].profile;
    ASSERT_EQ(a.size(), b.size()) << siblings.objects[i].name;
    for (std::size_t k = 1; k < a.size(); ++k) {
      ASSERT_EQ(a[k].size(), b[k].size());
      for (std::size_t j = 0; j < a[k].size(); ++j) {
        EXPECT_EQ(siblings.relations[a[k][j]].from, neighbours.relations[b[k][j]].from);
        EXPECT_EQ(siblings.relations[a[k][j]].to, neighbours.relations[b[k][j]].to);
      }
    }
  }
  pcl::ibs::LocalProfile parsed = pcl::ibs::LocalProfile::Siblings;
  EXPECT_TRUE(pcl::ibs::parseLocalProfile("Neighbours", parsed));
  EXPECT_EQ(parsed, pcl::ibs::LocalProfile::Neighbours);
  EXPECT_FALSE(pcl::ibs::parseLocalProfile("members", parsed));
}

/** Mean bin index of a histogram that sums to 1. */
double meanBin(const std::vector<float>& h) {
  double m = 0.0;
  for (std::size_t k = 0; k < h.size(); ++k)
    m += static_cast<double>(k) * h[k];
  return m;
}

TEST(DistanceRange, FromTheReferenceTheSmallObjectSeesItsSurroundingsAtItsOwnScale) {
  // A 0.3 m box on a 1.2 m slab (twoTablesWithStacks' box_a1 on table_a, alone). Over both
  // objects' diagonal (the thesis) the box's distances fill the first bins; over the box's own
  // (0.41 m against 1.46 m) the same importance samples spread further, so
  // the histogram says how far the slab is at the box's scale, and the two directions of the
  // relation are told apart by it.
  const pcl::ibs::Scene pair = pcl::ibs::isolatePair(pcl_ibs_test::twoTablesWithStacks(), 1, 2);
  pcl::ibs::PairDescriptionParameters p;
  p.sampling.samples_per_object = 600;
  p.relation.ibs_samples = 400;
  const auto thesis = pcl::ibs::describeScenePairBothWays(pair, 2, 1, p);
  p.relation.distance_from_reference = true;
  const auto own = pcl::ibs::describeScenePairBothWays(pair, 2, 1, p);
  // Over the pair's diagonal the two directions' histograms are alike (measured: 0.97 of the
  // samples in bin 0 either way): the feature cannot say which side is the query.
  for (std::size_t k = 0; k < thesis.first.distance.size(); ++k)
    EXPECT_NEAR(thesis.first.distance[k], thesis.second.distance[k], 0.02) << "bin " << k;
  // From the box's own diagonal the same samples leave the first bin (measured: 0.82 there).
  EXPECT_LT(own.first.distance[0], thesis.first.distance[0] - 0.1);
  EXPECT_GT(meanBin(own.first.distance), meanBin(thesis.first.distance));
  // From the slab's side its own diagonal is nearly the pair's: the histogram barely moves.
  EXPECT_NEAR(own.second.distance[0], thesis.second.distance[0], 0.05);
  EXPECT_GT(meanBin(own.first.distance), meanBin(own.second.distance));
}

TEST(ImportanceRange, FromTheReferenceTheSamplesStayNearerTheContact) {
  // The same box on the same slab. D of eq. 3.3 from both objects' box (the default) is half
  // of 1.46 m; from the box's own, half of 0.41 m, so the weights (1 - d / D)^20 fall off
  // 3.5 times as fast with the distance d to the objects and the samples gather nearer the
  // contact. Both histograms over the box's own range, to be read on one scale.
  const pcl::ibs::Scene pair = pcl::ibs::isolatePair(pcl_ibs_test::twoTablesWithStacks(), 1, 2);
  pcl::ibs::PairDescriptionParameters p;
  p.sampling.samples_per_object = 600;
  p.relation.ibs_samples = 400;
  p.relation.distance_from_reference = true;
  const auto pair_range = pcl::ibs::describeScenePairBothWays(pair, 2, 1, p);
  const std::string key_without = pcl::ibs::parametersKey(p);
  p.relation.importance_from_reference = true;
  const auto own_range = pcl::ibs::describeScenePairBothWays(pair, 2, 1, p);
  EXPECT_GT(own_range.first.distance[0], pair_range.first.distance[0] + 0.05);
  EXPECT_LT(meanBin(own_range.first.distance), meanBin(pair_range.first.distance));
  // The option is recorded with the descriptors, so caches made without it stay apart.
  EXPECT_NE(pcl::ibs::parametersKey(p), key_without);
}

/** The relation of `from` w.r.t. `to` (labels) in c, or null. */
const pcl::ibs::RelationDescriptor* relation(const pcl::ibs::SceneContexts& c,
                                             std::vector<std::uint32_t> from,
                                             std::vector<std::uint32_t> to) {
  for (const auto& r : c.relations)
    if (r.from == from && r.to == to)
      return &r.descriptor;
  return nullptr;
}

class TwoCopies : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    database_ = new std::vector<pcl::ibs::SceneContexts>;
    database_->push_back(contextsOf(pcl_ibs_test::twoTablesWithStacks(), "metres"));
    // A quarter turn: the distance histogram's range is the pair's axis-aligned box diagonal
    // (relation_descriptor.h), which other yaws change.
    database_->push_back(contextsOf(
        pcl_ibs_test::twoTablesWithStacks(1000.f, static_cast<float>(M_PI / 2)), "turned"));
  }
  static void TearDownTestSuite() { delete database_; }
  static std::vector<pcl::ibs::SceneContexts>* database_;
};
std::vector<pcl::ibs::SceneContexts>* TwoCopies::database_ = nullptr;

TEST_F(TwoCopies, RelationsAreInvariantToTurnAndUnit) {
  // The same relation in the copy turned a quarter and written in millimetres is closer than
  // any other.
  const auto& a = (*database_)[0];
  const auto& b = (*database_)[1];
  const auto ranges = pcl::ibs::featureRanges(*database_);
  RetrievalParameters p;
  for (const auto& r : a.relations) {
    const auto* same = relation(b, r.from, r.to);
    ASSERT_NE(same, nullptr);
    const double s_same = pcl::ibs::relationSimilarity(r.descriptor, *same, p, ranges);
    EXPECT_GT(s_same, 0.9);
    for (const auto& other : b.relations)
      if (other.from != r.from || other.to != r.to) {
        EXPECT_GT(s_same, pcl::ibs::relationSimilarity(r.descriptor, other.descriptor, p, ranges));
      }
  }
}

TEST_F(TwoCopies, SupportsFindSupportsAndTopsFindTops) {
  // Tables (1, 4) hold things, the tops of the stacks (3, 5) rest on things: what each relates
  // to differs in direction (up vs down), so each kind ranks all of its own kind first.
  const std::vector<std::uint32_t> tables = {1, 4}, tops = {3, 5};
  const auto& db = *database_;
  const auto ranges = pcl::ibs::featureRanges(db);
  RetrievalParameters p;
  auto labelOf = [&](const pcl::ibs::RetrievalResult& r) {
    return db[r.scene].objects[r.object].label;
  };
  auto in = [](const std::vector<std::uint32_t>& set, std::uint32_t label) {
    return std::find(set.begin(), set.end(), label) != set.end();
  };
  for (std::size_t s = 0; s < db.size(); ++s)
    for (std::size_t o = 0; o < db[s].objects.size(); ++o) {
      const std::uint32_t q = db[s].objects[o].label;
      const bool is_table = in(tables, q);
      if (!is_table && !in(tops, q))
        continue;
      const auto& own = is_table ? tables : tops;
      const auto& other = is_table ? tops : tables;
      const auto results = pcl::ibs::retrieve(db, s, o, p, ranges);
      ASSERT_EQ(results.size(), 9u); // every object but the query
      double worst_own = 1e9, best_other = -1e9;
      for (const auto& r : results) {
        if (in(own, labelOf(r)))
          worst_own = std::min(worst_own, r.score);
        if (in(other, labelOf(r)))
          best_other = std::max(best_other, r.score);
      }
      EXPECT_GT(worst_own, best_other) << db[s].name << "/" << db[s].objects[o].name;
      for (std::size_t k = 1; k < results.size(); ++k)
        EXPECT_LE(results[k].score, results[k - 1].score);
    }
}

TEST_F(TwoCopies, FirstQueryOfARoleIsItsFirstObjectWithItsBestResults) {
  // Roles by label in both copies: the pictured query of a role is its first object in database
  // order, and its best results are those retrieve() ranks first (a top finds a top first).
  const auto& db = *database_;
  pcl::ibs::RoleTable roles;
  for (const auto& scene : db)
    for (const auto& o : scene.objects)
      if (o.label == 3 || o.label == 5)
        roles[scene.name][o.name] = "top";
  const auto q = pcl::ibs::firstQueryOfRole(db, roles, "top", RetrievalParameters{}, 3);
  ASSERT_TRUE(q.found);
  EXPECT_EQ(q.scene, 0u);
  std::size_t first = db[0].objects.size();
  for (std::size_t o = 0; o < db[0].objects.size(); ++o)
    if (db[0].objects[o].label == 3 || db[0].objects[o].label == 5)
      first = std::min(first, o);
  EXPECT_EQ(q.object, first);
  ASSERT_EQ(q.results.size(), 3u);
  const auto all =
      pcl::ibs::retrieve(db, q.scene, q.object, RetrievalParameters{}, pcl::ibs::featureRanges(db));
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(q.results[k].scene, all[k].scene);
    EXPECT_EQ(q.results[k].object, all[k].object);
  }
  EXPECT_EQ(pcl::ibs::roleOf(roles, db[q.results[0].scene].name,
                             db[q.results[0].scene].objects[q.results[0].object].name),
            "top");
  EXPECT_FALSE(
      pcl::ibs::firstQueryOfRole(db, roles, "no such role", RetrievalParameters{}, 3).found);
  EXPECT_EQ(pcl::ibs::roleOf(roles, "no such scene", "object_00"), "");
}

} // namespace

TEST(RelationDescription, AModelMadeOnQhullDescribesOnQhullAndOneMadeOnCGALOnCGAL) {
  // Model files and dataset caches written before CGAL became the default name no engine: read
  // back, they must describe on Qhull (the engine their descriptors came from), whatever this
  // program's default; a key made on CGAL names it, so the two never share a cache.
  pcl::ibs::PairDescriptionParameters qhull, cgal;
  qhull.ibs.engine = pcl::ibs::VoronoiEngine::Qhull;
  cgal.ibs.engine = pcl::ibs::VoronoiEngine::CGAL;
  EXPECT_EQ(pcl::ibs::parametersKey(qhull).find("engine"), std::string::npos);
  EXPECT_NE(pcl::ibs::parametersKey(qhull), pcl::ibs::parametersKey(cgal));
  EXPECT_EQ(pcl::ibs::descriptionFromKeyValues(pcl::ibs::toKeyValues(qhull)).ibs.engine,
            pcl::ibs::VoronoiEngine::Qhull);
  EXPECT_EQ(pcl::ibs::descriptionFromKeyValues(pcl::ibs::toKeyValues(cgal)).ibs.engine,
            pcl::ibs::VoronoiEngine::CGAL);
  auto kv = pcl::ibs::toKeyValues(cgal);
  kv["engine"] = "voro++";
  EXPECT_THROW(pcl::ibs::descriptionFromKeyValues(kv), std::runtime_error);
}
