#pragma once
/**
 * \file scene_synthesis.h
 * New scenes from an example scene and new objects (thesis ch. 6, fig. 6.6): every new object is
 * fitted to its example object's sides of the example's IBSs, and every combination of fits
 * (one per example object) is checked for penetration and ranked.
 *
 * \code
 * pcl::ibs::SceneSynthesis synthesis;
 * synthesis.setExample(pcl::ibs::loadScene("chair_under_desk.json"));   // IBS, feature points, SCF
 * synthesis.addCandidate("chair", std::make_shared<pcl::ibs::CandidateObject>(
 *     "stool.obj", pcl::ibs::loadMesh("stool.obj"), Eigen::Vector3f::UnitY()));
 * synthesis.addCandidate("desk", ...);
 * const pcl::ibs::SynthesisResult result = synthesis.compute();
 * for (const auto& scene : result.scenes)            // best first
 *   for (std::size_t fit : scene.fits)
 *     std::cout << result.fits[fit].candidate << "\n" << result.fits[fit].placement << "\n";
 * \endcode
 *
 * More than two objects (the thesis leaves it to future work): the example's objects that are
 * close (SynthesisParameters::interaction_gap) each share an IBS; an object's feature points are
 * those of all its sides together, so its replacement is fitted to every IBS it shares at once
 * (a desk to the chair under it and the lamp on it). A combination is scored by all sides
 * together (the summed eq. 6.2 error over the summed d_original) and checked for penetration
 * between every two of its objects.
 *
 * Before the check, a combination's objects are adjusted to each other: an object resting on
 * another in the example has its replacement moved along up onto the replaced support's highest
 * surface under its footprint (support_contact.h, SynthesisParameters::rest_on_support; nothing
 * of the support under it rejects the combination), and an overlap deeper than the contact band
 * is slid clear (combination_adjustment.h); the scene's placements and score are then the
 * adjusted ones.
 *
 * From a scan: setExample(ScanExample) (scan_example.h).
 *
 * What is kept: one fit per (example object, candidate): the upright one with the smallest
 * distance error of SynthesisParameters::match_attempts hashing seeds (the thesis keeps the
 * single best match, and discards it when tilted). Score: lower is better, 0 = the example's
 * distances exactly.
 */
#include <pcl/ibs/progress.h>
#include <pcl/ibs/scene.h>
#include <pcl/ibs/synthesis/candidate_object.h>
#include <pcl/ibs/synthesis/object_fitting.h>
#include <pcl/ibs/synthesis/synthesis_example.h>
#include <pcl/ibs/synthesis/synthesis_parameters.h>

#include <Eigen/StdVector>

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** One synthesized scene: a fit per example object. */
struct SynthesizedScene {
  std::size_t rank = 0; ///< 1 = best
  /** Summed |d_current - d_original| over summed d_original, over every object's feature
   * points (eq. 6.2, normalised); lower is better. */
  double score = 0.0;
  /** Index into SynthesisResult::fits, one per example object, in the example's order. */
  std::vector<std::size_t> fits;
  /** Each object's pose in this scene (candidate frame -> scene), in the example's order: its
   * fit's placement, moved by the combination's adjustments (combination_adjustment.h). */
  std::vector<Eigen::Matrix4f, Eigen::aligned_allocator<Eigen::Matrix4f>> placements;
  /** What the adjustments did, one line each ("lamp rested on desk: moved 0.012 along up"). */
  std::vector<std::string> adjustments;
  float tilt_degrees = 0.f;      ///< largest over its objects
  float penetration_depth = 0.f; ///< deepest over its pairs (placement_penetration.h), scene units
  /** Largest share of one object's surface samples inside another beyond the contact band. */
  float penetration_fraction = 0.f;
};

/** A fit or a combination that was discarded, and why. */
struct SynthesisRejection {
  std::vector<std::string> objects; ///< "example object=candidate id" for each involved
  std::string reason;               ///< why it was discarded
};

/** \brief What SceneSynthesis::compute gives: the fits, the ranked scenes, the rejections. */
struct SynthesisResult {
  std::vector<ObjectFit> fits;          ///< every (example object, candidate) fit
  std::vector<SynthesizedScene> scenes; ///< the valid combinations, best first, at most top_k
  std::size_t valid_combinations = 0;   ///< before the top_k cut
  std::vector<SynthesisRejection> rejected; ///< every fit or combination discarded
  double total_ms = 0.0; ///< compute(); the example's preparation is SynthesisExample::total_ms
};

/** \brief Scene synthesis from an example (thesis 6.4.3): new meshes fitted to the example's
 * objects' sides of its IBSs, combined, adjusted and ranked. */
class SceneSynthesis {
public:
  using Ptr = std::shared_ptr<SceneSynthesis>; ///< shared pointer
  using ConstPtr = std::shared_ptr<const SceneSynthesis>; ///< shared pointer to const

  /** Before setExample (it uses them). */
  void setParameters(const SynthesisParameters& params) { params_ = params; }
  /** \brief The value set by setParameters. \return it */
  const SynthesisParameters& getParameters() const { return params_; }
  /** Called with (fits and combinations done, in all) during compute(). */
  void setProgressCallback(const ProgressCallback& progress) { progress_ = progress; }

  /** The example scene (meshes): its IBSs, feature points, SCF and hash tables are computed
   * here. Clears the candidates. \throws SceneError / std::runtime_error (one line). */
  void setExample(const Scene& scene);
  /** An example read from a labelled scan (scan_example.h): its seen surfaces, its support
   * plane as the floor, only the feature points the scan is evidence for. */
  void setExample(const ScanExample& scan);
  /** \brief The value set by setExample. \return it */
  const SynthesisExample& getExample() const { return example_; }

  /** Offers a replacement for the example object called `name` (a candidate may be offered for
   * several objects; its open space is described once). \throws SceneError on an unknown name. */
  void addCandidate(const std::string& name, const CandidateObject::Ptr& candidate);

  /** Fits every candidate, combines, checks and ranks. \throws std::runtime_error (one line)
   * without an example, when an example object has no candidate, or on too many combinations. */
  SynthesisResult compute();

  /** One fit, as compute() does it (benchmarks time this step). */
  ObjectFit fit(const std::string& name, CandidateObject& candidate);

private:
  void prepared(SynthesisExample example);
  std::size_t indexOf(const std::string& name) const;

  SynthesisParameters params_;
  SynthesisExample example_;
  std::vector<FeaturePointHashing::Ptr> hashing_;             // per example object
  std::vector<std::vector<CandidateObject::Ptr>> candidates_; // per example object
  float margin_factor_ = 0.f;
  ProgressCallback progress_;
};

} // namespace ibs
} // namespace pcl
