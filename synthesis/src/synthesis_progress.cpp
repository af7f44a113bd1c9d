#include <pcl/ibs/synthesis/synthesis_progress.h>

namespace pcl {
namespace ibs {
namespace {

std::string unseenText(std::size_t unseen, bool from_scan) {
  return from_scan ? " (" + std::to_string(unseen) + " unseen dropped)" : std::string();
}

} // namespace

std::string exampleCounts(const SynthesisExample& example, bool from_scan) {
  std::size_t feature_points = 0, unseen = 0;
  for (const auto& o : example.objects) {
    feature_points += o.feature_points->size();
    unseen += o.unseen_feature_points;
  }
  return std::to_string(example.interactions.size()) + " interacting pair(s), " +
         std::to_string(feature_points) + " feature points on " +
         std::to_string(example.objects.size()) + " objects" + unseenText(unseen, from_scan);
}

std::vector<std::string> exampleObjectLines(const SynthesisExample& example, bool from_scan) {
  std::vector<std::string> lines;
  for (const auto& o : example.objects)
    lines.push_back(o.name + ": " + std::to_string(o.feature_points->size()) + " feature points" +
                    unseenText(o.unseen_feature_points, from_scan));
  return lines;
}

} // namespace ibs
} // namespace pcl
