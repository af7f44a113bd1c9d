// The relationship classifier (thesis 4.1.2) on descriptors whose information is placed by
// construction: when the classes differ in one feature type only, exactly the feature sets that
// hold that type must separate them, whatever the other types do. Plus the per-type [0, 1]
// scaling, the stratified split, the grid search's shape, one-vs-one votes, model files and the
// confusion matrix.
#include <pcl/ibs/analysis/confusion_matrix.h>
#include <pcl/ibs/analysis/relation_classifier.h>
#include <pcl/ibs/analysis/relation_experiment.h>

#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

#include "scratch_dir.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>

namespace {

using pcl::ibs::FeatureSet;
using pcl::ibs::RelationClassifier;
using pcl::ibs::RelationDescriptor;
namespace fs = std::filesystem;

/** Where the classes differ. */
enum class Informative { Betti, Dis };

/**
 * `per_class` descriptors of each class 1..classes. The uninformative parts are, as in real
 * descriptors, a profile shared by all pairs (spread over the type's range) plus small noise of
 * the same distribution for every class; the informative part is exact: Betti numbers
 * (b1, b2) = (class % 2, class / 2), or DIS = (0.1 class, 0.05 class) metres plus 1 mm noise.
 */
void synthetic(int classes, int per_class, unsigned seed, Informative informative,
               std::vector<RelationDescriptor>& out, std::vector<int>& labels) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  std::mt19937 profile_rng(99); // the same profile for every call
  auto profile = [&](std::size_t n, float range) {
    std::vector<float> v(n);
    for (auto& x : v)
      x = range * std::uniform_real_distribution<float>(0.f, 1.f)(profile_rng);
    return v;
  };
  const auto shape = profile(250, 0.2f), direction = profile(10, 0.3f),
             distance = profile(10, 0.3f), dis = profile(2, 1.0f);
  auto noisy = [&](std::vector<float> v, float noise) {
    for (auto& x : v)
      x += noise * u(rng);
    return v;
  };
  for (int c = 1; c <= classes; ++c)
    for (int i = 0; i < per_class; ++i) {
      RelationDescriptor d;
      d.shape = noisy(shape, 0.002f);
      d.direction = noisy(direction, 0.003f);
      d.distance = noisy(distance, 0.003f);
      d.betti = {1.f, 1.f};
      d.dis = noisy(dis, 0.01f);
      if (informative == Informative::Betti)
        d.betti = {static_cast<float>(c % 2), static_cast<float>(c / 2)};
      else
        d.dis = {0.1f * c + 0.001f * u(rng), 0.05f * c + 0.001f * u(rng)};
      out.push_back(d);
      labels.push_back(c);
    }
}

double accuracy(const RelationClassifier& c, const std::vector<RelationDescriptor>& d,
                const std::vector<int>& labels) {
  std::size_t hits = 0;
  for (std::size_t i = 0; i < d.size(); ++i)
    hits += c.predict(d[i]).class_id == labels[i];
  return static_cast<double>(hits) / static_cast<double>(d.size());
}

pcl::ibs::GridSearchParameters smallGrid() {
  pcl::ibs::GridSearchParameters g;
  g.max_rounds = 2;
  return g;
}

class TempDir : public ::testing::Test {
protected:
  pcl_ibs_test::ScratchDir scratch_{"pcl_ibs_classifier"};
  const fs::path& dir_ = scratch_.path();

  /** A model of 3 classes trained with `seed`, saved to good.yml; its text. */
  std::string savedModelText(RelationClassifier& c, unsigned seed) const {
    std::vector<RelationDescriptor> train;
    std::vector<int> labels;
    synthetic(3, 10, seed, Informative::Betti, train, labels);
    EXPECT_TRUE(c.trainWith(train, labels, 4.0, 0.1));
    EXPECT_TRUE(c.save((dir_ / "good.yml").string()));
    std::ifstream in(dir_ / "good.yml");
    return std::string((std::istreambuf_iterator<char>(in)), {});
  }
};

TEST(FeatureScaling, MapsEachTypeOntoTheUnitIntervalWithOneAffineMap) {
  RelationDescriptor a, b;
  a.shape.assign(250, 0.1f);
  a.shape[0] = 0.0f;
  b.shape.assign(250, 0.3f);
  b.shape[1] = 0.5f;
  a.direction = {0.2f, 0.8f, 0, 0, 0, 0, 0, 0, 0, 0};
  b.direction = {0.5f, 0.5f, 0, 0, 0, 0, 0, 0, 0, 0};
  a.distance = b.distance = std::vector<float>(10, 0.1f); // constant over the data
  a.betti = {0, 0};
  b.betti = {2, 1};
  a.dis = b.dis = {0, 0};
  pcl::ibs::FeatureScaling s;
  ASSERT_TRUE(s.fit({a, b}, FeatureSet::PDDB));
  ASSERT_EQ(s.min.size(), 4u);
  EXPECT_FLOAT_EQ(s.min[0], 0.0f);
  EXPECT_FLOAT_EQ(s.max[0], 0.5f);
  const auto va = s.apply(a), vb = s.apply(b);
  ASSERT_EQ(va.size(), 272u);
  // Shape: one map for the whole type, so (v - 0) / 0.5.
  EXPECT_FLOAT_EQ(va[0], 0.0f);
  EXPECT_FLOAT_EQ(va[2], 0.2f);
  EXPECT_FLOAT_EQ(vb[1], 1.0f);
  EXPECT_FLOAT_EQ(vb[2], 0.6f);
  // Direction over [0, 0.8]: the histogram keeps its shape (ratios of bins are kept).
  EXPECT_FLOAT_EQ(va[250], 0.25f);
  EXPECT_FLOAT_EQ(va[251], 1.0f);
  EXPECT_FLOAT_EQ(vb[250] / vb[251], 1.0f);
  // A type constant over the training set carries nothing: 0.
  for (int k = 260; k < 270; ++k)
    EXPECT_EQ(va[k], 0.0f);
  // Betti over [0, 2].
  EXPECT_FLOAT_EQ(vb[270], 1.0f);
  EXPECT_FLOAT_EQ(vb[271], 0.5f);
  for (float v : va)
    EXPECT_TRUE(v >= 0.f && v <= 1.f);
}

TEST(FeatureScaling, ScalesTheBoxBaselinesPerDimension) {
  // Box numbers of very different ranges: one range over all 16 would squash the small ones
  // (here 0.01 wide next to 100); per dimension every number spans [0, 1] on the training set.
  RelationDescriptor a, b, c;
  for (auto* d : {&a, &b, &c})
    d->box.assign(16, 0.f);
  for (int k = 0; k < 16; ++k) {
    const float width = k == 3 ? 100.f : 0.01f * static_cast<float>(k + 1);
    a.box[k] = -width;
    b.box[k] = width;
    c.box[k] = 0.f; // the middle of each range
  }
  pcl::ibs::FeatureScaling s;
  ASSERT_TRUE(s.fit({a, b}, FeatureSet::BOX));
  ASSERT_EQ(s.min.size(), 16u);
  const auto va = s.apply(a), vb = s.apply(b), vc = s.apply(c);
  ASSERT_EQ(vc.size(), 16u);
  for (int k = 0; k < 16; ++k) {
    EXPECT_FLOAT_EQ(va[k], 0.f) << k;
    EXPECT_FLOAT_EQ(vb[k], 1.f) << k;
    EXPECT_NEAR(vc[k], 0.5f, 1e-6f) << k;
  }
  // PDDBN: the IBS parts keep one range per part, the DISN part gets one per dimension.
  for (auto* d : {&a, &b}) {
    d->shape.assign(250, 0.f);
    d->direction.assign(10, 0.f);
    d->distance.assign(10, 0.f);
    d->betti = {0, 0};
  }
  a.shape[0] = 1.f;
  a.dis_signed = {-1.f, 0.f};
  b.dis_signed = {1.f, 0.001f};
  ASSERT_TRUE(s.fit({a, b}, FeatureSet::PDDBN));
  EXPECT_EQ(s.min.size(), 6u);
  const auto pb = s.apply(b);
  ASSERT_EQ(pb.size(), 274u);
  EXPECT_FLOAT_EQ(pb[272], 1.f);
  EXPECT_FLOAT_EQ(pb[273], 1.f); // 0.001 is the top of its own range, not of [-1, 1]
}

TEST(FeatureScaling, RefusesDescriptorsWithoutAPartOfTheSet) {
  RelationDescriptor a;
  a.shape.assign(250, 0.1f);
  pcl::ibs::FeatureScaling s;
  EXPECT_TRUE(s.fit({a}, FeatureSet::P));
  EXPECT_FALSE(s.fit({a}, FeatureSet::PDI));
  EXPECT_TRUE(s.apply(a).empty());
}

TEST(StratifiedSplit, KeepsEveryClassInBothPartsInProportion) {
  std::vector<int> labels;
  for (int c = 1; c <= 5; ++c)
    labels.insert(labels.end(), 10 * c, c);
  std::vector<std::size_t> a, b, a2, b2;
  pcl::ibs::stratifiedSplit(labels, 0.7, 3, a, b);
  pcl::ibs::stratifiedSplit(labels, 0.7, 3, a2, b2);
  EXPECT_EQ(a, a2);
  EXPECT_EQ(b, b2);
  std::set<std::size_t> all(a.begin(), a.end());
  all.insert(b.begin(), b.end());
  EXPECT_EQ(all.size(), labels.size());
  EXPECT_EQ(a.size() + b.size(), labels.size());
  std::map<int, int> in_a;
  for (auto i : a)
    ++in_a[labels[i]];
  for (int c = 1; c <= 5; ++c)
    EXPECT_EQ(in_a[c], 7 * c);
  pcl::ibs::stratifiedSplit(labels, 0.7, 4, a2, b2);
  EXPECT_NE(a, a2) << "another seed, another split";
}

/** Trains `informative_set` and `blind_set` on `classes` classes that differ in one feature
 * type only; the first must classify other pairs perfectly, the second near chance. */
void expectOnlyTheSetWithTheTypeSeparates(Informative informative, int classes,
                                          FeatureSet informative_set, FeatureSet blind_set,
                                          double blind_at_most) {
  std::vector<RelationDescriptor> train, test;
  std::vector<int> train_labels, test_labels;
  synthetic(classes, 24, 1, informative, train, train_labels);
  synthetic(classes, 12, 2, informative, test, test_labels);
  RelationClassifier good, blind;
  good.setFeatureSet(informative_set);
  blind.setFeatureSet(blind_set);
  good.setGridSearchParameters(smallGrid());
  blind.setGridSearchParameters(smallGrid());
  pcl::ibs::GridSearchResult search;
  ASSERT_TRUE(good.train(train, train_labels, &search));
  ASSERT_TRUE(blind.train(train, train_labels));
  EXPECT_GE(search.best.accuracy, 0.99);
  EXPECT_EQ(accuracy(good, test, test_labels), 1.0);
  EXPECT_LT(accuracy(blind, test, test_labels), blind_at_most);
}

TEST(RelationClassifier, ClassesThatDifferOnlyInBettiNumbersNeedPDDB) {
  // Without the Betti numbers there is nothing to learn: chance is 0.25.
  expectOnlyTheSetWithTheTypeSeparates(Informative::Betti, 4, FeatureSet::PDDB, FeatureSet::PDD,
                                       0.5);
}

TEST(RelationClassifier, ClassesThatDifferOnlyInDisNeedDis) {
  // DIS is in no other set: PDDB sees nothing (chance 0.2).
  expectOnlyTheSetWithTheTypeSeparates(Informative::Dis, 5, FeatureSet::DIS, FeatureSet::PDDB,
                                       0.45);
}

TEST(RelationClassifier, GridSearchStartsCoarseThenHalvesTheSpacingAroundTheBest) {
  std::vector<RelationDescriptor> train;
  std::vector<int> labels;
  synthetic(3, 15, 5, Informative::Betti, train, labels);
  RelationClassifier c;
  c.setGridSearchParameters(smallGrid());
  pcl::ibs::GridSearchResult r;
  ASSERT_TRUE(c.train(train, labels, &r));
  // libsvm's ranges at spacing 4: log2 C in {-5, -1, ..., 15}, log2 gamma in {-15, ..., 1}.
  std::size_t coarse = 0;
  for (const auto& p : r.evaluated)
    if (p.round == 0) {
      ++coarse;
      EXPECT_EQ(std::fmod(p.log2_c + 5.0, 4.0), 0.0);
      EXPECT_EQ(std::fmod(p.log2_gamma + 15.0, 4.0), 0.0);
    }
  EXPECT_EQ(coarse, 6u * 5u);
  for (const auto& p : r.evaluated) {
    EXPECT_LE(p.accuracy, r.best.accuracy);
    EXPECT_LE(p.round, 2u);
  }
  // Round k evaluates the 8 neighbours, at spacing 4 / 2^k, of the best point of the rounds
  // before it (points already evaluated are not repeated).
  for (unsigned round = 1; round <= r.rounds; ++round) {
    const pcl::ibs::GridPoint* centre = nullptr;
    for (const auto& p : r.evaluated)
      if (p.round < round && (!centre || p.accuracy > centre->accuracy ||
                              (p.accuracy == centre->accuracy &&
                               (p.log2_c < centre->log2_c || (p.log2_c == centre->log2_c &&
                                                              p.log2_gamma < centre->log2_gamma)))))
        centre = &p;
    ASSERT_NE(centre, nullptr);
    const double step = 4.0 / std::exp2(round);
    for (const auto& p : r.evaluated)
      if (p.round == round) {
        EXPECT_LE(std::abs(p.log2_c - centre->log2_c), step);
        EXPECT_LE(std::abs(p.log2_gamma - centre->log2_gamma), step);
        EXPECT_TRUE(std::abs(p.log2_c - centre->log2_c) == step ||
                    std::abs(p.log2_gamma - centre->log2_gamma) == step)
            << "a neighbour, not the centre";
      }
  }
  // It stopped at the round limit (2), or when its last round gained less than 0.001.
  if (r.rounds < 2) {
    double best_before = 0.0, best_last = 0.0;
    for (const auto& p : r.evaluated)
      if (p.round < r.rounds)
        best_before = std::max(best_before, p.accuracy);
      else
        best_last = std::max(best_last, p.accuracy);
    EXPECT_LT(best_last - best_before, 0.001);
  }
  EXPECT_DOUBLE_EQ(c.getC(), std::exp2(r.best.log2_c));
  EXPECT_DOUBLE_EQ(c.getGamma(), std::exp2(r.best.log2_gamma));
}

TEST(RelationClassifier, PredictionIsTheOneVsOneVoteWinner) {
  std::vector<RelationDescriptor> train, test;
  std::vector<int> labels, test_labels;
  synthetic(4, 20, 6, Informative::Betti, train, labels);
  synthetic(4, 5, 7, Informative::Betti, test, test_labels);
  RelationClassifier c;
  ASSERT_TRUE(c.trainWith(train, labels, 8.0, 0.05));
  ASSERT_EQ(c.classes(), (std::vector<int>{1, 2, 3, 4}));
  for (std::size_t i = 0; i < test.size(); ++i) {
    const auto p = c.predict(test[i]);
    ASSERT_EQ(p.votes.size(), 4u);
    int total = 0;
    for (int v : p.votes)
      total += v;
    EXPECT_EQ(total, 6) << "4 classes: 6 pairwise contests";
    const auto winner = std::max_element(p.votes.begin(), p.votes.end()) - p.votes.begin();
    EXPECT_EQ(p.class_id, c.classes()[winner]);
    EXPECT_EQ(p.class_id, test_labels[i]);
    // The winner took all three of its contests, each with a positive decision value.
    EXPECT_EQ(p.votes[winner], 3);
    EXPECT_GT(p.decision[winner], 0.0);
  }
}

TEST_F(TempDir, ModelsSaveAndLoadWithIdenticalPredictions) {
  std::vector<RelationDescriptor> train, test;
  std::vector<int> labels, test_labels;
  synthetic(3, 15, 8, Informative::Dis, train, labels);
  synthetic(3, 5, 9, Informative::Dis, test, test_labels);
  RelationClassifier c;
  c.setFeatureSet(FeatureSet::DIS);
  c.setClassNames({"first", "second", "third"});
  c.setMetadata({{"samples_per_object", "1000"}});
  ASSERT_TRUE(c.trainWith(train, labels, 4.0, 2.0));
  for (const char* ext : {".yml", ".xml", ".json"}) {
    const std::string path = (dir_ / (std::string("model") + ext)).string();
    ASSERT_TRUE(c.save(path)) << ext;
    RelationClassifier loaded;
    ASSERT_TRUE(loaded.load(path)) << ext;
    EXPECT_EQ(loaded.getFeatureSet(), FeatureSet::DIS);
    EXPECT_EQ(loaded.classes(), c.classes());
    EXPECT_EQ(loaded.className(2), "second");
    EXPECT_EQ(loaded.getMetadata().at("samples_per_object"), "1000");
    EXPECT_DOUBLE_EQ(loaded.getGamma(), 2.0);
    for (const auto& d : test) {
      const auto a = c.predict(d), b = loaded.predict(d);
      EXPECT_EQ(a.class_id, b.class_id);
      EXPECT_EQ(a.votes, b.votes);
      for (std::size_t k = 0; k < a.decision.size(); ++k)
        EXPECT_NEAR(a.decision[k], b.decision[k], 1e-6);
    }
  }
}

TEST_F(TempDir, LoadRefusesFilesThatAreNotModelsAndKeepsTheModel) {
  RelationClassifier c;
  const std::string text = savedModelText(c, 10);
  ASSERT_TRUE(c.isTrained());
  std::ofstream(dir_ / "truncated.yml") << text.substr(0, text.size() / 2);
  std::ofstream(dir_ / "other.yml") << "%YAML:1.0\n---\nanswer: 42\n";
  std::ofstream(dir_ / "garbage.yml") << "\x01\x02 not yaml {{{";
  for (const char* name : {"truncated.yml", "other.yml", "garbage.yml", "missing.yml"}) {
    EXPECT_FALSE(c.load((dir_ / name).string())) << name;
    EXPECT_TRUE(c.isTrained()) << name << ": a failed load must keep the model";
    EXPECT_EQ(c.getFeatureSet(), FeatureSet::PDDB);
  }
}

TEST_F(TempDir, LoadRefusesAModelWhoseClassesDoNotMatchItsSVM) {
  RelationClassifier c;
  std::string text = savedModelText(c, 12);
  // The model's own class list, as save() writes it, with one class more.
  const std::string classes = "classes: [ 1, 2, 3 ]";
  const auto at = text.find(classes);
  ASSERT_NE(at, std::string::npos) << text.substr(0, 400);
  text.replace(at, classes.size(), "classes: [ 1, 2, 3, 4 ]");
  std::ofstream(dir_ / "tampered.yml") << text;
  RelationClassifier loaded;
  EXPECT_FALSE(loaded.load((dir_ / "tampered.yml").string()));
  EXPECT_NE(loaded.getLastError().find("inconsistent"), std::string::npos) << loaded.getLastError();
  EXPECT_FALSE(loaded.isTrained());
}

TEST(RelationClassifier, AClassWithOneSampleDoesNotBreakTheCrossValidation) {
  std::vector<RelationDescriptor> d;
  std::vector<int> labels;
  synthetic(2, 1, 13, Informative::Betti, d, labels); // classes 1 and 2, one pair each
  pcl::ibs::GridSearchParameters grid = smallGrid();
  grid.max_rounds = 0;
  RelationClassifier c;
  c.setGridSearchParameters(grid);
  pcl::ibs::GridSearchResult r;
  ASSERT_TRUE(c.train(d, labels, &r)) << c.getLastError();
  // Each fold trains on the other class only, so no validation pair can be right.
  EXPECT_EQ(r.best.accuracy, 0.0);
  EXPECT_TRUE(c.isTrained());
}

TEST(RelationClassifier, RefusesBadTrainingInput) {
  std::vector<RelationDescriptor> d;
  std::vector<int> labels;
  synthetic(1, 10, 11, Informative::Betti, d, labels);
  RelationClassifier c;
  EXPECT_FALSE(c.train(d, labels)) << "one class";
  labels.pop_back();
  EXPECT_FALSE(c.trainWith(d, labels, 1, 1)) << "sizes differ";
  EXPECT_FALSE(c.isTrained());
  EXPECT_EQ(c.predict(d.front()).class_id, 0);
}

TEST_F(TempDir, ConfusionMatrixCountsAndPicture) {
  pcl::ibs::ConfusionMatrix m({1, 2, 3});
  // True 1: 3 right, 1 as 2. True 2: 2 right. True 3: 1 as 1.
  for (auto [t, p] :
       std::vector<std::pair<int, int>>{{1, 1}, {1, 1}, {1, 1}, {1, 2}, {2, 2}, {2, 2}, {3, 1}})
    EXPECT_TRUE(m.add(t, p));
  EXPECT_FALSE(m.add(4, 1));
  EXPECT_EQ(m.total(), 7u);
  EXPECT_DOUBLE_EQ(m.accuracy(), 5.0 / 7.0);
  EXPECT_DOUBLE_EQ(m.classAccuracy(0), 0.75);
  EXPECT_DOUBLE_EQ(m.classAccuracy(1), 1.0);
  EXPECT_DOUBLE_EQ(m.classAccuracy(2), 0.0);
  const std::string png = (dir_ / "m.png").string();
  ASSERT_TRUE(pcl::ibs::writeConfusionMatrixPNG(m, {"one", "two", "three"}, "test", png));
  const cv::Mat image = cv::imread(png);
  ASSERT_FALSE(image.empty());
  EXPECT_GT(image.cols, 3 * 40);
  EXPECT_FALSE(pcl::ibs::writeConfusionMatrixPNG(m, {}, "t", (dir_ / "no/such/m.png").string()));
}

} // namespace

namespace {

/** Synthetic labelled descriptors (the Betti numbers hold the class), classes 1 and 2 marked
 * complex, as a data set's described pairs. */
pcl::ibs::LabelledDescriptors labelledSynthetic(unsigned seed, long long dataset_seed) {
  pcl::ibs::LabelledDescriptors d;
  synthetic(4, 20, seed, Informative::Betti, d.descriptors, d.labels);
  for (int label : d.labels)
    d.complex.push_back(label <= 2);
  d.class_names = {"one", "two", "three", "four"};
  d.seed = dataset_seed;
  return d;
}

TEST(RelationExperiment, RowsTakeTheirPairsAndOnlyTheSetsWithTheInformationSeparate) {
  const auto data = labelledSynthetic(5, 1);
  const auto heldout = labelledSynthetic(6, 2);
  pcl::ibs::RelationExperimentParameters params;
  params.sets = {FeatureSet::PDDB, FeatureSet::DIS};
  params.grid.max_rounds = 1;
  const auto rows = pcl::ibs::runRelationExperiment(data, &heldout, params);
  ASSERT_EQ(rows.size(), 3u);
  const std::size_t complex = std::count(data.complex.begin(), data.complex.end(), true);
  const std::size_t expected[3] = {data.labels.size() - complex, complex, data.labels.size()};
  for (std::size_t r = 0; r < 3; ++r) {
    ASSERT_EQ(rows[r].cells.size(), 2u);
    for (const auto& cell : rows[r].cells) {
      EXPECT_EQ(cell.train_pairs + cell.test_pairs, expected[r]) << toString(rows[r].rows);
      EXPECT_NEAR(static_cast<double>(cell.train_pairs) / expected[r], 0.7, 0.1);
      EXPECT_EQ(cell.test.total(), cell.test_pairs);
      EXPECT_EQ(cell.heldout.has_value(), rows[r].rows == pcl::ibs::ExperimentRows::All)
          << "only the S+C models are scored on the held-out set";
    }
  }
  // By construction only the Betti numbers tell the classes apart: PDDB holds them, DIS not.
  const auto& all = rows[2].cells;
  EXPECT_GE(all[0].test.accuracy(), 0.95);
  EXPECT_GE(all[0].heldout->accuracy(), 0.95);
  EXPECT_LE(all[1].heldout->accuracy(), 0.6);
}

TEST(RelationExperiment, AHeldOutSetOfTheTrainingSeedIsRefused) {
  const auto data = labelledSynthetic(5, 7);
  const auto same_seed = labelledSynthetic(6, 7);
  pcl::ibs::RelationExperimentParameters params;
  params.sets = {FeatureSet::DIS};
  EXPECT_THROW(pcl::ibs::runRelationExperiment(data, &same_seed, params), std::runtime_error);
}

} // namespace
