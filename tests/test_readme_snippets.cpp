// The README's C++ snippets are code that compiles and runs: each is a region of a file that a
// build compiles (the relation-descriptor one against the installed package, in
// tests/consumer; the scene-relations one here), and the README shows that region verbatim.
#include "scratch_dir.h"
#include "test_paths.h"

#include <pcl/ibs/analysis/relation_extraction.h>
#include <pcl/ibs/generators/pair_dataset.h>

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

/** The README's code block of snippet `name` equals the marked region of `file`. */
void expectSnippetIsTheFile(const std::string& name, const std::string& file) {
  const std::string readme = readFile(pcl_ibs_test::sourceDir() + "/README.md");
  const std::string section =
      between(readme, "<!-- snippet:" + name + " -->", "<!-- /snippet:" + name + " -->");
  const std::string code = between(section, "```cpp", "```");
  ASSERT_FALSE(code.empty()) << "README.md has no " << name << " snippet";
  const std::string compiled = between(readFile(pcl_ibs_test::sourceDir() + "/" + file),
                                       "// <snippet:" + name + ">", "// </snippet:" + name + ">");
  EXPECT_EQ(code, compiled);
}

TEST(Readme, RelationDescriptorSnippetIsTheCompiledConsumerFile) {
  expectSnippetIsTheFile("relation-descriptor", "tests/consumer/readme_relation_descriptor.cpp");
}

TEST(Readme, SCFSnippetIsTheCompiledConsumerFile) {
  expectSnippetIsTheFile("scf", "tests/consumer/readme_scf.cpp");
}

TEST(Readme, RegistrationSnippetIsTheCompiledConsumerFile) {
  expectSnippetIsTheFile("registration", "tests/readme/registration_usage.cpp");
}

TEST(Readme, SceneRelationsSnippetIsTheCompiledFile) {
  expectSnippetIsTheFile("scene-relations", "tests/readme/scene_relations.cpp");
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
