// The scene data set folder: scene files, shared part files and roles.json (scene_dataset.h).
#include <pcl/ibs/generators/scene_dataset.h>

#include "obj_file.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCaller = "pcl::ibs::writeSceneDataset";
/** roles.json's "generator": a folder holding it was written here. */
constexpr const char* kGeneratorTag = "pcl_ibs scene_dataset";

[[noreturn]] void fail(const std::string& what) {
  throwWriterError(kCaller, what);
}

bool isPreviousDataset(const fs::path& dir) {
  std::ifstream in(dir / "roles.json");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  return j.is_object() && j.value("generator", std::string()) == kGeneratorTag;
}

bool startsWith(const std::string& s, const char* prefix) {
  return s.rfind(prefix, 0) == 0;
}

/** Creates the folder, or clears a previous data set in it when overwriting. */
void prepareFolder(const fs::path& root, bool overwrite) {
  std::error_code ec;
  if (!fs::exists(root, ec)) {
    if (!fs::create_directories(root, ec))
      fail("cannot create folder '" + root.string() + "': " + ec.message());
  } else if (!fs::is_directory(root, ec)) {
    fail("'" + root.string() + "' is not a folder");
  } else if (!fs::is_empty(root, ec)) {
    if (!overwrite)
      fail("refusing to write into non-empty folder '" + root.string() + "' without overwrite");
    if (!isPreviousDataset(root))
      fail("refusing to overwrite '" + root.string() +
           "': it is not a scene data set (no roles.json of ours)");
    for (const auto& e : fs::directory_iterator(root)) {
      const std::string name = e.path().filename().string();
      if (e.is_regular_file() &&
          ((startsWith(name, "scene_") && e.path().extension() == ".json") || name == "roles.json"))
        fs::remove(e.path());
    }
    if (fs::is_directory(root / "parts"))
      for (const auto& e : fs::directory_iterator(root / "parts"))
        if (e.is_regular_file() && startsWith(e.path().filename().string(), "part_"))
          fs::remove(e.path());
  }
  fs::create_directories(root / "parts", ec);
  if (!fs::is_directory(root / "parts"))
    fail("cannot create folder '" + (root / "parts").string() + "'");
}

/** 9 significant digits (what a float holds), rotation round-off below that set to 0. */
std::vector<double> transformEntries(const Eigen::Matrix4d& m) {
  const double scale = m.topLeftCorner<3, 3>().cwiseAbs().maxCoeff();
  std::vector<double> out;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      double v = m(r, c);
      if (r < 3 && c < 3 && std::abs(v) < 1e-7 * scale)
        v = 0;
      char text[32];
      std::snprintf(text, sizeof(text), "%.9g", v);
      v = std::strtod(text, nullptr);
      out.push_back(v == 0 ? 0.0 : v); // no "-0.0"
    }
  return out;
}

void writeJson(const nlohmann::json& j, const fs::path& path) {
  std::ofstream f(path);
  f << j.dump(1) << "\n";
  if (!f)
    fail("cannot write '" + path.string() + "'");
}

} // namespace

void writeSceneDataset(const SceneDataset& dataset, const std::string& dir, bool overwrite,
                       const std::function<void(std::size_t, std::size_t)>& progress) {
  const fs::path root(dir);
  prepareFolder(root, overwrite);
  for (std::size_t i = 0; i < dataset.parts.size(); ++i)
    writeObjFile(dataset.parts[i], (root / scenePartFile(static_cast<int>(i))).string(),
                 "pcl_ibs scene dataset part", kCaller);
  // Real meshes by path relative to the folder, as loadScene resolves them.
  const fs::path from = fs::weakly_canonical(fs::absolute(root));
  const fs::path meshes =
      dataset.mesh_dir.empty() ? fs::path() : fs::weakly_canonical(fs::absolute(dataset.mesh_dir));
  nlohmann::json roles = {{"generator", kGeneratorTag}, {"seed", dataset.seed}};
  if (dataset.group_scale_min != 1.f || dataset.group_scale_max != 1.f)
    roles["group_scale"] = {dataset.group_scale_min, dataset.group_scale_max};
  roles["furniture_sizes"] =
      dataset.furniture_sizes == FurnitureSizes::Narrow ? "narrow" : "varied";
  roles["scenes"] = nlohmann::json::object();
  for (std::size_t s = 0; s < dataset.scenes.size(); ++s) {
    const GeneratedScene& scene = dataset.scenes[s];
    nlohmann::json j;
    j["up"] = {scene.up.x(), scene.up.y(), scene.up.z()};
    j["unit"] = scene.unit;
    j["objects"] = nlohmann::json::array();
    nlohmann::json& scene_roles = roles["scenes"][scene.id];
    scene_roles = nlohmann::json::object();
    for (const auto& o : scene.objects) {
      const std::string mesh =
          o.part >= 0 ? scenePartFile(o.part)
                      : (meshes / o.real_mesh).lexically_relative(from).generic_string();
      j["objects"].push_back(
          {{"name", o.name}, {"mesh", mesh}, {"transform", transformEntries(o.transform)}});
      scene_roles[o.name] = o.role;
    }
    writeJson(j, root / (scene.id + ".json"));
    if (progress)
      progress(s + 1, dataset.scenes.size());
  }
  writeJson(roles, root / "roles.json");
}

} // namespace ibs
} // namespace pcl
