// The C++ snippets of the README and of the docs pages are code that compiles and runs: each is
// a region of a file that a build compiles (the relation-descriptor, SCF and registration ones
// against the installed package, in tests/consumer; the IBS and scene-relations ones here), and
// the page shows that region verbatim.
#include "analytic_solids.h"
#include "scratch_dir.h"
#include "test_paths.h"

#include <pcl/conversions.h>
#include <pcl/ibs/analysis/relation_extraction.h>
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/generators/pair_dataset.h>
#include <pcl/ibs/primitives.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

// tests/readme/scene_relations.cpp
void trainModel(const std::string& dataset, const std::string& model_file,
                const pcl::ibs::PairDescriptionParameters& description);
void printRelations(const std::string& scene_file, const std::string& model_file);
double pddbAccuracy(const std::string& dataset,
                    const pcl::ibs::PairDescriptionParameters& description);
// tests/readme/ibs_usage.cpp
pcl::PolygonMesh restingIBS(const pcl::PolygonMesh::ConstPtr& table,
                            const pcl::PolygonMesh::ConstPtr& object, pcl::ibs::BettiNumbers& pair);

namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/** The text between the line holding `begin` and the next line holding `end`. */
std::string between(const std::string& text, const std::string& begin, const std::string& end) {
  const auto b = text.find(begin);
  if (b == std::string::npos)
    return {};
  const auto start = text.find('\n', b) + 1;
  const auto e = text.find(end, start);
  if (e == std::string::npos)
    return {};
  return text.substr(start, text.rfind('\n', e) + 1 - start);
}

/** The code block of snippet `name` in the page `page` (README.md or a page under docs/) equals the
 * marked region of `file`. */
void expectSnippetIsTheFile(const std::string& page, const std::string& name,
                            const std::string& file) {
  const std::string text = readFile(pcl_ibs_test::sourceDir() + "/" + page);
  const std::string section =
      between(text, "<!-- snippet:" + name + " -->", "<!-- /snippet:" + name + " -->");
  const std::string code = between(section, "```cpp", "```");
  ASSERT_FALSE(code.empty()) << page << " has no " << name << " snippet";
  const std::string compiled = between(readFile(pcl_ibs_test::sourceDir() + "/" + file),
                                       "// <snippet:" + name + ">", "// </snippet:" + name + ">");
  EXPECT_EQ(code, compiled);
}

TEST(Readme, IBSSnippetIsTheCompiledFile) {
  expectSnippetIsTheFile("README.md", "ibs", "tests/readme/ibs_usage.cpp");
}

TEST(Readme, RelationDescriptorSnippetIsTheCompiledConsumerFile) {
  expectSnippetIsTheFile("docs/relations.md", "relation-descriptor",
                         "tests/consumer/readme_relation_descriptor.cpp");
}

TEST(Readme, SCFSnippetIsTheCompiledConsumerFile) {
  expectSnippetIsTheFile("docs/scf.md", "scf", "tests/consumer/readme_scf.cpp");
}

TEST(Readme, RegistrationSnippetIsTheCompiledConsumerFile) {
  expectSnippetIsTheFile("docs/registration.md", "registration",
                         "tests/readme/registration_usage.cpp");
}

TEST(Readme, SceneRelationsSnippetIsTheCompiledFile) {
  expectSnippetIsTheFile("docs/relations.md", "scene-relations",
                         "tests/readme/scene_relations.cpp");
}

TEST(Readme, IBSSnippetGivesOneSheetOutsideBothSolids) {
  // A box standing on a table top: their IBS is one sheet between them (b = (1, 0, 0)), and no
  // vertex of the mesh lies inside either solid, checked against the analytic boxes (not the
  // refinement's own mesh distances) with the IBS's contact tolerance: twice the contact
  // distance, 0.2 % of the scene's diagonal (IBSParameters::contact_distance).
  namespace prim = pcl::ibs::primitives;
  const Eigen::Vector3f table_lo(-0.5f, -0.5f, -0.03f), table_hi(0.5f, 0.5f, 0.f);
  const Eigen::Vector3f box_lo(-0.1f, -0.1f, 0.f), box_hi(0.1f, 0.1f, 0.2f);
  const auto table = pcl::make_shared<pcl::PolygonMesh>(prim::makeBox(table_lo, table_hi));
  const auto box = pcl::make_shared<pcl::PolygonMesh>(prim::makeBox(box_lo, box_hi));
  pcl::ibs::BettiNumbers pair;
  const pcl::PolygonMesh mesh = restingIBS(table, box, pair);
  EXPECT_EQ(pair, (pcl::ibs::BettiNumbers{1, 0, 0}))
      << "b0 " << pair.b0 << " b1 " << pair.b1 << " b2 " << pair.b2;

  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  ASSERT_FALSE(vertices.empty());
  const float diagonal = (Eigen::Vector3f(0.5f, 0.5f, 0.2f) - table_lo).norm();
  const float tolerance = 2.f * 2e-3f * diagonal;
  const auto in_table = pcl_ibs_test::boxDepth(table_lo, table_hi);
  const auto in_box = pcl_ibs_test::boxDepth(box_lo, box_hi);
  float deepest = 0.f;
  for (const auto& v : vertices)
    deepest = std::max({deepest, in_table(v.getVector3fMap()), in_box(v.getVector3fMap())});
  EXPECT_LE(deepest, tolerance) << vertices.size() << " vertices";
}

TEST(Readme, SceneRelationsSnippetTrainsClassifiesAndReports) {
  // A small data set of every class (sparser sampling than the defaults, to stay quick).
  const pcl_ibs_test::ScratchDir scratch("pcl_ibs_readme");
  const std::string dataset = (scratch.path() / "pairs").string();
  const std::string model = (scratch.path() / "model.yml").string();
  pcl::ibs::writePairDataset(pcl::ibs::generatePairDataset(64, 3, 20), dataset);
  pcl::ibs::PairDescriptionParameters description;
  description.sampling.samples_per_object = 300;
  description.relation.ibs_samples = 200;

  trainModel(dataset, model, description);
  testing::internal::CaptureStdout();
  printRelations(dataset + "/pair_00000.json", model);
  const std::string printed = testing::internal::GetCapturedStdout();
  // Both directions of the pair, each with one of the 16 class names.
  const auto& names = pcl::ibs::relationClassNames();
  std::istringstream lines(printed);
  std::string line;
  std::set<std::string> pairs;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string reference, relation, other;
    words >> reference >> relation >> other;
    EXPECT_NE(std::find(names.begin(), names.end(), relation), names.end()) << line;
    pairs.insert(reference + "-" + other);
  }
  EXPECT_EQ(pairs, (std::set<std::string>{"1-2", "2-1"})) << printed;

  // 16 classes: chance is about 6 %; even this small set puts PDDB far above it (measured 0.81).
  const double accuracy = pddbAccuracy(dataset, description);
  std::printf("PDDB test accuracy on the 30 %% split of %s: %.3f\n", dataset.c_str(), accuracy);
  EXPECT_GE(accuracy, 0.6);
}

} // namespace
