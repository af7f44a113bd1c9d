// The records the commands write, built by the library (issue 21: apps/ only parses and
// writes): each checked field by field against a known answer on small hand-made inputs.
#include <pcl/ibs/analysis/relation_json.h>
#include <pcl/ibs/analysis/retrieval_query.h>
#include <pcl/ibs/analysis/retrieval_report.h>
#include <pcl/ibs/analysis/scan_evaluation_report.h>
#include <pcl/ibs/analysis/scene_hierarchy_json.h>
#include <pcl/ibs/canonical_path.h>
#include <pcl/ibs/json_matrix.h>
#include <pcl/ibs/synthesis/placement_oracle_json.h>
#include <pcl/ibs/synthesis/synthesis_json.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace {

using nlohmann::json;

TEST(CommandRecords, MatricesAreWrittenRowMajorAsTheyAreRead) {
  Eigen::Matrix4f m = Eigen::Matrix4f::Identity();
  m(0, 3) = 0.5f; // translation x: the 4th number of a row-major file
  m(1, 0) = 0.25f;
  const json j = pcl::ibs::rowMajorJson(m);
  ASSERT_EQ(j.size(), 16u);
  EXPECT_EQ(j[3].get<float>(), 0.5f);
  EXPECT_EQ(j[4].get<float>(), 0.25f);
  Eigen::Matrix4f back;
  EXPECT_EQ(pcl::ibs::readRowMajorAffine(j, back), "");
  EXPECT_EQ(back, m);
  EXPECT_EQ(pcl::ibs::canonicalPath("/tmp/../tmp/x/../y.obj"), "/tmp/y.obj");
}

pcl::ibs::SynthesisResult twoFits() {
  pcl::ibs::SynthesisResult result;
  pcl::ibs::ObjectFit desk;
  desk.object = "desk";
  desk.candidate = "/meshes/table.obj";
  desk.accepted = true;
  desk.scale = 2.f;
  desk.distance_error = 1.0;
  desk.original_distance = 4.0;
  desk.ms.total = 10.0;
  pcl::ibs::ObjectFit chair = desk;
  chair.object = "chair";
  chair.candidate = "/meshes/stool.obj";
  chair.ms.total = 5.0;
  result.fits = {desk, chair, desk};
  pcl::ibs::SynthesizedScene scene;
  scene.rank = 1;
  scene.score = 0.125;
  scene.fits = {0, 1};
  Eigen::Matrix4f moved = Eigen::Matrix4f::Identity();
  moved(2, 3) = 1.f;
  scene.placements = {Eigen::Matrix4f::Identity(), moved};
  scene.adjustments = {"chair slid clear of desk"};
  result.scenes = {scene};
  result.valid_combinations = 1;
  result.rejected = {{{"desk=/meshes/table.obj", "chair=/meshes/chair.obj"}, "penetration"}};
  return result;
}

TEST(CommandRecords, SynthesisResultsRankScenesAndSumEachCandidatesFitTime) {
  const pcl::ibs::SynthesisResult result = twoFits();
  EXPECT_EQ(pcl::ibs::synthesizedSceneStem(1), "result_01");
  EXPECT_EQ(pcl::ibs::synthesizedSceneStem(123), "result_123");

  const json fit = pcl::ibs::objectFitJson(result.fits[0]);
  EXPECT_EQ(fit["object"], "desk");
  EXPECT_EQ(fit["mesh"], "/meshes/table.obj");
  EXPECT_EQ(fit["relative_distance_error"].get<double>(), 0.25);
  EXPECT_EQ(fit["scale"].get<float>(), 2.f);
  EXPECT_EQ(fit["timings_ms"]["total"].get<double>(), 10.0);

  const json entry = pcl::ibs::synthesizedSceneJson(result, result.scenes[0]);
  EXPECT_EQ(entry["scene"], "result_01.json");
  EXPECT_EQ(entry["objects"][1]["name"], "chair");
  EXPECT_EQ(entry["objects"][1]["mesh"], "/meshes/stool.obj") << "the candidate's id";
  EXPECT_EQ(entry["objects"][1]["transform"][11].get<float>(), 1.f);
  EXPECT_EQ(entry["adjustments"][0], "chair slid clear of desk");

  // The scene file: meshes relative to its folder, the fixed objects after the new ones.
  const json fixed = json::array({{{"name", "table"}, {"mesh", "example_table.ply"}}});
  const json file = pcl::ibs::synthesizedSceneFileJson(result, result.scenes[0],
                                                       Eigen::Vector3f::UnitY(), "/out", fixed);
  EXPECT_EQ(file["up"], json::array({0.f, 1.f, 0.f}));
  EXPECT_EQ(file["unit"].get<double>(), 1.0);
  ASSERT_EQ(file["objects"].size(), 3u);
  EXPECT_EQ(file["objects"][0]["mesh"], "../meshes/table.obj");
  EXPECT_EQ(file["objects"][2]["name"], "table");

  pcl::ibs::SynthesisExample example;
  pcl::ibs::SynthesisParameters params;
  params.scale_prior = pcl::ibs::SynthesisParameters::ScalePrior::RealSize;
  const json all =
      pcl::ibs::synthesisResultsJson(example, result, params, "/ex.json", json::object(), 42.0);
  EXPECT_EQ(all["example"], "/ex.json");
  EXPECT_EQ(all["results"].size(), 1u);
  EXPECT_EQ(all["fits"].size(), 3u);
  EXPECT_EQ(all["rejected"][0]["reason"], "penetration");
  EXPECT_EQ(all["criteria"]["size"], "real");
  EXPECT_EQ(all["timings_ms"]["per_object"]["/meshes/table.obj"].get<double>(), 20.0)
      << "both fits of the table mesh";
  EXPECT_EQ(all["timings_ms"]["total"].get<double>(), 42.0);
}

TEST(CommandRecords, AnOracleVerdictNamesItsPairAndRelation) {
  pcl::ibs::PlacementCheck check{"chair", "desk", pcl::ibs::PlacementRelation::TuckedUnder};
  pcl::ibs::PlacementVerdict v;
  v.reason = "not on one floor";
  v.tucked_share = 0.5f;
  const json j = pcl::ibs::placementVerdictJson(check, v);
  EXPECT_EQ(j["a"], "chair");
  EXPECT_EQ(j["b"], "desk");
  EXPECT_EQ(j["relation"], "tucked_under");
  EXPECT_FALSE(j["valid"].get<bool>());
  EXPECT_EQ(j["reason"], "not on one floor");
  EXPECT_EQ(j["tucked_share"].get<float>(), 0.5f);
}

pcl::ibs::Scene labelled(std::initializer_list<std::pair<std::uint32_t, const char*>> objects) {
  pcl::ibs::Scene scene;
  for (const auto& [label, name] : objects) {
    pcl::ibs::SceneObject o;
    o.label = label;
    o.name = name;
    scene.objects.push_back(o);
  }
  return scene;
}

TEST(CommandRecords, AScansMistakesAreItsMissedTruthAndItsFalseSupportClaims) {
  const pcl::ibs::Scene scene = labelled({{1, "table"}, {2, "cup"}, {3, "box"}});
  pcl::ibs::ScanEvaluation e;
  e.scan = "scan1";
  e.objects = 3;
  e.truth.relations = {{{2, 1}, "on_top_of"}, {{3, 1}, "on_top_of"}, {{4, 1}, "on_top_of"}};
  e.truth.uncertain = {{4, 1}};
  const std::string model = pcl::ibs::scanMethods().front();
  e.claims[model] = {{{3, 1}, "on_top_of"}, {{2, 3}, "on_top_of"}, {{1, 2}, "beside"}};
  e.scores[model].overall = {1, 1, 1};
  const pcl::ibs::SupportClassNames names;

  const auto [misses, claims] = pcl::ibs::scanMistakes(e, model, names);
  ASSERT_EQ(misses.size(), 1u) << "the uncertain pair is not a miss";
  EXPECT_EQ(misses[0].pair, (pcl::ibs::DirectedPair{2, 1}));
  EXPECT_FALSE(misses[0].predicted.has_value());
  ASSERT_EQ(claims.size(), 1u) << "only support classes are claims";
  EXPECT_EQ(claims[0].pair, (pcl::ibs::DirectedPair{2, 3}));

  const json j = pcl::ibs::scanEvaluationJson("/scans/scan1.pcd", scene, e, names, 1.5, 3.0);
  EXPECT_EQ(j["scan"], "/scans/scan1.pcd");
  EXPECT_EQ(j["misses"][0]["reference"], "cup");
  EXPECT_EQ(j["misses"][0]["other"], "table");
  EXPECT_TRUE(j["misses"][0]["predicted"].is_null());
  EXPECT_EQ(j["false_claims"][0]["other"], "box");
  EXPECT_EQ(j["rests_on"].size(), 3u);
  EXPECT_EQ(j["rests_on"][2]["supported"], "4") << "a label no object has, as text";
  EXPECT_EQ(j["scores"][model]["precision"].get<double>(), 0.5);
  EXPECT_EQ(j["cpu_seconds"].get<double>(), 3.0);

  EXPECT_EQ(pcl::ibs::scanMistakeLines(scene, e, names),
            "    missed:  cup on_top_of table (predicted nothing: no shared IBS or no "
            "descriptor)\n    claimed: cup on_top_of box (not in the truth)\n");
  EXPECT_EQ(pcl::ibs::scanTableRow(e, 1.5, 3.0),
            "scan1                3      3      50.0      50.0       0      0     1.5     3.0");
  EXPECT_EQ(pcl::ibs::scanPercent(std::numeric_limits<double>::quiet_NaN()), "    -");
  const json none = pcl::ibs::relationCountsJson({});
  EXPECT_TRUE(none["precision"].is_null()) << "no claim: precision undefined";
}

TEST(CommandRecords, ADescribedSceneListsEachRelationOrWhyItHasNoDescriptor) {
  pcl::ibs::Scene scene = labelled({{1, "desk"}, {2, "lamp"}});
  scene.up = Eigen::Vector3f::UnitY();
  pcl::ibs::SceneRelations result;
  pcl::ibs::SceneRelation described, far;
  described.reference = 1;
  described.other = 2;
  described.importance_samples.reset(new pcl::PointCloud<pcl::ibs::IBSSample>);
  described.importance_samples->resize(7);
  far.reference = 2;
  far.other = 3; // no object has label 3: named by its label
  far.error = "too far apart";
  result.relations = {described, far};
  const json timings = {{"total", 1.0}};
  const json j = pcl::ibs::describedSceneJson("scene.json", scene, result, {}, timings);
  EXPECT_EQ(j["scene"], "scene.json");
  EXPECT_EQ(j["up"], json::array({0.f, 1.f, 0.f}));
  ASSERT_EQ(j["relations"].size(), 2u);
  EXPECT_EQ(j["relations"][0]["reference"], "desk");
  EXPECT_EQ(j["relations"][0]["other"], "lamp");
  EXPECT_EQ(j["relations"][0]["ibs_samples"].get<std::size_t>(), 7u);
  EXPECT_TRUE(j["relations"][0].contains("shape")) << "the descriptor's parts";
  EXPECT_EQ(j["relations"][1]["other"], "3");
  EXPECT_EQ(j["relations"][1]["error"], "too far apart");
  EXPECT_FALSE(j["relations"][1].contains("shape"));
  EXPECT_EQ(j["timings_ms"], timings);
}

TEST(CommandRecords, StabilityListsEveryPairOfTausWithNullForUndefined) {
  pcl::ibs::HierarchyStability s;
  s.taus = {0.1, 0.2, 0.3};
  s.gammas = {1.0, std::numeric_limits<double>::quiet_NaN(), 0.5};
  s.mean = 0.75;
  s.minimum = 0.5;
  s.undefined = 1;
  const json j = pcl::ibs::hierarchyStabilityJson(s);
  ASSERT_EQ(j["pairs"].size(), 3u);
  EXPECT_EQ(j["pairs"][1]["tau_a"].get<double>(), 0.1);
  EXPECT_EQ(j["pairs"][1]["tau_b"].get<double>(), 0.3);
  EXPECT_TRUE(j["pairs"][1]["gamma"].is_null());
  EXPECT_EQ(j["pairs"][2]["gamma"].get<double>(), 0.5);
  EXPECT_EQ(j["mean"].get<double>(), 0.75);
  EXPECT_EQ(j["undefined"].get<std::size_t>(), 1u);
}

TEST(CommandRecords, RetrievalReportTableAndAnswerNameTheirRows) {
  pcl::ibs::MeasuredRetrieval ibs, dis;
  ibs.name = "IBS d=1";
  ibs.mean = 0.5;
  ibs.interval = {0.25, 0.75};
  pcl::ibs::RoleRetrieval chair;
  chair.role = "chair";
  chair.queries = 3;
  chair.precision_at_half = 0.5;
  chair.per_query = {1.0, 0.5, 0.0};
  chair.query_objects = {{"kitchen", "c1"}, {"kitchen", "c2"}, {"office", "c3"}};
  ibs.roles = {chair};
  dis = ibs;
  dis.name = "DIS";
  dis.params.measure = pcl::ibs::RetrievalMeasure::DIS;
  dis.mean = 0.75;
  EXPECT_EQ(pcl::ibs::retrievalReportMarkdown({ibs, dis}),
            "| role | queries | IBS d=1 | DIS |\n|---|---|---|---|\n| chair | 3 | 0.50 | 0.50 |\n"
            "| **mean (95 % interval)** | | **0.50** (0.25-0.75) | **0.75** (0.25-0.75) |\n");
  const std::vector<pcl::ibs::MeasuredRetrieval> rows = {ibs, dis};
  EXPECT_EQ(pcl::ibs::bestIBSMeasure(rows).name, "IBS d=1") << "a baseline is never the best";
  const json report = pcl::ibs::retrievalReportJson("db.sqlite", "roles.json", 4, 9, rows);
  EXPECT_EQ(report["objects_with_role"].get<std::size_t>(), 9u);
  EXPECT_EQ(report["measures"][1]["measure"], "DIS");
  EXPECT_EQ(report["measures"][0]["roles"]["chair"]["queries"].get<std::size_t>(), 3u);
  // Each query by name beside its own figure, so the queries one measure loses are named.
  const auto& each = report["measures"][0]["roles"]["chair"]["per_query"];
  ASSERT_EQ(each.size(), 3u);
  EXPECT_EQ(each[2]["scene"], "office");
  EXPECT_EQ(each[2]["object"], "c3");
  EXPECT_EQ(each[1]["precision_at_50_recall"].get<double>(), 0.5);

  std::vector<pcl::ibs::SceneContexts> database(2);
  database[0].name = "kitchen";
  database[1].name = "office";
  database[1].objects.resize(2);
  database[1].objects[0].name = "desk";
  database[1].objects[1].name = "lamp";
  const auto [s, o] = pcl::ibs::findIndexedObject(database, "office", "lamp", "db.sqlite");
  EXPECT_EQ(s, 1u);
  EXPECT_EQ(o, 1u);
  try {
    pcl::ibs::findIndexedObject(database, "office", "sofa", "db.sqlite");
    ADD_FAILURE() << "no object 'sofa'";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "scene 'office' has no object 'sofa' (it has: desk, lamp)");
  }
  EXPECT_THROW(pcl::ibs::findIndexedObject(database, "attic", "lamp", "db.sqlite"),
               std::runtime_error);
  pcl::ibs::RetrievalParameters params;
  params.depth = 2;
  const json answer = pcl::ibs::retrievalAnswerJson(database, 1, 1, params, {{1, 0, 0.5}});
  EXPECT_EQ(answer["query"]["object"], "lamp");
  EXPECT_EQ(answer["depth"].get<std::size_t>(), 2u);
  EXPECT_EQ(answer["results"][0]["object"], "desk");
  EXPECT_EQ(answer["results"][0]["score"].get<double>(), 0.5);
}

} // namespace
