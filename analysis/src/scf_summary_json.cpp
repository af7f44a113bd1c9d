#include <pcl/ibs/analysis/scf_summary_json.h>

#include <algorithm>

namespace pcl {
namespace ibs {

nlohmann::json scfSummaryJson(const std::string& object_path, const Scene& scene,
                              std::size_t points, const ShapeCoverage& engine,
                              const std::vector<SCFPointStatus>& status,
                              const std::vector<std::uint8_t>& inside, std::size_t embree_bytes,
                              double build_ms, double total_ms) {
  auto count = [&](SCFPointStatus which) {
    return static_cast<std::size_t>(std::count(status.begin(), status.end(), which));
  };
  nlohmann::json objects = nlohmann::json::array();
  for (const auto& o : scene.objects)
    objects.push_back(o.name);
  const SCFParameters& p = engine.getParameters();
  const SCFTimings& t = engine.getTimings();
  return {
      {"object", object_path},
      {"objects", objects},
      {"points", points},
      {"rays_per_point", engine.raysPerPoint()},
      {"bandwidth", p.bandwidth},
      {"degrees", p.degrees},
      {"variant", p.variant == SCFVariant::DegreeEnergies ? "degree-energies" : "pole-magnitudes"},
      {"signature_size", engine.signatureSize()},
      {"points_seeing_nothing", count(SCFPointStatus::NothingHit)},
      {"points_on_a_surface", count(SCFPointStatus::OnSurface)},
      {"points_inside_a_closed_mesh", std::count(inside.begin(), inside.end(), 1)},
      {"embree_bytes", embree_bytes},
      {"timings_ms",
       {{"build", build_ms},
        {"cast", t.cast_ms},
        {"transform", t.transform_ms},
        {"total", total_ms}}}};
}

nlohmann::json scfConvergenceJson(const std::string& object_path, std::size_t points,
                                  int benchmark_bands, const SCFConvergence& convergence) {
  const double range = convergence.value_range;
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t i = 0; i < convergence.bands.size(); ++i) {
    const Eigen::VectorXd& diff = convergence.mean_difference[i];
    rows.push_back(
        {{"bands", convergence.bands[i]},
         {"mean_abs_difference", std::vector<double>(diff.data(), diff.data() + diff.size())},
         {"worst_relative_to_range", range > 0 ? diff.maxCoeff() / range : 0.0}});
  }
  return {{"object", object_path},
          {"points", points},
          {"benchmark_bands", benchmark_bands},
          {"value_range", range},
          {"bandwidths", rows}};
}

} // namespace ibs
} // namespace pcl
