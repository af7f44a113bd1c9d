// Writing BVH: the CMU files written and read back are the motion read (hierarchy, offsets,
// channel orders, End Sites, every value to the bit, the frame time), and a motion the reader
// would refuse or misread is refused, writing nothing.
#include "test_paths.h"

#include <pcl/ibs/motion/bvh_reader.h>
#include <pcl/ibs/motion/bvh_writer.h>

#include <gtest/gtest.h>

#include <sstream>

namespace {

using namespace pcl::ibs;

void expectSameMotion(const Motion& a, const Motion& b) {
  ASSERT_EQ(a.skeleton.joints.size(), b.skeleton.joints.size());
  EXPECT_EQ(a.skeleton.channel_count, b.skeleton.channel_count);
  for (std::size_t j = 0; j < a.skeleton.joints.size(); ++j) {
    const Joint &x = a.skeleton.joints[j], &y = b.skeleton.joints[j];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.parent, y.parent) << x.name;
    EXPECT_EQ(x.children, y.children) << x.name;
    EXPECT_TRUE(x.offset == y.offset) << x.name;
    EXPECT_EQ(x.channels, y.channels) << x.name;
    EXPECT_EQ(x.first_channel, y.first_channel) << x.name;
    EXPECT_EQ(x.has_end_site, y.has_end_site) << x.name;
    EXPECT_TRUE(x.end_site == y.end_site) << x.name;
  }
  EXPECT_EQ(a.frame_time, b.frame_time);
  EXPECT_TRUE(a.values == b.values); // bit for bit
}

TEST(BVHWriter, CMUFilesReadBackTheSame) {
  for (const char* name : {"01_01.bvh", "01_03.bvh", "Boxing_Toes.bvh"}) {
    SCOPED_TRACE(name);
    const Motion m = readBVH(pcl_ibs_test::dataDir() + "/motion/" + name);
    std::stringstream text;
    writeBVH(m, text);
    const Motion back = parseBVH(text, "written");
    expectSameMotion(m, back);
    EXPECT_EQ(back.surplus_lines, 0u); // Boxing_Toes's extra line is not written
  }
}

TEST(BVHWriter, RefusesWhatTheReaderWouldNot) {
  const Motion m = readBVH(pcl_ibs_test::dataDir() + "/motion/01_01.bvh");
  const auto refused = [](const Motion& bad, const std::string& part) {
    std::stringstream text;
    try {
      writeBVH(bad, text);
      ADD_FAILURE() << "not refused: " << part;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
    EXPECT_TRUE(text.str().empty()) << part;
  };
  Motion bad = m;
  bad.values.pop_back();
  refused(bad, "are not whole frames");
  bad = m;
  bad.values[5] = NAN;
  refused(bad, "not finite");
  bad = m;
  const int leaf = bad.skeleton.find("RFingers");
  ASSERT_GE(leaf, 0);
  ASSERT_TRUE(bad.skeleton.joints[leaf].children.empty());
  bad.skeleton.joints[leaf].has_end_site = false;
  refused(bad, "leaf joint 'RFingers' has no End Site");
  bad = m;
  bad.skeleton.joints[3].first_channel += 1;
  refused(bad, "where the file order puts them");
  bad = m;
  bad.skeleton.channel_count += 3;
  bad.values.resize(bad.values.size() / m.skeleton.channel_count * bad.skeleton.channel_count);
  refused(bad, "channel_count");
  bad = m;
  bad.skeleton.joints[1].offset.x() = INFINITY;
  refused(bad, "offset that is not finite");
  EXPECT_THROW(writeBVH(m, std::string("/nonexistent-dir/x.bvh")), std::runtime_error);
}

} // namespace
