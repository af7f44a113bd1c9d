// pcl_ibs dataset pictures: a contact sheet of a pair data set, the first pairs of every class
// with their IBS (pcl::ibs::writePairSheet), so one can see what each class means and how much
// it varies. Options in, library call, one summary line.
#include "dataset_commands.h"

#include "progress_bar.h"
#include "scene_pipeline.h"

#include <pcl/ibs/visualization/pair_sheet.h>

#include <filesystem>

namespace pcl_ibs_cli {

int datasetPictures(const Options& opt) {
  if (opt.positional().size() != 2)
    throw UsageError("expected 'pcl_ibs dataset pictures DIR --output SHEET.png' (see --help)");
  const std::string output = opt.get("output");
  if (output.empty())
    throw UsageError("--output SHEET.png is required");
  if (std::filesystem::path(output).extension() != ".png")
    throw UsageError("--output must name a .png file, not '" + output + "'");
  checkWritableOutput(output, opt.has("overwrite"));
  pcl::ibs::PairSheetParameters params;
  params.per_class = opt.getCount("per-class", params.per_class, 20);
  if (params.per_class == 0)
    throw UsageError("--per-class must be at least 1");
  params.size = static_cast<int>(opt.getCount("size", params.size, 2000));
  if (params.size < 64)
    throw UsageError("--size must be at least 64 pixels");
  applySceneOptions(opt, params.ibs.sampling, params.ibs.ibs); // --samples, --seed

  ProgressBar bar("pictures", opt.has("quiet"));
  const pcl::ibs::PairSheetCounts drawn = pcl::ibs::writePairSheet(
      opt.positional()[1], params, output,
      [&](std::size_t done, std::size_t total) { bar.update(done, total); });
  bar.finish(std::to_string(drawn.pairs) + " pairs of " + std::to_string(drawn.classes) +
             " classes -> " + output);
  return 0;
}

} // namespace pcl_ibs_cli
