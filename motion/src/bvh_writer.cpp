#include <pcl/ibs/motion/bvh_writer.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace pcl {
namespace ibs {

namespace {

std::invalid_argument refused(const std::string& what) {
  return std::invalid_argument("writeBVH: " + what);
}

void writeVector(std::ostream& out, const Eigen::Vector3f& v, const Joint& joint) {
  if (!v.allFinite())
    throw refused("joint '" + joint.name + "' has an offset that is not finite");
  out << v.x() << ' ' << v.y() << ' ' << v.z();
}

/** Writes joint j and its subtree; \a channel is the frame index its first channel must have. */
void writeJoint(const Skeleton& s, int j, int depth, std::size_t& channel, std::ostream& out) {
  const Joint& joint = s.joints[j];
  const std::string indent(depth, '\t');
  out << indent << (j == 0 ? "ROOT " : "JOINT ") << joint.name << "\n" << indent << "{\n";
  out << indent << "\tOFFSET ";
  writeVector(out, joint.offset, joint);
  out << "\n";
  // The reader wants CHANNELS on every joint, "CHANNELS 0" for none.
  if (!joint.channels.empty() && joint.first_channel != channel)
    throw refused("joint '" + joint.name + "' has its channels at " +
                  std::to_string(joint.first_channel) + ", not at " + std::to_string(channel) +
                  " where the file order puts them");
  out << indent << "\tCHANNELS " << joint.channels.size();
  for (Channel c : joint.channels)
    out << ' ' << channelName(c);
  out << "\n";
  channel += joint.channels.size();
  for (int child : joint.children) {
    if (child <= j || child >= static_cast<int>(s.joints.size()) || s.joints[child].parent != j)
      throw refused("joint '" + joint.name + "' names a child that is not its own");
    writeJoint(s, child, depth + 1, channel, out);
  }
  if (joint.has_end_site) {
    out << indent << "\tEnd Site\n" << indent << "\t{\n" << indent << "\t\tOFFSET ";
    writeVector(out, joint.end_site, joint);
    out << "\n" << indent << "\t}\n";
  } else if (joint.children.empty()) {
    throw refused("leaf joint '" + joint.name + "' has no End Site");
  }
  out << indent << "}\n";
}

} // namespace

void writeBVH(const Motion& motion, std::ostream& out) {
  const Skeleton& s = motion.skeleton;
  if (s.joints.empty() || s.joints[0].parent != -1)
    throw refused("the skeleton has no root joint first");
  for (std::size_t j = 1; j < s.joints.size(); ++j)
    if (s.joints[j].parent < 0)
      throw refused("joint '" + s.joints[j].name + "' is a second root");
  if (s.channel_count == 0 || motion.values.size() % s.channel_count != 0)
    throw refused(std::to_string(motion.values.size()) + " values are not whole frames of " +
                  std::to_string(s.channel_count) + " channels");
  for (float v : motion.values)
    if (!std::isfinite(v))
      throw refused("a frame value is not finite");
  // Text first, so a refused skeleton writes nothing to the stream.
  std::ostringstream text;
  text.precision(std::numeric_limits<float>::max_digits10);
  text << "HIERARCHY\n";
  std::size_t channels = 0;
  writeJoint(s, 0, 0, channels, text);
  if (channels != s.channel_count)
    throw refused("the joints have " + std::to_string(channels) + " channels, channel_count " +
                  std::to_string(s.channel_count));
  text << "MOTION\nFrames: " << motion.frameCount() << "\n";
  text.precision(std::numeric_limits<double>::max_digits10);
  text << "Frame Time: " << motion.frame_time << "\n";
  text.precision(std::numeric_limits<float>::max_digits10);
  for (std::size_t f = 0; f < motion.frameCount(); ++f) {
    const float* v = motion.frame(f);
    for (std::size_t c = 0; c < s.channel_count; ++c)
      text << (c ? " " : "") << v[c];
    text << "\n";
  }
  out << text.str();
}

void writeBVH(const Motion& motion, const std::string& path) {
  std::ostringstream text;
  writeBVH(motion, text);
  std::ofstream out(path);
  out << text.str();
  out.close();
  if (!out)
    throw std::runtime_error("writeBVH: cannot write '" + path + "'");
}

} // namespace ibs
} // namespace pcl
