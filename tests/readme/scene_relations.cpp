// docs/relations.md's scene-relations snippet, verbatim between the snippet comments (the test
// Readme.SceneRelationsSnippetIsTheCompiledFile checks that); test_readme_snippets runs it.
// <snippet:scene-relations>
#include <pcl/ibs/analysis/dataset_features.h>
#include <pcl/ibs/analysis/relation_experiment.h>
#include <pcl/ibs/analysis/scene_relation_pipeline.h>
#include <pcl/ibs/scene_io.h>

#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>

// Trains a PDDB classifier on a pair data set (descriptors computed in parallel, cached in its
// folder) and saves it with the parameters its descriptors were computed with.
void trainModel(const std::string& dataset, const std::string& model_file,
                const pcl::ibs::PairDescriptionParameters& description = {}) {
  const auto data =
      pcl::ibs::labelledDescriptors(pcl::ibs::describeDataset(dataset, description, 0));
  pcl::ibs::RelationClassifier model;
  model.setFeatureSet(pcl::ibs::FeatureSet::PDDB);
  model.setClassNames(data.class_names);
  model.setDescriptionParameters(description); // saved with the model
  if (!model.train(data.descriptors, data.labels) || !model.save(model_file))
    throw std::runtime_error(model.getLastError()); // (train: 5-fold grid search of C, gamma)
}

// The relations of a scene's objects, exactly as `pcl_ibs classify predict` finds them: which
// objects interact (the scene's IBS), each such ordered pair described alone as the training
// pairs were, then classified.
void printRelations(const std::string& scene_file, const std::string& model_file) {
  auto model = std::make_shared<pcl::ibs::RelationClassifier>();
  if (!model->load(model_file)) // also reads the description parameters
    throw std::runtime_error(model->getLastError());
  pcl::ibs::SceneRelationPipeline pipeline;
  pipeline.setClassifier(model); // describe scenes as the training pairs were
  for (const auto& r : pipeline.compute(pcl::ibs::loadScene(scene_file)).relations)
    std::cout << r.reference << " "
              << (r.described() ? model->className(r.prediction.class_id) : "(" + r.error + ")")
              << " " << r.other << "\n";
}

// Thesis tables 4.2 and 4.3 (rows S, C, S+C x sets P, PDI, PDD, PDDB, DIS), as `pcl_ibs
// classify report` runs them; here the test accuracy of PDDB on all pairs.
double pddbAccuracy(const std::string& dataset,
                    const pcl::ibs::PairDescriptionParameters& description = {}) {
  const auto data =
      pcl::ibs::labelledDescriptors(pcl::ibs::describeDataset(dataset, description, 0));
  const auto rows = pcl::ibs::runRelationExperiment(data, nullptr, {});
  return rows[2].cells[3].test.accuracy(); // row S+C, column PDDB
}
// </snippet:scene-relations>
