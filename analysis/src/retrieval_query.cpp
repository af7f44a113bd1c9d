#include <pcl/ibs/analysis/retrieval_query.h>

#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

/** The names of `items`, comma separated, for an error line ("none" for no item). */
template <typename Items>
std::string namesOf(const Items& items) {
  std::string text;
  for (const auto& item : items)
    text += (text.empty() ? "" : ", ") + item.name;
  return text.empty() ? "none" : text;
}

} // namespace

std::pair<std::size_t, std::size_t> findIndexedObject(const std::vector<SceneContexts>& database,
                                                      const std::string& scene_name,
                                                      const std::string& object_name,
                                                      const std::string& index_path) {
  std::size_t s = 0;
  while (s < database.size() && database[s].name != scene_name)
    ++s;
  if (s == database.size())
    throw std::runtime_error("index '" + index_path + "' has no scene '" + scene_name +
                             "' (it has: " + namesOf(database) + ")");
  const auto& objects = database[s].objects;
  std::size_t o = 0;
  while (o < objects.size() && objects[o].name != object_name)
    ++o;
  if (o == objects.size())
    throw std::runtime_error("scene '" + scene_name + "' has no object '" + object_name +
                             "' (it has: " + namesOf(objects) + ")");
  return {s, o};
}

nlohmann::json retrievalAnswerJson(const std::vector<SceneContexts>& database, std::size_t scene,
                                   std::size_t object, const RetrievalParameters& params,
                                   const std::vector<RetrievalResult>& results) {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& r : results)
    list.push_back({{"scene", database[r.scene].name},
                    {"object", database[r.scene].objects[r.object].name},
                    {"score", r.score}});
  return {{"query",
           {{"scene", database[scene].name}, {"object", database[scene].objects[object].name}}},
          {"measure", toString(params.measure)},
          {"depth", params.depth},
          {"results", list}};
}

} // namespace ibs
} // namespace pcl
