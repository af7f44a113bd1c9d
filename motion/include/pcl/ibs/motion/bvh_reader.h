#pragma once
/**
 * \file bvh_reader.h
 * Reading Biovision hierarchy (BVH) files. The reader is strict where a lenient reading would
 * silently give a wrong skeleton (a frame of the wrong length shifts every later joint; an
 * unknown channel would be skipped) and says so in one line naming the file and line; it never
 * trusts a declared size before the data is there (a file declaring 10^9 frames allocates only
 * what it holds).
 */
#include <pcl/ibs/motion/skeleton.h>

#include <istream>
#include <string>

namespace pcl {
namespace ibs {

struct BVHReadParameters {
  /** Largest magnitude accepted for any offset, position or angle (file units or degrees).
   * Beyond 10^6 a float keeps less than 0.1 of a unit (a millimetre in a millimetre file), and
   * no capture volume or joint angle needs more: such numbers are corrupt data. */
  double max_abs_value = 1e6;
  /** Deepest joint nesting accepted (a human skeleton is under 20 deep; the limit keeps a
   * malicious file from exhausting the stack of the recursive reading). */
  std::size_t max_depth = 256;
};

/** Read a BVH file.
 * \throws BVHError (one line: 'file':line: reason) for a missing file, a truncated hierarchy or
 * motion block, an unknown or repeated channel, a leaf JOINT without an End Site, a repeated
 * joint name, a frame with too few or too many numbers, a number that is not finite or not a
 * number, a value beyond max_abs_value, or fewer frames than declared. */
Motion readBVH(const std::string& path, const BVHReadParameters& params = {});

/** Read BVH text from a stream; \a name stands for the file in messages and Motion::source. */
Motion parseBVH(std::istream& in, const std::string& name, const BVHReadParameters& params = {});

} // namespace ibs
} // namespace pcl
