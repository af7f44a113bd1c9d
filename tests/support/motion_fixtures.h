#pragma once
// Interaction clips the motion tests share, on the CMU files of ../shared/data/motion.
#include <pcl/ibs/motion/clip.h>

#include <memory>

namespace pcl_ibs_test {

/** CMU's cgspeed unit: 1/0.45 inch. */
constexpr float kCmuUnit = 0.056444f;

/** CMU 01_01 with a cube of \a side metres attached to the right hand, 16 cm out along the
 * hand's bone (the joint's -x for CMU's right hand): a 12 cm cube's near face is then 4 cm
 * beyond the fingertips. \a left: the same at the left hand (its bone along the joint's +x). */
std::shared_ptr<pcl::ibs::Clip> cmuClipWithCubeInRightHand(float side = 0.12f, bool left = false);

} // namespace pcl_ibs_test
