// pcl::ibs::describeClipFile (motion/clip_file_description.h), what `pcl_ibs motion describe`
// computes, on a clip file of a skeleton that is not CMU's (Boxing_Toes, a Mixamo-style rig)
// with a box beside the boxer: the range's frames in frame order, every V^r a share of the
// interaction (sums to 1) over the skeleton's own regions, keyframes among the frames, and the
// frames' times summed.
#include "scratch_dir.h"
#include "test_paths.h"

#include <pcl/ibs/motion/clip_file_description.h>

#include <gtest/gtest.h>

#include <fstream>

namespace {

std::string boxingClipWithBox(const pcl_ibs_test::ScratchDir& dir) {
  std::ofstream((dir.path() / "cube.obj").string())
      << "v 0 0 0\nv 40 0 0\nv 40 40 0\nv 0 40 0\nv 0 0 40\nv 40 0 40\nv 40 40 40\nv 0 40 40\n"
         "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  // A 40 cm box a metre from the origin (the clip's units: BVH centimetres, y up).
  const std::string path = (dir.path() / "clip.json").string();
  std::ofstream(path) << "{\"skeleton\": \"" << pcl_ibs_test::dataDir()
                      << "/motion/Boxing_Toes.bvh\", \"unit\": 0.01, \"up\": [0, 1, 0], "
                         "\"objects\": [{\"name\": \"box\", \"mesh\": \"cube.obj\", "
                         "\"transform\": [1, 0, 0, -20,  0, 1, 0, 0,  0, 0, 1, 100,  "
                         "0, 0, 0, 1]}]}";
  return path;
}

TEST(ClipFileDescription, TheRangesFramesOverTheSkeletonsOwnRegions) {
  pcl_ibs_test::ScratchDir dir("clip_file_description");
  pcl::ibs::BodyModelParameters body;
  body.samples = 600;
  pcl::ibs::MotionIBSParameters ibs;
  ibs.object_samples = 300;
  pcl::ibs::ClipDescriptionParameters range;
  range.first = 2;
  range.last = 8;
  range.step = 2;
  std::size_t calls = 0;
  const pcl::ibs::ClipFileDescription d = pcl::ibs::describeClipFile(
      boxingClipWithBox(dir), body, ibs, range, {}, [&](std::size_t, std::size_t) { ++calls; });
  ASSERT_TRUE(d.clip && d.body && d.ibs);
  ASSERT_EQ(d.frames.size(), 3u);
  EXPECT_EQ(calls, 3u);
  double ms = 0.0;
  for (std::size_t i = 0; i < d.frames.size(); ++i) {
    EXPECT_EQ(d.frames[i].frame, 2 + 2 * i);
    EXPECT_GT(d.frames[i].polygons, 0u);
    for (int level = 0; level < pcl::ibs::kBodyLevels; ++level) {
      EXPECT_EQ(static_cast<std::size_t>(d.frames[i].V.level[level].size()),
                d.body->regionCount(level));
      EXPECT_NEAR(d.frames[i].V.level[level].sum(), 1.0, 1e-9) << "frame " << i;
    }
    ms += d.frames[i].milliseconds;
  }
  EXPECT_DOUBLE_EQ(d.frames_ms, ms);
  ASSERT_FALSE(d.keyframes.indices.empty());
  for (std::size_t k : d.keyframes.indices)
    EXPECT_LT(k, d.frames.size());
}

TEST(ClipFileDescription, AnEmptyRangeIsRefused) {
  pcl_ibs_test::ScratchDir dir("clip_file_description");
  pcl::ibs::ClipDescriptionParameters range;
  range.first = 5;
  range.last = 5;
  EXPECT_THROW(pcl::ibs::describeClipFile(boxingClipWithBox(dir), {}, {}, range, {}),
               std::invalid_argument);
}

} // namespace
