#include <pcl/ibs/analysis/scene_relation_pipeline.h>

#include <pcl/ibs/parallel_for.h>
#include <pcl/ibs/scene_io.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <stdexcept>
#include <string>

namespace pcl {
namespace ibs {

namespace {

using Clock = std::chrono::steady_clock;

/** The ordered pairs (indices into relations) one job describes: one unordered pair both ways
 * when all relations are wanted (one IBS for the two), else a single direction. */
struct Job {
  std::size_t first = 0;
  std::optional<std::size_t> back;
};

} // namespace

void SceneRelationPipeline::setClassifier(const RelationClassifier::ConstPtr& classifier) {
  classifier_ = classifier;
  if (classifier_)
    params_ = classifier_->getDescriptionParameters();
}

SceneRelations SceneRelationPipeline::compute(const Scene& input) const {
  SceneRelations out;
  // Segmentation of a scan, support completion and the two-object check, as the commands do.
  ScenePreparationResult prepared = prepareScene(input, preparation_);
  out.scene = std::move(prepared.scene);
  out.small_clusters = std::move(prepared.small_clusters);
  out.segment_ms = prepared.segment_ms;
  out.support_points_added = prepared.support_points_added;
  const Scene& scene = out.scene;
  if (other_ && !reference_)
    throw SceneError("'" + scene.source + "': an other object needs a reference object");
  for (const auto& label : {reference_, other_})
    if (label && std::none_of(scene.objects.begin(), scene.objects.end(),
                              [&](const SceneObject& o) { return o.label == *label; }))
      throw SceneError("'" + scene.source + "': no object with label " + std::to_string(*label));

  out.ibs = computeSceneIBS(scene, params_.sceneIBS());
  const IBSMesh& ibs = out.ibs.surface->getIBS();
  for (const auto& a : scene.objects)
    for (const auto& b : scene.objects)
      if (a.label != b.label && (!reference_ || *reference_ == a.label) &&
          (!other_ || *other_ == b.label) && !ibs.polygonsOfPair(a.label, b.label).empty()) {
        SceneRelation r;
        r.reference = a.label;
        r.other = b.label;
        out.relations.push_back(r);
      }
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < out.relations.size(); ++i) {
    const SceneRelation& r = out.relations[i];
    if (reference_) {
      jobs.push_back({i, std::nullopt});
      continue;
    }
    const auto back = std::find_if(out.relations.begin(), out.relations.end(), [&](const auto& s) {
      return s.reference == r.other && s.other == r.reference;
    });
    const auto j = static_cast<std::size_t>(back - out.relations.begin());
    if (j > i) // each unordered pair once; polygonsOfPair is symmetric, so the back one exists
      jobs.push_back({i, j});
  }

  PairDescriptionParameters per_pair = params_;
  // The parallelism is over pairs; a single pair keeps the shape descriptor's own threads (its
  // result does not depend on their number).
  if (jobs.size() > 1)
    per_pair.relation.shape_threads = 1;
  auto finish = [&](SceneRelation& r, RelationDescriptor d) {
    r.descriptor = std::move(d);
    if (!classifier_)
      return;
    r.prediction = classifier_->predict(r.descriptor);
    if (r.prediction.class_id == 0)
      r.error = "the model cannot classify this descriptor (it lacks a part of the model's "
                "feature set)";
  };
  // Where a pair's importance samples go, if they are kept.
  auto samplesOf = [&](SceneRelation& r) -> pcl::PointCloud<IBSSample>* {
    if (!keep_importance_samples_)
      return nullptr;
    r.importance_samples = std::make_shared<pcl::PointCloud<IBSSample>>();
    return r.importance_samples.get();
  };
  auto describeOne = [&](SceneRelation& r) {
    try {
      finish(r, describeScenePair(scene, r.reference, r.other, per_pair, samplesOf(r)));
    } catch (const std::exception& e) {
      r.error = e.what();
    }
  };
  std::mutex progress_mutex;
  std::size_t done = 0;
  const auto t = Clock::now();
  parallelFor(jobs.size(), threads_, [&](std::size_t k) {
    SceneRelation& r = out.relations[jobs[k].first];
    if (!jobs[k].back) {
      describeOne(r);
    } else {
      SceneRelation& s = out.relations[*jobs[k].back];
      try {
        auto both = describeScenePairBothWays(scene, r.reference, r.other, per_pair, samplesOf(r),
                                              samplesOf(s));
        finish(r, std::move(both.first));
        finish(s, std::move(both.second));
      } catch (const std::exception&) { // one direction may still have a descriptor
        describeOne(r);
        describeOne(s);
      }
    }
    if (progress_) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      progress_(++done, jobs.size());
    }
  });
  out.describe_ms = millisecondsSince(t);
  return out;
}

pcl::PointCloud<IBSSample> gatherImportanceSamples(const SceneRelations& relations) {
  pcl::PointCloud<IBSSample> all;
  for (const auto& r : relations.relations) {
    if (!r.described())
      throw std::runtime_error(r.error);
    if (!r.importance_samples)
      throw std::runtime_error("the importance samples of pair (" + std::to_string(r.reference) +
                               ", " + std::to_string(r.other) +
                               ") were not kept (setKeepImportanceSamples)");
    all += *r.importance_samples;
  }
  return all;
}

} // namespace ibs
} // namespace pcl
