#include <pcl/ibs/motion/clip_description.h>
#include <pcl/ibs/parallel_for.h>

#include <chrono>
#include <mutex>
#include <stdexcept>
#include <string>

namespace pcl {
namespace ibs {

std::vector<FrameDescription>
describeClip(const MotionIBS& ibs, std::size_t frames, const ClipDescriptionParameters& params,
             const std::function<void(std::size_t, std::size_t)>& progress) {
  if (params.step == 0)
    throw std::invalid_argument("describe: the frame step must be at least 1");
  const std::size_t last = std::min(params.last, frames);
  if (params.first >= last)
    throw std::invalid_argument("describe: no frame in [" + std::to_string(params.first) + ", " +
                                std::to_string(last) + ") of a clip of " + std::to_string(frames) +
                                " frames");
  const std::size_t count = (last - params.first + params.step - 1) / params.step;
  std::vector<FrameDescription> out(count);
  std::mutex report;
  std::size_t done = 0;
  parallelFor(count, params.threads, [&](std::size_t k) {
    const auto start = std::chrono::steady_clock::now();
    const FrameIBS f = ibs.compute(params.first + k * params.step);
    FrameDescription& d = out[k];
    d.frame = f.frame;
    d.V = f.V;
    d.shape = f.shape;
    d.pos_obj = ibs.posObj(d.frame);
    d.samples = f.samples->size();
    d.raw_weight = f.raw_weight;
    std::vector<std::size_t> body;
    for (std::size_t p = 0; p < f.ibs->size(); ++p)
      if (f.ibs->info[p].label_a == MotionIBS::kBodyLabel)
        body.push_back(p);
    d.polygons = body.size();
    d.betti = computeBettiNumbers(*f.ibs, body);
    d.milliseconds =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (progress) {
      std::lock_guard<std::mutex> lock(report);
      progress(++done, count);
    }
  });
  return out;
}

} // namespace ibs
} // namespace pcl
