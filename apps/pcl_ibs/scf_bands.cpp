// pcl_ibs scf-bands: how far the SCF of a bandwidth B is from that of a large one (thesis fig.
// 6.12: B = 40 as the benchmark, the mean difference per dimension over the query points), as a
// plot and a summary, to choose B with the figures in hand.
#include "commands.h"
#include "ibs_output.h"
#include "options.h"
#include "scene_pipeline.h"
#include "scf_inputs.h"

#include <nlohmann/json.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

namespace pcl_ibs_cli {
namespace {

const char* kUsage =
    "usage: pcl_ibs scf-bands OBJECT (--points P.pcd | --open-space N) --output CURVE.png\n"
    "                         [options]\n\n"
    "The thesis's SCF (|a_lm|, l < 4) of the query points at bandwidths B = 4, 6, ... up to\n"
    "--max-bands, and per dimension the mean |SCF_B - SCF_max| over the points (fig. 6.12).\n\n"
    "options:\n"
    "  --points P.pcd            the query points (x y z; every point must be finite)\n"
    "  --open-space N            instead, N blue-noise points of the open space around it\n"
    "  --seed S                  seed of --open-space (default 0)\n"
    "  --max-bands B             the benchmark bandwidth (default 40, as the thesis)\n"
    "  --pole x,y,z              the pole of the ray grid (default: the scene's up, +z)\n"
    "  --object NAME|LABEL       only this object of a scene or labelled cloud\n"
    "  --label-scheme as-is|mosd labels as they are, or mOSD's\n"
    "  --summary S.json          the differences per B and dimension, and the value range\n"
    "  --title TEXT              the plot's title (default: OBJECT's file name)\n"
    "  --threads T               threads casting rays (default: all cores)\n"
    "  --overwrite               replace existing output files\n"
    "  --quiet                   no progress lines\n";

constexpr int kDegrees = 4; // the thesis's L: 10 values

/** Mean over the points with a signature of |a - b| per row. */
Eigen::VectorXd meanDifference(const Eigen::MatrixXf& a, const Eigen::MatrixXf& b) {
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(a.rows());
  int n = 0;
  for (Eigen::Index i = 0; i < a.cols(); ++i)
    if (a.col(i).allFinite() && b.col(i).allFinite()) {
      sum += (a.col(i) - b.col(i)).cwiseAbs().cast<double>();
      ++n;
    }
  return n ? Eigen::VectorXd(sum / n) : sum;
}

void drawCurves(const std::vector<int>& bands, const std::vector<Eigen::VectorXd>& diff,
                const std::string& title, const std::string& png) {
  const int w = 900, h = 560, left = 80, right = 150, top = 50, bottom = 60;
  cv::Mat image(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  double top_value = 1e-6;
  for (const auto& d : diff)
    top_value = std::max(top_value, d.maxCoeff());
  const auto x = [&](double b) {
    return left + static_cast<int>((b - bands.front()) / (bands.back() - bands.front()) *
                                   (w - left - right));
  };
  const auto y = [&](double v) {
    return h - bottom - static_cast<int>(v / top_value * (h - top - bottom));
  };
  cv::line(image, {left, h - bottom}, {w - right, h - bottom}, {0, 0, 0}, 1, cv::LINE_AA);
  cv::line(image, {left, h - bottom}, {left, top}, {0, 0, 0}, 1, cv::LINE_AA);
  for (int b : bands)
    if (b % 4 == 0 || b == bands.front())
      cv::putText(image, std::to_string(b), {x(b) - 8, h - bottom + 20}, cv::FONT_HERSHEY_SIMPLEX,
                  0.45, {0, 0, 0}, 1, cv::LINE_AA);
  for (int t = 0; t <= 4; ++t) {
    char label[32];
    std::snprintf(label, sizeof label, "%.3f", top_value * t / 4);
    cv::putText(image, label, {8, y(top_value * t / 4) + 5}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                {0, 0, 0}, 1, cv::LINE_AA);
  }
  cv::putText(image, "bandwidth B", {w / 2 - 60, h - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.55, {0, 0, 0},
              1, cv::LINE_AA);
  cv::putText(image, title, {left, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.65, {0, 0, 0}, 1, cv::LINE_AA);
  const int dims = static_cast<int>(diff.front().size());
  for (int k = 0; k < dims; ++k) {
    cv::Mat1b in(1, 1, static_cast<std::uint8_t>(255 * k / std::max(1, dims - 1)));
    cv::Mat3b colour;
    cv::applyColorMap(in, colour, cv::COLORMAP_TURBO);
    const cv::Scalar c(colour(0, 0)[0], colour(0, 0)[1], colour(0, 0)[2]);
    for (std::size_t i = 1; i < bands.size(); ++i)
      cv::line(image, {x(bands[i - 1]), y(diff[i - 1][k])}, {x(bands[i]), y(diff[i][k])}, c, 2,
               cv::LINE_AA);
    cv::line(image, {w - right + 15, top + 22 * k}, {w - right + 45, top + 22 * k}, c, 2);
    cv::putText(image, "dim " + std::to_string(k + 1), {w - right + 52, top + 22 * k + 5},
                cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
  }
  if (!cv::imwrite(png, image))
    throw std::runtime_error("cannot write '" + png + "'");
}

int scfBands(const Options& opt) {
  if (opt.positional().size() != 1)
    throw UsageError("expected exactly one OBJECT argument (see --help)");
  auto run = parseSceneOptions(opt, opt.positional()[0]);
  const std::string output = opt.get("output"), summary_path = opt.get("summary");
  if (output.empty() || !hasExtension(output, ".png"))
    throw UsageError("--output CURVE.png is required");
  checkQueryPointOptions(opt);
  const int max_bands = opt.getInt("max-bands", 40);
  if (max_bands < kDegrees + 2 || max_bands > 128)
    throw UsageError("--max-bands must be in [" + std::to_string(kDegrees + 2) + ", 128]");
  checkWritableOutput(output, opt.has("overwrite"));
  if (!summary_path.empty())
    checkWritableOutput(summary_path, opt.has("overwrite"));

  Progress progress(opt.has("quiet"));
  pcl::ibs::Scene scene = loadObjects(run->scene_path, *run);
  if (opt.has("object"))
    scene.objects = {findObject(scene, opt.get("object"))};
  const auto points = queryPoints(opt, scene);
  std::size_t bytes = 0;
  pcl::ibs::ShapeCoverage engine;
  engine.setObjects(rayCasters(scene, bytes));
  pcl::ibs::SCFParameters parameters;
  parameters.degrees = kDegrees;
  parameters.pole = opt.has("pole") ? parseAxis("pole", opt.get("pole")) : scene.up;
  parameters.threads = static_cast<unsigned>(opt.getCount("threads", 0, 1024));
  progress.done("load", std::to_string(points.size()) + " query points");

  const auto scfAt = [&](int bands) {
    parameters.bandwidth = bands;
    Eigen::MatrixXf s;
    if (!engine.setParameters(parameters) || !engine.compute(points, s))
      throw std::runtime_error(engine.getLastError());
    return s;
  };
  const Eigen::MatrixXf reference = scfAt(max_bands);
  progress.done("benchmark", "B = " + std::to_string(max_bands));
  std::vector<int> bands;
  std::vector<Eigen::VectorXd> diff;
  for (int b = kDegrees; b <= max_bands; b += 2) {
    bands.push_back(b);
    diff.push_back(b == max_bands ? Eigen::VectorXd::Zero(reference.rows())
                                  : meanDifference(scfAt(b), reference));
  }
  progress.done("bands", std::to_string(bands.size()) + " bandwidths");
  double range = 0.0; // the largest value of any dimension: the thesis's "feature value range"
  for (Eigen::Index i = 0; i < reference.cols(); ++i)
    if (reference.col(i).allFinite())
      range = std::max(range, static_cast<double>(reference.col(i).maxCoeff()));

  const std::string title =
      opt.get("title", std::filesystem::path(run->scene_path).filename().string()) +
      ": mean |SCF(B) - SCF(" + std::to_string(max_bands) + ")|";
  drawCurves(bands, diff, title, output);
  if (!summary_path.empty()) {
    nlohmann::json rows = nlohmann::json::array();
    for (std::size_t i = 0; i < bands.size(); ++i)
      rows.push_back({{"bands", bands[i]},
                      {"mean_abs_difference",
                       std::vector<double>(diff[i].data(), diff[i].data() + diff[i].size())},
                      {"worst_relative_to_range", range > 0 ? diff[i].maxCoeff() / range : 0.0}});
    std::ofstream(summary_path) << nlohmann::json{{"object", run->scene_path},
                                                  {"points", points.size()},
                                                  {"benchmark_bands", max_bands},
                                                  {"value_range", range},
                                                  {"bandwidths", rows}}
                                       .dump(2)
                                << "\n";
  }
  return 0;
}

} // namespace

int runSCFBands(int argc, char** argv) {
  return runCommand("scf-bands", kUsage, argc, argv,
                    {"points", "open-space", "seed", "output", "max-bands", "pole", "object",
                     "label-scheme", "summary", "title", "threads"},
                    {"overwrite", "quiet"}, scfBands);
}

} // namespace pcl_ibs_cli
