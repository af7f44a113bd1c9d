#include <pcl/ibs/motion/clip_description_json.h>

#include <cmath>

namespace pcl {
namespace ibs {
namespace {

/** A vector as a JSON array; NaN (an undescribed shape) as null. */
nlohmann::json numbers(const Eigen::VectorXf& v) {
  nlohmann::json out = nlohmann::json::array();
  for (int i = 0; i < v.size(); ++i)
    out.push_back(std::isfinite(v[i]) ? nlohmann::json(v[i]) : nlohmann::json());
  return out;
}

} // namespace

const char* placementName(ClipObject::Placement p) {
  switch (p) {
  case ClipObject::Placement::Fixed:
    return "fixed";
  case ClipObject::Placement::Track:
    return "track";
  case ClipObject::Placement::Attached:
    return "attached";
  }
  return "?";
}

nlohmann::json clipDescriptionJson(const std::string& clip_path, const Clip& clip,
                                   const BodyModel& body, const MotionIBS& ibs,
                                   const std::vector<FrameDescription>& frames,
                                   const KeyframeSelection& keys,
                                   const KeyframeParameters& key_params, double frames_ms,
                                   double wall_ms) {
  nlohmann::json levels = nlohmann::json::array();
  for (int level = 0; level < kBodyLevels; ++level) {
    nlohmann::json names = nlohmann::json::array();
    for (std::size_t r = 0; r < body.regionCount(level); ++r)
      names.push_back(body.regionName(level, r));
    levels.push_back({{"level", level + 1}, {"regions", names}});
  }
  nlohmann::json objects = nlohmann::json::array();
  for (std::size_t i = 0; i < clip.objects.size(); ++i)
    objects.push_back({{"name", clip.objects[i].name},
                       {"label", MotionIBS::kBodyLabel + 1 + i},
                       {"placement", placementName(clip.objects[i].placement)},
                       {"samples", ibs.objectSamples(i).size()}});
  nlohmann::json described = nlohmann::json::array();
  for (const auto& f : frames) {
    nlohmann::json v = nlohmann::json::array();
    for (int level = 0; level < kBodyLevels; ++level)
      v.push_back(std::vector<double>(f.V.level[level].data(),
                                      f.V.level[level].data() + f.V.level[level].size()));
    described.push_back({{"frame", f.frame},
                         {"time_s", f.frame * clip.motion.frame_time},
                         {"betti", {f.betti.b0, f.betti.b1, f.betti.b2}},
                         {"polygons", f.polygons},
                         {"samples", f.samples},
                         {"raw_weight", f.raw_weight},
                         {"V", v},
                         {"pfh", numbers(f.shape)},
                         {"pos_obj", numbers(f.pos_obj)},
                         {"ms", f.milliseconds}});
  }
  // Keyframes by frame number (the description's "frames" holds them too); "index" is the
  // position in "frames", "distance" what each was chosen at (see keyframes.h).
  nlohmann::json chosen = nlohmann::json::array();
  for (std::size_t k = 0; k < keys.chosen.size(); ++k)
    chosen.push_back({{"frame", frames[keys.chosen[k]].frame},
                      {"index", keys.chosen[k]},
                      {"distance", keys.distance[k]}});
  nlohmann::json key_frames = nlohmann::json::array();
  for (std::size_t k : keys.indices)
    key_frames.push_back(frames[k].frame);
  const nlohmann::json keyframes = {{"threshold", key_params.threshold},
                                    {"keep_pair", key_params.keep_pair},
                                    {"measure", "multi"},
                                    {"frames", key_frames},
                                    {"chosen", chosen},
                                    {"coverage", keys.coverage}};
  return {{"clip", clip_path},
          {"class", clip.label},
          {"skeleton",
           {{"joints", clip.motion.skeleton.joints.size()},
            {"frames", clip.motion.frameCount()},
            {"frame_time_s", clip.motion.frame_time},
            {"unit_m", clip.pose.unit}}},
          {"body",
           {{"samples", body.samples().size()},
            {"capsules", body.capsules().size()},
            {"levels", levels}}},
          {"objects", objects},
          {"frames", described},
          {"keyframes", keyframes},
          {"timings_ms", {{"frames_total", frames_ms}, {"wall", wall_ms}}}};
}

} // namespace ibs
} // namespace pcl
