#include <pcl/ibs/analysis/box_baseline.h>
#include <pcl/ibs/analysis/dataset_features.h>

#include <pcl/ibs/parallel_for.h>
#include <pcl/ibs/scene_io.h>

#include <pcl/console/print.h>
#include <pcl/conversions.h>

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <mutex>
#include <sstream>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

namespace fs = std::filesystem;
/** Part of the cache key: bump it when the descriptor code changes what it computes, so caches
 * of the old code are recomputed instead of trusted. */
// v2: the IBS is refined against the true surfaces, with contact pairing; v3: without the
// reference-point pre-pass (each changes the descriptors).
constexpr const char* kDescriptorFormat = "descriptors-v3";

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  if (!in)
    throw std::runtime_error("cannot read '" + path.string() + "'");
  return s.str();
}

nlohmann::json toJson(const RelationDescriptor& d) {
  nlohmann::json j = {{"shape", d.shape},
                      {"direction", d.direction},
                      {"distance", d.distance},
                      {"betti", d.betti},
                      {"dis", d.dis},
                      {"box", d.box},
                      {"dis_signed", d.dis_signed}};
  // Only when asked for (RelationParameters::layout_samples), so other caches stay as they were.
  if (!d.layout.empty())
    j["layout"] = d.layout;
  return j;
}

bool fromJson(const nlohmann::json& j, RelationDescriptor& d) {
  try {
    d.shape = j.at("shape").get<std::vector<float>>();
    d.direction = j.at("direction").get<std::vector<float>>();
    d.distance = j.at("distance").get<std::vector<float>>();
    d.betti = j.at("betti").get<std::vector<float>>();
    d.dis = j.at("dis").get<std::vector<float>>();
    // The box baselines came later: a cache without them keeps its descriptors, and only the
    // (cheap) box numbers are computed again.
    d.box = j.value("box", std::vector<float>());
    d.dis_signed = j.value("dis_signed", std::vector<float>());
    d.layout = j.value("layout", std::vector<float>());
  } catch (const nlohmann::json::exception&) {
    return false;
  }
  // Complete and finite, with the sizes the pipeline produces.
  return concatenate(d, FeatureSet::PDDB).size() == featureSetSize(FeatureSet::PDDB) &&
         concatenate(d, FeatureSet::DIS).size() == featureSetSize(FeatureSet::DIS);
}

const SceneObject& objectNamed(const Scene& scene, const std::string& name) {
  for (const auto& o : scene.objects)
    if (o.name == name)
      return o;
  throw std::runtime_error("no object named '" + name + "'");
}

std::uint32_t labelOf(const Scene& scene, const std::string& name) {
  return objectNamed(scene, name).label;
}

pcl::PointCloud<pcl::PointXYZ> pointsOf(const SceneObject& o) {
  pcl::PointCloud<pcl::PointXYZ> points;
  if (o.mesh)
    pcl::fromPCLPointCloud2(o.mesh->cloud, points);
  else if (o.cloud)
    points = *o.cloud;
  return points;
}

/** The box baselines (box_baseline.h) of a w.r.t. b from the objects' full geometry. */
void addBoxBaselines(const Scene& scene, RelationDescriptor& d) {
  const auto a = pointsOf(objectNamed(scene, "a")), b = pointsOf(objectNamed(scene, "b"));
  d.box = boxFeatures(a, b, scene.up);
  d.dis_signed = signedDIS(a, b, scene.up);
  if (d.box.empty() || d.dis_signed.empty())
    throw std::runtime_error("the box baselines cannot be computed");
}

bool hasBoxBaselines(const RelationDescriptor& d) {
  return d.box.size() == featureSetSize(FeatureSet::BOX) &&
         d.dis_signed.size() == featureSetSize(FeatureSet::DISN);
}

} // namespace

DatasetFeatures describeDataset(const std::string& dir, const PairDescriptionParameters& params,
                                unsigned threads, const ProgressCallback& progress) {
  const auto start = std::chrono::steady_clock::now();
  DatasetFeatures out;
  out.index = readPairIndex(dir);
  const std::size_t n = out.index.pairs.size();
  out.descriptors.resize(n);

  // The cache is valid for these parameters and exactly this index.
  const fs::path cache_path = fs::path(dir) / kFeatureCacheFile;
  const std::string key =
      std::string(kDescriptorFormat) + " " + parametersKey(params) +
      " index=" + std::to_string(std::hash<std::string>{}(readFile(fs::path(dir) / "index.json")));
  nlohmann::json cache;
  if (fs::is_regular_file(cache_path)) {
    cache = nlohmann::json::parse(readFile(cache_path), nullptr, false);
    if (!cache.is_object() || cache.value("key", std::string()) != key)
      cache = nlohmann::json();
  }
  std::vector<std::size_t> todo;
  std::vector<bool> boxes_only(n, false); // cached descriptors that lack the box baselines
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& file = out.index.pairs[i].scene_file;
    if (cache.contains("pairs") && cache["pairs"].contains(file) &&
        fromJson(cache["pairs"][file], out.descriptors[i])) {
      ++out.from_cache;
      if (!hasBoxBaselines(out.descriptors[i])) {
        todo.push_back(i);
        boxes_only[i] = true;
      }
    } else {
      todo.push_back(i);
    }
  }

  std::vector<std::string> errors(n);
  std::mutex progress_mutex;
  std::size_t done = out.from_cache - static_cast<std::size_t>(
                                          std::count(boxes_only.begin(), boxes_only.end(), true));
  if (progress)
    progress(done, n);
  PairDescriptionParameters per_pair = params;
  per_pair.relation.shape_threads = 1; // the parallelism is over pairs
  parallelFor(todo.size(), threads, [&](std::size_t t) {
    const std::size_t i = todo[t];
    const std::string& file = out.index.pairs[i].scene_file;
    try {
      const Scene scene = loadScene((fs::path(dir) / file).string());
      if (out.descriptors[i].shape.empty())
        out.descriptors[i] =
            describeScenePair(scene, labelOf(scene, "a"), labelOf(scene, "b"), per_pair);
      addBoxBaselines(scene, out.descriptors[i]);
    } catch (const std::exception& e) {
      errors[i] = file + ": " + e.what();
      out.descriptors[i] = RelationDescriptor();
    }
    std::lock_guard<std::mutex> lock(progress_mutex);
    ++done;
    if (progress)
      progress(done, n);
  });

  nlohmann::json pairs = nlohmann::json::object();
  for (std::size_t i = 0; i < n; ++i) {
    if (!errors[i].empty())
      out.failed.push_back(errors[i]);
    else
      pairs[out.index.pairs[i].scene_file] = toJson(out.descriptors[i]);
  }
  out.computed = 0;
  for (const std::size_t i : todo)
    out.computed += !boxes_only[i] && errors[i].empty();
  if (todo.size() > out.failed.size()) {
    // Written beside (a name of this process's own), then renamed: an interrupted or concurrent
    // run never leaves a truncated cache. A data set we cannot write into is still usable.
    const fs::path tmp = cache_path.string() + "." + std::to_string(::getpid()) + ".tmp";
    std::error_code ec;
    {
      std::ofstream f(tmp);
      f << nlohmann::json({{"key", key}, {"pairs", pairs}}).dump() << "\n";
      if (!f)
        ec = std::make_error_code(std::errc::io_error);
    }
    if (!ec)
      fs::rename(tmp, cache_path, ec);
    if (ec) {
      fs::remove(tmp, ec);
      out.cache_warning = "cannot write the descriptor cache '" + cache_path.string() +
                          "'; the descriptors will be computed again next time";
      PCL_WARN("[pcl::ibs::describeDataset] %s.\n", out.cache_warning.c_str());
    }
  }
  out.milliseconds = millisecondsSince(start);
  return out;
}

LabelledDescriptors labelledDescriptors(const DatasetFeatures& features) {
  LabelledDescriptors out;
  out.class_names = features.index.classes;
  out.seed = features.index.seed;
  for (std::size_t i = 0; i < features.index.pairs.size(); ++i) {
    if (features.descriptors[i].shape.empty())
      continue;
    out.descriptors.push_back(features.descriptors[i]);
    out.labels.push_back(features.index.pairs[i].class_id);
    const PairIndexEntry& e = features.index.pairs[i];
    out.complex.push_back(e.complex);
    // A pair without a group is a group of its own.
    out.groups.push_back(e.group.empty() ? "pair:" + e.scene_file : e.group);
    out.families.push_back(e.family);
    out.sizes.push_back(e.scale);
    out.hard.push_back(e.hard);
    out.sources_a.push_back(e.source_a);
    out.sources_b.push_back(e.source_b);
  }
  if (out.descriptors.empty())
    throw std::runtime_error("no pair of the data set could be described");
  return out;
}

} // namespace ibs
} // namespace pcl
