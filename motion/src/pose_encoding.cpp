#include <pcl/ibs/motion/pose_encoding.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace pcl {
namespace ibs {

namespace {

constexpr float kTolerance = 1e-4f;

int axisOf(Channel c) {
  switch (c) {
  case Channel::Xposition:
  case Channel::Xrotation:
    return 0;
  case Channel::Yposition:
  case Channel::Yrotation:
    return 1;
  case Channel::Zposition:
  case Channel::Zrotation:
    return 2;
  }
  return -1;
}

bool isRotation(Channel c) {
  return c == Channel::Xrotation || c == Channel::Yrotation || c == Channel::Zrotation;
}

} // namespace

void encodeJoint(const Joint& joint, const Eigen::Isometry3f& parent_from_joint, float* values) {
  const auto refuse = [&](const std::string& what) {
    return std::invalid_argument("encode pose: joint '" + joint.name + "' " + what);
  };
  std::vector<int> rotation_axes;
  std::vector<std::size_t> rotation_slots;
  bool has_position[3] = {false, false, false};
  for (std::size_t c = 0; c < joint.channels.size(); ++c)
    if (isRotation(joint.channels[c])) {
      rotation_axes.push_back(axisOf(joint.channels[c]));
      rotation_slots.push_back(c);
    } else {
      has_position[axisOf(joint.channels[c])] = true;
    }
  const Eigen::Matrix3f r = parent_from_joint.linear();
  if (rotation_axes.empty()) {
    if (!r.isIdentity(kTolerance))
      throw refuse("has no rotation channel for a rotation");
  } else {
    // Three distinct axes: every rotation has Tait-Bryan angles in that order (a repeated or
    // missing axis would need a check of what it cannot hold; the CMU skeletons have none).
    if (rotation_axes.size() != 3 || rotation_axes[0] == rotation_axes[1] ||
        rotation_axes[1] == rotation_axes[2] || rotation_axes[0] == rotation_axes[2])
      throw refuse("needs three rotation channels on distinct axes to be encoded");
    const Eigen::Vector3f angles =
        r.eulerAngles(rotation_axes[0], rotation_axes[1], rotation_axes[2]);
    for (int k = 0; k < 3; ++k)
      values[joint.first_channel + rotation_slots[k]] =
          angles[k] * static_cast<float>(180.0 / M_PI);
  }
  const Eigen::Vector3f shift = parent_from_joint.translation() - joint.offset;
  for (int axis = 0; axis < 3; ++axis)
    if (!has_position[axis] && std::abs(shift[axis]) > kTolerance * (1.f + joint.offset.norm()))
      throw refuse("has no position channel to move along axis " + std::to_string(axis));
  for (std::size_t c = 0; c < joint.channels.size(); ++c)
    if (!isRotation(joint.channels[c]))
      values[joint.first_channel + c] = shift[axisOf(joint.channels[c])];
}

std::vector<float> encodePose(const Skeleton& skeleton,
                              const std::vector<Eigen::Isometry3f>& parent_from_joint) {
  if (parent_from_joint.size() != skeleton.joints.size())
    throw std::invalid_argument("encode pose: " + std::to_string(parent_from_joint.size()) +
                                " joint frames for " + std::to_string(skeleton.joints.size()) +
                                " joints");
  std::vector<float> values(skeleton.channel_count, 0.f);
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j)
    encodeJoint(skeleton.joints[j], parent_from_joint[j], values.data());
  return values;
}

} // namespace ibs
} // namespace pcl
