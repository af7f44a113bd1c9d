#include <pcl/ibs/motion/keyframes.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pcl {
namespace ibs {

namespace {

/** The distance of frames a and b, checked (a == b: 0 without asking). */
double checked(const std::function<double(std::size_t, std::size_t)>& distance, std::size_t a,
               std::size_t b) {
  if (a == b)
    return 0.0;
  const double d = a < b ? distance(a, b) : distance(b, a);
  if (!std::isfinite(d) || d < 0.0)
    throw std::invalid_argument("keyframes: the distance of frames " + std::to_string(a) + " and " +
                                std::to_string(b) + " is " + std::to_string(d) +
                                " (must be finite and not negative)");
  return d;
}

} // namespace

KeyframeSelection selectKeyframes(std::size_t count,
                                  const std::function<double(std::size_t, std::size_t)>& distance,
                                  double threshold, bool keep_pair) {
  if (!std::isfinite(threshold) || threshold < 0.0)
    throw std::invalid_argument("keyframes: the threshold must be finite and not negative, not " +
                                std::to_string(threshold));
  KeyframeSelection out;
  if (count == 0)
    return out;
  // The farthest pair; strict comparisons keep the first pair in (i, j) order on ties.
  std::size_t first = 0, second = 0;
  double farthest = 0.0;
  for (std::size_t i = 0; i < count; ++i)
    for (std::size_t j = i + 1; j < count; ++j) {
      const double d = checked(distance, i, j);
      if (d > farthest) {
        farthest = d;
        first = i;
        second = j;
      }
    }
  // nearest[f]: the distance of frame f from its nearest keyframe so far.
  std::vector<double> nearest(count);
  const auto add = [&](std::size_t key, double at) {
    out.chosen.push_back(key);
    out.distance.push_back(at);
    for (std::size_t f = 0; f < count; ++f)
      nearest[f] = out.chosen.size() == 1 ? checked(distance, key, f)
                                          : std::min(nearest[f], checked(distance, key, f));
  };
  add(first, farthest);
  // The pair kept on request needs two distinct frames (first == second: no two frames differ).
  if (farthest > threshold || (keep_pair && first != second)) {
    add(second, farthest);
    while (true) {
      // The frame farthest from the keyframes, the earliest on ties.
      const auto next = std::max_element(nearest.begin(), nearest.end()) - nearest.begin();
      if (!(nearest[next] > threshold))
        break;
      add(static_cast<std::size_t>(next), nearest[next]);
    }
  }
  out.coverage = *std::max_element(nearest.begin(), nearest.end());
  out.indices = out.chosen;
  std::sort(out.indices.begin(), out.indices.end());
  return out;
}

KeyframeSelection selectKeyframes(const std::vector<CorrespondenceVectors>& vectors,
                                  const KeyframeParameters& params) {
  return selectKeyframes(
      vectors.size(),
      [&](std::size_t i, std::size_t j) {
        return multiresolutionDistance(vectors[i], vectors[j], params.multi);
      },
      params.threshold, params.keep_pair);
}

KeyframeSelection selectKeyframes(const std::vector<FrameDescription>& frames,
                                  const KeyframeParameters& params) {
  return selectKeyframes(
      frames.size(),
      [&](std::size_t i, std::size_t j) {
        return multiresolutionDistance(frames[i].V, frames[j].V, params.multi);
      },
      params.threshold, params.keep_pair);
}

} // namespace ibs
} // namespace pcl
