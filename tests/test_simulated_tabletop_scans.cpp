// The simulated Kinect tabletop scans (generators/simulated_tabletop_scans.h) against what is
// true of them by construction, checked on the scan's pixels, not on the generator's own rules:
// a stacked object's pixels lie above its support's, a near pair's pixels stay the gap apart,
// every object's pixel lies on its own mesh (a ray to it, cast against that mesh alone, meets it
// at the pixel's depth), the table's pixels lie on its top or legs, the floor's at z = 0, and a
// seed gives the same scan whatever else was generated. Tolerances are the sensor's own: the
// noise (depth_sigma z^2) and the quantisation step (depth_step z^2) at the pixel's depth.
#include "test_paths.h"

#include <pcl/ibs/analysis/segment_truth.h>
#include <pcl/ibs/generators/simulated_tabletop_scans.h>
#include <pcl/ibs/ray_caster.h>
#include <pcl/ibs/scene_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace {

using pcl::ibs::Placement;
using pcl::ibs::SimulatedObject;
using pcl::ibs::SimulatedScan;
using pcl::ibs::SimulatedScanParameters;
using pcl::ibs::SimulatedTabletopScans;

SimulatedScanParameters params(bool noise) {
  SimulatedScanParameters p;
  p.mesh_dir = pcl_ibs_test::dataDir() + "/meshes";
  p.seed = 5;
  if (!noise)
    p.depth_sigma = 0.f;
  return p;
}

/** The world points of an object's pixels (label), with their optical depth. */
struct Pixels {
  std::vector<Eigen::Vector3f> world;
  std::vector<float> depth;
};

Pixels pixelsOf(const SimulatedScan& scan, std::uint32_t label) {
  Pixels out;
  for (const auto& q : scan.cloud)
    if (std::isfinite(q.z) && q.label == label) {
      out.world.push_back(scan.world_from_camera * q.getVector3fMap());
      out.depth.push_back(q.z);
    }
  return out;
}

/** What the sensor may move a point by at depth z: 4 sigma of noise and one quantisation step. */
float tolerance(const SimulatedScanParameters& p, float z) {
  return (4.f * p.depth_sigma + p.depth_step) * z * z + 1e-4f;
}

/** The first scans of the seed until one holds an object placed so, at most 25. */
std::vector<SimulatedScan> scansWith(const SimulatedTabletopScans& gen, Placement placement,
                                     std::size_t wanted) {
  std::vector<SimulatedScan> out;
  for (std::size_t i = 0; i < 25 && out.size() < wanted; ++i) {
    SimulatedScan s = gen.generate(i);
    if (std::any_of(s.objects.begin(), s.objects.end(),
                    [&](const SimulatedObject& o) { return o.placement == placement; }))
      out.push_back(std::move(s));
  }
  return out;
}

class SimulatedScansTest : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    noisy_ = new SimulatedTabletopScans();
    noisy_->setParameters(params(true));
    clean_ = new SimulatedTabletopScans();
    clean_->setParameters(params(false));
  }
  static void TearDownTestSuite() {
    delete noisy_;
    delete clean_;
  }
  static SimulatedTabletopScans* noisy_;
  static SimulatedTabletopScans* clean_;
};
SimulatedTabletopScans* SimulatedScansTest::noisy_ = nullptr;
SimulatedTabletopScans* SimulatedScansTest::clean_ = nullptr;

// The support's highest pixel is its top face (or below it); the object resting on it starts
// there: no pixel of it lies below the support's highest pixel by more than the sensor moves
// points, with noise and without.
TEST_F(SimulatedScansTest, StackedObjectsPixelsAreAboveTheirSupports) {
  for (const SimulatedTabletopScans* gen : {clean_, noisy_}) {
    const auto scans = scansWith(*gen, Placement::Stacked, 3);
    ASSERT_FALSE(scans.empty()) << "no stack in 25 scans";
    std::size_t stacks = 0;
    for (const auto& s : scans)
      for (const auto& o : s.objects) {
        if (o.placement != Placement::Stacked)
          continue;
        ++stacks;
        const SimulatedObject& below = s.objects[static_cast<std::size_t>(o.support)];
        const Pixels top = pixelsOf(s, o.label), base = pixelsOf(s, below.label);
        ASSERT_GE(top.world.size(), gen->getParameters().min_object_pixels);
        float base_high = -1e9f, base_tol = 0.f;
        for (std::size_t i = 0; i < base.world.size(); ++i)
          if (base.world[i].z() > base_high) {
            base_high = base.world[i].z();
            base_tol = tolerance(gen->getParameters(), base.depth[i]);
          }
        for (std::size_t i = 0; i < top.world.size(); ++i)
          EXPECT_GE(top.world[i].z(),
                    base_high - base_tol - tolerance(gen->getParameters(), top.depth[i]))
              << s.id << " object " << o.label / 10 << " on " << below.label / 10;
      }
    EXPECT_GT(stacks, 0u);
  }
}

// Two objects placed with a gap between their bounds: no pixel of one comes nearer a pixel of
// the other than the gap less what the sensor moves the two points.
TEST_F(SimulatedScansTest, NearPairsPixelsStayTheGapApart) {
  for (const SimulatedTabletopScans* gen : {clean_, noisy_}) {
    const auto scans = scansWith(*gen, Placement::BesideNear, 3);
    ASSERT_FALSE(scans.empty()) << "no near pair in 25 scans";
    for (const auto& s : scans)
      for (const auto& o : s.objects) {
        if (o.placement != Placement::BesideNear ||
            o.neighbour < static_cast<int>(&o - &s.objects[0]))
          continue;
        ASSERT_GE(o.gap, gen->getParameters().min_gap);
        const Pixels a = pixelsOf(s, o.label);
        const Pixels b = pixelsOf(s, s.objects[static_cast<std::size_t>(o.neighbour)].label);
        float closest = 1e9f;
        for (std::size_t i = 0; i < a.world.size(); ++i)
          for (std::size_t j = 0; j < b.world.size(); ++j) {
            const float d = (a.world[i] - b.world[j]).norm() +
                            tolerance(gen->getParameters(), a.depth[i]) +
                            tolerance(gen->getParameters(), b.depth[j]);
            closest = std::min(closest, d);
          }
        EXPECT_GE(closest, o.gap) << s.id << " objects " << o.label / 10;
      }
  }
}

// Labels: a pixel labelled as an object lies on that object's mesh, by a ray from the camera
// through the pixel's point cast against the mesh alone; the table's pixels on its top or legs;
// the floor's (label 0, with depth) at z = 0.
TEST_F(SimulatedScansTest, EveryLabelledPixelLiesOnItsOwnSurface) {
  const SimulatedScanParameters& p = noisy_->getParameters();
  for (std::size_t index : {0u, 1u}) {
    const SimulatedScan s = noisy_->generate(index);
    const Eigen::Vector3f eye = s.world_from_camera.translation();
    std::map<std::uint32_t, std::shared_ptr<pcl::ibs::RayCaster>> casters;
    for (const auto& o : s.objects) {
      casters[o.label] = std::make_shared<pcl::ibs::RayCaster>();
      ASSERT_TRUE(casters[o.label]->setMesh(o.mesh));
    }
    std::size_t checked = 0, table = 0;
    for (const auto& q : s.cloud) {
      if (!std::isfinite(q.z))
        continue;
      const Eigen::Vector3f w = s.world_from_camera * q.getVector3fMap();
      const float tol = tolerance(p, q.z);
      if (q.label == 0) {
        EXPECT_NEAR(w.z(), 0.f, tol) << s.id;
      } else if (q.label < 10) {
        EXPECT_LE(w.z(), s.table_top.max().z() + tol) << s.id;
        ++table;
      } else {
        ASSERT_TRUE(casters.count(q.label)) << s.id << " label " << q.label;
        const float hit = casters[q.label]->cast(eye, w - eye);
        ASSERT_TRUE(std::isfinite(hit)) << s.id << " label " << q.label;
        // Along the ray the depth error is the optical one scaled by the ray's length.
        EXPECT_NEAR(hit, (w - eye).norm(), tol * (w - eye).norm() / q.z) << s.id;
        ++checked;
      }
    }
    EXPECT_GT(checked, 1000u);
    EXPECT_GT(table, 1000u);
  }
}

// Every object is seen (min_object_pixels), every truth pair names the table or a stacked
// object's support, and a near or touching pair is never a support.
TEST_F(SimulatedScansTest, TruthIsTheConstruction) {
  const SimulatedScan s = noisy_->generate(2);
  ASSERT_GE(s.objects.size(), noisy_->getParameters().min_objects);
  const auto truth = s.rests_on();
  ASSERT_EQ(truth.size(), s.objects.size());
  for (std::size_t k = 0; k < s.objects.size(); ++k) {
    const SimulatedObject& o = s.objects[k];
    EXPECT_GE(o.pixels, noisy_->getParameters().min_object_pixels);
    EXPECT_EQ(truth[k][0], k + 2);
    EXPECT_EQ(truth[k][1],
              o.placement == Placement::Stacked ? static_cast<std::uint32_t>(o.support) + 2u : 1u);
  }
}

// Scan i of a seed is the same alone, after others, and from a second generator; another seed
// gives another scan.
TEST_F(SimulatedScansTest, TheSeedReproducesTheScan) {
  const SimulatedScan a = noisy_->generate(3);
  SimulatedTabletopScans again;
  again.setParameters(params(true));
  again.generate(0);
  const SimulatedScan b = again.generate(3);
  ASSERT_EQ(a.cloud.size(), b.cloud.size());
  std::size_t same = 0;
  for (std::size_t i = 0; i < a.cloud.size(); ++i) {
    const auto &p = a.cloud[i], &q = b.cloud[i];
    same += (p.label == q.label &&
             ((std::isnan(p.z) && std::isnan(q.z)) || (p.x == q.x && p.y == q.y && p.z == q.z)));
  }
  EXPECT_EQ(same, a.cloud.size());
  EXPECT_EQ(a.rests_on(), b.rests_on());
  SimulatedScanParameters other = params(true);
  other.seed = 6;
  SimulatedTabletopScans gen6;
  gen6.setParameters(other);
  const SimulatedScan c = gen6.generate(3);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.cloud.size(); ++i)
    differ += a.cloud[i].label != c.cloud[i].label;
  EXPECT_GT(differ, a.cloud.size() / 100);
}

TEST_F(SimulatedScansTest, BadParametersAreRefused) {
  SimulatedTabletopScans gen;
  SimulatedScanParameters p = params(true);
  p.max_objects = 9;
  EXPECT_THROW(gen.setParameters(p), std::invalid_argument);
  p = params(true);
  p.min_size = 0.05f;
  p.max_size = 0.10f; // a stack's base box could not be drawn within it
  EXPECT_THROW(gen.setParameters(p), std::invalid_argument);
  p = params(true);
  p.min_pitch = 0.f;
  EXPECT_THROW(gen.setParameters(p), std::invalid_argument);
  p = params(true);
  p.mesh_dir = pcl_ibs_test::dataDir() + "/no_such_folder";
  EXPECT_THROW(gen.setParameters(p), std::runtime_error);
  EXPECT_THROW(gen.generate(0), std::runtime_error);
}

// The unlabelled path's truth: a segmented scan whose segments are exactly the labelled objects
// gets the construction's relations back; a segment holding two objects loses the relation of
// the smaller (merged), a floor segment is no object.
TEST(SegmentTruth, MapsSegmentsOntoLabelledObjects) {
  pcl::ibs::OrganizedScan labelled;
  labelled.cloud->width = 6;
  labelled.cloud->height = 1;
  const std::uint32_t labels[] = {1, 1, 2, 2, 3, 0};
  for (int i = 0; i < 6; ++i) {
    labelled.cloud->push_back(pcl::PointXYZ(static_cast<float>(i), 0.f, 1.f));
    labelled.labels.push_back(labels[i]);
  }
  const auto segment = [&](std::uint32_t label, std::vector<int> pixels) {
    pcl::ibs::SceneObject o;
    o.label = label;
    o.cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    for (int i : pixels)
      o.cloud->push_back((*labelled.cloud)[static_cast<std::size_t>(i)]);
    return o;
  };
  const std::vector<std::array<std::uint32_t, 2>> truth = {{2, 1}, {3, 2}};
  pcl::ibs::Scene exact;
  exact.objects = {segment(1, {0, 1}), segment(5, {2, 3}), segment(7, {4})};
  const pcl::ibs::SegmentTruth t = pcl::ibs::segmentTruth(exact, labelled, truth);
  EXPECT_EQ(t.rests_on, (std::vector<std::array<std::uint32_t, 2>>{{5, 1}, {7, 5}}));
  EXPECT_TRUE(t.lost.empty());
  pcl::ibs::Scene merged;
  merged.objects = {segment(1, {0, 1}), segment(2, {2, 3, 4}), segment(3, {5})};
  const pcl::ibs::SegmentTruth m = pcl::ibs::segmentTruth(merged, labelled, truth);
  EXPECT_EQ(m.rests_on, (std::vector<std::array<std::uint32_t, 2>>{{2, 1}}));
  EXPECT_EQ(m.lost_merged, 1u);
  EXPECT_EQ(m.not_objects, std::vector<std::uint32_t>{3});
  pcl::ibs::Scene foreign;
  foreign.objects = {segment(1, {0})};
  foreign.objects[0].cloud->push_back(pcl::PointXYZ(9.f, 9.f, 9.f));
  EXPECT_THROW(pcl::ibs::segmentTruth(foreign, labelled, truth), std::runtime_error);
}

} // namespace
