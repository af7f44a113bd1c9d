#include <pcl/ibs/synthesis/candidate_set.h>

#include <pcl/ibs/canonical_path.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/synthesis/synthesis_json.h>

#include <filesystem>
#include <regex>

namespace pcl {
namespace ibs {
namespace {

namespace fs = std::filesystem;

/** SCAN.pcd:LABEL (or .ply): the scan's path, its extension, the label. */
const std::regex kScanItem("(.*\\.(pcd|ply)):([0-9]{1,9})");

} // namespace

const CandidateObject::Ptr& CandidateSet::at(const std::string& item) const {
  return candidates.at(candidateItemKey(item));
}

std::map<std::string, CandidateObject::Ptr> CandidateSet::fromScans() const {
  std::map<std::string, CandidateObject::Ptr> scans;
  for (const auto& [key, candidate] : candidates)
    if (scan_meshes.count(candidate->id()))
      scans[key] = candidate;
  return scans;
}

void CandidateSet::writeScanMeshes() const {
  for (const auto& [file, mesh] : scan_meshes)
    writeSynthesisMesh(*mesh, file);
}

bool isScanItem(const std::string& item) {
  return std::regex_match(item, kScanItem);
}

std::string candidateItemKey(const std::string& item) {
  std::smatch m;
  if (std::regex_match(item, m, kScanItem))
    return "scan " + canonicalPath(m[1].str()) + ":" + m[3].str();
  return canonicalPath(item);
}

CandidateSet loadCandidates(const std::vector<std::string>& items,
                            const CandidateSetParameters& params) {
  CandidateSet set;
  for (const auto& item : items) {
    const std::string key = candidateItemKey(item);
    if (set.candidates.count(key))
      continue;
    std::smatch m;
    if (std::regex_match(item, m, kScanItem)) { // an object of a scan: its completed surface
      const auto label = static_cast<std::uint32_t>(std::stoul(m[3].str()));
      const ScanObject object = loadScanObject(m[1].str(), label, params.scan);
      const std::string stem = fs::path(m[1].str()).stem().string();
      const std::string file =
          (fs::absolute(params.output_dir) / ("new_" + stem + "_" + m[3].str() + ".ply"))
              .lexically_normal()
              .string();
      auto candidate = std::make_shared<CandidateObject>(file, object.mesh, object.up);
      candidate->setSeenFreeSpace(object.free_space, object.free_space_tolerance);
      set.candidates[key] = candidate;
      set.scan_meshes[file] = object.mesh;
      continue;
    }
    const auto up = params.mesh_up.find(key);
    auto candidate = std::make_shared<CandidateObject>(
        key, loadMesh(item), up == params.mesh_up.end() ? params.default_up : up->second);
    if (const auto unit = params.mesh_unit.find(key); unit != params.mesh_unit.end())
      candidate->setMetresPerUnit(unit->second);
    set.candidates[key] = candidate;
  }
  return set;
}

std::size_t removeSynthesisResults(const std::string& dir) {
  const std::regex owned("result_[0-9]{2,}\\.(json|png)|overview\\.png");
  std::size_t removed = 0;
  for (const auto& entry : fs::directory_iterator(dir))
    if (std::regex_match(entry.path().filename().string(), owned))
      removed += fs::remove(entry.path());
  return removed;
}

} // namespace ibs
} // namespace pcl
