// pcl_ibs motion retrieve / motion report: clips of a folder ranked by DTW over keyframes
// (thesis 5.4.2) under MULTI+PFH, PFH or POS+OBJ, and the evaluation of 5.5.3 (similarity
// matrices, precision-recall per class, mAP with a bootstrap interval). The work is
// pcl::ibs::loadClipDatabase, retrieveClips, clipDistanceMatrix and scoreClipRetrieval; this
// file parses options, draws the pictures and writes the reports.
#include "json_output.h"
#include "motion_commands.h"
#include "progress_bar.h"

#include <pcl/ibs/motion/clip_retrieval_json.h>
#include <pcl/ibs/motion/clip_retrieval_report.h>
#include <pcl/ibs/motion/motion_retrieval.h>
#include <pcl/ibs/visualization/clip_retrieval_pictures.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>

namespace pcl_ibs_cli {

namespace {

namespace fs = std::filesystem;

const char* kShared =
    "  --frames-per-clip N       frames described per clip, evenly spaced (default {frames})\n"
    "  --body-samples N          body samples (default {body})\n"
    "  --object-samples N        samples per object (default {object})\n"
    "  --refinement-rounds R     IBS refinement rounds (default {rounds})\n"
    "  --keyframe-threshold T    keyframes' d_multi threshold (default {threshold})\n"
    "  --keep-pair               keep the farthest pair of frames as keyframes whatever their\n"
    "                            distance (the thesis's wording; default off)\n"
    "  --normalisation total|path  DTW's total cost or its mean per path cell (default path)\n"
    "  --w-multi W, --w-pfh W    w1, w2 of d_relation, eq. 5.3 (default {w1}, {w2})\n"
    "  --threads T               threads (default: every core)\n"
    "  --quiet                   no progress on stderr\n";

/** The distance defaults the evaluation chose (motion/README.md: set on the development seed). */
pcl::ibs::MotionDistanceParameters defaultDistance() {
  pcl::ibs::MotionDistanceParameters d;
  d.dtw.normalisation = pcl::ibs::DTWParameters::Normalisation::PathLength;
  return d;
}

std::string sharedUsage() {
  const pcl::ibs::ClipRetrievalDescription d;
  const auto dist = defaultDistance();
  return fillDefaults(kShared, {{"frames", std::to_string(d.frames_per_clip)},
                                {"body", std::to_string(d.body.samples)},
                                {"object", std::to_string(d.ibs.object_samples)},
                                {"rounds", std::to_string(d.ibs.ibs.max_refinement_rounds)},
                                {"threshold", nlohmann::json(d.keyframes.threshold).dump()},
                                {"w1", nlohmann::json(dist.relation.w_multi).dump()},
                                {"w2", nlohmann::json(dist.relation.w_shape).dump()}});
}

pcl::ibs::ClipRetrievalDescription describeOptions(const Options& opt) {
  pcl::ibs::ClipRetrievalDescription d;
  d.frames_per_clip = opt.getCount("frames-per-clip", d.frames_per_clip, 100000);
  if (d.frames_per_clip == 0)
    throw UsageError("--frames-per-clip must be at least 1");
  applyMotionIBSOptions(opt, d.body, d.ibs);
  d.keyframes.threshold = opt.getNumber("keyframe-threshold", d.keyframes.threshold);
  if (!(d.keyframes.threshold >= 0.0) || !std::isfinite(d.keyframes.threshold))
    throw UsageError("--keyframe-threshold must be a number >= 0");
  d.keyframes.keep_pair = opt.has("keep-pair");
  d.threads = static_cast<unsigned>(opt.getCount("threads", 0, 1024));
  return d;
}

pcl::ibs::MotionDistanceParameters distanceOptions(const Options& opt) {
  pcl::ibs::MotionDistanceParameters d = defaultDistance();
  const std::string norm = opt.get("normalisation", "path");
  if (norm == "total")
    d.dtw.normalisation = pcl::ibs::DTWParameters::Normalisation::None;
  else if (norm != "path")
    throw UsageError("--normalisation takes total or path, not '" + norm + "'");
  d.relation.w_multi = opt.getNumber("w-multi", d.relation.w_multi);
  d.relation.w_shape = opt.getNumber("w-pfh", d.relation.w_shape);
  if (!(d.relation.w_multi >= 0.0) || !(d.relation.w_shape >= 0.0))
    throw UsageError("--w-multi and --w-pfh must be numbers >= 0");
  return d;
}

std::vector<pcl::ibs::DescribedClip>
loadDatabase(const std::string& folder, const pcl::ibs::ClipRetrievalDescription& d, bool quiet) {
  if (!fs::is_directory(folder))
    throw UsageError("'" + folder + "' is not a folder of clips");
  ProgressBar bar("clips described", quiet);
  auto db = pcl::ibs::loadClipDatabase(
      folder, d, [&](std::size_t done, std::size_t total) { bar.update(done, total); });
  bar.finish(std::to_string(db.size()) + " clips");
  return db;
}

int retrieve(const Options& opt) {
  if (opt.positional().size() != 1)
    throw UsageError("expected exactly one DB_DIR (see --help)");
  const std::string query_path = opt.get("query");
  if (query_path.empty())
    throw UsageError("--query CLIP.json is required (see --help)");
  const std::string output = opt.get("output");
  if (!output.empty())
    checkWritableOutput(output, opt.has("overwrite"));
  pcl::ibs::MotionDistanceParameters distance = distanceOptions(opt);
  try {
    distance.measure = pcl::ibs::parseFrameMeasure(opt.get("measure", "multi+pfh"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--measure: ") + e.what());
  }
  const pcl::ibs::ClipRetrievalDescription describe = describeOptions(opt);
  const auto db = loadDatabase(opt.positional()[0], describe, opt.has("quiet"));
  // A query inside the database is its cached description (and is left out of its results).
  const pcl::ibs::DescribedClip query =
      pcl::ibs::describeQueryClip(query_path, opt.positional()[0], db, describe);
  writeJsonOutput(pcl::ibs::clipRankingJson(query_path, distance.measure,
                                            pcl::ibs::retrieveClips(query, db, distance), db),
                  output, output.empty());
  return 0;
}

int report(const Options& opt) {
  if (opt.positional().size() != 1)
    throw UsageError("expected exactly one DB_DIR (see --help)");
  const std::string output = opt.get("output");
  if (output.empty())
    throw UsageError("--output DIR is required (see --help)");
  fs::create_directories(output);
  checkWritableOutput((fs::path(output) / "report.json").string(), opt.has("overwrite"));
  const pcl::ibs::MotionDistanceParameters base = distanceOptions(opt);
  const pcl::ibs::ClipRetrievalDescription describe = describeOptions(opt);
  const auto db = loadDatabase(opt.positional()[0], describe, opt.has("quiet"));
  std::vector<std::string> labels;
  for (const auto& c : db)
    labels.push_back(c.label);
  const std::vector<pcl::ibs::MeasuredClipRetrieval> measured =
      pcl::ibs::evaluateClipMeasures(db, base, describe.threads);
  pcl::ibs::writeClipRetrievalPictures(measured, labels, output);
  std::fputs(pcl::ibs::clipRetrievalReportTable(measured).c_str(), stdout);
  writeJsonFile(
      pcl::ibs::clipRetrievalReportJson(opt.positional()[0], describe, base, db, measured),
      (fs::path(output) / "report.json").string());
  return 0;
}

} // namespace

int runMotionRetrieval(const std::string& sub, int argc, char** argv) {
  static const std::string retrieve_usage =
      "usage: pcl_ibs motion retrieve DB_DIR --query CLIP.json [options]\n\n"
      "The clips of DB_DIR ranked by their distance from the query, best first: DTW between\n"
      "keyframe sequences (thesis 5.4.2) with a frame measure as the cost. Each clip's\n"
      "description is cached in DB_DIR/descriptions (computed once).\n"
      "Writes {\"results\": [{\"clip\", \"distance\"}]} to --output or stdout.\n\n"
      "options:\n"
      "  --query CLIP.json         the query clip (required)\n"
      "  --measure M               multi+pfh (default, d_relation), multi, pfh, pos+obj\n"
      "  --output R.json           the ranking (default: stdout)\n"
      "  --overwrite               replace an existing output\n" +
      sharedUsage();
  static const std::string report_usage =
      "usage: pcl_ibs motion report DB_DIR --output DIR [options]\n\n"
      "Every clip of DB_DIR with a class queries all others (relevant = same class; the\n"
      "measures never read it), under MULTI+PFH, PFH, POS+OBJ and MULTI (thesis 5.5.3).\n"
      "Prints mAP per measure with a 95 % bootstrap interval over queries; writes\n"
      "DIR/report.json (mAP, per class, average precision per query, the distance matrices),\n"
      "DIR/similarity_<measure>.png (fig. 5.14) and DIR/pr_<class>.png (fig. 5.15).\n\n"
      "options:\n"
      "  --output DIR              the report folder (required)\n"
      "  --overwrite               replace an existing report\n" +
      sharedUsage();
  if (sub == "retrieve")
    return runCommand("motion retrieve", retrieve_usage, argc, argv, retrieve);
  return runCommand("motion report", report_usage, argc, argv, report);
}

} // namespace pcl_ibs_cli
