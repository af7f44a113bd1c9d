#include <pcl/ibs/motion/inverse_kinematics.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace pcl {
namespace ibs {

float reachTwoBone(const Skeleton& skeleton, JointFrames& frames, int a, int b, int c,
                   const Eigen::Vector3f& target, const Eigen::Vector3f& pole,
                   const TwoBoneIKParameters& params) {
  const int n = static_cast<int>(skeleton.joints.size());
  if (a < 0 || b < 0 || c < 0 || a >= n || b >= n || c >= n || skeleton.joints[b].parent != a ||
      skeleton.joints[c].parent != b || frames.size() != skeleton.joints.size())
    throw std::invalid_argument("two-bone IK: joints " + std::to_string(a) + ", " +
                                std::to_string(b) + ", " + std::to_string(c) +
                                " are not a chain of the skeleton's posed joints");
  const Eigen::Vector3f pa = frames[a].translation(), pb = frames[b].translation(),
                        pc = frames[c].translation();
  const float l1 = (pb - pa).norm(), l2 = (pc - pb).norm();
  if (!(l1 > 0.f) || !(l2 > 0.f))
    throw std::invalid_argument("two-bone IK: a bone of the chain has no length");
  const Eigen::Vector3f to_target = target - pa;
  const float distance = to_target.norm();
  const Eigen::Vector3f u = distance > 0.f ? Eigen::Vector3f(to_target / distance)
                                           : Eigen::Vector3f((pc - pa).normalized());
  // The bend's direction: the pole's part perpendicular to the reach.
  Eigen::Vector3f w = (pole - pa) - (pole - pa).dot(u) * u;
  if (!(w.norm() > 1e-6f * (1.f + (pole - pa).norm())))
    throw std::invalid_argument("two-bone IK: the pole lies on the line to the target");
  w.normalize();
  const float d =
      std::clamp(distance, std::abs(l1 - l2) * 1.001f + 1e-6f, (l1 + l2) * params.max_extension);
  const float cos_a = std::clamp((l1 * l1 + d * d - l2 * l2) / (2.f * l1 * d), -1.f, 1.f);
  const Eigen::Vector3f new_b = pa + l1 * (cos_a * u + std::sqrt(1.f - cos_a * cos_a) * w);
  const Eigen::Vector3f new_c = pa + d * u;

  // Frames relative to their parents, to carry a's subtree along.
  std::vector<Eigen::Isometry3f> local(frames.size());
  for (int j = 0; j < n; ++j) {
    const int parent = skeleton.joints[j].parent;
    local[j] = parent < 0 ? frames[j] : frames[parent].inverse() * frames[j];
  }
  const Eigen::Matrix3f turn_a =
      Eigen::Quaternionf::FromTwoVectors(pb - pa, new_b - pa).normalized().toRotationMatrix();
  frames[a].linear() = turn_a * frames[a].linear();
  // b's frame under the turned a, then turned so that c comes to new_c.
  const Eigen::Isometry3f b_moved = frames[a] * local[b];
  const Eigen::Vector3f c_moved = b_moved * local[c].translation();
  const Eigen::Matrix3f turn_b =
      Eigen::Quaternionf::FromTwoVectors(c_moved - b_moved.translation(), new_c - new_b)
          .normalized()
          .toRotationMatrix();
  frames[b] = b_moved;
  frames[b].linear() = turn_b * b_moved.linear();
  // Everything below b (and a's other children) follows its parent; joints are parents first.
  std::vector<bool> moved(n, false);
  moved[a] = moved[b] = true;
  for (int j = a + 1; j < n; ++j) {
    const int parent = skeleton.joints[j].parent;
    if (j != b && parent >= 0 && moved[parent]) {
      frames[j] = frames[parent] * local[j];
      moved[j] = true;
    }
  }
  return (frames[c].translation() - target).norm();
}

} // namespace ibs
} // namespace pcl
