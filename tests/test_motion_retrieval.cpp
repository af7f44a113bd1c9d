// Clip retrieval (thesis 5.5.3): average precision and mAP on distance matrices whose ranking is
// known by hand; descriptions cached and read back only under the parameters they were made
// with; a clip copied under another name is its own nearest clip at distance 0 (every measure),
// through the library and through `pcl_ibs motion retrieve`; bad options are one line, exit 2.
#include "cli_run.h"
#include "scratch_dir.h"
#include "test_paths.h"

#include <pcl/ibs/motion/body_model.h>
#include <pcl/ibs/motion/body_regions.h>
#include <pcl/ibs/motion/bvh_reader.h>
#include <pcl/ibs/motion/bvh_writer.h>
#include <pcl/ibs/motion/interaction_clip_generator.h>
#include <pcl/ibs/motion/motion_retrieval.h>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <fstream>

namespace {

using namespace pcl::ibs;
namespace fs = std::filesystem;

TEST(MotionRetrievalScores, AveragePrecisionByHand) {
  // A0 A1 B0 B1. A0's ranking: B0 (1), A1 (2), B1 (3): AP = 1/2. Every other query finds its
  // class first: AP = 1.
  Eigen::MatrixXd d(4, 4);
  d << 0, 2, 1, 3,  //
      2, 0, 5, 6,   //
      1, 5, 0, 0.5, //
      3, 6, 0.5, 0;
  const RetrievalScores s = scoreClipRetrieval(d, {"A", "A", "B", "B"});
  ASSERT_EQ(s.average_precision.size(), 4u);
  EXPECT_DOUBLE_EQ(s.average_precision[0], 0.5);
  EXPECT_DOUBLE_EQ(s.average_precision[1], 1.0);
  EXPECT_DOUBLE_EQ(s.average_precision[2], 1.0);
  EXPECT_DOUBLE_EQ(s.average_precision[3], 1.0);
  EXPECT_DOUBLE_EQ(s.mean_ap, 3.5 / 4.0);
  EXPECT_LE(s.interval.first, s.mean_ap);
  EXPECT_GE(s.interval.second, s.mean_ap);
  EXPECT_GE(s.interval.first, 0.5);
  EXPECT_LE(s.interval.second, 1.0);
  ASSERT_EQ(s.classes.size(), 2u);
  EXPECT_EQ(s.classes[0].label, "A");
  EXPECT_DOUBLE_EQ(s.classes[0].mean_ap, 0.75);
  // The interpolated curve of A: A0's precision is 1/2 at every recall, A1's 1.
  EXPECT_DOUBLE_EQ(s.classes[0].curve.front(), 0.75);
  EXPECT_DOUBLE_EQ(s.classes[0].curve.back(), 0.75);
  // A clip without a class competes but is not a query; a class of one clip is not scored.
  Eigen::MatrixXd e = Eigen::MatrixXd::Ones(5, 5);
  const RetrievalScores t = scoreClipRetrieval(e, {"A", "A", "", "C", "A"});
  EXPECT_TRUE(std::isnan(t.average_precision[2]));
  EXPECT_TRUE(std::isnan(t.average_precision[3]));
  EXPECT_EQ(t.classes.size(), 1u);
  EXPECT_THROW(scoreClipRetrieval(e, {"A", "B", "C", "D", "E"}), std::invalid_argument);
}

class ClipDatabase : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    dir_ = new pcl_ibs_test::ScratchDir("motion_db");
    const Motion cmu = readBVH(pcl_ibs_test::dataDir() + "/motion/01_01.bvh");
    InteractionClipParameters p;
    p.seed = 9;
    p.classes = {InteractionClass::Kick, InteractionClass::SitDown};
    const InteractionClipGenerator gen(cmu.skeleton, 0.056444f, p);
    const fs::path db = dir_->path() / "db";
    writeGeneratedClipSet(gen, 3, db.string());
    // clip_0000 again under another name, outside the database: the query.
    writeGeneratedClip(gen.generate(0), (dir_->path() / "query").string(), "copy");
    params_.body.samples = 300;
    params_.ibs.object_samples = 100;
    params_.ibs.shape_samples = 30;
    params_.frames_per_clip = 3;
  }
  static void TearDownTestSuite() { delete dir_; }

  static pcl_ibs_test::ScratchDir* dir_;
  static ClipRetrievalDescription params_;
};
pcl_ibs_test::ScratchDir* ClipDatabase::dir_ = nullptr;
ClipRetrievalDescription ClipDatabase::params_;

TEST_F(ClipDatabase, CachedDescriptionsAndSelfRetrieval) {
  const std::string db = (dir_->path() / "db").string();
  const auto first = loadClipDatabase(db, params_);
  ASSERT_EQ(first.size(), 3u);
  EXPECT_EQ(first[0].clip, "clip_0000.json");
  EXPECT_EQ(first[0].label, "kick");
  EXPECT_EQ(first[1].label, "sit_down");
  for (const auto& c : first) {
    EXPECT_EQ(c.frames.size(), 3u);
    EXPECT_FALSE(c.keyframes.empty());
    EXPECT_TRUE(fs::exists(descriptionCachePath(db, c.clip)));
  }
  // Read back from the cache: the same numbers; another key is not read.
  DescribedClip again;
  ASSERT_TRUE(readClipDescription(descriptionCachePath(db, "clip_0001.json"),
                                  descriptionKey(params_), again));
  EXPECT_EQ(again.keyframes, first[1].keyframes);
  ASSERT_EQ(again.frames.size(), first[1].frames.size());
  for (std::size_t f = 0; f < again.frames.size(); ++f) {
    EXPECT_EQ(again.frames[f].frame, first[1].frames[f].frame);
    EXPECT_TRUE(again.frames[f].V.level[4].isApprox(first[1].frames[f].V.level[4], 1e-6));
    EXPECT_TRUE(again.frames[f].pos_obj.isApprox(first[1].frames[f].pos_obj, 1e-5f));
  }
  ClipRetrievalDescription other = params_;
  other.frames_per_clip = 4;
  EXPECT_FALSE(readClipDescription(descriptionCachePath(db, "clip_0001.json"),
                                   descriptionKey(other), again));

  // The copy of clip_0000 finds it first, at distance 0, under every measure.
  const DescribedClip query =
      describeClipForRetrieval((dir_->path() / "query" / "copy.json").string(), params_);
  for (FrameMeasure m :
       {FrameMeasure::Relation, FrameMeasure::Multi, FrameMeasure::Shape, FrameMeasure::PosObj}) {
    MotionDistanceParameters p;
    p.measure = m;
    const auto ranked = retrieveClips(query, first, p);
    ASSERT_EQ(ranked.size(), 3u) << frameMeasureName(m);
    EXPECT_EQ(ranked[0].index, 0u) << frameMeasureName(m);
    EXPECT_NEAR(ranked[0].distance, 0.0, 1e-9) << frameMeasureName(m);
    EXPECT_LE(ranked[1].distance, ranked[2].distance);
    const Eigen::MatrixXd d = clipDistanceMatrix(first, p, 1);
    EXPECT_TRUE(d.isApprox(d.transpose()));
    EXPECT_EQ(d.diagonal().norm(), 0.0);
  }
  // A query that is in the database is left out of its own results.
  EXPECT_EQ(retrieveClips(first[1], first).size(), 2u);
}

int run(const std::string& args, const std::string& err_file, std::string& err) {
  return pcl_ibs_test::runCli(pcl_ibs_test::cliPath(), args, err_file, err);
}

TEST_F(ClipDatabase, RetrieveCommand) {
  const std::string db = (dir_->path() / "db").string();
  const std::string out = (dir_->path() / "r.json").string();
  const std::string err_file = (dir_->path() / "err.txt").string();
  const std::string light =
      " --body-samples 300 --object-samples 100 --frames-per-clip 3 --quiet --threads 2";
  std::string err;
  ASSERT_EQ(run("motion retrieve " + db + " --query " +
                    (dir_->path() / "query/copy.json").string() + " --measure pos+obj --output " +
                    out + light,
                err_file, err),
            0)
      << err;
  std::ifstream in(out);
  const nlohmann::json r = nlohmann::json::parse(in);
  ASSERT_EQ(r["results"].size(), 3u);
  EXPECT_EQ(r["results"][0]["clip"], "clip_0000.json");
  EXPECT_NEAR(r["results"][0]["distance"].get<double>(), 0.0, 1e-9);
  EXPECT_LE(r["results"][1]["distance"].get<double>(), r["results"][2]["distance"].get<double>());
  // Bad input: one line, exit 2.
  EXPECT_EQ(run("motion retrieve " + db + " --query x.json --measure nope" + light, err_file, err),
            2);
  EXPECT_NE(err.find("--measure"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_EQ(run("motion retrieve " + (dir_->path() / "nowhere").string() + " --query x.json",
                err_file, err),
            2);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

TEST_F(ClipDatabase, ReportAndRenderCommands) {
  const std::string db = (dir_->path() / "db").string();
  const std::string out = (dir_->path() / "report").string();
  const std::string err_file = (dir_->path() / "err.txt").string();
  std::string err;
  ASSERT_EQ(run("motion report " + db + " --output " + out +
                    " --body-samples 300 --object-samples 100 --frames-per-clip 3 --quiet",
                err_file, err),
            0)
      << err;
  std::ifstream in(out + "/report.json");
  const nlohmann::json r = nlohmann::json::parse(in);
  for (const char* m : {"multi+pfh", "pfh", "pos+obj", "multi"}) {
    const double map = r["measures"][m]["mean_ap"].get<double>();
    EXPECT_GT(map, 0.0) << m;
    EXPECT_LE(map, 1.0) << m;
    EXPECT_LE(r["measures"][m]["interval_95"][0].get<double>(), map);
  }
  EXPECT_TRUE(fs::exists(out + "/similarity_multi_pfh.png"));
  EXPECT_TRUE(fs::exists(out + "/pr_kick.png"));
  // Render: a frame the clip lacks is one line, exit 2 (before any display is needed).
  EXPECT_EQ(run("motion render " + db + "/clip_0000.json --frame 100000 --output " + out + "/f.png",
                err_file, err),
            2);
  EXPECT_NE(err.find("frames"), std::string::npos) << err;
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
}

// A clip on a skeleton other than CMU's (Boxing_Toes's joints: Ab, Chest, LeftWrist...; its first
// three frames in the rest pose, written as a small BVH) is described with that skeleton's own
// region table, as `motion describe` describes it: a 10 cm cube held 3 cm beyond the right fist
// puts most of level 2's V on the right arm and none on the legs at every frame. With CMU's table
// (the default of BodyModelParameters::regions) the body could not be built at all: the rows name
// CMU's joints.
TEST(ClipRetrievalSkeletons, ABoxingClipIsDescribedWithItsOwnRegions) {
  const pcl_ibs_test::ScratchDir dir("motion_boxing");
  Motion boxing = readBVH(pcl_ibs_test::dataDir() + "/motion/Boxing_Toes.bvh");
  boxing.values.resize(3 * boxing.skeleton.channel_count);
  // The rest pose (every rotation 0: the arms straight out to the sides, as the file's offsets
  // lie), so nothing but the right hand is near the cube; the root's positions are kept.
  for (const Joint& j : boxing.skeleton.joints)
    for (std::size_t c = 0; c < j.channels.size(); ++c)
      if (j.channels[c] != Channel::Xposition && j.channels[c] != Channel::Yposition &&
          j.channels[c] != Channel::Zposition)
        for (std::size_t f = 0; f < 3; ++f)
          boxing.values[f * boxing.skeleton.channel_count + j.first_channel + c] = 0.f;
  writeBVH(boxing, (dir.path() / "boxing3.bvh").string());
  // The cube in file units (cm), centred on the fist's axis: the End Site is 15 cm along -x of
  // RightWrist, the hand's capsule ends 4 cm beyond it, then 3 cm of air and the 5 cm half side.
  {
    std::ofstream obj(dir.path() / "cube.obj");
    for (int i = 0; i < 8; ++i)
      obj << "v " << ((i & 1) ? 5 : -5) << " " << ((i & 2) ? 5 : -5) << " " << ((i & 4) ? 5 : -5)
          << "\n";
    obj << "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";
  }
  {
    std::ofstream clip(dir.path() / "boxing.json");
    clip << R"({"skeleton": "boxing3.bvh", "unit": 0.01, "up": [0, 1, 0], "class": "hold",
      "objects": [{"name": "cube", "mesh": "cube.obj", "attach": {"joint": "RightWrist",
      "transform": [1, 0, 0, -27, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}}]})";
  }
  ClipRetrievalDescription params;
  params.body.samples = 600;
  params.ibs.object_samples = 200;
  params.ibs.shape_samples = 30;
  params.frames_per_clip = 3;
  const DescribedClip d = describeClipForRetrieval((dir.path() / "boxing.json").string(), params);
  ASSERT_EQ(d.frames.size(), 3u);
  BodyModelParameters names;
  names.samples = 10;
  names.regions = boxingBoneRegions();
  PoseParameters cm;
  cm.unit = 0.01f;
  const BodyModel body(boxing.skeleton, cm, names);
  for (const FrameDescription& f : d.frames) {
    ASSERT_EQ(f.V.level[1].size(), 6);
    double arm = 0.0, legs = 0.0;
    for (std::size_t r = 0; r < 6; ++r) {
      const std::string& name = body.regionName(1, r);
      if (name == "right arm")
        arm += f.V.level[1][static_cast<Eigen::Index>(r)];
      if (name == "left leg" || name == "right leg")
        legs += f.V.level[1][static_cast<Eigen::Index>(r)];
    }
    EXPECT_GT(arm, 0.8) << "frame " << f.frame;
    EXPECT_LT(legs, 0.01) << "frame " << f.frame;
  }
}

} // namespace
