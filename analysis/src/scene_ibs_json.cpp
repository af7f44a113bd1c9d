#include <pcl/ibs/analysis/scene_ibs_json.h>

#include <map>
#include <string>

namespace pcl {
namespace ibs {
namespace {

/** Per pair of objects the contact distance and bisector tolerance (scene units), and per
 * object its sample spacing. */
nlohmann::json contactPairsJson(const RefinementReport& r) {
  nlohmann::json pairs = nlohmann::json::array();
  for (const auto& p : r.contact_pairs)
    pairs.push_back({{"labels", {p.label_a, p.label_b}},
                     {"contact_distance", p.contact_distance},
                     {"bisector_tolerance", p.bisector_tolerance}});
  nlohmann::json spacing = nlohmann::json::object();
  for (const auto& [label, s] : r.sample_spacing)
    spacing[std::to_string(label)] = s;
  return {{"pairs", pairs}, {"sample_spacing", spacing}};
}

} // namespace

nlohmann::json bettiJson(const BettiNumbers& b) {
  return {{"b0", b.b0}, {"b1", b.b1}, {"b2", b.b2}};
}

nlohmann::json refinementJson(const RefinementReport& r) {
  nlohmann::json rounds = nlohmann::json::array();
  for (const auto& k : r.per_round)
    rounds.push_back({{"offending_vertices", k.offending_vertices},
                      {"max_excess", k.max_excess},
                      {"inside_solid", k.inside},
                      {"max_depth", k.max_depth},
                      {"samples_added", k.samples_added}});
  return {{"checked", r.checked},
          {"criterion", "a penetration is an IBS vertex nearer to an object's true surface "
                        "(mesh triangles, or a cloud's points) than to the two samples it "
                        "bisects, by more than max(contact distance, 10% of that sample "
                        "distance); within twice its pair's contact distance of every object "
                        "it separates (the band), a vertex whose signed distances to them "
                        "differ by more than the pair's bisector_tolerance; and any vertex "
                        "deeper than half that tolerance inside a solid, except in the overlap "
                        "of the two it separates (inside_solid_left counts those)"},
          {"contact_distance", r.contact_distance},
          {"contact_distance_max", r.contact_distance_max},
          {"contact_rule", r.contact_rule},
          {"contact_pairs", contactPairsJson(r)},
          {"inside_solid_left", r.inside_solid_left},
          {"max_inside_depth_left", r.max_inside_depth_left},
          {"rounds", r.rounds},
          {"penetrations_initial", r.penetrations_initial},
          {"penetrations_left", r.penetrations_left},
          {"max_excess_left", r.max_excess_left},
          {"samples_added", r.samples_added},
          {"reference_promoted", r.reference_promoted},
          {"contact_paired", r.contact_paired},
          {"contact_moved", r.contact_moved},
          {"contact_dropped", r.contact_dropped},
          {"coincident_removed", r.coincident_removed},
          {"timings_ms",
           {{"triangulation", r.triangulation_ms},
            {"extraction", r.extraction_ms},
            {"surface_test", r.surface_test_ms},
            {"coincident", r.coincident_ms},
            {"refining", r.milliseconds}}},
          {"per_round", rounds}};
}

nlohmann::json smallClustersJson(const std::vector<SmallCluster>& small) {
  nlohmann::json j = nlohmann::json::array();
  for (const auto& c : small)
    j.push_back({{"points", c.points},
                 {"extent_m", c.extent},
                 {"largest_extent_m", c.largest_extent},
                 {"gap_m", c.gap},
                 {"merged_into", c.merged_into ? nlohmann::json(c.merged_into) : nullptr}});
  return j;
}

nlohmann::json sceneIBSJson(const Scene& scene, const SceneIBS& result, const BettiNumbers& betti,
                            const std::vector<PairSummary>& pairs) {
  const auto& ibs = *result.surface;
  const IBSMesh& surface = ibs.getIBS();
  const auto& stats = ibs.getBisectorStats();
  std::map<std::uint32_t, std::string> names;
  nlohmann::json objects = nlohmann::json::array();
  std::map<std::uint32_t, std::size_t> final_counts;
  for (const auto& p : *ibs.getSamples())
    ++final_counts[p.label];
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const auto& o = scene.objects[k];
    names[o.label] = o.name;
    objects.push_back({{"name", o.name},
                       {"label", o.label},
                       {"source", o.mesh ? "mesh" : "cloud"},
                       {"samples", result.sampled.samples_per_label[k]},
                       {"samples_after_refinement", final_counts[o.label]}});
  }
  nlohmann::json pair_list = nlohmann::json::array();
  for (const auto& s : pairs)
    pair_list.push_back({{"a", names[s.label_a]},
                         {"b", names[s.label_b]},
                         {"label_a", s.label_a},
                         {"label_b", s.label_b},
                         {"polygons", s.polygons},
                         {"area", s.area},
                         {"min_distance", s.min_distance},
                         {"mean_distance", s.mean_distance},
                         {"betti", bettiJson(s.betti)}});
  return {{"objects", objects},
          {"ibs",
           {{"polygons", surface.size()},
            {"vertices", surface.vertices.size()},
            {"area", surface.area(surface.allPolygons())},
            {"voronoi_sites", stats.sites},
            {"unbounded_ridges_dropped", stats.unbounded_dropped}}},
          {"betti", bettiJson(betti)},
          {"pairs", pair_list},
          {"origin", {scene.origin.x(), scene.origin.y(), scene.origin.z()}},
          {"refinement", refinementJson(ibs.getRefinementReport())}};
}

nlohmann::json sceneIBSParametersJson(const SceneIBSParameters& params) {
  return {{"samples_per_object", params.sampling.samples_per_object},
          {"seed", params.sampling.seed},
          {"refine_rounds", params.ibs.max_refinement_rounds},
          {"bounding_sphere_scale", params.ibs.bounding_sphere_scale},
          {"keep_all_points", params.sampling.keep_all_points}};
}

} // namespace ibs
} // namespace pcl
