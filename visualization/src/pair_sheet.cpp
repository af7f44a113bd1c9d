#include <pcl/ibs/visualization/offscreen_view.h>
#include <pcl/ibs/visualization/pair_sheet.h>

#include <pcl/ibs/analysis/scene_preparation.h>
#include <pcl/ibs/generators/pair_dataset.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <filesystem>
#include <map>
#include <stdexcept>
#include <vector>

namespace pcl {
namespace ibs {

cv::Mat renderPairThumbnail(const pcl::ibs::Scene& scene, const IBSMesh& ibs_mesh, int size) {
  const Eigen::AlignedBox3f box = pcl::ibs::sceneBounds(scene);
  const Eigen::Vector3f grow = 0.15f * box.sizes();
  const pcl::PolygonMesh ibs =
      cropped(ibs_mesh.toPolygonMesh(), Eigen::AlignedBox3f(box.min() - grow, box.max() + grow));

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

PairSheetCounts writePairSheet(const std::string& dir, const PairSheetParameters& params,
                               const std::string& png, const ProgressCallback& progress) {
  const PairIndex index = readPairIndex(dir);
  requireDisplay();
  std::map<int, std::vector<const PairIndexEntry*>> by_class;
  for (const auto& p : index.pairs)
    if (by_class[p.class_id].size() < params.per_class)
      by_class[p.class_id].push_back(&p);
  std::size_t total = 0;
  for (const auto& [id, pairs] : by_class)
    total += pairs.size();

  // Classes in a grid of 4 columns; each class cell holds its pairs side by side.
  const int size = params.size, columns = 4, label_height = 26;
  const int cell_w = static_cast<int>(params.per_class) * size, cell_h = size + label_height;
  const int rows = (static_cast<int>(by_class.size()) + columns - 1) / columns;
  cv::Mat sheet(rows * cell_h, columns * cell_w, CV_8UC3, cv::Scalar(255, 255, 255));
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
      const ScenePreparationResult pair =
          loadPreparedScene((std::filesystem::path(dir) / pairs[k]->scene_file).string(), {});
      const SceneIBS ibs = computeSceneIBS(pair.scene, params.ibs);
      const cv::Mat image = renderPairThumbnail(pair.scene, ibs.surface->getIBS(), size);
      image.copyTo(sheet(cv::Rect(x0 + static_cast<int>(k) * size, y0 + label_height, size, size)));
      if (progress)
        progress(++done, total);
      else
        ++done;
    }
    cv::rectangle(sheet, cv::Rect(x0, y0, cell_w, cell_h), cv::Scalar(210, 210, 210));
    ++cell;
  }
  if (!cv::imwrite(png, sheet))
    throw std::runtime_error("cannot write '" + png + "'");
  return {done, by_class.size()};
}

} // namespace ibs
} // namespace pcl
