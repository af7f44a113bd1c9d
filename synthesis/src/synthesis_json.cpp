#include <pcl/ibs/canonical_path.h>
#include <pcl/ibs/json_matrix.h>
#include <pcl/ibs/synthesis/synthesis_json.h>
#include <pcl/io/ply_io.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

namespace fs = std::filesystem;

void writeMesh(const pcl::PolygonMesh& mesh, const fs::path& path) {
  writeSynthesisMesh(mesh, path.string());
}

/** An up axis as the scene files write it. */
nlohmann::json upJson(const Eigen::Vector3f& up) {
  return {up.x(), up.y(), up.z()};
}

/** The new objects of a result, by example object name, with the candidate's id as mesh. */
nlohmann::json resultObjectsJson(const SynthesisResult& result, const SynthesizedScene& scene) {
  nlohmann::json objects = nlohmann::json::array();
  for (std::size_t i = 0; i < scene.fits.size(); ++i)
    objects.push_back({{"name", result.fits[scene.fits[i]].object},
                       {"mesh", result.fits[scene.fits[i]].candidate},
                       {"transform", rowMajorJson(scene.placements[i])}});
  return objects;
}

} // namespace

void writeSynthesisMesh(const pcl::PolygonMesh& mesh, const std::string& path) {
  if (pcl::io::savePLYFileBinary(path, mesh) != 0)
    throw std::runtime_error("cannot write '" + path + "'");
}

std::string synthesizedSceneStem(std::size_t rank) {
  char name[32];
  std::snprintf(name, sizeof name, "result_%02zu", rank);
  return name;
}

nlohmann::json objectFitJson(const ObjectFit& f) {
  return {{"object", f.object},
          {"mesh", f.candidate},
          {"accepted", f.accepted},
          {"reason", f.reason},
          {"scale", f.scale},
          {"transform", rowMajorJson(f.placement)},
          {"tilt_deg", f.tilt_degrees},
          {"relative_distance_error", f.relativeError()},
          {"scf_mismatch", f.scf_mismatch},
          {"feature_points", f.feature_points},
          {"candidate_points", f.candidate_points},
          {"hashing_inliers", f.hashing_inliers},
          {"attempts", f.attempts},
          {"timings_ms",
           {{"open_space", f.ms.open_space},
            {"scf", f.ms.scf},
            {"candidates", f.ms.candidates},
            {"hashing", f.ms.hashing},
            {"icp", f.ms.icp},
            {"total", f.ms.total}}}};
}

nlohmann::json synthesizedSceneFileJson(const SynthesisResult& result,
                                        const SynthesizedScene& scene, const Eigen::Vector3f& up,
                                        const std::string& dir, const nlohmann::json& fixed) {
  nlohmann::json objects = nlohmann::json::array();
  for (std::size_t i = 0; i < scene.fits.size(); ++i) {
    const auto& fit = result.fits[scene.fits[i]];
    objects.push_back({{"name", fit.object},
                       {"mesh", fs::relative(fit.candidate, fs::absolute(dir)).string()},
                       {"transform", rowMajorJson(scene.placements[i])}});
  }
  if (fixed.is_array()) // after the new objects, so each keeps the example's colour
    for (const auto& o : fixed)
      objects.push_back(o);
  return {{"up", upJson(up)}, {"unit", 1.0}, {"objects", objects}};
}

nlohmann::json synthesizedSceneJson(const SynthesisResult& result, const SynthesizedScene& scene) {
  return {{"rank", scene.rank},
          {"score", scene.score},
          {"scene", synthesizedSceneStem(scene.rank) + ".json"},
          {"objects", resultObjectsJson(result, scene)},
          {"tilt_deg", scene.tilt_degrees},
          {"penetration_depth", scene.penetration_depth},
          {"penetration_fraction", scene.penetration_fraction},
          {"adjustments", scene.adjustments}};
}

nlohmann::json synthesisCriteriaJson(const SynthesisParameters& params, float example_diagonal) {
  const bool real = params.scale_prior == SynthesisParameters::ScalePrior::RealSize;
  return {{"score", "sum |d_current - d_original| / sum d_original over every object's IBS feature "
                    "points (eq. 6.2); lower is better"},
          {"tilt_deg", "largest angle between a new object's up axis, placed, and the scene's up"},
          {"penetration_depth",
           "deepest surface sample of one object inside another, scene units (inside a "
           "watertight mesh by a 5-ray majority vote, inside an open one by its generalized "
           "winding number, |w| > 1/2)"},
          {"penetration_fraction", "largest share of one object's surface samples inside another "
                                   "deeper than the contact band"},
          {"penetration_tolerance", params.penetrationToleranceFor(example_diagonal)},
          {"penetration_fraction_tolerance", params.penetration_fraction},
          {"contact_band", params.contactBandFor(example_diagonal)},
          {"upright_deg", params.upright_degrees},
          {"stand_on_floor", params.stand_on_floor},
          {"floor_tolerance", params.floor_tolerance},
          {"rest_on_support", params.rest_on_support},
          {"clear_penetrations", params.clear_penetrations},
          {"size", real ? "real" : "diagonal"},
          {"max_clearing_shift", params.max_clearing_shift},
          // The opt-in paths, so an on/off comparison's outputs say which path made them.
          {"hang_through_held_part", params.hang_through_held_part},
          {"hang_fit_scale_only", params.hang_fit_scale_only},
          {"prior_starts", params.prior_starts},
          {"scale_on_floor", params.scale_on_floor},
          {"nominal_stood_starts", params.nominal_stood_starts},
          {"nominal_stood_scale_factor", params.nominal_stood_scale_factor},
          {"hang_over_part", params.hang_over_part},
          {"hang_slope_from_normals", params.hang_slope_from_normals},
          {"hang_settle_dense", params.hang_settle_dense},
          {"resting_stands_upright", params.resting_stands_upright}};
}

nlohmann::json scanCandidatesJson(const std::map<std::string, CandidateObject::Ptr>& from_scans) {
  nlohmann::json objects = nlohmann::json::object();
  for (const auto& [from, candidate] : from_scans)
    objects[candidate->id()] = {{"from", from},
                                {"unseen_open_space_samples", candidate->unseenOpenSpaceSamples()}};
  return objects;
}

nlohmann::json synthesisResultsJson(const SynthesisExample& example, const SynthesisResult& result,
                                    const SynthesisParameters& params,
                                    const std::string& example_file,
                                    const nlohmann::json& scan_objects, double total_ms) {
  nlohmann::json results = nlohmann::json::array();
  for (const auto& scene : result.scenes)
    results.push_back(synthesizedSceneJson(result, scene));
  nlohmann::json rejected = nlohmann::json::array();
  for (const auto& r : result.rejected)
    rejected.push_back({{"objects", r.objects}, {"reason", r.reason}});
  nlohmann::json fits = nlohmann::json::array(), per_object = nlohmann::json::object();
  for (const auto& f : result.fits) {
    fits.push_back(objectFitJson(f));
    per_object[f.candidate] = per_object.value(f.candidate, 0.0) + f.ms.total;
  }
  nlohmann::json pairs = nlohmann::json::array();
  for (const auto& x : example.interactions)
    pairs.push_back({{"a", example.scene.objects[x.a - 1].name},
                     {"b", example.scene.objects[x.b - 1].name},
                     {"gap", x.gap},
                     {"ibs_polygons", x.ibs_polygons}});
  nlohmann::json example_objects = nlohmann::json::array();
  for (const auto& o : example.objects)
    example_objects.push_back({{"name", o.name},
                               {"feature_points", o.feature_points->size()},
                               {"unseen_feature_points_dropped", o.unseen_feature_points}});
  return {{"example", example_file},
          {"example_objects", example_objects},
          {"interactions", pairs},
          {"criteria", synthesisCriteriaJson(params, example.diagonal)},
          {"results", results},
          {"valid_combinations", result.valid_combinations},
          {"rejected", rejected},
          {"fits", fits},
          {"scan_objects", scan_objects},
          {"timings_ms",
           {{"example", example.total_ms}, {"per_object", per_object}, {"total", total_ms}}}};
}

std::string writeScanExampleScene(const ScanExample& scan, const std::string& dir,
                                  nlohmann::json& support) {
  const fs::path folder = dir;
  nlohmann::json objects = nlohmann::json::array();
  for (std::size_t i = 0; i < scan.scene.objects.size(); ++i) {
    const auto& o = scan.scene.objects[i];
    const std::string file = "example_" + o.name + ".ply";
    writeMesh(*o.mesh, folder / file);
    writeMesh(*scan.seen[i], folder / ("example_" + o.name + "_seen.ply")); // to look at
    objects.push_back({{"name", o.name}, {"mesh", file}});
  }
  const std::string file = "example_" + scan.support_name + ".ply";
  writeMesh(*scan.support, folder / file);
  support = nlohmann::json::array({{{"name", scan.support_name}, {"mesh", file}}});
  objects.push_back(support[0]);
  const fs::path path = folder / "example.json";
  std::ofstream out(path);
  out << nlohmann::json({{"up", upJson(scan.scene.up)},
                         {"unit", 1.0},
                         {"scan", canonicalPath(scan.scene.source)},
                         {"objects", objects}})
             .dump(2)
      << "\n";
  if (!out)
    throw std::runtime_error("cannot write '" + path.string() + "'");
  return path.string();
}

} // namespace ibs
} // namespace pcl
