// The pair data set folder: writePairDataset and readPairIndex, the writer and the reader of its
// index.json, side by side so the format is stated in one place.
#include <pcl/ibs/generators/pair_dataset.h>

#include "obj_file.h"

#include <pcl/conversions.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

namespace fs = std::filesystem;

/** index.json's "generator": a folder holding it was written by writePairDataset. */
constexpr const char* kGeneratorTag = "pcl_ibs pair_dataset";

void writeObj(const pcl::PolygonMesh& mesh, const fs::path& path) {
  writeObjFile(mesh, path.string(), "pcl_ibs pair dataset mesh", "pcl::ibs::writePairDataset");
}

bool isPreviousDataset(const fs::path& dir) {
  const fs::path index = dir / "index.json";
  if (!fs::is_regular_file(index))
    return false;
  std::ifstream in(index);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_object() && j.contains("generator") && j["generator"] == kGeneratorTag;
}

bool isPairFile(const fs::path& p) {
  const std::string name = p.filename().string();
  const std::string ext = p.extension().string();
  return name.rfind("pair_", 0) == 0 && (ext == ".json" || ext == ".obj");
}

/** Refuses a foreign or non-folder dir; clears a previous data set's pairs and cache. */
void prepareFolder(const fs::path& root) {
  const std::string dir = root.string();
  std::error_code ec;
  if (fs::exists(root, ec)) {
    if (!fs::is_directory(root))
      throw std::runtime_error("[pcl::ibs::writePairDataset] '" + dir + "' is not a folder");
    if (!fs::is_empty(root)) {
      if (!isPreviousDataset(root))
        throw std::runtime_error("[pcl::ibs::writePairDataset] refusing to write into non-empty "
                                 "folder '" +
                                 dir + "': it is not a pair dataset (no index.json of ours)");
      for (const auto& entry : fs::directory_iterator(root))
        if (entry.is_regular_file() &&
            (isPairFile(entry.path()) || entry.path().filename() == kFeatureCacheFile))
          fs::remove(entry.path());
    }
  } else if (!fs::create_directories(root, ec)) {
    throw std::runtime_error("[pcl::ibs::writePairDataset] cannot create folder '" + dir +
                             "': " + ec.message());
  }
}

/** The scene file of one pair (scene_io.h's JSON format), its meshes written beside it. */
void writePair(const PairSample& s, const fs::path& root) {
  const std::vector<double> identity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
  nlohmann::json scene;
  scene["up"] = {0, 0, 1};
  scene["unit"] = 1.0;
  scene["objects"] = nlohmann::json::array();
  for (const auto& o : s.scene.objects) {
    if (!o.mesh)
      throw std::runtime_error("[pcl::ibs::writePairDataset] sample '" + s.id + "' object '" +
                               o.name + "' has no mesh");
    const std::string mesh_file = s.id + "_" + o.name + ".obj";
    writeObj(*o.mesh, root / mesh_file);
    scene["objects"].push_back({{"name", o.name}, {"mesh", mesh_file}, {"transform", identity}});
  }
  const fs::path scene_file = root / (s.id + ".json");
  std::ofstream f(scene_file);
  f << scene.dump(2) << "\n";
  if (!f)
    throw std::runtime_error("[pcl::ibs::writePairDataset] cannot write '" + scene_file.string() +
                             "'");
}

} // namespace

void writePairDataset(const std::vector<PairSample>& samples, const std::string& dir,
                      const ProgressCallback& progress) {
  writePairDataset(samples, dir, std::string(), progress);
}

void writePairDataset(const std::vector<PairSample>& samples, const std::string& dir,
                      const std::string& generator_name, const ProgressCallback& progress) {
  const fs::path root(dir);
  prepareFolder(root);
  nlohmann::json index;
  index["generator"] = kGeneratorTag;
  // Only a named generator is recorded: the thesis generator's index stays as it was, so the
  // descriptor caches keyed by its contents stay valid.
  if (!generator_name.empty())
    index["generator_name"] = generator_name;
  index["classes"] = relationClassNames();
  if (!samples.empty())
    index["seed"] = samples.front().seed;
  index["pairs"] = nlohmann::json::object();
  for (const auto& s : samples) {
    writePair(s, root);
    nlohmann::json entry = {{"id", s.id},
                            {"class_id", s.class_id},
                            {"class_name", s.class_name},
                            {"complex", s.complex}};
    if (!s.group.empty())
      entry["group"] = s.group;
    if (!s.family.empty())
      entry["family"] = s.family;
    if (s.scale > 0.f)
      entry["scale"] = s.scale;
    if (!s.hard.empty())
      entry["hard"] = s.hard;
    if (!s.source_a.empty() || !s.source_b.empty())
      entry["sources"] = {s.source_a, s.source_b};
    if (!s.shape_a.empty() || !s.shape_b.empty())
      entry["shapes"] = {s.shape_a, s.shape_b};
    index["pairs"][s.id + ".json"] = std::move(entry);
    if (progress)
      progress(index["pairs"].size(), samples.size());
  }
  std::ofstream f(root / "index.json");
  f << index.dump(2) << "\n";
  if (!f)
    throw std::runtime_error("[pcl::ibs::writePairDataset] cannot write '" +
                             (root / "index.json").string() + "'");
}

namespace {
/** An optional [a, b] array of strings of an index entry (the pair's sources or shapes). */
void readTwo(const nlohmann::json& e, const char* key, const std::string& file, std::string& a,
             std::string& b) {
  if (!e.contains(key))
    return;
  const auto two = e[key].get<std::vector<std::string>>();
  if (two.size() != 2)
    throw std::runtime_error("pair '" + file + "' has " + std::to_string(two.size()) + " " + key +
                             " (two expected: a, b)");
  a = two[0];
  b = two[1];
}
} // namespace

PairIndex readPairIndex(const std::string& dir) {
  const fs::path path = fs::path(dir) / "index.json";
  if (!fs::is_regular_file(path))
    throw std::runtime_error("'" + dir + "' is not a pair data set (no index.json)");
  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object() || !j.contains("pairs") || !j["pairs"].is_object())
    throw std::runtime_error("'" + path.string() + "' is not a pair index (no \"pairs\" object)");
  PairIndex index;
  try {
    if (j.contains("classes"))
      index.classes = j["classes"].get<std::vector<std::string>>();
    if (j.contains("seed"))
      index.seed = j["seed"].get<long long>();
    index.generator = j.value("generator_name", std::string("thesis"));
    for (const auto& [file, e] : j["pairs"].items()) {
      PairIndexEntry entry;
      entry.scene_file = file;
      entry.id = e.value("id", fs::path(file).stem().string());
      entry.class_id = e.at("class_id").get<int>();
      entry.class_name = e.value("class_name", std::string());
      entry.complex = e.value("complex", false);
      entry.group = e.value("group", std::string());
      entry.family = e.value("family", std::string());
      entry.scale = e.value("scale", 0.f);
      entry.hard = e.value("hard", std::string());
      readTwo(e, "sources", file, entry.source_a, entry.source_b);
      readTwo(e, "shapes", file, entry.shape_a, entry.shape_b);
      if (entry.class_id < 1)
        throw std::runtime_error("pair '" + file + "' has class id " +
                                 std::to_string(entry.class_id) + " (ids start at 1)");
      index.pairs.push_back(std::move(entry));
    }
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error("'" + path.string() + "' is malformed: " + e.what());
  }
  if (index.pairs.empty())
    throw std::runtime_error("'" + path.string() + "' lists no pairs");
  return index;
}

} // namespace ibs
} // namespace pcl
