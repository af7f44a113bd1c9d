// pcl_ibs synthesize: new scenes from an example scene and new objects (thesis ch. 6), written as
// scenes `compute` reads, a results.json that ranks them, and pictures.
#include "commands.h"
#include "json_output.h"
#include "options.h"
#include "progress_bar.h"
#include "scene_pipeline.h"

#include <pcl/ibs/canonical_path.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/ibs/synthesis/candidate_set.h>
#include <pcl/ibs/synthesis/scan_example.h>
#include <pcl/ibs/synthesis/scene_synthesis.h>
#include <pcl/ibs/synthesis/synthesis_inputs.h>
#include <pcl/ibs/synthesis/synthesis_json.h>
#include <pcl/ibs/synthesis/synthesis_progress.h>
#include <pcl/ibs/visualization/synthesis_render.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <optional>

namespace pcl_ibs_cli {
namespace {

namespace fs = std::filesystem;

const char* kUsage =
    "usage: pcl_ibs synthesize EXAMPLE.json --new NAME=MESH[,MESH...] [--new NAME=...]\n"
    "                          --output DIR [options]\n\n"
    "Replaces the objects of the example scene by new ones so that they relate as the example's\n"
    "do (thesis ch. 6): the IBS of every close pair of example objects, {feature_points}\n"
    "importance samples on each side with their SCF; around each new mesh, open-space samples\n"
    "and their SCF; candidate points by SCF, geometric hashing and distance-field ICP fit each\n"
    "new mesh (moved, turned, uniformly scaled) to its example object's sides; fits tilted more\n"
    "than --upright-deg are dropped; every combination of one fit per example object is checked\n"
    "for penetration between all its pairs and ranked by the distance error of eq. 6.2 (summed\n"
    "|d_current - d_original| over summed d_original; 0 = the example's distances exactly).\n\n"
    "Writes DIR/results.json (ranked results, rejections and why, timings), DIR/result_NN.json\n"
    "for each result (a scene `pcl_ibs compute` reads; mesh paths relative to it) and, with\n"
    "--render, DIR/result_NN.png and DIR/overview.png (the example beside the best results).\n\n"
    "EXAMPLE may be a labelled, organized scan (.pcd/.ply, e.g. mOSD's) with --scan-object for\n"
    "each object to replace: each becomes the convex hull of what the sensor saw of it, the\n"
    "support's completed plane is the floor, and only IBS feature points whose ball of radius\n"
    "d_original is seen free space are kept (synthesis/scan_example.h). DIR/example.json is\n"
    "then the example as a scene (the hulls and the support's slab, DIR/example_*.ply; the seen\n"
    "surfaces as DIR/example_*_seen.ply), and every result holds the support too.\n\n"
    "  --new NAME=MESH,...    the meshes that may replace example object NAME; one --new per\n"
    "                         example object (.obj, .ply, .stl, in any units); SCAN.pcd:LABEL\n"
    "                         is object LABEL of a labelled scan (its convex hull, up its\n"
    "                         table's normal, open space only where that scan saw free space;\n"
    "                         --label-scheme and --support apply; written as DIR/new_*.ply)\n"
    "  --mesh-up MESH=x,y,z   up axis of a new mesh in its own frame (default: the example's up)\n"
    "  --mesh-unit MESH=M     a new mesh's unit in metres (with --size real)\n"
    "  --size diagonal|real   a new object's size: the example object's diagonal, within\n"
    "                         x/{scale_change} (default diagonal), or its real size within\n"
    "                         x/{real_change} (its --mesh-unit, else its unit guessed from its\n"
    "                         height: mm, cm or m; inches or feet need --mesh-unit)\n"
    "  --real-size-change F   with --size real, the fitted scale stays within x/F of the real\n"
    "                         size (default {real_change})\n"
    "  --max-penetration M    a combination whose objects overlap deeper than M metres (or 1 %\n"
    "                         of the example's diagonal, if less) is rejected (default\n"
    "                         {penetration}; 0: the 1 % alone)\n"
    "  --top K                results kept (default {top_k})\n"
    "  --upright-deg A        largest tilt of a new object's up from the scene's (default\n"
    "                         {upright})\n"
    "  --open-space N         open-space samples per new mesh (default {open_space})\n"
    "  --feature-points N     importance samples per IBS side (default {feature_points})\n"
    "  --candidates N         candidate points per feature point (default {candidates})\n"
    "  --scan-object NAME=LABEL  an object of a scan EXAMPLE to replace, by its label (after\n"
    "                         --label-scheme); one per object, in the example's order\n"
    "  --support LABEL        a scan's support, its floor (default {support})\n"
    "  --label-scheme as-is|mosd  how a scan's labels map to objects (default as-is)\n"
    "  --completion hull|seen  a scan object's surface: the convex hull of its seen points\n"
    "                         (default) or what the sensor saw, as is\n"
    "  --free-space-tolerance M  a point this far behind a seen surface still counts as seen\n"
    "                         free (default {free_tolerance})\n"
    "  --free-height          fit objects that stand on the example's floor freely, as the\n"
    "                         thesis does (default: stood on that floor)\n"
    "  --free-rest            fit objects that rest on another in the example freely too\n"
    "                         (default: stood at their contact height, then put on their\n"
    "                         support's replacement)\n"
    "  --support-fits-resting  fit a support (a desk under a lamp) to its IBS with what rests\n"
    "                         on it too, as the thesis does (default: left out when another\n"
    "                         IBS places it; the resting object is put on it anyway)\n"
    "  --carry-hanging        an object that hangs on another (a bag on a peg): its holder\n"
    "                         fitted freely and stood carrying its IBS, the hung object\n"
    "                         carried with it and hung on it (default: both fitted to the\n"
    "                         example's IBS where it is; not yet better, docs/synthesis.md)\n"
    "  --hang-held-region     a hung object (a bag on a peg) moved so that where the\n"
    "                         example's holder held it lies on the new holder, free of it\n"
    "                         (default: where its fit put it; not yet better,\n"
    "                         docs/synthesis.md)\n"
    "  --level-facing-cos C   resting stably: the support's faces within acos(C) of level\n"
    "                         (default {level_cos}; 0: every face, as before)\n"
    "  --stability-band M     ... within M metres of the object's bottom (default\n"
    "                         {stability_band}; 0: the 1.5 cm rest tolerance, as before)\n"
    "  --slide-ignores-resting  an overlap slide need not keep an object resting stably on\n"
    "                         its support (default: it must)\n"
    "  --open-space-inside-open-meshes  a new mesh with holes gets open-space samples inside\n"
    "                         it too (default: kept out of the inside its winding number\n"
    "                         bounds, the inside the penetration check gives it)\n"
    "  --hang-free            a hung object (a bag on a peg) placed where its fit to the\n"
    "                         IBS put it, as before (default: hung through the new holder's\n"
    "                         part like the one that held it: that part found on the new\n"
    "                         holder by itself, the object turned so it runs through it as\n"
    "                         in the example and let down onto it; docs/synthesis.md)\n"
    "  --hang-held-part       the default (kept for the scripts that name it)\n"
    "  --prior-starts         a standing object is also started upright at its nominal\n"
    "                         scale where the example's object stood (default: hashed\n"
    "                         starts only)\n"
    "  --no-scale-on-floor    a standing object keeps its fitted scale while stood (the\n"
    "                         code before issue 22's seventh pass; default: its size is\n"
    "                         refined about the floor too)\n"
    "  --no-nominal-stood-starts  no extra starts on the floor at the nominal scale where\n"
    "                         the example's object stood (default: tried beside the hashed)\n"
    "  --nominal-stood-scale-factor F  ... also at the nominal scale / F and x F, with\n"
    "                         --size diagonal (default {stood_scale}; 1: the nominal only;\n"
    "                         at most the scale bound, 2)\n"
    "  --hang-fit-judged      hung through the held part, the hung object's fit judged as any\n"
    "                         other's: refused tilted or unmatched (default: its fit gives\n"
    "                         only its scale, the hanging places and judges it)\n"
    "  --rest-fit-judged      an object resting on another (a lamp on a desk): its fit\n"
    "                         judged as any other's, refused when a tilted one fits better\n"
    "                         (default: stood upright on the support, judged by resting)\n"
    "  --hang-not-over        hung through the held part, kept without anything of it lying\n"
    "                         straight over the part (default: something over it, as a\n"
    "                         handle's top on a peg)\n"
    "  --hang-slope-from-normals  hung through the held part, its slope read along the\n"
    "                         peg's own run, from the example holder's normals (default:\n"
    "                         along the held region's principal axis)\n"
    "  --hang-let-down        hung through the held part, left as let down with the sparse\n"
    "                         samples (default: lifted clear by the dense ones)\n"
    "  --final-samples N      surface samples an object for the final penetration check of\n"
    "                         the ranked results (default {final_samples}; 0: none)\n"
    "  --independent          combinations as the fits left them: nothing put on its\n"
    "                         support, no overlap slid clear (with --free-height: the thesis)\n"
    "  --max-clearing-shift F  an overlap is slid clear by at most F x the moved object's\n"
    "                         diagonal (default {clearing})\n"
    "  --max-support-slide F  an object resting on another that does not rest stably where\n"
    "                         it was fitted is slid onto it by at most F x its support's\n"
    "                         diagonal (default {support_slide}; 0: rested where fitted)\n"
    "  --seed S               seed of every random choice (default {seed})\n"
    "  --threads T            0 = all cores (default)\n"
    "  --render               pictures (needs a display: run under xvfb-run)\n"
    "  --view x,y,z           direction toward the camera of the pictures\n"
    "  --overwrite            replace DIR's results\n"
    "  --quiet                no progress lines\n"
    "  --verbose              progress lines with each example object's feature points\n";

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  for (std::size_t at; (at = text.find(separator, start)) != std::string::npos; start = at + 1)
    parts.push_back(text.substr(start, at - start));
  parts.push_back(text.substr(start));
  return parts;
}

/** "NAME=VALUE" of option --`option` (`value` names VALUE in the error). */
std::pair<std::string, std::string> nameValue(const char* option, const std::string& text,
                                              const char* value = "VALUE") {
  const auto at = text.find('=');
  if (at == std::string::npos || at == 0 || at + 1 == text.size())
    throw UsageError(std::string("--") + option + " takes NAME=" + value + ", not '" + text + "'");
  return {text.substr(0, at), text.substr(at + 1)};
}

/** A scan's objects as the user named them (--scan-object NAME=LABEL). */
pcl::ibs::ScanExampleParameters scanParameters(const Options& opt) {
  pcl::ibs::ScanExampleParameters params;
  for (const auto& text : opt.getAll("scan-object")) {
    const auto [name, label] = nameValue("scan-object", text, "LABEL");
    if (label.find_first_not_of("0123456789") != std::string::npos || label.size() > 9)
      throw UsageError("--scan-object " + text + ": the label must be a whole number");
    params.objects.push_back({name, static_cast<std::uint32_t>(std::stoul(label))});
  }
  params.support_label =
      static_cast<std::uint32_t>(opt.getCount("support", params.support_label, 0xffffffffUL));
  params.load.label_scheme = parseLoadOptions(opt).label_scheme;
  const std::string completion = opt.get("completion", "hull");
  if (completion != "hull" && completion != "seen")
    throw UsageError("--completion is 'hull' or 'seen', not '" + completion + "'");
  params.completion = completion == "hull" ? pcl::ibs::ScanCompletion::ConvexHull
                                           : pcl::ibs::ScanCompletion::SeenSurface;
  opt.readNumber("free-space-tolerance", params.free_space_tolerance, 0, 1, " metres");
  return params;
}

int synthesize(const Options& opt) {
  if (opt.positional().size() != 1)
    throw UsageError("synthesize takes one example scene (see --help)");
  if (!opt.has("output"))
    throw UsageError("--output DIR is required");
  const std::vector<std::string> news = opt.getAll("new");
  if (news.empty())
    throw UsageError("at least one --new NAME=MESH,... is required");

  pcl::ibs::SynthesisParameters params;
  params.top_k = opt.getCount("top", params.top_k, 100000);
  opt.readNumber("upright-deg", params.upright_degrees, 0, 180);
  params.open_space_samples = opt.getCount("open-space", params.open_space_samples, 1000000);
  params.feature_points = opt.getCount("feature-points", params.feature_points, 100000);
  params.candidates_per_point = opt.getCount("candidates", params.candidates_per_point, 1000);
  if (params.candidates_per_point < 1)
    throw UsageError("--candidates must be at least 1");
  if (params.open_space_samples < 10 || params.feature_points < 3)
    throw UsageError("--open-space needs at least 10 samples and --feature-points at least 3");
  params.seed = static_cast<unsigned>(opt.getCount("seed", params.seed, 0xffffffffUL));
  params.stand_on_floor = !opt.has("free-height");
  params.rest_on_support = !opt.has("free-rest") && !opt.has("independent");
  params.clear_penetrations = !opt.has("independent");
  params.support_ignores_resting = !opt.has("support-fits-resting");
  params.open_space_outside_open_meshes = !opt.has("open-space-inside-open-meshes");
  params.carry_hung_objects = opt.has("carry-hanging") && !opt.has("independent");
  // Hung through the held part unless another way of hanging is asked for.
  params.hang_through_held_part = !opt.has("hang-free") && !params.carry_hung_objects &&
                                  !opt.has("independent") && !opt.has("hang-held-region");
  if (opt.has("hang-held-part") && !params.hang_through_held_part)
    throw UsageError("--hang-held-part goes with none of --hang-free, --carry-hanging, "
                     "--independent and --hang-held-region");
  if (opt.has("hang-held-region")) {
    if (params.carry_hung_objects || opt.has("independent"))
      throw UsageError("--hang-held-region goes with neither --carry-hanging nor --independent");
    params.hang_starts = 12;
  }
  if (opt.has("hang-fit-judged") && !params.hang_through_held_part)
    throw UsageError("--hang-fit-judged goes with hanging through the held part (not with "
                     "--hang-free, --carry-hanging, --independent or --hang-held-region)");
  params.hang_fit_scale_only = !opt.has("hang-fit-judged");
  if (opt.has("rest-fit-judged") && !params.rest_on_support)
    throw UsageError("--rest-fit-judged goes with resting on the support (not with --free-rest or "
                     "--independent)");
  params.resting_stands_upright = !opt.has("rest-fit-judged");
  if (opt.has("hang-not-over") && !params.hang_through_held_part)
    throw UsageError("--hang-not-over goes with hanging through the held part (not with "
                     "--hang-free, --carry-hanging, --independent or --hang-held-region)");
  params.hang_over_part = !opt.has("hang-not-over");
  for (const char* flag : {"hang-slope-from-normals", "hang-let-down"})
    if (opt.has(flag) && !params.hang_through_held_part)
      throw UsageError(std::string("--") + flag +
                       " goes with hanging through the held part (not with --hang-free, "
                       "--carry-hanging, --independent or --hang-held-region)");
  params.hang_slope_from_normals = opt.has("hang-slope-from-normals");
  params.hang_settle_dense = !opt.has("hang-let-down");
  params.prior_starts = opt.has("prior-starts");
  params.scale_on_floor = !opt.has("no-scale-on-floor");
  params.nominal_stood_starts = !opt.has("no-nominal-stood-starts");
  opt.readNumber("nominal-stood-scale-factor", params.nominal_stood_scale_factor, 1, 10);
  params.final_penetration_samples =
      opt.getCount("final-samples", params.final_penetration_samples, 10000000);
  const std::string size = opt.get("size", "diagonal");
  if (size != "diagonal" && size != "real")
    throw UsageError("--size must be 'diagonal' or 'real'");
  if (size == "real")
    params.scale_prior = pcl::ibs::SynthesisParameters::ScalePrior::RealSize;
  else if (opt.has("mesh-unit"))
    throw UsageError("--mesh-unit sets a new mesh's real size: it needs --size real");
  if (size == "real" && opt.has("nominal-stood-scale-factor"))
    throw UsageError("--nominal-stood-scale-factor acts on the diagonal's scale guess: not "
                     "with --size real");
  opt.readNumber("max-clearing-shift", params.max_clearing_shift, 0, 1);
  opt.readNumber("max-support-slide", params.max_support_slide, 0, 1);
  opt.readNumber("level-facing-cos", params.level_facing_cos, 0, 1);
  opt.readNumber("stability-band", params.stability_band, 0, 1, " metres");
  params.slide_keeps_resting = !opt.has("slide-ignores-resting");
  opt.readNumber("real-size-change", params.max_real_size_change, 1, 10);
  params.max_penetration_depth =
      static_cast<float>(opt.getNumber("max-penetration", params.max_penetration_depth));
  if (!(params.max_penetration_depth >= 0.f))
    throw UsageError("--max-penetration must be at least 0 (0: no cap)");
  params.threads = static_cast<unsigned>(opt.getCount("threads", 0, 1024));
  const bool render = opt.has("render"), quiet = opt.has("quiet");
  const Eigen::Vector3f view =
      opt.has("view") ? parseAxis("view", opt.get("view")) : Eigen::Vector3f::Zero();

  const fs::path dir = opt.get("output");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw UsageError("--output '" + dir.string() + "' is a file, not a folder");
  const fs::path parent = fs::absolute(dir).parent_path();
  if (!fs::is_directory(parent, ec))
    throw UsageError("cannot write '" + dir.string() + "': folder '" + parent.string() +
                     "' does not exist");
  if (fs::exists(dir / "results.json", ec) && !opt.has("overwrite"))
    throw UsageError("'" + (dir / "results.json").string() +
                     "' exists; pass --overwrite to replace the results in it");

  // Everything the user named is read before the long work starts.
  const std::string example_path = opt.positional()[0];
  const bool scan_items = std::any_of(news.begin(), news.end(), pcl::ibs::isScanItem);
  if (!opt.has("scan-object") && !scan_items &&
      (opt.has("support") || opt.has("label-scheme") || opt.has("free-space-tolerance") ||
       opt.has("completion")))
    throw UsageError("--support, --label-scheme and --free-space-tolerance are for scans (an "
                     "example with --scan-object, or new objects SCAN.pcd:LABEL)");
  if (!opt.has("scan-object") &&
      (fs::path(example_path).extension() == ".pcd" ||
       (fs::path(example_path).extension() == ".ply" && !pcl::ibs::isMeshFile(example_path))))
    throw UsageError("'" + example_path +
                     "' is a scan: name its objects with --scan-object "
                     "NAME=LABEL (see --help)");
  pcl::ibs::SynthesisRequest request;
  request.example = example_path;
  if (opt.has("scan-object"))
    request.scan = scanParameters(opt);
  if (scan_items)
    request.candidates.scan = scanParameters(opt);
  request.candidates.output_dir = dir.string();
  for (const auto& text : opt.getAll("mesh-up")) {
    const auto [mesh, axis] = nameValue("mesh-up", text);
    request.candidates.mesh_up[pcl::ibs::canonicalPath(mesh)] = parseAxis("mesh-up", axis);
  }
  for (const auto& text : opt.getAll("mesh-unit")) {
    const auto [mesh, unit] = nameValue("mesh-unit", text);
    char* end = nullptr;
    const float metres = std::strtof(unit.c_str(), &end);
    if (end == unit.c_str() || *end != '\0' || !(metres > 0.f) || !std::isfinite(metres))
      throw UsageError("--mesh-unit " + text + ": the unit must be a positive number of metres");
    request.candidates.mesh_unit[pcl::ibs::canonicalPath(mesh)] = metres;
  }
  for (const auto& text : news) {
    const auto [name, meshes] = nameValue("new", text);
    request.offers.push_back({name, split(meshes, ',')});
  }
  pcl::ibs::SynthesisInputs inputs;
  try {
    inputs = pcl::ibs::loadSynthesisInputs(request);
  } catch (const pcl::ibs::SynthesisOfferError& e) { // a name the user typed (exit 2)
    throw UsageError(e.unknown ? "--new " + e.object + ": the example has no object '" + e.object +
                                     "' (it has: " + e.example_objects + ")"
                               : "no --new for example object '" + e.object + "'");
  }
  const std::optional<pcl::ibs::ScanExample>& scan = inputs.scan;
  const pcl::ibs::Scene& example_scene = inputs.example;
  fs::create_directories(dir);
  inputs.candidates.writeScanMeshes();
  // --overwrite replaces the results of an earlier run: its numbered scenes and pictures go too,
  // so DIR never mixes two runs (nothing else in DIR is touched).
  pcl::ibs::removeSynthesisResults(dir.string());

  Progress progress(opt);
  pcl::ibs::SceneSynthesis synthesis;
  synthesis.setParameters(params);
  nlohmann::json fixed; // a scan's support, in every result
  fs::path example_file = example_path;
  if (scan) {
    example_file = pcl::ibs::writeScanExampleScene(*scan, dir.string(), fixed);
    synthesis.setExample(*scan);
  } else {
    synthesis.setExample(example_scene);
  }
  const auto& example = synthesis.getExample();
  // Counts on the line (an example from a scan has many objects); each object's on its own line
  // with --verbose, and in results.json.
  progress.done("example (IBS, feature points, SCF)",
                pcl::ibs::exampleCounts(example, scan.has_value()));
  for (const std::string& line : pcl::ibs::exampleObjectLines(example, scan.has_value()))
    progress.detail(line);
  pcl::ibs::addOffers(synthesis, request, inputs.candidates);
  ProgressBar bar("fitting and combining", quiet);
  synthesis.setProgressCallback([&](std::size_t done, std::size_t all) { bar.update(done, all); });
  const pcl::ibs::SynthesisResult result = synthesis.compute();
  bar.finish(std::to_string(result.valid_combinations) + " valid of " +
             std::to_string(result.valid_combinations + result.rejected.size()) + " examined");

  const std::vector<std::string> files =
      pcl::ibs::writeSynthesizedScenes(result, example_scene.up, dir.string(), fixed);
  if (render) {
    std::vector<std::string> titles;
    for (std::size_t i = 0; i < files.size(); ++i) {
      char title[64];
      std::snprintf(title, sizeof title, "rank %zu, score %.3f", result.scenes[i].rank,
                    result.scenes[i].score);
      titles.push_back(title);
    }
    pcl::ibs::writeSynthesisPictures(example_file.string(), files, titles, view,
                                     scan ? scan->support_name : std::string(),
                                     (dir / "overview.png").string());
  }

  writeJsonFile(pcl::ibs::synthesisResultsJson(
                    example, result, params, pcl::ibs::canonicalPath(example_file.string()),
                    pcl::ibs::scanCandidatesJson(inputs.candidates.fromScans()), progress.total()),
                (dir / "results.json").string(), 2);
  if (!quiet)
    std::fprintf(stderr, "%zu result(s) in %s (best score %s)\n", result.scenes.size(),
                 dir.string().c_str(),
                 result.scenes.empty() ? "-" : std::to_string(result.scenes[0].score).c_str());
  return result.scenes.empty() ? 3 : 0;
}

} // namespace

int runSynthesize(int argc, char** argv) {
  const pcl::ibs::SynthesisParameters d;
  const pcl::ibs::ScanExampleParameters scan_defaults;
  const std::string usage =
      fillDefaults(kUsage, {{"feature_points", std::to_string(d.feature_points)},
                            {"top_k", std::to_string(d.top_k)},
                            {"candidates", std::to_string(d.candidates_per_point)},
                            {"upright", std::to_string(int(d.upright_degrees))},
                            {"open_space", std::to_string(d.open_space_samples)},
                            {"seed", std::to_string(d.seed)},
                            {"clearing", shortNumber(d.max_clearing_shift)},
                            {"support_slide", shortNumber(d.max_support_slide)},
                            {"level_cos", shortNumber(d.level_facing_cos)},
                            {"stability_band", shortNumber(d.stability_band)},
                            {"final_samples", std::to_string(d.final_penetration_samples)},
                            {"stood_scale", shortNumber(d.nominal_stood_scale_factor)},
                            {"scale_change", shortNumber(d.max_scale_change)},
                            {"real_change", shortNumber(d.max_real_size_change)},
                            {"penetration", shortNumber(d.max_penetration_depth)},
                            {"support", std::to_string(scan_defaults.support_label)},
                            {"free_tolerance", shortNumber(scan_defaults.free_space_tolerance)}});
  return runCommand("synthesize", usage, argc, argv, synthesize);
}

} // namespace pcl_ibs_cli
