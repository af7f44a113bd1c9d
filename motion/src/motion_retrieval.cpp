#include <pcl/ibs/motion/motion_retrieval.h>

#include <pcl/ibs/analysis/retrieval_evaluation.h>
#include <pcl/ibs/motion/body_regions.h>
#include <pcl/ibs/motion/clip.h>
#include <pcl/ibs/parallel_for.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <random>
#include <sstream>

namespace pcl {
namespace ibs {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

json numbers(const Eigen::VectorXf& v) {
  json out = json::array();
  for (int i = 0; i < v.size(); ++i)
    out.push_back(std::isfinite(v[i]) ? json(v[i]) : json());
  return out;
}

Eigen::VectorXf readNumbers(const json& a) {
  Eigen::VectorXf v(static_cast<Eigen::Index>(a.size()));
  for (std::size_t i = 0; i < a.size(); ++i)
    v[static_cast<Eigen::Index>(i)] =
        a[i].is_null() ? std::numeric_limits<float>::quiet_NaN() : a[i].get<float>();
  return v;
}

} // namespace

DescribedClip describeClipForRetrieval(const std::string& clip_path,
                                       const ClipRetrievalDescription& params) {
  if (params.frames_per_clip < 1)
    throw std::invalid_argument("motion retrieval: frames_per_clip must be at least 1");
  const auto clip = std::make_shared<const Clip>(loadClip(clip_path));
  // The skeleton's own region table, as describeClipFile takes it: params.body.regions holds
  // the CMU table by default, and a clip on another skeleton (Boxing_Toes's) would fail or
  // get the wrong regions with it.
  BodyModelParameters body_params = params.body;
  body_params.regions = boneRegionsFor(clip->motion.skeleton);
  const auto body =
      std::make_shared<const BodyModel>(clip->motion.skeleton, clip->pose, body_params);
  const MotionIBS ibs(clip, body, params.ibs);
  const std::size_t frames = clip->motion.frameCount();
  ClipDescriptionParameters range;
  range.threads = params.threads;
  // frames_per_clip frames from frame 0, evenly spaced, the last as near the end as the
  // spacing allows (all of them for a clip shorter than that).
  const std::size_t n = params.frames_per_clip;
  if (n >= 2 && frames > n) {
    range.step = (frames - 1) / (n - 1);
    range.last = (n - 1) * range.step + 1;
  } else if (n == 1) {
    range.last = 1;
  }
  DescribedClip out;
  out.clip = fs::path(clip_path).filename().string();
  out.label = clip->label;
  out.frames = describeClip(ibs, frames, range);
  out.keyframes = selectKeyframes(out.frames, params.keyframes).indices;
  return out;
}

DescribedClip describeQueryClip(const std::string& query_path, const std::string& folder,
                                const std::vector<DescribedClip>& database,
                                const ClipRetrievalDescription& params) {
  const fs::path query(query_path);
  const fs::path query_folder = query.parent_path().empty() ? fs::path(".") : query.parent_path();
  const std::string query_name = query.filename().string();
  DescribedClip found;
  bool in_database = false;
  if (fs::exists(query_path) && fs::equivalent(query_folder, folder))
    for (const auto& c : database)
      if (c.clip == query_name) {
        found = c;
        in_database = true;
      }
  if (in_database)
    return found;
  DescribedClip described = describeClipForRetrieval(query_path, params);
  described.clip = query_path; // outside the database: never left out of the results
  return described;
}

std::string descriptionCachePath(const std::string& folder, const std::string& clip_name) {
  return (fs::path(folder) / "descriptions" / clip_name).string();
}

std::string descriptionKey(const ClipRetrievalDescription& p) {
  std::ostringstream s;
  s << "v2 body " << p.body.samples << " object " << p.ibs.object_samples << " oversampling "
    << p.ibs.body_reference_oversampling << " rounds " << p.ibs.ibs.max_refinement_rounds
    << " exponent " << p.ibs.exponent << " angle " << p.ibs.max_angle << " shape "
    << p.ibs.shape_samples << " seed " << p.ibs.seed << " frames " << p.frames_per_clip
    << " keyframes " << p.keyframes.threshold;
  for (double w : p.keyframes.multi.weights)
    s << " " << w;
  // Only when on, so that the caches made before the option still read.
  if (p.keyframes.keep_pair)
    s << " pair";
  return s.str();
}

void writeClipDescription(const DescribedClip& clip, const std::string& key,
                          const std::string& path) {
  json frames = json::array();
  for (const FrameDescription& f : clip.frames) {
    json v = json::array();
    for (const auto& level : f.V.level)
      v.push_back(std::vector<double>(level.data(), level.data() + level.size()));
    frames.push_back({{"frame", f.frame},
                      {"V", v},
                      {"raw_weight", f.raw_weight},
                      {"pfh", numbers(f.shape)},
                      {"pos_obj", numbers(f.pos_obj)}});
  }
  std::vector<std::size_t> keyframes;
  for (std::size_t k : clip.keyframes)
    keyframes.push_back(clip.frames.at(k).frame);
  std::error_code error;
  fs::create_directories(fs::path(path).parent_path(), error);
  std::ofstream out(path);
  out << json({{"clip", clip.clip},
               {"class", clip.label},
               {"parameters", key},
               {"frames", frames},
               {"keyframes", {{"frames", keyframes}}}})
             .dump()
      << "\n";
  out.close();
  if (!out)
    throw std::runtime_error("cannot write the description '" + path + "'");
}

bool readClipDescription(const std::string& path, const std::string& key, DescribedClip& out) {
  std::ifstream in(path);
  if (!in)
    return false;
  try {
    const json doc = json::parse(in);
    if (!doc.contains("parameters") || doc["parameters"] != key)
      return false;
    DescribedClip d;
    d.clip = doc.at("clip").get<std::string>();
    d.label = doc.at("class").get<std::string>();
    std::map<std::size_t, std::size_t> index;
    for (const json& f : doc.at("frames")) {
      FrameDescription fd;
      fd.frame = f.at("frame").get<std::size_t>();
      const json& v = f.at("V");
      if (v.size() != static_cast<std::size_t>(kBodyLevels))
        throw std::runtime_error("V needs one vector per level");
      for (int l = 0; l < kBodyLevels; ++l) {
        const auto values = v[l].get<std::vector<double>>();
        fd.V.level[l] = Eigen::Map<const Eigen::VectorXd>(values.data(),
                                                          static_cast<Eigen::Index>(values.size()));
      }
      // Older caches were written without it; it scales no measure, so they still read.
      fd.raw_weight = f.value("raw_weight", 0.0);
      fd.shape = readNumbers(f.at("pfh"));
      fd.pos_obj = readNumbers(f.at("pos_obj"));
      index[fd.frame] = d.frames.size();
      d.frames.push_back(std::move(fd));
    }
    for (const json& k : doc.at("keyframes").at("frames")) {
      const auto it = index.find(k.get<std::size_t>());
      if (it == index.end())
        throw std::runtime_error("a keyframe is not a described frame");
      d.keyframes.push_back(it->second);
    }
    if (d.frames.empty() || d.keyframes.empty())
      throw std::runtime_error("no frame or no keyframe");
    out = std::move(d);
    return true;
  } catch (const std::exception& e) {
    throw std::runtime_error("malformed clip description '" + path + "': " + e.what());
  }
}

std::vector<DescribedClip>
loadClipDatabase(const std::string& folder, const ClipRetrievalDescription& params,
                 const std::function<void(std::size_t, std::size_t)>& progress) {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(folder, error)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".json")
      continue;
    std::ifstream in(entry.path());
    const json doc = json::parse(in, nullptr, false);
    if (doc.is_object() && doc.contains("skeleton"))
      names.push_back(entry.path().filename().string());
  }
  if (error)
    throw std::runtime_error("cannot read the folder '" + folder + "': " + error.message());
  if (names.empty())
    throw std::runtime_error("'" + folder + "' holds no clip file (NAME.json with a skeleton)");
  std::sort(names.begin(), names.end());
  const std::string key = descriptionKey(params);
  std::vector<DescribedClip> out(names.size());
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string cache = descriptionCachePath(folder, names[i]);
    const std::string clip = (fs::path(folder) / names[i]).string();
    const bool fresh = fs::exists(cache) && fs::last_write_time(cache) >= fs::last_write_time(clip);
    if (!(fresh && readClipDescription(cache, key, out[i]))) {
      try {
        out[i] = describeClipForRetrieval(clip, params);
      } catch (const std::exception& e) {
        throw std::runtime_error(names[i] + ": " + e.what());
      }
      writeClipDescription(out[i], key, cache);
    }
    if (progress)
      progress(i + 1, names.size());
  }
  return out;
}

namespace {

double clipDistance(const DescribedClip& a, const DescribedClip& b,
                    const MotionDistanceParameters& params) {
  return motionDistance(a.frames, a.keyframes, b.frames, b.keyframes, params).distance;
}

} // namespace

std::vector<ClipMatch> retrieveClips(const DescribedClip& query,
                                     const std::vector<DescribedClip>& database,
                                     const MotionDistanceParameters& params) {
  std::vector<ClipMatch> out;
  for (std::size_t i = 0; i < database.size(); ++i)
    if (database[i].clip != query.clip)
      out.push_back({i, clipDistance(query, database[i], params)});
  std::stable_sort(out.begin(), out.end(),
                   [](const ClipMatch& x, const ClipMatch& y) { return x.distance < y.distance; });
  return out;
}

Eigen::MatrixXd clipDistanceMatrix(const std::vector<DescribedClip>& database,
                                   const MotionDistanceParameters& params, unsigned threads) {
  const std::size_t n = database.size();
  Eigen::MatrixXd d =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  parallelFor(n, threads, [&](std::size_t i) {
    for (std::size_t j = i + 1; j < n; ++j)
      d(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          clipDistance(database[i], database[j], params);
  });
  d.triangularView<Eigen::StrictlyLower>() = d.transpose();
  return d;
}

RetrievalScores scoreClipRetrieval(const Eigen::MatrixXd& distances,
                                   const std::vector<std::string>& labels, unsigned seed) {
  const std::size_t n = labels.size();
  if (distances.rows() != static_cast<Eigen::Index>(n) || distances.cols() != distances.rows())
    throw std::invalid_argument("motion retrieval: the matrix is not one row per clip");
  std::map<std::string, std::size_t> members;
  for (const auto& l : labels)
    if (!l.empty())
      ++members[l];
  RetrievalScores scores;
  scores.average_precision.assign(n, std::numeric_limits<double>::quiet_NaN());
  std::map<std::string, ClassRetrieval> classes;
  std::vector<double> evaluated;
  for (std::size_t q = 0; q < n; ++q) {
    if (labels[q].empty() || members[labels[q]] < 2)
      continue;
    std::vector<std::size_t> order;
    for (std::size_t j = 0; j < n; ++j)
      if (j != q)
        order.push_back(j);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return distances(static_cast<Eigen::Index>(q), static_cast<Eigen::Index>(a)) <
             distances(static_cast<Eigen::Index>(q), static_cast<Eigen::Index>(b));
    });
    std::vector<bool> relevant;
    for (std::size_t j : order)
      relevant.push_back(labels[j] == labels[q]);
    const std::size_t total = members[labels[q]] - 1;
    const PrecisionRecall pr = precisionRecall(relevant, total);
    // Average precision: the precision at each relevant result, averaged over the relevant.
    double ap = 0.0;
    for (std::size_t k = 0; k < relevant.size(); ++k)
      if (relevant[k])
        ap += pr.precision[k];
    ap /= static_cast<double>(total);
    scores.average_precision[q] = ap;
    evaluated.push_back(ap);
    ClassRetrieval& c = classes[labels[q]];
    c.label = labels[q];
    const std::vector<double> curve = interpolatedCurve(pr);
    if (c.curve.empty())
      c.curve.assign(curve.size(), 0.0);
    for (std::size_t k = 0; k < curve.size(); ++k)
      c.curve[k] += curve[k];
    c.mean_ap += ap;
    ++c.queries;
  }
  for (auto& [label, c] : classes) {
    for (double& v : c.curve)
      v /= static_cast<double>(c.queries);
    c.mean_ap /= static_cast<double>(c.queries);
    scores.classes.push_back(c);
  }
  if (evaluated.empty())
    throw std::invalid_argument("motion retrieval: no class has two clips");
  scores.mean_ap = std::accumulate(evaluated.begin(), evaluated.end(), 0.0) /
                   static_cast<double>(evaluated.size());
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, evaluated.size() - 1);
  std::vector<double> means(2000);
  for (double& m : means) {
    double sum = 0.0;
    for (std::size_t k = 0; k < evaluated.size(); ++k)
      sum += evaluated[pick(rng)];
    m = sum / static_cast<double>(evaluated.size());
  }
  std::sort(means.begin(), means.end());
  scores.interval = {means[50], means[1949]};
  return scores;
}

} // namespace ibs
} // namespace pcl
