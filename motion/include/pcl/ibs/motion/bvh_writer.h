#pragma once
/**
 * \file bvh_writer.h
 * Writing a Motion as a BVH file, so that generated clips (issue 19, item 5) are ordinary clip
 * files: every number is written with the digits that read back to the same float (offsets,
 * values) or double (frame time), so readBVH(writeBVH(m)) gives m again.
 */
#include <pcl/ibs/motion/skeleton.h>

#include <ostream>
#include <string>

namespace pcl {
namespace ibs {

/** Write \a motion as BVH text. Joints go out depth-first from the root, children in order.
 * \throws std::invalid_argument (one line) for a motion the reader would refuse or misread: no
 * joint, a root that is not joints[0], a parent/children mismatch, a leaf without an End Site,
 * channels whose first_channel is not where the depth-first order puts them, a channel_count
 * other than their number, values that are not whole frames, or a value or offset that is not
 * finite. */
void writeBVH(const Motion& motion, std::ostream& out);

/** The same to a file. \throws std::runtime_error if it cannot be written. */
void writeBVH(const Motion& motion, const std::string& path);

} // namespace ibs
} // namespace pcl
