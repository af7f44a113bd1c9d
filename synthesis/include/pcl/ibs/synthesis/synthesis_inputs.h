#pragma once
/**
 * \file synthesis_inputs.h
 * What a synthesis run is asked for, read before the long work starts: the example (a scene
 * file, or a labelled scan whose objects are named: scan_example.h) and, for each of its
 * objects, the new objects offered to replace it (candidate_set.h), checked against the
 * example's objects; and the ranked results written as scene files (what `pcl_ibs synthesize`
 * writes as DIR/result_NN.json).
 *
 *   pcl::ibs::SynthesisRequest request;
 *   request.example = "chair_under_desk.json";
 *   request.offers = {{"chair", {"stool.obj"}}, {"desk", {"table.obj", "bench.obj"}}};
 *   request.candidates.output_dir = "out";
 *   const pcl::ibs::SynthesisInputs inputs = pcl::ibs::loadSynthesisInputs(request);
 *   pcl::ibs::SceneSynthesis synthesis;
 *   synthesis.setExample(inputs.example);
 *   pcl::ibs::addOffers(synthesis, request, inputs.candidates);
 */
#include <pcl/ibs/scene.h>
#include <pcl/ibs/synthesis/candidate_set.h>
#include <pcl/ibs/synthesis/scan_example.h>
#include <pcl/ibs/synthesis/scene_synthesis.h>

#include <nlohmann/json.hpp>

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief A synthesis run as a user asks for it. */
struct SynthesisRequest {
  /** The example: a scene file, or a labelled scan when scan.objects names its objects. */
  std::string example;
  /** A scan example's objects, support and completion (empty objects: a scene file). */
  ScanExampleParameters scan;
  /** Per example object (by name), the items offered to replace it: mesh paths or SCAN:LABEL. */
  std::vector<std::pair<std::string, std::vector<std::string>>> offers;
  /** How the items are read; default_up is replaced by the example's up. */
  CandidateSetParameters candidates;
};

/** \brief An offer that does not match the example's objects: one for an object the example
 * does not have, or an example object offered nothing. */
struct SynthesisOfferError : std::invalid_argument {
  /** \brief The error, with its one-line message.
   * \param[in] object the object named
   * \param[in] example_objects the example's objects, ", " between them
   * \param[in] unknown whether `object` is not the example's (else it has no offer) */
  SynthesisOfferError(const std::string& object, const std::string& example_objects, bool unknown);
  std::string object;          ///< the object named
  std::string example_objects; ///< the example's objects, ", " between them
  bool unknown = false; ///< true: an offer for an object the example lacks; false: none for it
};

/** \brief What a run's request reads. */
struct SynthesisInputs {
  std::optional<ScanExample> scan; ///< a scan example, prepared (loadScanExample)
  Scene example;                   ///< the example scene (a scan's: its hulls and support)
  CandidateSet candidates;         ///< every offered item, read once
};

/** \brief Reads the example and every offered item, after checking the offers name the
 * example's objects, each of them once at least.
 * \param[in] request the example, the offers and how to read them
 * \return the example and the candidates (a scan item's surface is not written:
 * CandidateSet::writeScanMeshes)
 * \throws SynthesisOfferError (one line) for an offer naming no example object (the line
 * names the example's objects) or an example object without an offer; SceneError (one line)
 * for an example of fewer than two objects or a file that cannot be read */
SynthesisInputs loadSynthesisInputs(const SynthesisRequest& request);

/** \brief Offers every item of the request to its example object.
 * \param[in,out] synthesis a synthesis whose example is set
 * \param[in] request the offers
 * \param[in] candidates the items read (loadSynthesisInputs) */
void addOffers(SceneSynthesis& synthesis, const SynthesisRequest& request,
               const CandidateSet& candidates);

/** \brief Writes each ranked result as a scene file DIR/result_NN.json
 * (synthesizedSceneFileJson).
 * \param[in] result the run's result
 * \param[in] up the example's up axis
 * \param[in] dir the run's folder
 * \param[in] fixed a scan example's support, in every result (null: none)
 * \return the files written, in rank order
 * \throws std::runtime_error naming a file that cannot be written */
std::vector<std::string> writeSynthesizedScenes(const SynthesisResult& result,
                                                const Eigen::Vector3f& up, const std::string& dir,
                                                const nlohmann::json& fixed);

} // namespace ibs
} // namespace pcl
