// The furniture set folder: one OBJ a shape and manifest.json (furniture_set.h).
#include <pcl/ibs/generators/furniture_set.h>

#include "obj_file.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

namespace fs = std::filesystem;

constexpr const char* kCaller = "pcl::ibs::writeFurnitureSet";
/** manifest.json's "generator": a folder holding it was written here. */
constexpr const char* kGeneratorTag = "pcl_ibs furniture_set";

/** Names of the OBJ files of the set written in `dir` before, or fails if it is not one. */
std::vector<std::string> previousSetFiles(const fs::path& dir) {
  std::ifstream in(dir / "manifest.json");
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (!j.is_object() || j.value("generator", std::string()) != kGeneratorTag ||
      !j.value("shapes", nlohmann::json()).is_array())
    throwWriterError(kCaller, "refusing to overwrite '" + dir.string() +
                                  "': it is not a furniture set (no manifest.json of ours)");
  std::vector<std::string> files;
  for (const auto& s : j["shapes"])
    if (s.is_object() && s.value("file", std::string()).find('/') == std::string::npos)
      files.push_back(s.value("file", std::string()));
  return files;
}

} // namespace

void writeFurnitureSet(const FurnitureSet& set, const std::string& dir, bool overwrite) {
  const fs::path root(dir);
  std::error_code ec;
  if (fs::exists(root, ec) && !fs::is_directory(root, ec))
    throwWriterError(kCaller, "'" + dir + "' is not a folder");
  if (fs::exists(root, ec) && !fs::is_empty(root, ec)) {
    if (!overwrite)
      throwWriterError(kCaller,
                       "refusing to write into non-empty folder '" + dir + "' without overwrite");
    for (const std::string& f : previousSetFiles(root))
      if (!f.empty())
        fs::remove(root / f, ec);
    fs::remove(root / "manifest.json", ec);
  }
  fs::create_directories(root, ec);
  if (!fs::is_directory(root))
    throwWriterError(kCaller, "cannot create folder '" + dir + "'");
  nlohmann::json manifest = {{"generator", kGeneratorTag}, {"seed", set.seed}};
  manifest["shapes"] = nlohmann::json::array();
  for (const FurnitureShape& s : set.shapes) {
    const std::string file = s.name + ".obj";
    writeObjFile(s.mesh, (root / file).string(),
                 s.kind + " (" + s.variant + "), " + std::to_string(s.metres_per_unit) +
                     " m per unit",
                 kCaller);
    manifest["shapes"].push_back({{"name", s.name},
                                  {"file", file},
                                  {"kind", s.kind},
                                  {"variant", s.variant},
                                  {"metres_per_unit", s.metres_per_unit},
                                  {"up", {s.up.x(), s.up.y(), s.up.z()}}});
  }
  std::ofstream out(root / "manifest.json");
  out << manifest.dump(1) << "\n";
  if (!out)
    throwWriterError(kCaller, "cannot write '" + (root / "manifest.json").string() + "'");
}

} // namespace ibs
} // namespace pcl
