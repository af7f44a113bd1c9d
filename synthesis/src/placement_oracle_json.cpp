#include <pcl/ibs/canonical_path.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/synthesis/placement_oracle_json.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

namespace pcl {
namespace ibs {

namespace fs = std::filesystem;

nlohmann::json placementVerdictJson(const PlacementCheck& c, const PlacementVerdict& v) {
  return {{"a", c.a},
          {"b", c.b},
          {"relation", placementRelationName(c.relation)},
          {"valid", v.valid},
          {"reason", v.reason},
          {"floor_checked", v.floor_checked},
          {"floor_offset", v.floor_offset},
          {"penetration_depth", v.penetration_depth},
          {"penetration_share", v.penetration_share},
          {"tucked_share", v.tucked_share},
          {"seat_height", v.seat_height},
          {"top_underside", v.top_underside},
          {"hanging_gap_deg", v.hanging_gap_deg},
          {"linking_number", v.linking_number},
          {"peg_reach", v.peg_reach},
          {"peg_radius", v.peg_radius},
          {"gap_rule_valid", v.gap_rule_valid},
          {"gap_rule_gap_deg", v.gap_rule_gap_deg},
          {"com_below_peg", v.com_below_peg},
          {"peg_samples", v.peg_samples},
          {"contact_area", v.contact_area},
          {"contact_gap", v.contact_gap},
          {"com_over_support", v.com_over_support}};
}

nlohmann::json judgeSceneJson(const Scene& scene, const Scene& example,
                              const std::vector<PlacementCheck>& checks,
                              const PlacementOracleParameters& params) {
  nlohmann::json pairs = nlohmann::json::array();
  bool valid = true;
  for (const auto& c : checks) {
    const auto v = judgePlacement(scene, example, c.a, c.b, c.relation, params);
    valid = valid && v.valid;
    pairs.push_back(placementVerdictJson(c, v));
  }
  return {{"valid", valid}, {"pairs", pairs}};
}

std::size_t judgeSynthesisResults(nlohmann::json& results, const std::string& dir,
                                  const std::vector<PlacementCheck>& checks,
                                  const PlacementOracleParameters& params, float scan_contact_gap) {
  const std::string example_path = results.at("example").get<std::string>();
  const Scene example = loadScene(example_path);
  for (const auto& c : checks)
    for (const auto& name : {c.a, c.b})
      if (std::none_of(example.objects.begin(), example.objects.end(),
                       [&](const SceneObject& o) { return o.name == name; }))
        throw std::invalid_argument("the example has no object '" + name + "'");
  // The example's own mesh per object name, to tell results that re-find the example.
  const nlohmann::json example_json = nlohmann::json::parse(std::ifstream(example_path));
  std::map<std::string, std::string> own;
  for (const auto& o : example_json.at("objects"))
    own[o.at("name")] = canonicalPath(
        (fs::path(example_path).parent_path() / o.at("mesh").get<std::string>()).string());

  // A scanned example's contacts are hidden from the sensor (PlacementOracleParameters::
  // hidden_contact_gap); its results are placed surfaces, judged as meshes.
  PlacementOracleParameters example_params = params;
  if (example_json.contains("scan"))
    example_params.hidden_contact_gap = scan_contact_gap;
  results["example_oracle"] = judgeSceneJson(example, example, checks, example_params);
  std::size_t valid = 0;
  for (auto& r : results.at("results")) {
    const Scene scene = loadScene((fs::path(dir) / r.at("scene").get<std::string>()).string());
    nlohmann::json verdict = judgeSceneJson(scene, example, checks, params);
    std::size_t same = 0;
    for (const auto& o : r.at("objects"))
      same += own.count(o.at("name")) &&
              own.at(o.at("name")) == canonicalPath(o.at("mesh").get<std::string>());
    verdict["example_meshes"] = same;
    verdict["is_example"] = same == r.at("objects").size();
    valid += verdict["valid"].get<bool>();
    r["oracle"] = verdict;
  }
  results["oracle_criteria"] = {{"samples_per_object", params.samples_per_object},
                                {"floor_tolerance", params.floor_tolerance},
                                {"penetration_depth", params.penetration_depth},
                                {"contact_tolerance", params.contact_tolerance},
                                {"contact_area", params.contact_area},
                                {"tucked_share", params.tucked_share},
                                {"seat_min_height", params.seat_min_height},
                                {"top_min_height", params.top_min_height},
                                {"handle_fraction", params.handle_fraction},
                                {"scan_example_contact_gap", example_params.hidden_contact_gap}};
  return valid;
}

} // namespace ibs
} // namespace pcl
