#include <pcl/ibs/analysis/scene_ibs_report.h>

#include <cstdio>

namespace pcl {
namespace ibs {

std::string segmentationCounts(const ScenePreparationResult& prepared) {
  const auto& clusters = prepared.small_clusters;
  std::size_t merged = 0;
  for (const auto& c : clusters)
    merged += c.merged_into != 0;
  std::string counts =
      std::to_string(prepared.scene.objects.size()) + " objects (table + clusters)";
  if (!clusters.empty())
    counts += "; " + std::to_string(clusters.size()) +
              (clusters.size() == 1 ? " small cluster: " : " small clusters: ") +
              std::to_string(merged) + " merged, " + std::to_string(clusters.size() - merged) +
              " dropped";
  return counts;
}

std::vector<std::string> smallClusterLines(const ScenePreparationResult& prepared) {
  const auto& clusters = prepared.small_clusters;
  std::vector<std::string> lines;
  if (clusters.empty())
    return lines;
  char text[160];
  std::snprintf(text, sizeof text, "no object: a cluster under %.0f %% of the widest's %.1f cm",
                100 * prepared.min_relative_extent, 100 * clusters.front().largest_extent);
  lines.push_back(text);
  for (const auto& c : clusters) {
    if (c.merged_into)
      std::snprintf(text, sizeof text,
                    "%zu points, %.1f cm across: merged into object_%u, %.1f cm away", c.points,
                    100 * c.extent, c.merged_into - 1, 100 * c.gap);
    else
      std::snprintf(text, sizeof text,
                    "%zu points, %.1f cm across: dropped, the nearest object %.1f cm away",
                    c.points, 100 * c.extent, 100 * c.gap);
    lines.push_back(text);
  }
  return lines;
}

std::string sampleCounts(const SceneIBS& ibs) {
  return std::to_string(ibs.sampled.samples->size()) + " samples, " +
         std::to_string(ibs.sampled.reference->size()) + " reference points";
}

std::string ibsCounts(const SceneIBS& ibs) {
  const auto& report = ibs.surface->getRefinementReport();
  return std::to_string(ibs.surface->getIBS().size()) + " polygons, " +
         std::to_string(report.rounds) + " refinement rounds, " +
         std::to_string(report.penetrations_left) + " penetrations left";
}

} // namespace ibs
} // namespace pcl
