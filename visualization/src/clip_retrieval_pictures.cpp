#include <pcl/ibs/visualization/clip_retrieval_pictures.h>
#include <pcl/ibs/visualization/line_plot.h>
#include <pcl/ibs/visualization/similarity_matrix.h>

#include <algorithm>
#include <filesystem>
#include <map>

namespace pcl {
namespace ibs {

void writeClipRetrievalPictures(const std::vector<MeasuredClipRetrieval>& measured,
                                const std::vector<std::string>& labels, const std::string& dir) {
  const std::filesystem::path folder = dir;
  std::map<std::string, LinePlot> per_class;
  for (const auto& m : measured) {
    const std::string name = frameMeasureName(m.measure);
    std::string file = name;
    std::replace(file.begin(), file.end(), '+', '_');
    writeSimilarityMatrix(m.distances, labels, "similarity, " + name,
                          (folder / ("similarity_" + file + ".png")).string());
    for (const auto& c : m.scores.classes) {
      LinePlot& plot = per_class[c.label];
      plot.title = "precision-recall, " + c.label;
      plot.x_label = "recall";
      plot.y_label = "precision";
      PlotSeries series;
      series.name = name;
      series.dashed = m.measure == FrameMeasure::Multi;
      for (std::size_t k = 0; k < c.curve.size(); ++k) {
        series.x.push_back(static_cast<double>(k) / static_cast<double>(c.curve.size() - 1));
        series.y.push_back(c.curve[k]);
      }
      plot.series.push_back(series);
    }
  }
  for (auto& [label, plot] : per_class)
    writeLinePlot(plot, (folder / ("pr_" + label + ".png")).string());
}

} // namespace ibs
} // namespace pcl
