// pcl_ibs dataset pictures: a contact sheet of a pair data set, the first pairs of every class
// with their IBS, so one can see what each class means and how much it varies.
#include "dataset_pictures.h"

#include "offscreen_view.h"
#include "progress_bar.h"
#include "scene_pipeline.h"

#include <pcl/ibs/analysis/dataset_features.h>
#include <pcl/ibs/scene.h>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <map>

namespace pcl_ibs_cli {
namespace {

/** One pair: a in orange, b in blue, their IBS in translucent green, cropped to the pair. */
cv::Mat renderPair(const std::string& scene_path, const Options& opt, int size) {
  auto run = parseSceneOptions(opt, scene_path);
  if (!opt.has("samples"))
    run->params.sampling.samples_per_object = 800; // a thumbnail needs no more
  Progress quiet(true);
  computeSceneIBS(*run, quiet);
  const pcl::ibs::Scene& scene = run->scene;
  const Eigen::AlignedBox3f box = pcl::ibs::sceneBounds(scene);
  const Eigen::Vector3f grow = 0.15f * box.sizes();
  const pcl::PolygonMesh ibs = cropped(run->ibs().getIBS().toPolygonMesh(),
                                       Eigen::AlignedBox3f(box.min() - grow, box.max() + grow));

  auto viewer = offscreenViewer(size, size);
  const double colours[2][3] = {{0.95, 0.55, 0.15}, {0.25, 0.45, 0.85}};
  for (std::size_t i = 0; i < scene.objects.size() && i < 2; ++i) {
    if (!scene.objects[i].mesh)
      continue;
    const std::string id = "object" + std::to_string(i);
    viewer->addPolygonMesh(*scene.objects[i].mesh, id);
    viewer->setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_COLOR,
                                             colours[i][0], colours[i][1], colours[i][2], id);
  }
  if (!ibs.polygons.empty()) {
    viewer->addPolygonMesh(ibs, "ibs");
    viewer->setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_COLOR, 0.2, 0.75,
                                             0.35, "ibs");
    viewer->setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_OPACITY, 0.45,
                                             "ibs");
  }
  frameBox(*viewer, box, scene.up.normalized());
  return grabImage(*viewer);
}

} // namespace

int datasetPictures(const Options& opt) {
  if (opt.positional().size() != 2)
    throw UsageError("expected 'pcl_ibs dataset pictures DIR --output SHEET.png' (see --help)");
  const std::string output = opt.get("output");
  if (output.empty())
    throw UsageError("--output SHEET.png is required");
  if (std::filesystem::path(output).extension() != ".png")
    throw UsageError("--output must name a .png file, not '" + output + "'");
  checkWritableOutput(output, opt.has("overwrite"));
  const std::size_t per_class = opt.getCount("per-class", 2, 20);
  if (per_class == 0)
    throw UsageError("--per-class must be at least 1");
  const int size = static_cast<int>(opt.getCount("size", 200, 2000));
  if (size < 64)
    throw UsageError("--size must be at least 64 pixels");

  const std::string dir = opt.positional()[1];
  const pcl::ibs::PairIndex index = pcl::ibs::readPairIndex(dir);
  requireDisplay();
  std::map<int, std::vector<const pcl::ibs::PairIndexEntry*>> by_class;
  for (const auto& p : index.pairs)
    if (by_class[p.class_id].size() < per_class)
      by_class[p.class_id].push_back(&p);
  std::size_t total = 0;
  for (const auto& [id, pairs] : by_class)
    total += pairs.size();

  // Classes in a grid of 4 columns; each class cell holds its pairs side by side.
  const int columns = 4, label_height = 26;
  const int cell_w = static_cast<int>(per_class) * size, cell_h = size + label_height;
  const int rows = (static_cast<int>(by_class.size()) + columns - 1) / columns;
  cv::Mat sheet(rows * cell_h, columns * cell_w, CV_8UC3, cv::Scalar(255, 255, 255));
  ProgressBar bar("pictures", opt.has("quiet"));
  std::size_t done = 0, cell = 0;
  for (const auto& [id, pairs] : by_class) {
    const int x0 = static_cast<int>(cell % columns) * cell_w;
    const int y0 = static_cast<int>(cell / columns) * cell_h;
    const std::string name = pairs.front()->class_name.empty()
                                 ? std::to_string(id)
                                 : std::to_string(id) + " " + pairs.front()->class_name;
    cv::putText(sheet, name, {x0 + 6, y0 + 19}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0),
                1, cv::LINE_AA);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const cv::Mat image =
          renderPair((std::filesystem::path(dir) / pairs[k]->scene_file).string(), opt, size);
      image.copyTo(sheet(cv::Rect(x0 + static_cast<int>(k) * size, y0 + label_height, size, size)));
      bar.update(++done, total);
    }
    cv::rectangle(sheet, cv::Rect(x0, y0, cell_w, cell_h), cv::Scalar(210, 210, 210));
    ++cell;
  }
  if (!cv::imwrite(output, sheet))
    throw std::runtime_error("cannot write '" + output + "'");
  bar.finish(std::to_string(done) + " pairs of " + std::to_string(by_class.size()) +
             " classes -> " + output);
  return 0;
}

} // namespace pcl_ibs_cli
