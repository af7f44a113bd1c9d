// What the commands used to build themselves and now call from the library (issue 21: commands
// that only parse): the index run's lines, a segmented scan's counts, a synthesis run's
// candidates and the files an earlier run leaves, a scan's hand labels checked against it. Each
// on an input whose answer is written out by hand.
#include "scratch_dir.h"

#include <pcl/ibs/analysis/index_run_report.h>
#include <pcl/ibs/analysis/scan_run.h>
#include <pcl/ibs/analysis/scene_ibs_report.h>
#include <pcl/ibs/analysis/scf_summary_json.h>
#include <pcl/ibs/canonical_path.h>
#include <pcl/ibs/primitives.h>
#include <pcl/ibs/synthesis/candidate_set.h>
#include <pcl/ibs/synthesis/synthesis_json.h>
#include <pcl/ibs/synthesis/synthesis_progress.h>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

namespace {

namespace fs = std::filesystem;
using pcl::ibs::IndexOutcome;
using pcl::ibs::PreparedScene;

IndexOutcome outcome(PreparedScene::Status status, const std::string& name) {
  IndexOutcome o;
  o.status = status;
  o.name = name;
  o.path = "scenes/" + name + ".json";
  return o;
}

TEST(IndexRunReport, ComputedSkippedAndFailedScenesReadAsTheirOutcome) {
  IndexOutcome added = outcome(PreparedScene::Status::Computed, "room");
  added.objects = 3;
  added.relations = 4;
  added.compute_ms = 12.7;
  added.write_ms = 3.2;
  added.stability.mean = 0.5;
  added.stability.minimum = 0.25;
  EXPECT_EQ(pcl::ibs::indexOutcomeLine(added),
            "index added    room (3 objects, 4 relations, 12 ms "
            "+ 3 ms write, gamma over tau 0.500 (lowest 0.250))");
  EXPECT_EQ(pcl::ibs::indexOutcomeLine(outcome(PreparedScene::Status::Skipped, "hall"), 2),
            "index skipped  hall (already indexed with the same content and parameters, rank 2)");
  EXPECT_EQ(pcl::ibs::indexOutcomeLine(outcome(PreparedScene::Status::Failed, "attic")),
            "index failed   attic (the reason is on the last line)");
  EXPECT_EQ(pcl::ibs::gammaText(std::numeric_limits<double>::quiet_NaN(), 0.0), "undefined");
}

TEST(IndexRunReport, FailureLineNamesEveryFailedSceneOnceAndNothingWhenNoneFailed) {
  pcl::ibs::IndexRun run;
  run.scenes.push_back(outcome(PreparedScene::Status::Computed, "room"));
  run.scenes.push_back(outcome(PreparedScene::Status::Failed, "attic"));
  run.scenes.back().error = "no object";
  run.scenes.push_back(outcome(PreparedScene::Status::Failed, "cellar"));
  run.scenes.back().error = "cannot read 'scenes/cellar.json'"; // names its path already
  EXPECT_EQ(pcl::ibs::indexRunFailure(run), "");
  run.added = 1;
  run.failed = 2;
  EXPECT_EQ(pcl::ibs::indexRunFailure(run),
            "2 of 3 scenes failed (the others are indexed): scenes/attic.json: no object; "
            "cannot read 'scenes/cellar.json'");
  const auto summary = pcl::ibs::indexRunSummary(run, 2500.0);
  ASSERT_FALSE(summary.empty());
  EXPECT_EQ(summary.front(), "index: 1 added, 0 skipped, 2 failed in 2.5 s");
}

TEST(SceneIBSReport, SmallClustersCountedOnTheLineAndOneLineEachBelow) {
  pcl::ibs::ScenePreparationResult prepared;
  prepared.scene.objects.resize(3);
  prepared.min_relative_extent = 0.05;
  pcl::ibs::SmallCluster merged, dropped;
  merged.points = 120;
  merged.extent = 0.015f;
  merged.largest_extent = 0.2f;
  merged.gap = 0.004f;
  merged.merged_into = 2; // output label 2: object_1
  dropped.points = 40;
  dropped.extent = 0.008f;
  dropped.largest_extent = 0.2f;
  dropped.gap = 0.031f;
  EXPECT_EQ(pcl::ibs::segmentationCounts(prepared), "3 objects (table + clusters)");
  EXPECT_TRUE(pcl::ibs::smallClusterLines(prepared).empty());
  prepared.small_clusters = {merged, dropped};
  EXPECT_EQ(pcl::ibs::segmentationCounts(prepared),
            "3 objects (table + clusters); 2 small clusters: 1 merged, 1 dropped");
  const std::vector<std::string> lines = pcl::ibs::smallClusterLines(prepared);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "no object: a cluster under 5 % of the widest's 20.0 cm");
  EXPECT_EQ(lines[1], "120 points, 1.5 cm across: merged into object_1, 0.4 cm away");
  EXPECT_EQ(lines[2], "40 points, 0.8 cm across: dropped, the nearest object 3.1 cm away");
  prepared.small_clusters = {dropped};
  EXPECT_EQ(pcl::ibs::segmentationCounts(prepared),
            "3 objects (table + clusters); 1 small cluster: 0 merged, 1 dropped");
}

TEST(CandidateSet, ScanItemsAreScanPathColonWholeLabel) {
  EXPECT_TRUE(pcl::ibs::isScanItem("scan.pcd:3"));
  EXPECT_TRUE(pcl::ibs::isScanItem("dir/scan.ply:123456789"));
  EXPECT_FALSE(pcl::ibs::isScanItem("scan.pcd:x"));
  EXPECT_FALSE(pcl::ibs::isScanItem("scan.pcd:1234567890")); // ten digits
  EXPECT_FALSE(pcl::ibs::isScanItem("chair.obj"));
  EXPECT_EQ(pcl::ibs::candidateItemKey("scan.pcd:3"),
            "scan " + pcl::ibs::canonicalPath("scan.pcd") + ":3");
}

TEST(CandidateSet, AMeshNamedTwoWaysIsReadOnceWithItsUpAndUnit) {
  const pcl_ibs_test::ScratchDir dir("candidate_set");
  const fs::path box = dir.path() / "box.ply", other = dir.path() / "other.ply";
  pcl::ibs::writeSynthesisMesh(pcl::ibs::primitives::makeBox({0, 0, 0}, {1, 2, 3}), box.string());
  pcl::ibs::writeSynthesisMesh(pcl::ibs::primitives::makeBox({0, 0, 0}, {1, 1, 1}), other.string());
  pcl::ibs::CandidateSetParameters params;
  params.default_up = Eigen::Vector3f::UnitY();
  params.mesh_up[pcl::ibs::canonicalPath(box.string())] = Eigen::Vector3f::UnitX();
  params.mesh_unit[pcl::ibs::canonicalPath(box.string())] = 0.01f;
  const std::string same_box = (dir.path() / "." / "box.ply").string();
  const pcl::ibs::CandidateSet set =
      pcl::ibs::loadCandidates({box.string(), same_box, other.string()}, params);
  ASSERT_EQ(set.candidates.size(), 2u);
  EXPECT_EQ(set.at(box.string()), set.at(same_box));
  EXPECT_EQ(set.at(box.string())->id(), pcl::ibs::canonicalPath(box.string()));
  EXPECT_TRUE(set.at(box.string())->up().isApprox(Eigen::Vector3f::UnitX()));
  EXPECT_FLOAT_EQ(set.at(box.string())->metresPerUnit(), 0.01f);
  EXPECT_NEAR(set.at(box.string())->diagonal(), std::sqrt(14.f), 1e-5f);
  EXPECT_TRUE(set.at(other.string())->up().isApprox(Eigen::Vector3f::UnitY()));
  EXPECT_FLOAT_EQ(set.at(other.string())->metresPerUnit(), 0.f);
  EXPECT_TRUE(set.fromScans().empty());
  EXPECT_THROW(pcl::ibs::loadCandidates({(dir.path() / "missing.obj").string()}, params),
               std::exception);
}

TEST(CandidateSet, AnEarlierRunsResultsGoAndNothingElse) {
  const pcl_ibs_test::ScratchDir dir("synthesis_results");
  for (const char* name : {"result_01.json", "result_01.png", "result_123.json", "overview.png",
                           "results.json", "example.json", "result_1.json", "notes.png"})
    std::ofstream(dir.path() / name) << "x";
  EXPECT_EQ(pcl::ibs::removeSynthesisResults(dir.path().string()), 4u);
  std::set<std::string> left;
  for (const auto& entry : fs::directory_iterator(dir.path()))
    left.insert(entry.path().filename().string());
  EXPECT_EQ(left,
            (std::set<std::string>{"results.json", "example.json", "result_1.json", "notes.png"}));
}

TEST(ScanRun, HandLabelsNamingNoObjectOfTheScanAreRefused) {
  pcl::ibs::Scene scene;
  scene.objects.resize(2);
  scene.objects[0].label = 1;
  scene.objects[1].label = 2;
  pcl::ibs::SupportLabels truth;
  truth.relations[{2, 1}] = "on_top_of";
  EXPECT_NO_THROW(pcl::ibs::checkSupportLabels(truth, scene, "scan"));
  truth.relations[{7, 1}] = "on_top_of";
  try {
    pcl::ibs::checkSupportLabels(truth, scene, "scan");
    FAIL() << "label 7 is no object of the scan";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "--labels: scan 'scan' has no object 7");
  }
}

TEST(SynthesisProgress, FeaturePointsCountedOverTheExampleAndPerObject) {
  pcl::ibs::SynthesisExample example;
  example.objects.resize(2);
  example.objects[0].name = "desk";
  example.objects[0].feature_points->resize(3);
  example.objects[0].unseen_feature_points = 1;
  example.objects[1].name = "chair";
  example.objects[1].feature_points->resize(2);
  example.interactions.resize(1);
  EXPECT_EQ(pcl::ibs::exampleCounts(example, false),
            "1 interacting pair(s), 5 feature points on 2 objects");
  EXPECT_EQ(pcl::ibs::exampleCounts(example, true),
            "1 interacting pair(s), 5 feature points on 2 objects (1 unseen dropped)");
  EXPECT_EQ(pcl::ibs::exampleObjectLines(example, true),
            (std::vector<std::string>{"desk: 3 feature points (1 unseen dropped)",
                                      "chair: 2 feature points (0 unseen dropped)"}));
  EXPECT_EQ(pcl::ibs::exampleObjectLines(example, false).front(), "desk: 3 feature points");
}

TEST(SCFConvergenceJson, WorstDifferenceIsTheLargestOverTheValueRange) {
  pcl::ibs::SCFConvergence c;
  c.bands = {4, 40};
  c.mean_difference = {Eigen::Vector2d(1.0, 2.0), Eigen::Vector2d::Zero()};
  c.value_range = 4.0;
  const nlohmann::json j = pcl::ibs::scfConvergenceJson("cup.obj", 7, 40, c);
  EXPECT_EQ(j["object"], "cup.obj");
  EXPECT_EQ(j["points"], 7);
  EXPECT_EQ(j["benchmark_bands"], 40);
  ASSERT_EQ(j["bandwidths"].size(), 2u);
  EXPECT_EQ(j["bandwidths"][0]["bands"], 4);
  EXPECT_EQ(j["bandwidths"][0]["mean_abs_difference"], (std::vector<double>{1.0, 2.0}));
  EXPECT_DOUBLE_EQ(j["bandwidths"][0]["worst_relative_to_range"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["bandwidths"][1]["worst_relative_to_range"].get<double>(), 0.0);
  c.value_range = 0.0; // nothing seen at the benchmark: no ratio
  EXPECT_DOUBLE_EQ(
      pcl::ibs::scfConvergenceJson("cup.obj", 7, 40, c)["bandwidths"][0]["worst_relative_to_range"]
          .get<double>(),
      0.0);
}

} // namespace
