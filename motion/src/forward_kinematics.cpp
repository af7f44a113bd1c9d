#include <pcl/ibs/motion/forward_kinematics.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace pcl {
namespace ibs {

namespace {

void checkParameters(const PoseParameters& params) {
  if (!(std::isfinite(params.unit) && params.unit > 0.f))
    throw std::invalid_argument("pose: the unit must be a positive number of metres");
  if (!params.up.allFinite() || params.up.norm() < 1e-12f)
    throw std::invalid_argument("pose: the up axis must be a non-zero finite vector");
}

} // namespace

Eigen::Isometry3f worldFromFile(const PoseParameters& params) {
  checkParameters(params);
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  t.linear() = Eigen::Quaternionf::FromTwoVectors(params.up.normalized(), Eigen::Vector3f::UnitZ())
                   .toRotationMatrix();
  return t;
}

void jointFrames(const Skeleton& skeleton, const float* values, const PoseParameters& params,
                 JointFrames& out) {
  const Eigen::Isometry3f world = worldFromFile(params);
  constexpr float degrees = static_cast<float>(M_PI / 180.0);
  out.resize(skeleton.joints.size());
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const Joint& joint = skeleton.joints[j];
    Eigen::Vector3f translation = joint.offset;
    Eigen::Matrix3f rotation = Eigen::Matrix3f::Identity();
    for (std::size_t c = 0; c < joint.channels.size(); ++c) {
      const float v = values[joint.first_channel + c];
      switch (joint.channels[c]) {
      case Channel::Xposition:
        translation.x() += v;
        break;
      case Channel::Yposition:
        translation.y() += v;
        break;
      case Channel::Zposition:
        translation.z() += v;
        break;
      case Channel::Xrotation:
        rotation = rotation * Eigen::AngleAxisf(v * degrees, Eigen::Vector3f::UnitX());
        break;
      case Channel::Yrotation:
        rotation = rotation * Eigen::AngleAxisf(v * degrees, Eigen::Vector3f::UnitY());
        break;
      case Channel::Zrotation:
        rotation = rotation * Eigen::AngleAxisf(v * degrees, Eigen::Vector3f::UnitZ());
        break;
      }
    }
    Eigen::Isometry3f local = Eigen::Isometry3f::Identity();
    local.linear() = rotation;
    local.translation() = params.unit * translation;
    // Parents come before children (Skeleton's order), so the parent's frame is ready.
    out[j] = (joint.parent < 0 ? world : out[joint.parent]) * local;
  }
}

void jointFrames(const Motion& motion, std::size_t frame, const PoseParameters& params,
                 JointFrames& out) {
  if (frame >= motion.frameCount())
    throw std::out_of_range("pose: frame " + std::to_string(frame) + " of a motion of " +
                            std::to_string(motion.frameCount()) + " frames");
  jointFrames(motion.skeleton, motion.frame(frame), params, out);
}

Eigen::Vector3f endSitePosition(const Skeleton& skeleton, std::size_t joint,
                                const JointFrames& frames, const PoseParameters& params) {
  return frames.at(joint) * (params.unit * skeleton.joints.at(joint).end_site);
}

} // namespace ibs
} // namespace pcl
