// The labelled pair generator (thesis 4.1.1, table 4.1): reproducible from its seed, counts and
// class coverage as asked, mirrored classes really mirrored, and per class the geometric truth
// that the construction promises. No IBS is computed here.
#include <pcl/conversions.h>
#include <pcl/ibs/generators/pair_dataset.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <unistd.h>

namespace fs = std::filesystem;
using pcl::ibs::PairSample;

namespace {

std::vector<Eigen::Vector3f> vertices(const pcl::ibs::SceneObject& o) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(o.mesh->cloud, cloud);
  std::vector<Eigen::Vector3f> v;
  for (const auto& p : cloud)
    v.push_back(p.getVector3fMap());
  return v;
}

Eigen::AlignedBox3f box(const std::vector<Eigen::Vector3f>& v) {
  Eigen::AlignedBox3f b;
  for (const auto& p : v)
    b.extend(p);
  return b;
}

Eigen::Vector3f centroid(const std::vector<Eigen::Vector3f>& v) {
  Eigen::Vector3f c = Eigen::Vector3f::Zero();
  for (const auto& p : v)
    c += p;
  return c / static_cast<float>(v.size());
}

float horizontalRadius(const std::vector<Eigen::Vector3f>& v, const Eigen::Vector3f& c) {
  float r = 0;
  for (const auto& p : v)
    r = std::max(r, (p - c).head<2>().norm());
  return r;
}

/** Generalised winding number of the closed (possibly self-overlapping union of closed) mesh
 * around p: ~0 outside, >= ~1 inside any part; inward-wound cavities count -1. */
double windingNumber(const pcl::ibs::SceneObject& o, const std::vector<Eigen::Vector3f>& v,
                     const Eigen::Vector3f& p) {
  double total = 0;
  for (const auto& poly : o.mesh->polygons) {
    const Eigen::Vector3d a = (v[poly.vertices[0]] - p).cast<double>();
    const Eigen::Vector3d b = (v[poly.vertices[1]] - p).cast<double>();
    const Eigen::Vector3d c = (v[poly.vertices[2]] - p).cast<double>();
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double num = a.dot(b.cross(c));
    const double den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2 * std::atan2(num, den);
  }
  return total / (4 * 3.14159265358979323846);
}

struct Geo {
  std::vector<Eigen::Vector3f> va, vb;
  Eigen::AlignedBox3f a, b;
};

Geo geo(const PairSample& s) {
  Geo g;
  g.va = vertices(s.scene.objects.at(0));
  g.vb = vertices(s.scene.objects.at(1));
  g.a = box(g.va);
  g.b = box(g.vb);
  return g;
}

class PairDataset : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    samples_ = new std::vector<PairSample>(pcl::ibs::generatePairDataset(200, 7, 20));
  }
  static void TearDownTestSuite() {
    delete samples_;
    samples_ = nullptr;
  }
  static std::vector<const PairSample*> ofClass(int id) {
    std::vector<const PairSample*> out;
    for (const auto& s : *samples_)
      if (s.class_id == id)
        out.push_back(&s);
    return out;
  }
  static std::vector<PairSample>* samples_;
};
std::vector<PairSample>* PairDataset::samples_ = nullptr;

} // namespace

TEST(PairDatasetNames, ExactlyTheSixteenClasses) {
  const std::vector<std::string> expected = {
      "enclosed_by",        "encloses",         "encircled_by",
      "encircles",          "interlocked",      "side_by_side_similar",
      "tucked_under",       "has_tucked_under", "side_by_side_higher",
      "side_by_side_lower", "loosely_above",    "loosely_below",
      "on_top_of",          "supports",         "partially_inside",
      "partially_contains"};
  EXPECT_EQ(pcl::ibs::relationClassNames(), expected);
}

TEST(PairDatasetCounts, ThesisSizeHonoursCountAndComplexShare) {
  const auto all = pcl::ibs::generatePairDataset(1381, 1);
  EXPECT_GE(all.size(), 1381u);
  EXPECT_LE(all.size(), 1381u + 40u); // rounding up per class, not wildly more
  std::map<int, std::size_t> per_class;
  std::size_t complex = 0;
  std::set<std::string> ids;
  for (const auto& s : all) {
    ++per_class[s.class_id];
    complex += s.complex ? 1 : 0;
    EXPECT_EQ(s.complex, s.class_id <= 5);
    EXPECT_EQ(s.class_name, pcl::ibs::relationClassNames().at(s.class_id - 1));
    ids.insert(s.id);
  }
  EXPECT_EQ(ids.size(), all.size()) << "ids must be unique";
  EXPECT_GE(complex, 92u);
  ASSERT_EQ(per_class.size(), 16u);
  for (int c = 1; c <= 16; ++c) {
    EXPECT_GE(per_class[c], c <= 5 ? 18u : 100u) << "class " << c;
    EXPECT_LE(per_class[c], c <= 5 ? 30u : 130u) << "class " << c;
  }
  for (int c : {1, 3, 7, 9, 11, 13, 15})
    EXPECT_EQ(per_class[c], per_class[c + 1]) << "a class and its mirror";
}

TEST_F(PairDataset, SmallRequestStillCoversEveryClass) {
  const auto few = pcl::ibs::generatePairDataset(10, 3, 1);
  std::set<int> classes;
  for (const auto& s : few)
    classes.insert(s.class_id);
  EXPECT_EQ(classes.size(), 16u);
  EXPECT_GE(few.size(), 16u);
  std::size_t complex = 0;
  for (const auto& s : *samples_)
    complex += s.complex;
  EXPECT_GE(samples_->size(), 200u);
  EXPECT_GE(complex, 20u);
}

TEST_F(PairDataset, SameSeedSameVerticesOtherSeedDifferent) {
  const auto again = pcl::ibs::generatePairDataset(200, 7, 20);
  ASSERT_EQ(again.size(), samples_->size());
  for (std::size_t i = 0; i < again.size(); ++i) {
    ASSERT_EQ(again[i].class_id, (*samples_)[i].class_id);
    for (int k = 0; k < 2; ++k) {
      ASSERT_EQ(again[i].scene.objects[k].mesh->cloud.data,
                (*samples_)[i].scene.objects[k].mesh->cloud.data)
          << "pair " << i << " object " << k;
      ASSERT_EQ(again[i].scene.objects[k].mesh->polygons.size(),
                (*samples_)[i].scene.objects[k].mesh->polygons.size());
    }
  }
  const auto other = pcl::ibs::generatePairDataset(200, 8, 20);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < std::min(other.size(), samples_->size()); ++i)
    differ += other[i].scene.objects[0].mesh->cloud.data !=
              (*samples_)[i].scene.objects[0].mesh->cloud.data;
  EXPECT_GT(differ, samples_->size() * 9 / 10);
}

TEST_F(PairDataset, ObjectsAreNamedLabelledMeshes) {
  for (const auto& s : *samples_) {
    ASSERT_EQ(s.scene.objects.size(), 2u);
    EXPECT_EQ(s.scene.objects[0].name, "a");
    EXPECT_EQ(s.scene.objects[0].label, 1u);
    EXPECT_EQ(s.scene.objects[1].name, "b");
    EXPECT_EQ(s.scene.objects[1].label, 2u);
    for (const auto& o : s.scene.objects) {
      ASSERT_TRUE(o.mesh);
      EXPECT_GT(o.mesh->polygons.size(), 0u);
      for (const auto& p : vertices(o))
        ASSERT_TRUE(p.allFinite());
    }
  }
}

TEST_F(PairDataset, EvenDirectedClassesMirrorTheOddOnes) {
  const auto& all = *samples_;
  for (std::size_t i = 0; i < all.size(); ++i) {
    const int c = all[i].class_id;
    if (c % 2 == 0 || c == 5)
      continue;
    ASSERT_LT(i + 1, all.size());
    const auto& m = all[i + 1];
    ASSERT_EQ(m.class_id, c + 1) << all[i].id;
    EXPECT_EQ(m.scene.objects[0].mesh->cloud.data, all[i].scene.objects[1].mesh->cloud.data);
    EXPECT_EQ(m.scene.objects[1].mesh->cloud.data, all[i].scene.objects[0].mesh->cloud.data);
    EXPECT_EQ(m.scene.objects[0].name, "a");
  }
}

TEST_F(PairDataset, NoVertexOfOneObjectInsideTheOther) {
  for (const auto& s : *samples_) {
    if (s.class_id % 2 == 0 && s.class_id != 6)
      continue; // mirrors hold the same meshes
    const Geo g = geo(s);
    for (int k = 0; k < 2; ++k) {
      const auto& vin = k == 0 ? g.va : g.vb;
      const auto& vout = k == 0 ? g.vb : g.va;
      const auto& other = s.scene.objects[1 - k];
      const auto& other_box = k == 0 ? g.b : g.a;
      for (const auto& p : vin) {
        if (!other_box.contains(p))
          continue;
        ASSERT_LT(std::abs(windingNumber(other, vout, p)), 0.5)
            << s.id << " (" << s.class_name << "): a vertex of " << s.scene.objects[k].name
            << " lies inside " << other.name;
      }
    }
  }
}

TEST_F(PairDataset, OnTopOfRestsWithASmallGap) {
  const auto cls = ofClass(13);
  ASSERT_FALSE(cls.empty());
  for (const auto* s : cls) {
    const Geo g = geo(*s);
    const float gap = g.a.min().z() - g.b.max().z();
    EXPECT_GE(gap, 0.0f) << s->id;
    EXPECT_LE(gap, 0.021f * g.a.sizes().maxCoeff() * 1.5f) << s->id; // yaw may shrink the box
    EXPECT_GT(gap, 0.0f) << s->id << ": resting contacts keep a gap";
    // a sits over b.
    const Eigen::Vector3f cb = centroid(g.vb);
    EXPECT_LT((centroid(g.va) - cb).head<2>().norm(), horizontalRadius(g.vb, cb)) << s->id;
  }
  for (const auto* s : ofClass(14)) {
    const Geo g = geo(*s);
    EXPECT_GE(g.b.min().z() - g.a.max().z(), 0.0f) << "supports: b is the one on top";
  }
}

TEST_F(PairDataset, LooselyAboveHasAClearGap) {
  const auto cls = ofClass(11);
  ASSERT_FALSE(cls.empty());
  for (const auto* s : cls) {
    const Geo g = geo(*s);
    const float size = std::max(g.a.sizes().z(), g.b.sizes().z());
    EXPECT_GT(g.a.min().z() - g.b.max().z(), 0.2f * size) << s->id;
    const Eigen::Vector3f cb = centroid(g.vb);
    EXPECT_LE((centroid(g.va) - cb).head<2>().norm(), 0.51f * horizontalRadius(g.vb, cb));
  }
}

TEST_F(PairDataset, SideBySideHeights) {
  for (int c : {6, 9, 10}) {
    const auto cls = ofClass(c);
    ASSERT_FALSE(cls.empty()) << c;
    for (const auto* s : cls) {
      const Geo g = geo(*s);
      // Both stand on the floor, horizontally apart (bounding cylinders disjoint).
      EXPECT_NEAR(g.a.min().z(), 0.0f, 1e-4f);
      EXPECT_NEAR(g.b.min().z(), 0.0f, 1e-4f);
      const Eigen::Vector3f ca = centroid(g.va), cb = centroid(g.vb);
      EXPECT_GT((ca - cb).head<2>().norm(), horizontalRadius(g.va, ca) + horizontalRadius(g.vb, cb))
          << s->id;
      const float top = std::max(g.a.max().z(), g.b.max().z());
      const float diff = g.a.max().z() - g.b.max().z();
      if (c == 6) {
        EXPECT_LT(std::abs(diff), 0.15f * top) << s->id;
      } else if (c == 9)
        EXPECT_GT(diff, 0.35f * top) << s->id;
      else
        EXPECT_LT(diff, -0.35f * top) << s->id;
    }
  }
}

TEST_F(PairDataset, EnclosedByIsStrictlyInside) {
  const auto cls = ofClass(1);
  ASSERT_FALSE(cls.empty());
  for (const auto* s : cls) {
    const Geo g = geo(*s);
    const float margin = 0.01f * g.b.sizes().minCoeff();
    for (int k = 0; k < 3; ++k) {
      EXPECT_GT(g.a.min()[k], g.b.min()[k] + margin) << s->id;
      EXPECT_LT(g.a.max()[k], g.b.max()[k] - margin) << s->id;
    }
  }
}

TEST_F(PairDataset, EncircledByPassesThroughTheHole) {
  const auto cls = ofClass(3);
  ASSERT_FALSE(cls.empty());
  for (const auto* s : cls) {
    const Geo g = geo(*s);
    const Eigen::Vector3f cb = centroid(g.vb);
    float hole = std::numeric_limits<float>::max();
    for (const auto& p : g.vb)
      hole = std::min(hole, (p - cb).head<2>().norm());
    EXPECT_LT(horizontalRadius(g.va, cb), hole) << s->id;
    EXPECT_LT(g.a.min().z(), g.b.min().z()) << s->id;
    EXPECT_GT(g.a.max().z(), g.b.max().z()) << s->id;
  }
}

TEST_F(PairDataset, TuckedUnderAndPartiallyInside) {
  for (const auto* s : ofClass(7)) {
    const Geo g = geo(*s);
    EXPECT_LT(g.a.max().z(), g.b.max().z()) << s->id;
    EXPECT_NEAR(g.a.min().z(), 0.0f, 1e-4f);
    const Eigen::Vector3f cb = centroid(g.vb);
    EXPECT_LT((centroid(g.va) - cb).head<2>().norm(), horizontalRadius(g.vb, cb)) << s->id;
  }
  for (const auto* s : ofClass(15)) {
    const Geo g = geo(*s);
    EXPECT_GT(g.a.min().z(), g.b.min().z()) << s->id; // rests on the inner floor
    EXPECT_LT(g.a.min().z(), g.b.max().z()) << s->id; // goes in...
    EXPECT_GT(g.a.max().z(), g.b.max().z()) << s->id; // ...and sticks out
  }
}

TEST_F(PairDataset, InterlockedToriAreTangledNotTouching) {
  for (const auto* s : ofClass(5)) {
    const Geo g = geo(*s);
    // Linked: each one's bounding box overlaps the other's; nothing else is cheap to check
    // without the IBS (the Betti number of the IBS is the real test, elsewhere).
    EXPECT_TRUE(g.a.intersects(g.b)) << s->id;
    float closest = std::numeric_limits<float>::max();
    for (const auto& p : g.va)
      for (const auto& q : g.vb)
        closest = std::min(closest, (p - q).norm());
    EXPECT_GT(closest, 0.0f) << s->id;
  }
}

TEST_F(PairDataset, WriteRoundTripAndRefuseForeignFolder) {
  const fs::path dir = fs::temp_directory_path() / ("pcl_ibs_pairs_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  std::vector<PairSample> some;
  for (std::size_t i = 0; i < samples_->size(); i += 9)
    some.push_back((*samples_)[i]);
  pcl::ibs::writePairDataset(some, dir.string());

  std::ifstream in(dir / "index.json");
  const auto index = nlohmann::json::parse(in);
  ASSERT_EQ(index["pairs"].size(), some.size());
  for (const auto& s : some) {
    const std::string file = s.id + ".json";
    ASSERT_TRUE(index["pairs"].contains(file));
    EXPECT_EQ(index["pairs"][file]["class_id"], s.class_id);
    EXPECT_EQ(index["pairs"][file]["class_name"], s.class_name);
    EXPECT_EQ(index["pairs"][file]["complex"], s.complex);
    const pcl::ibs::Scene loaded = pcl::ibs::loadScene((dir / file).string());
    ASSERT_EQ(loaded.objects.size(), 2u);
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(loaded.objects[k].name, s.scene.objects[k].name);
      const auto want = box(vertices(s.scene.objects[k]));
      const auto got = box(vertices(loaded.objects[k]));
      EXPECT_TRUE(want.min().isApprox(got.min(), 1e-5f) || (want.min() - got.min()).norm() < 1e-5f)
          << file;
      EXPECT_LT((want.max() - got.max()).norm(), 1e-5f) << file;
    }
  }

  // Rewriting a previous dataset is fine and replaces its pairs; a user file there survives.
  { std::ofstream(dir / "notes.txt") << "mine\n"; }
  pcl::ibs::writePairDataset({some.front()}, dir.string());
  EXPECT_TRUE(fs::exists(dir / "notes.txt"));
  EXPECT_FALSE(fs::exists(dir / (some.back().id + ".json")));
  EXPECT_TRUE(fs::exists(dir / (some.front().id + ".json")));

  // A foreign non-empty folder is refused, and left untouched.
  const fs::path foreign = dir / "foreign";
  fs::create_directories(foreign);
  { std::ofstream(foreign / "thesis.tex") << "precious\n"; }
  try {
    pcl::ibs::writePairDataset(some, foreign.string());
    ADD_FAILURE() << "wrote into a foreign folder";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("refusing"), std::string::npos);
  }
  EXPECT_EQ(std::distance(fs::directory_iterator(foreign), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}
