#include <pcl/ibs/analysis/relation_json.h>

#include <string>

namespace pcl {
namespace ibs {

nlohmann::json pairJson(const SceneRelation& r, const Scene& scene) {
  auto name = [&](std::uint32_t label) {
    for (const auto& o : scene.objects)
      if (o.label == label)
        return o.name;
    return std::to_string(label);
  };
  return {{"reference", name(r.reference)},
          {"other", name(r.other)},
          {"reference_label", r.reference},
          {"other_label", r.other}};
}

nlohmann::json descriptorJson(const RelationDescriptor& d) {
  return {{"shape", d.shape},
          {"direction", d.direction},
          {"distance", d.distance},
          {"betti", d.betti},
          {"dis", d.dis}};
}

} // namespace ibs
} // namespace pcl
