// What the commands read and decide before their work, done by the library (issue 21: apps/
// only parses and writes): a synthesis run's offers checked against its example and each file
// read once; which report a pair data set gets and the files it writes; the thesis's share of
// complex pairs; the counts a generated data set's progress line gives.
#include "scratch_dir.h"
#include "test_paths.h"

#include <pcl/ibs/analysis/relation_report.h>
#include <pcl/ibs/generators/pair_dataset.h>
#include <pcl/ibs/generators/pair_dataset_report.h>
#include <pcl/ibs/synthesis/synthesis_inputs.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <stdexcept>
#include <string>

namespace {

namespace fs = std::filesystem;

/** A test with a fresh folder of its own (dir_), removed after it. */
class InScratchDir : public ::testing::Test {
protected:
  pcl_ibs_test::ScratchDir scratch_{"command_inputs"};
  const std::string dir_ = scratch_.path().string();
};

std::string scenes() {
  return pcl_ibs_test::sourceDir() + "/data/scenes/";
}

pcl::ibs::SynthesisRequest cupOnTable(const std::string& out) {
  pcl::ibs::SynthesisRequest request;
  request.example = scenes() + "cup_on_table.json";
  request.candidates.output_dir = out;
  return request;
}

using SynthesisInputs = InScratchDir;

TEST_F(SynthesisInputs, EveryFileOfferedIsReadOnceForTheObjectsItIsOfferedFor) {
  pcl::ibs::SynthesisRequest request = cupOnTable(dir_);
  // The table's mesh is offered for both objects: one candidate serves both.
  request.offers = {{"table", {scenes() + "table_top.obj"}},
                    {"cup", {scenes() + "cup.obj", scenes() + "table_top.obj"}}};
  const pcl::ibs::SynthesisInputs inputs = pcl::ibs::loadSynthesisInputs(request);
  EXPECT_FALSE(inputs.scan.has_value());
  ASSERT_EQ(inputs.example.objects.size(), 2u);
  EXPECT_EQ(inputs.candidates.candidates.size(), 2u);
  EXPECT_EQ(inputs.candidates.at(scenes() + "table_top.obj"),
            inputs.candidates.at(request.offers[1].second[1]));
  EXPECT_NE(inputs.candidates.at(scenes() + "cup.obj"),
            inputs.candidates.at(scenes() + "table_top.obj"));
}

TEST_F(SynthesisInputs, AnOfferForNoExampleObjectNamesTheObjectsTheExampleHas) {
  pcl::ibs::SynthesisRequest request = cupOnTable(dir_);
  request.offers = {{"teapot", {scenes() + "cup.obj"}}, {"cup", {scenes() + "cup.obj"}}};
  try {
    pcl::ibs::loadSynthesisInputs(request);
    FAIL() << "an offer for 'teapot' was taken";
  } catch (const pcl::ibs::SynthesisOfferError& e) {
    EXPECT_TRUE(e.unknown);
    EXPECT_EQ(e.object, "teapot");
    EXPECT_EQ(e.example_objects, "table, cup");
    EXPECT_NE(std::string(e.what()).find("'teapot'"), std::string::npos) << e.what();
  }
}

TEST_F(SynthesisInputs, AnExampleObjectWithoutAnOfferIsNamed) {
  pcl::ibs::SynthesisRequest request = cupOnTable(dir_);
  request.offers = {{"cup", {scenes() + "cup.obj"}}};
  try {
    pcl::ibs::loadSynthesisInputs(request);
    FAIL() << "the table was left without an offer";
  } catch (const pcl::ibs::SynthesisOfferError& e) {
    EXPECT_FALSE(e.unknown);
    EXPECT_EQ(e.object, "table");
    EXPECT_NE(std::string(e.what()).find("'table'"), std::string::npos) << e.what();
  }
}

using RelationReportFiles = InScratchDir;

TEST_F(RelationReportFiles, OnlyADataSetWhosePairsRecordGroupsGetsTheBenchmark) {
  std::vector<pcl::ibs::PairSample> pairs = pcl::ibs::generatePairDataset(16, 7, 5);
  pcl::ibs::writePairDataset(pairs, dir_ + "/thesis");
  EXPECT_FALSE(pcl::ibs::recordsGroups(dir_ + "/thesis"));
  pairs[3].group = "g3"; // one pair in a group of its own making is enough
  pcl::ibs::writePairDataset(pairs, dir_ + "/grouped");
  EXPECT_TRUE(pcl::ibs::recordsGroups(dir_ + "/grouped"));
}

TEST_F(RelationReportFiles, AReportWritesExactlyItsFiles) {
  for (const bool benchmark : {false, true}) {
    pcl::ibs::RelationReport report;
    report.benchmark = benchmark;
    report.markdown = "| a | b |\n";
    report.json = {{"rows", 3}};
    const std::string dir = dir_ + (benchmark ? "/benchmark" : "/tables");
    pcl::ibs::writeRelationReport(report, dir);
    std::set<std::string> written;
    for (const auto& f : fs::directory_iterator(dir))
      written.insert(f.path().filename().string());
    // Tables 4.2/4.3's pictures are drawn only when the report has them; this one has none.
    const std::vector<std::string> files = pcl::ibs::relationReportFiles(benchmark);
    EXPECT_EQ(written, std::set<std::string>(files.begin(), files.begin() + 2));
    std::ifstream md(fs::path(dir) / files[0]);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(md), std::istreambuf_iterator<char>()),
              report.markdown);
    std::ifstream js(fs::path(dir) / files[1]);
    EXPECT_EQ(nlohmann::json::parse(js), report.json);
  }
  EXPECT_EQ(pcl::ibs::relationReportFiles(true),
            (std::vector<std::string>{"benchmark.md", "benchmark.json"}));
}

TEST_F(RelationReportFiles, AFolderThatCannotBeWrittenIsOneLineNamingIt) {
  std::ofstream(dir_ + "/file") << "x"; // a file where the folder would go
  pcl::ibs::RelationReport report;
  try {
    pcl::ibs::writeRelationReport(report, dir_ + "/file/report");
    FAIL() << "wrote into a file";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write the report into '" + dir_ + "/file/report'");
  }
}

TEST(BenchmarkRows, TheLayoutRowsComeOnlyWithTheLayoutPart) {
  const auto plain = pcl::ibs::defaultBenchmarkSets(false);
  const auto layout = pcl::ibs::defaultBenchmarkSets(true);
  EXPECT_EQ(plain, pcl::ibs::BenchmarkParameters().sets);
  ASSERT_EQ(layout.size(), plain.size() + 4);
  EXPECT_TRUE(std::equal(plain.begin(), plain.end(), layout.begin()));
  EXPECT_EQ(layout.back(), pcl::ibs::FeatureSet::PDDBLBOX);
}

TEST(PairDatasetReport, TheThesisShareOfComplexPairsWithOneForEachComplexClass) {
  EXPECT_EQ(pcl::ibs::defaultComplexPairs(1381), 92u); // thesis 4.1.1: 92 of its 1381 pairs
  EXPECT_EQ(pcl::ibs::defaultComplexPairs(13810), 920u);
  EXPECT_EQ(pcl::ibs::defaultComplexPairs(40), 5u); // 2.7 by the share: one per class 1-5
  EXPECT_EQ(pcl::ibs::defaultComplexPairs(3), 3u);  // never more than the pairs
}

TEST(PairDatasetReport, TheCountsAreThoseOfTheGeneratedPairs) {
  const auto pairs = pcl::ibs::generatePairDataset(40, 3, pcl::ibs::defaultComplexPairs(40));
  // Complex relations are classes 1-5 (thesis table 4.1); every class is represented.
  const auto complex = std::count_if(pairs.begin(), pairs.end(),
                                     [](const pcl::ibs::PairSample& p) { return p.class_id <= 5; });
  EXPECT_GE(complex, 5);
  EXPECT_EQ(pcl::ibs::pairDatasetCounts(pairs), std::to_string(pairs.size()) + " pairs, " +
                                                    std::to_string(complex) +
                                                    " complex, 16 classes");
  std::vector<pcl::ibs::PairSample> honest(3);
  honest[1].hard = "lid";
  EXPECT_EQ(pcl::ibs::honestDatasetCounts(honest), "3 pairs, 1 of them in hard-negative groups");
}

} // namespace
