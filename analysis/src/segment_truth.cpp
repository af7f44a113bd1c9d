#include <pcl/ibs/analysis/segment_truth.h>

#include <pcl/ibs/analysis/scene_preparation.h>
#include <pcl/io/pcd_io.h>

#include <filesystem>
#include <fstream>

#include <algorithm>
#include <stdexcept>
#include <tuple>

namespace pcl {
namespace ibs {

SegmentTruth segmentTruth(const Scene& segmented, const OrganizedScan& labelled,
                          const std::vector<std::array<std::uint32_t, 2>>& truth) {
  // Pixels by their exact coordinates: the unlabelled file holds the labelled one's points.
  std::map<std::tuple<float, float, float>, std::uint32_t> label_at;
  for (std::size_t i = 0; i < labelled.cloud->size(); ++i) {
    const auto& p = (*labelled.cloud)[i];
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      label_at[{p.x, p.y, p.z}] = labelled.labels[i];
  }
  SegmentTruth t;
  // object -> (segment, its points of the object) of the segments that are it; object -> the
  // segment holding most of its points, whatever that segment is.
  std::map<std::uint32_t, std::pair<std::uint32_t, std::size_t>> best_of, holder_of;
  for (const SceneObject& o : segmented.objects) {
    if (!o.cloud)
      continue;
    std::map<std::uint32_t, std::size_t> counts;
    for (const auto& p : *o.cloud) {
      const auto it = label_at.find({p.x, p.y, p.z});
      if (it == label_at.end())
        throw std::runtime_error("segmentTruth: a point of segment " + std::to_string(o.label) +
                                 " is no pixel of '" + labelled.source + "'");
      ++counts[it->second];
    }
    const auto major =
        std::max_element(counts.begin(), counts.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; });
    const std::uint32_t object = major == counts.end() ? 0u : major->first;
    t.object_of[o.label] = object;
    for (const auto& [label, n] : counts)
      if (label != 0 && n > holder_of[label].second)
        holder_of[label] = {o.label, n};
    if (object == 0) {
      t.not_objects.push_back(o.label);
      continue;
    }
    auto& best = best_of[object];
    if (major->second > best.second) {
      if (best.second > 0)
        t.fragments.push_back(best.first);
      best = {o.label, major->second};
    } else {
      t.fragments.push_back(o.label);
    }
  }
  for (const auto& [object, best] : best_of)
    t.segment_of[object] = best.first;
  std::sort(t.fragments.begin(), t.fragments.end());
  for (const auto& pair : truth) {
    const auto x = t.segment_of.find(pair[0]), y = t.segment_of.find(pair[1]);
    if (x != t.segment_of.end() && y != t.segment_of.end()) {
      t.rests_on.push_back({x->second, y->second});
      continue;
    }
    t.lost.push_back(pair);
    // Merged: each object of the pair without a segment of its own has most of its points in
    // a segment that is another object.
    bool merged = true;
    for (const std::uint32_t object : pair)
      if (!t.segment_of.count(object)) {
        const auto h = holder_of.find(object);
        merged = merged && h != holder_of.end() && h->second.second > 0 &&
                 t.object_of[h->second.first] != 0;
      }
    ++(merged ? t.lost_merged : t.lost_missed);
  }
  return t;
}

nlohmann::json segmentTruthJson(const SegmentTruth& t, bool errors_excluded) {
  nlohmann::json rests = nlohmann::json::array();
  for (const auto& p : t.rests_on)
    rests.push_back({p[0], p[1]});
  nlohmann::json j = {{"rests_on", rests}};
  if (errors_excluded) {
    std::vector<std::uint32_t> errors = t.fragments;
    errors.insert(errors.end(), t.not_objects.begin(), t.not_objects.end());
    nlohmann::json uncertain = nlohmann::json::array();
    for (const std::uint32_t e : errors)
      for (const auto& [segment, object] : t.object_of)
        if (segment != e &&
            (segment > e || std::find(errors.begin(), errors.end(), segment) == errors.end()))
          uncertain.push_back({e, segment});
    j["uncertain"] = uncertain;
  }
  nlohmann::json objects = nlohmann::json::object();
  for (const auto& [segment, object] : t.object_of)
    objects[std::to_string(segment)] = object;
  nlohmann::json lost = nlohmann::json::array();
  for (const auto& p : t.lost)
    lost.push_back({p[0], p[1]});
  j["segments"] = {{"object_of", objects},         {"fragments", t.fragments},
                   {"not_objects", t.not_objects}, {"lost_relations", lost},
                   {"lost_merged", t.lost_merged}, {"lost_missed", t.lost_missed}};
  return j;
}

std::vector<SegmentTruthSummary>
writeSegmentTruths(const std::string& dir,
                   const std::function<void(const SegmentTruthSummary&)>& progress) {
  return writeSegmentTruths(dir, ScenePreparationParameters(), progress);
}

std::vector<SegmentTruthSummary>
writeSegmentTruths(const std::string& dir, const ScenePreparationParameters& preparation,
                   const std::function<void(const SegmentTruthSummary&)>& progress) {
  namespace fs = std::filesystem;
  const fs::path root(dir);
  std::ifstream in(root / "truth.json");
  const nlohmann::json truth = nlohmann::json::parse(in, nullptr, false);
  if (!truth.is_object() || !truth.contains("scans") || !truth["scans"].is_object())
    throw std::runtime_error("writeSegmentTruths: no truth.json of simulated scans in '" + dir +
                             "'");
  SceneLoadOptions mosd;
  mosd.label_scheme = LabelScheme::MOSD;
  std::vector<SegmentTruthSummary> out;
  nlohmann::json strict = {{"about", "The unlabelled scans' segments (TabletopSegmentation) "
                                     "mapped onto the labelled scans' objects "
                                     "(pcl::ibs::segmentTruth): segmentation errors rest on "
                                     "nothing."},
                           {"scans", nlohmann::json::object()},
                           {"refused", nlohmann::json::object()}};
  nlohmann::json excluded = strict;
  excluded["about"] = "As truth.json, every pair with a fragment or a segment that is no object "
                      "uncertain (left out).";
  for (const auto& [id, entry] : truth["scans"].items()) {
    std::vector<std::array<std::uint32_t, 2>> rests;
    for (const auto& p : entry.at("rests_on"))
      rests.push_back({p.at(0).get<std::uint32_t>(), p.at(1).get<std::uint32_t>()});
    SegmentTruthSummary s;
    s.scan = id;
    s.objects = rests.size() + 1;
    // A scan that cannot be read is an error of the data set, not a refusal of the pipeline:
    // only what loadPreparedScene says of a readable file counts as the pipeline's.
    const std::string unlabelled = (root / "unlabelled" / (id + ".pcd")).string();
    pcl::PCLPointCloud2 header;
    Eigen::Vector4f origin;
    Eigen::Quaternionf orientation;
    int version = 0, type = 0;
    unsigned int offset = 0;
    if (pcl::PCDReader().readHeader(unlabelled, header, origin, orientation, version, type,
                                    offset) != 0)
      throw std::runtime_error("writeSegmentTruths: cannot read scan '" + unlabelled + "'");
    ScenePreparationResult prepared;
    try {
      prepared = loadPreparedScene(unlabelled, preparation);
    } catch (const SceneError& e) {
      // The pipeline refuses the scan (no table found, no object): every relation of it is
      // lost to the unlabelled path, and classify scans is not given it.
      s.refused = e.what();
      s.truth.lost = rests;
      s.truth.lost_missed = rests.size();
      strict["refused"][id] = excluded["refused"][id] = s.refused;
      if (progress)
        progress(s);
      out.push_back(std::move(s));
      continue;
    }
    const OrganizedScan labelled =
        loadOrganizedScan((root / "labelled" / (id + ".pcd")).string(), mosd);
    s.segments = prepared.scene.objects.size();
    s.truth = segmentTruth(prepared.scene, labelled, rests);
    strict["scans"][id] = segmentTruthJson(s.truth, false);
    excluded["scans"][id] = segmentTruthJson(s.truth, true);
    if (progress)
      progress(s);
    out.push_back(std::move(s));
  }
  for (const auto& [name, j] :
       {std::pair<const char*, const nlohmann::json*>{"truth.json", &strict},
        {"truth_errors_excluded.json", &excluded}}) {
    std::ofstream file(root / "unlabelled" / name);
    file << j->dump(1) << '\n';
    if (!file)
      throw std::runtime_error("writeSegmentTruths: cannot write '" +
                               (root / "unlabelled" / name).string() + "'");
  }
  return out;
}

} // namespace ibs
} // namespace pcl
