#include <pcl/ibs/motion/motion_distance.h>

#include <cmath>
#include <stdexcept>

namespace pcl {
namespace ibs {

namespace {

const FrameMeasure kMeasures[] = {FrameMeasure::Relation, FrameMeasure::Multi, FrameMeasure::Shape,
                                  FrameMeasure::PosObj};

void checkKeys(const std::vector<FrameDescription>& frames, const std::vector<std::size_t>& keys,
               const char* which) {
  if (keys.empty())
    throw std::invalid_argument(std::string("motion distance: clip ") + which + " has no keyframe");
  for (std::size_t k : keys)
    if (k >= frames.size())
      throw std::invalid_argument(std::string("motion distance: keyframe ") + std::to_string(k) +
                                  " of clip " + which + " beyond its " +
                                  std::to_string(frames.size()) + " frames");
}

} // namespace

const char* frameMeasureName(FrameMeasure measure) {
  switch (measure) {
  case FrameMeasure::Relation:
    return "multi+pfh";
  case FrameMeasure::Multi:
    return "multi";
  case FrameMeasure::Shape:
    return "pfh";
  case FrameMeasure::PosObj:
    return "pos+obj";
  }
  return "?";
}

FrameMeasure parseFrameMeasure(const std::string& name) {
  for (FrameMeasure m : kMeasures)
    if (name == frameMeasureName(m))
      return m;
  throw std::invalid_argument("unknown frame measure '" + name +
                              "' (multi+pfh, multi, pfh or pos+obj)");
}

double frameDistance(const FrameDescription& a, const FrameDescription& b,
                     const MotionDistanceParameters& params) {
  switch (params.measure) {
  case FrameMeasure::Relation:
    return relationDistance(a.V, a.shape, b.V, b.shape, params.relation);
  case FrameMeasure::Multi:
    return multiresolutionDistance(a.V, b.V, params.relation.multi);
  case FrameMeasure::Shape:
    return shapeDistance(a.shape, b.shape);
  case FrameMeasure::PosObj:
    return posObjDistance(a.pos_obj, b.pos_obj);
  }
  throw std::invalid_argument("frame distance: unknown measure");
}

DTWResult motionDistance(const std::vector<FrameDescription>& a,
                         const std::vector<std::size_t>& keys_a,
                         const std::vector<FrameDescription>& b,
                         const std::vector<std::size_t>& keys_b,
                         const MotionDistanceParameters& params) {
  checkKeys(a, keys_a, "a");
  checkKeys(b, keys_b, "b");
  Eigen::MatrixXd cost(keys_a.size(), keys_b.size());
  for (std::size_t i = 0; i < keys_a.size(); ++i)
    for (std::size_t j = 0; j < keys_b.size(); ++j) {
      const FrameDescription& fa = a[keys_a[i]];
      const FrameDescription& fb = b[keys_b[j]];
      cost(i, j) = frameDistance(fa, fb, params);
      // DTW would refuse it too, but only the frames say why (an undescribed IBS shape).
      if (!std::isfinite(cost(i, j)))
        throw std::invalid_argument(std::string("motion distance: ") +
                                    frameMeasureName(params.measure) + " of frame " +
                                    std::to_string(fa.frame) + " (clip a) and frame " +
                                    std::to_string(fb.frame) + " (clip b) is not finite");
    }
  return dynamicTimeWarping(cost, params.dtw);
}

} // namespace ibs
} // namespace pcl
