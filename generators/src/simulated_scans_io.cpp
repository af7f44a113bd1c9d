// The simulated scans' folder (simulated_tabletop_scans.h): labelled and unlabelled PCDs, the
// truth in the form `classify scans --labels` reads, and a manifest of how each was made.
#include <pcl/ibs/generators/simulated_tabletop_scans.h>

#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

namespace fs = std::filesystem;
constexpr const char* kGeneratorTag = "pcl_ibs simulated_tabletop_scans";

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("pcl::ibs::writeSimulatedScans: " + what);
}

const char* placementName(Placement p) {
  switch (p) {
  case Placement::Stacked:
    return "stacked";
  case Placement::BesideTouching:
    return "beside_touching";
  case Placement::BesideNear:
    return "beside_near";
  default:
    return "on_table";
  }
}

/** Empty or missing, or (overwrite) a folder this wrote before, emptied of its files. */
void prepareFolder(const fs::path& root, bool overwrite) {
  std::error_code ec;
  if (fs::exists(root, ec) && !fs::is_empty(root, ec)) {
    if (!overwrite)
      fail("refusing to write into non-empty folder '" + root.string() + "' without overwrite");
    std::ifstream in(root / "manifest.json");
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (!j.is_object() || j.value("generator", std::string()) != kGeneratorTag)
      fail("refusing to overwrite '" + root.string() + "': no manifest.json of ours");
    for (const char* sub : {"labelled", "unlabelled"})
      fs::remove_all(root / sub, ec);
    fs::remove(root / "truth.json", ec);
    fs::remove(root / "manifest.json", ec);
  }
  for (const char* sub : {"labelled", "unlabelled"})
    if (!fs::create_directories(root / sub, ec) && !fs::is_directory(root / sub))
      fail("cannot create folder '" + (root / sub).string() + "'");
}

void writeJson(const fs::path& path, const nlohmann::json& j) {
  std::ofstream out(path);
  out << j.dump(1) << '\n';
  if (!out)
    fail("cannot write '" + path.string() + "'");
}

nlohmann::json vec(const Eigen::Vector3f& v) {
  return {v.x(), v.y(), v.z()};
}

} // namespace

void writeSimulatedScans(const SimulatedTabletopScans& generator, std::size_t count,
                         const std::string& dir, bool overwrite,
                         const SimulatedScanProgress& progress) {
  const fs::path root(dir);
  prepareFolder(root, overwrite);
  nlohmann::json truth = {
      {"about", "Support truth of simulated tabletop scans, by construction "
                "(pcl::ibs::SimulatedTabletopScans): [X, Y] means X rests on Y, labels as "
                "--label-scheme mosd reads the scans (table 1, the k-th object k + 2)."},
      {"scans", nlohmann::json::object()}};
  nlohmann::json manifest = {{"generator", kGeneratorTag}, {"scans", nlohmann::json::array()}};
  for (std::size_t s = 0; s < count; ++s) {
    const SimulatedScan scan = generator.generate(s);
    pcl::PointCloud<pcl::PointXYZRGB> unlabelled;
    pcl::copyPointCloud(scan.cloud, unlabelled);
    const std::string name = scan.id + ".pcd";
    if (pcl::io::savePCDFileBinaryCompressed((root / "labelled" / name).string(), scan.cloud) !=
            0 ||
        pcl::io::savePCDFileBinaryCompressed((root / "unlabelled" / name).string(), unlabelled) !=
            0)
      fail("cannot write '" + name + "' in '" + dir + "'");
    nlohmann::json rests = nlohmann::json::array();
    for (const auto& pair : scan.rests_on())
      rests.push_back({pair[0], pair[1]});
    truth["scans"][scan.id] = {{"rests_on", rests}};
    nlohmann::json objects = nlohmann::json::array();
    for (const auto& o : scan.objects) {
      nlohmann::json j = {{"label", o.label / 10},
                          {"raw_label", o.label},
                          {"source", o.source},
                          {"placement", placementName(o.placement)},
                          {"bounds_min", vec(o.bounds.min())},
                          {"bounds_max", vec(o.bounds.max())},
                          {"pixels", o.pixels}};
      j["rests_on"] =
          o.support < 0 ? 1u : scan.objects[static_cast<std::size_t>(o.support)].label / 10;
      if (o.neighbour >= 0)
        j["neighbour"] = scan.objects[static_cast<std::size_t>(o.neighbour)].label / 10;
      if (o.placement == Placement::BesideNear)
        j["gap"] = o.gap;
      objects.push_back(j);
    }
    const Eigen::Matrix4f pose = scan.world_from_camera.matrix();
    std::vector<float> pose_rows;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        pose_rows.push_back(pose(r, c));
    manifest["scans"].push_back({{"id", scan.id},
                                 {"seed", scan.seed},
                                 {"index", scan.index},
                                 {"range", scan.range},
                                 {"pitch_degrees", scan.pitch},
                                 {"roll_degrees", scan.roll},
                                 {"camera_draws", scan.camera_draws},
                                 {"world_from_camera", pose_rows},
                                 {"table_top_min", vec(scan.table_top.min())},
                                 {"table_top_max", vec(scan.table_top.max())},
                                 {"objects", objects}});
    if (progress)
      progress(scan, s + 1, count);
  }
  writeJson(root / "truth.json", truth);
  writeJson(root / "manifest.json", manifest);
}

} // namespace ibs
} // namespace pcl
