// pcl_ibs oracle: the geometric verdict (no IBS, no classifier; synthesis/placement_oracle.h) on
// every result of a `pcl_ibs synthesize` run, written into its results.json.
#include "commands.h"
#include "json_output.h"
#include "options.h"

#include <pcl/ibs/synthesis/placement_oracle_json.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace pcl_ibs_cli {
namespace {

namespace fs = std::filesystem;

const char* kUsage =
    "usage: pcl_ibs oracle DIR --relation A,B=RELATION [--relation ...] [options]\n\n"
    "Judges every result of a synthesis run (DIR/results.json and its result_NN.json, as\n"
    "`pcl_ibs synthesize` writes them) by geometry alone, no IBS and no classifier: A and B on\n"
    "one floor where the example has them so, no penetration, and RELATION between them:\n"
    "  tucked_under  A's seat (its dominant horizontal layer) under B's top, share >= --tucked\n"
    "  hanging_on    A's handle (its top quarter) winds round B's peg, seen along the peg, and\n"
    "                A's centre of mass is below the peg\n"
    "  on_top_of     A's bottom touches B's horizontal top over an area and A's centre of mass\n"
    "                projects inside that top\n"
    "Writes, per result, \"oracle\": {valid, example_meshes, pairs: [verdict, numbers]} and the\n"
    "example's own verdict and the criteria at the top (results.json is rewritten in place).\n\n"
    "  --relation A,B=REL     a pair of example object names and its relation (repeatable)\n"
    "  --samples N            surface samples per object (default {samples})\n"
    "  --floor-tolerance M    lowest points level within M metres (default {floor})\n"
    "  --penetration-depth M  deepest sample inside the other allowed (default {depth})\n"
    "  --contact M            contact band, metres (default {contact})\n"
    "  --tucked S             share of the seat under the top (default {tucked})\n"
    "  --scan-contact-gap M   a scanned example's on_top_of: its lowest seen point within M\n"
    "                         metres of the support's top, its footprint over that top is\n"
    "                         the contact the sensor cannot see (default {scan_gap}; 0: as "
    "meshes)\n"
    "  --quiet                no summary line\n";

int oracle(const Options& opt) {
  if (opt.positional().size() != 1)
    throw UsageError("oracle takes one synthesis output folder (see --help)");
  const fs::path dir = opt.positional()[0];
  std::vector<pcl::ibs::PlacementCheck> checks;
  for (const auto& text : opt.getAll("relation")) {
    const auto eq = text.find('='), comma = text.find(',');
    pcl::ibs::PlacementCheck c;
    if (eq == std::string::npos || comma == std::string::npos || comma > eq || comma == 0 ||
        comma + 1 == eq || !pcl::ibs::parsePlacementRelation(text.substr(eq + 1), c.relation))
      throw UsageError("--relation takes A,B=tucked_under|hanging_on|on_top_of, not '" + text +
                       "'");
    c.a = text.substr(0, comma);
    c.b = text.substr(comma + 1, eq - comma - 1);
    checks.push_back(c);
  }
  if (checks.empty())
    throw UsageError("at least one --relation A,B=RELATION is required");
  pcl::ibs::PlacementOracleParameters params;
  params.samples_per_object = opt.getCount("samples", params.samples_per_object, 10000000);
  params.floor_tolerance =
      static_cast<float>(opt.getNumber("floor-tolerance", params.floor_tolerance));
  params.penetration_depth =
      static_cast<float>(opt.getNumber("penetration-depth", params.penetration_depth));
  params.contact_tolerance = static_cast<float>(opt.getNumber("contact", params.contact_tolerance));
  params.tucked_share = static_cast<float>(opt.getNumber("tucked", params.tucked_share));
  const float scan_contact_gap = static_cast<float>(
      opt.getNumber("scan-contact-gap", pcl::ibs::PlacementOracleParameters::kScanContactGap));
  if (!(scan_contact_gap >= 0.f))
    throw UsageError("--scan-contact-gap must be at least 0 metres");
  if (params.samples_per_object < 100)
    throw UsageError("--samples must be at least 100");

  const fs::path file = dir / "results.json";
  std::ifstream in(file);
  if (!in)
    throw UsageError("cannot read '" + file.string() + "' (run pcl_ibs synthesize first)");
  nlohmann::json results = nlohmann::json::parse(in);
  std::size_t valid = 0;
  try {
    valid =
        pcl::ibs::judgeSynthesisResults(results, dir.string(), checks, params, scan_contact_gap);
  } catch (const std::invalid_argument& e) { // a check naming no example object
    throw UsageError(std::string("--relation: ") + e.what());
  }
  writeJsonFile(results, file.string(), 2);
  if (!opt.has("quiet"))
    std::printf("%zu of %zu result(s) valid by the oracle (example: %s)\n", valid,
                results.at("results").size(),
                results["example_oracle"]["valid"].get<bool>() ? "valid" : "NOT valid");
  return 0;
}

} // namespace

int runOracle(int argc, char** argv) {
  const pcl::ibs::PlacementOracleParameters d;
  const std::string usage = fillDefaults(kUsage, {{"samples", std::to_string(d.samples_per_object)},
                                                  {"floor", std::to_string(d.floor_tolerance)},
                                                  {"depth", std::to_string(d.penetration_depth)},
                                                  {"contact", std::to_string(d.contact_tolerance)},
                                                  {"tucked", std::to_string(d.tucked_share)},
                                                  {"scan_gap", std::to_string(d.kScanContactGap)}});
  return runCommand("oracle", usage, argc, argv, oracle);
}

} // namespace pcl_ibs_cli
