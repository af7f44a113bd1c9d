#pragma once
/**
 * \file skeleton.h
 * A motion-capture clip as a BVH file holds it: the joint hierarchy (names, offsets from the
 * parent, the order of each joint's channels, End Sites) and the frames (one number per channel,
 * in file order, degrees for rotations, file units for positions). Nothing here is posed or
 * scaled: forward_kinematics.h turns a frame into joint frames in metres.
 */
#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** A BVH file could not be read. what() is one line: 'file':line: what is wrong. */
class BVHError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

/** The six BVH channel kinds. */
enum class Channel : std::uint8_t {
  Xposition,
  Yposition,
  Zposition,
  Xrotation,
  Yrotation,
  Zrotation
};

/** The channel's name as BVH spells it ("Zrotation"). */
const char* channelName(Channel channel);

struct Joint {
  std::string name;
  /** Index of the parent in Skeleton::joints; -1 for the root. */
  int parent = -1;
  /** Child joints, in file order. */
  std::vector<int> children;
  /** Origin in the parent's frame (file units). */
  Eigen::Vector3f offset = Eigen::Vector3f::Zero();
  /** Channels in file order: rotations compose in this order (R = R_1 R_2 R_3). */
  std::vector<Channel> channels;
  /** Index of the joint's first channel in a frame's numbers. */
  std::size_t first_channel = 0;
  /** Set when the joint ends in an End Site; end_site is its offset (file units). */
  bool has_end_site = false;
  Eigen::Vector3f end_site = Eigen::Vector3f::Zero();
  /** Line of the file that declares the joint (for messages). */
  std::size_t line = 0;
};

struct Skeleton {
  /** Parents before children (file order); joints[0] is the root. */
  std::vector<Joint> joints;
  /** Numbers in one frame (the sum of every joint's channels; the reader requires > 0). */
  std::size_t channel_count = 0;

  /** Index of the joint with this name, or -1. */
  int find(const std::string& name) const;
};

/** A skeleton and its frames. */
struct Motion {
  Skeleton skeleton;
  /** Seconds between frames ("Frame Time:"). */
  double frame_time = 0.0;
  /** frameCount() x skeleton.channel_count numbers, frame after frame. */
  std::vector<float> values;
  /** Non-blank lines after the declared frames, ignored with a warning: some exporters write
   * one frame more than they declare (Boxing_Toes.bvh), and the declared count is what the file
   * states. */
  std::size_t surplus_lines = 0;
  /** The file read (or the name given to parseBVH). */
  std::string source;

  /** Frames held (what "Frames:" declares; the reader checks the file holds them). */
  std::size_t frameCount() const {
    return skeleton.channel_count == 0 ? 0 : values.size() / skeleton.channel_count;
  }
  /** The numbers of frame f (skeleton.channel_count of them). */
  const float* frame(std::size_t f) const { return values.data() + f * skeleton.channel_count; }
};

} // namespace ibs
} // namespace pcl
