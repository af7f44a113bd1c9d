// pcl_ibs dataset scenes: seeded indoor scenes of 10-60 objects with a ground-truth role per
// object in roles.json (generators/scene_dataset.h). Options in, library call, one line a scene.
#include "dataset_commands.h"

#include <pcl/ibs/generators/scene_dataset.h>

#include <cstdio>
#include <filesystem>

namespace pcl_ibs_cli {

const char* kScenesUsage =
    "scenes    writes N indoor scenes (DIR/scene_NNNN.json, procedural parts in DIR/parts/,\n"
    "          real meshes referenced from MESHDIR) of min-max objects each, and\n"
    "          DIR/roles.json with every object's ground-truth role (chair_at_desk,\n"
    "          book_on_shelf, cup_on_plate, ...), for evaluation only. DIR must be empty or\n"
    "          missing; --overwrite replaces a scene data set written before.\n"
    "          --group-scale MIN,MAX scales each furniture group as a whole by a factor\n"
    "          drawn log-uniformly in [MIN, MAX] (default 1,1: unscaled), so distances vary\n"
    "          within every role while its relations stay.\n"
    "          --furniture-sizes varied|narrow: the size ranges of the procedural furniture\n"
    "          and items (default varied: the spans of real rooms; narrow: the earlier\n"
    "          generator's, each type in a narrow range, its scenes byte for byte).\n";

int datasetScenes(const Options& opt) {
  opt.requireOnly({"output", "count", "seed", "min-objects", "max-objects", "meshes", "mesh-axes",
                   "group-scale", "furniture-sizes", "overwrite", "quiet"},
                  "dataset scenes");
  if (opt.positional().size() != 1)
    throw UsageError("'dataset scenes' takes no positional arguments (see --help)");
  pcl::ibs::SceneDatasetParameters params;
  const std::string dir = opt.get("output");
  if (dir.empty())
    throw UsageError("--output DIR is required");
  params.count = opt.getCount("count", params.count, 100000UL);
  if (params.count == 0)
    throw UsageError("--count must be at least 1");
  params.seed = static_cast<unsigned>(opt.getCount("seed", params.seed, 0xffffffffUL));
  params.min_objects = opt.getCount("min-objects", params.min_objects, 200UL);
  params.max_objects = opt.getCount("max-objects", params.max_objects, 200UL);
  if (params.min_objects < 4 || params.min_objects > params.max_objects)
    throw UsageError("--min-objects and --max-objects need 4 <= min <= max <= 200");
  if (opt.has("group-scale")) {
    float lo = 0.f, hi = 0.f;
    char rest = 0;
    if (std::sscanf(opt.get("group-scale").c_str(), "%f,%f%c", &lo, &hi, &rest) != 2 ||
        !(lo > 0.f) || !(lo <= hi) || hi > 4.f)
      throw UsageError("--group-scale must be MIN,MAX with 0 < MIN <= MAX <= 4, not '" +
                       opt.get("group-scale") + "'");
    params.group_scale_min = lo;
    params.group_scale_max = hi;
  }
  if (opt.has("furniture-sizes")) {
    const std::string sizes = opt.get("furniture-sizes");
    if (sizes != "varied" && sizes != "narrow")
      throw UsageError("--furniture-sizes must be varied or narrow, not '" + sizes + "'");
    params.furniture_sizes =
        sizes == "narrow" ? pcl::ibs::FurnitureSizes::Narrow : pcl::ibs::FurnitureSizes::Varied;
  }
  params.mesh_axes_file = opt.get("mesh-axes", PCL_IBS_DEFAULT_MESH_AXES);
  params.mesh_dir =
      opt.has("meshes") ? opt.get("meshes") : pcl::ibs::meshFolderOf(params.mesh_axes_file);
  if (!std::filesystem::is_directory(params.mesh_dir))
    throw UsageError("the mesh folder '" + params.mesh_dir + "' does not exist (--meshes MESHDIR)");
  std::error_code ec;
  if (std::filesystem::exists(dir, ec) && !std::filesystem::is_empty(dir, ec) &&
      !opt.has("overwrite"))
    throw UsageError("output '" + dir + "' is not empty; pass --overwrite to replace it");

  const pcl::ibs::SceneDataset data = pcl::ibs::generateScenes(params);
  const bool quiet = opt.has("quiet");
  pcl::ibs::writeSceneDataset(
      data, dir, opt.has("overwrite"), [&](std::size_t done, std::size_t total) {
        if (quiet)
          return;
        const auto& s = data.scenes[done - 1];
        std::printf("[%zu/%zu] %s/%s.json: %zu objects, unit %g m, %s up\n", done, total,
                    dir.c_str(), s.id.c_str(), s.objects.size(), s.unit, s.up.y() > 0 ? "y" : "z");
        std::fflush(stdout);
      });
  if (!quiet)
    std::printf("%s/roles.json: %zu scenes, %zu parts, seed %u\n", dir.c_str(), data.scenes.size(),
                data.parts.size(), data.seed);
  return 0;
}

} // namespace pcl_ibs_cli
