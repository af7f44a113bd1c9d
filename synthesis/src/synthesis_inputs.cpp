#include <pcl/ibs/synthesis/synthesis_inputs.h>

#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/synthesis/synthesis_json.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace pcl {
namespace ibs {

SynthesisOfferError::SynthesisOfferError(const std::string& object_name, const std::string& objects,
                                         bool unknown_object)
    : std::invalid_argument(unknown_object
                                ? "new objects offered for '" + object_name +
                                      "': the example has no object '" + object_name +
                                      "' (it has: " + objects + ")"
                                : "no new object offered for example object '" + object_name + "'"),
      object(object_name), example_objects(objects), unknown(unknown_object) {}

SynthesisInputs loadSynthesisInputs(const SynthesisRequest& request) {
  SynthesisInputs inputs;
  if (!request.scan.objects.empty())
    inputs.scan = loadScanExample(request.example, request.scan);
  inputs.example = inputs.scan ? inputs.scan->scene : loadScene(request.example);
  requireAtLeastTwoObjects(inputs.example);
  const auto& objects = inputs.example.objects;
  std::string names;
  for (const auto& o : objects)
    names += (names.empty() ? "" : ", ") + o.name;
  std::vector<std::string> items;
  for (const auto& [name, offered] : request.offers) {
    if (std::none_of(objects.begin(), objects.end(),
                     [&](const SceneObject& o) { return o.name == name; }))
      throw SynthesisOfferError(name, names, true);
    items.insert(items.end(), offered.begin(), offered.end());
  }
  for (const auto& o : objects)
    if (std::none_of(request.offers.begin(), request.offers.end(),
                     [&](const auto& offer) { return offer.first == o.name; }))
      throw SynthesisOfferError(o.name, names, false);
  CandidateSetParameters load = request.candidates;
  load.default_up = inputs.example.up;
  inputs.candidates = loadCandidates(items, load);
  return inputs;
}

void addOffers(SceneSynthesis& synthesis, const SynthesisRequest& request,
               const CandidateSet& candidates) {
  for (const auto& [name, items] : request.offers)
    for (const auto& item : items)
      synthesis.addCandidate(name, candidates.at(item));
}

std::vector<std::string> writeSynthesizedScenes(const SynthesisResult& result,
                                                const Eigen::Vector3f& up, const std::string& dir,
                                                const nlohmann::json& fixed) {
  std::vector<std::string> files;
  for (const auto& scene : result.scenes) {
    const std::string file =
        (std::filesystem::path(dir) / (synthesizedSceneStem(scene.rank) + ".json")).string();
    std::ofstream out(file);
    out << synthesizedSceneFileJson(result, scene, up, dir, fixed).dump(2) << "\n";
    out.close();
    if (!out)
      throw std::runtime_error("cannot write '" + file + "'");
    files.push_back(file);
  }
  return files;
}

} // namespace ibs
} // namespace pcl
