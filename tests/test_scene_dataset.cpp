// The indoor scene generator (generators/scene_dataset.h), judged on what it writes: the scene
// files loaded back through pcl::ibs::loadScene, in metres and z up after their unit and up axis
// are applied. The geometry is checked independently of the generator's placement: resting
// objects by a vertical line down onto their support's triangles, interpenetration by the
// winding number (filters/winding_number.h) at points spread over every surface that reaches
// into another object's bounding box.
#include "scratch_dir.h"
#include "test_paths.h"

#include <pcl/ibs/filters/winding_number.h>
#include <pcl/ibs/generators/scene_dataset.h>
#include <pcl/ibs/scene_io.h>

#include <pcl/conversions.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <regex>
#include <set>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using V3 = Eigen::Vector3f;

constexpr float kGap = 0.001f;     // the generator's default contact gap, metres
constexpr float kSpacing = 0.005f; // a fine IBS sample spacing, metres: resting gaps stay below
// The fixture's seed. Seed 1 was until the varied furniture sizes; under them its ten rooms put
// no plate on a shelf (shallower shelves refuse the larger plates) and no keyboard off a desk.
constexpr unsigned kFixtureSeed = 3;

pcl::ibs::SceneDatasetParameters parameters(unsigned seed) {
  pcl::ibs::SceneDatasetParameters p;
  p.count = 10;
  p.seed = seed;
  p.mesh_dir = pcl_ibs_test::dataDir() + "/meshes";
  p.mesh_axes_file = pcl_ibs_test::sourceDir() + "/data/mesh_axes.json";
  return p;
}

std::string readFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/** Every file under dir, relative path -> bytes. */
std::map<std::string, std::string> folderBytes(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file())
      files[fs::relative(e.path(), dir).string()] = readFile(e.path());
  return files;
}

/** An object of a loaded scene, z up, in metres. */
struct Solid {
  std::string name;
  std::vector<V3> vertices;
  std::vector<std::array<int, 3>> triangles;
  Eigen::AlignedBox3f box;
  pcl::PolygonMesh mesh;
};

Solid solidOf(const pcl::ibs::SceneObject& o, const V3& up) {
  Solid s;
  s.name = o.name;
  pcl::PointCloud<pcl::PointXYZ> cloud;
  pcl::fromPCLPointCloud2(o.mesh->cloud, cloud);
  for (const auto& p : cloud) {
    const V3 v = p.getVector3fMap();
    // y up -> z up: (x, y, z) -> (x, -z, y)
    s.vertices.push_back(up.y() > 0.5f ? V3(v.x(), -v.z(), v.y()) : v);
    s.box.extend(s.vertices.back());
  }
  for (const auto& poly : o.mesh->polygons)
    for (std::size_t k = 1; k + 1 < poly.vertices.size(); ++k)
      s.triangles.push_back({static_cast<int>(poly.vertices[0]), static_cast<int>(poly.vertices[k]),
                             static_cast<int>(poly.vertices[k + 1])});
  pcl::PointCloud<pcl::PointXYZ> zup;
  for (const auto& v : s.vertices)
    zup.push_back(pcl::PointXYZ(v.x(), v.y(), v.z()));
  pcl::toPCLPointCloud2(zup, s.mesh.cloud);
  s.mesh.polygons = o.mesh->polygons;
  return s;
}

/** Heights where the vertical line through (x, y) meets the solid's triangles. */
std::vector<float> verticalHits(const Solid& s, float x, float y) {
  std::vector<float> hits;
  for (const auto& t : s.triangles) {
    const V3 &a = s.vertices[t[0]], &b = s.vertices[t[1]], &c = s.vertices[t[2]];
    const float d = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
    if (std::abs(d) < 1e-12f)
      continue;
    const float u = ((x - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (y - a.y())) / d;
    const float v = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / d;
    if (u >= 0 && v >= 0 && u + v <= 1)
      hits.push_back(a.z() + u * (b.z() - a.z()) + v * (c.z() - a.z()));
  }
  return hits;
}

/** Points over the solid's surface at most `h` apart along each triangle, those in `box`. */
std::vector<V3> surfacePointsIn(const Solid& s, const Eigen::AlignedBox3f& box, float h) {
  std::vector<V3> points;
  for (const auto& t : s.triangles) {
    const V3 &a = s.vertices[t[0]], &b = s.vertices[t[1]], &c = s.vertices[t[2]];
    Eigen::AlignedBox3f tb(a);
    tb.extend(b);
    tb.extend(c);
    if (!tb.intersects(box))
      continue;
    const float longest = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
    const int n = std::max(1, static_cast<int>(std::ceil(longest / h)));
    for (int i = 0; i <= n; ++i)
      for (int j = 0; i + j <= n; ++j) {
        const V3 p = a + (b - a) * (float(i) / n) + (c - a) * (float(j) / n);
        if (box.contains(p))
          points.push_back(p);
      }
  }
  return points;
}

/** The item stands on its support: inside its footprint (to tol) and, on the vertical line
 * through its centre, at least half of `gap` and under a fine sample spacing above the
 * support's highest triangle below it. */
void expectRestsOn(const Solid& item, const Solid& support, float gap, float tol,
                   const std::string& where) {
  EXPECT_TRUE(
      (item.box.min().head<2>().array() >= support.box.min().head<2>().array() - tol).all() &&
      (item.box.max().head<2>().array() <= support.box.max().head<2>().array() + tol).all())
      << where << " overhangs its support's footprint";
  const V3 c = item.box.center();
  const float bottom = item.box.min().z();
  float top = -1e9f;
  for (float z : verticalHits(support, c.x(), c.y()))
    if (z < bottom + 0.02f)
      top = std::max(top, z);
  ASSERT_GT(top, -1e8f) << where << ": nothing of the support below it";
  EXPECT_GT(bottom - top, 0.5f * gap) << where;
  EXPECT_LT(bottom - top, kSpacing) << where;
}

class SceneDatasetTest : public ::testing::Test {
protected:
  static void SetUpTestSuite() {
    std::string pattern = ::testing::TempDir() + "pcl_ibs_scenes_XXXXXX";
    ASSERT_NE(mkdtemp(pattern.data()), nullptr);
    root_ = new fs::path(pattern);
    data_ = new pcl::ibs::SceneDataset(pcl::ibs::generateScenes(parameters(kFixtureSeed)));
    pcl::ibs::writeSceneDataset(*data_, (*root_ / "a").string(), false);
    for (const auto& s : data_->scenes)
      loaded_.push_back(pcl::ibs::loadScene((*root_ / "a" / (s.id + ".json")).string()));
  }
  static void TearDownTestSuite() {
    std::error_code ec;
    fs::remove_all(*root_, ec);
    delete root_;
    delete data_;
    loaded_.clear();
  }

  static std::vector<Solid> solids(std::size_t scene) {
    std::vector<Solid> out;
    for (const auto& o : loaded_[scene].objects)
      out.push_back(solidOf(o, loaded_[scene].up));
    return out;
  }

  static fs::path* root_;
  static pcl::ibs::SceneDataset* data_;
  static std::vector<pcl::ibs::Scene> loaded_;
};

fs::path* SceneDatasetTest::root_ = nullptr;
pcl::ibs::SceneDataset* SceneDatasetTest::data_ = nullptr;
std::vector<pcl::ibs::Scene> SceneDatasetTest::loaded_;

TEST_F(SceneDatasetTest, EverySceneLoadsWithObjectCountsInBoundsInSeveralUnitsAndUps) {
  ASSERT_EQ(loaded_.size(), 10u);
  std::set<float> units;
  std::set<bool> y_up;
  for (std::size_t i = 0; i < loaded_.size(); ++i) {
    EXPECT_GE(loaded_[i].objects.size(), 10u) << data_->scenes[i].id;
    EXPECT_LE(loaded_[i].objects.size(), 60u) << data_->scenes[i].id;
    EXPECT_EQ(loaded_[i].objects.size(), data_->scenes[i].objects.size());
    units.insert(loaded_[i].unit);
    y_up.insert(loaded_[i].up.y() > 0.5f);
    // The room is metres-sized whatever the unit: a floor a few metres across.
    const Eigen::AlignedBox3f b = pcl::ibs::sceneBounds(loaded_[i]);
    EXPECT_GT(b.sizes().maxCoeff(), 2.f) << data_->scenes[i].id;
    EXPECT_LT(b.sizes().maxCoeff(), 20.f) << data_->scenes[i].id;
  }
  EXPECT_GE(units.size(), 2u);
  EXPECT_EQ(y_up.size(), 2u);
}

TEST_F(SceneDatasetTest, SameSeedSameBytesOtherSeedOtherScenes) {
  pcl::ibs::writeSceneDataset(pcl::ibs::generateScenes(parameters(kFixtureSeed)),
                              (*root_ / "b").string(), false);
  const auto a = folderBytes(*root_ / "a"), b = folderBytes(*root_ / "b");
  EXPECT_EQ(a.size(), b.size());
  for (const auto& [file, bytes] : a) {
    ASSERT_TRUE(b.count(file)) << file;
    EXPECT_TRUE(b.at(file) == bytes) << file << " differs between two runs of a seed";
  }
  const auto other = pcl::ibs::generateScenes(parameters(2));
  pcl::ibs::writeSceneDataset(other, (*root_ / "c").string(), false);
  const auto c = folderBytes(*root_ / "c");
  std::size_t differ = 0;
  for (const auto& s : data_->scenes)
    differ += c.count(s.id + ".json") && c.at(s.id + ".json") != a.at(s.id + ".json");
  EXPECT_EQ(differ, data_->scenes.size());
  // No overwrite without leave, and with it only over a data set of ours.
  EXPECT_THROW(pcl::ibs::writeSceneDataset(other, (*root_ / "c").string(), false),
               std::runtime_error);
  EXPECT_NO_THROW(pcl::ibs::writeSceneDataset(other, (*root_ / "c").string(), true));
  EXPECT_THROW(pcl::ibs::writeSceneDataset(other, root_->string(), true), std::runtime_error);
}

TEST_F(SceneDatasetTest, RolesCoverExactlyEveryObjectOfEveryScene) {
  std::ifstream in(*root_ / "a" / "roles.json");
  const auto roles = nlohmann::json::parse(in);
  EXPECT_EQ(roles["seed"].get<unsigned>(), kFixtureSeed);
  EXPECT_EQ(roles["furniture_sizes"].get<std::string>(), "varied"); // the default
  ASSERT_EQ(roles["scenes"].size(), loaded_.size());
  for (std::size_t i = 0; i < loaded_.size(); ++i) {
    const auto& of_scene = roles["scenes"][data_->scenes[i].id];
    std::set<std::string> named, loaded;
    for (const auto& [name, role] : of_scene.items()) {
      named.insert(name);
      EXPECT_FALSE(role.get<std::string>().empty()) << name;
    }
    for (const auto& o : loaded_[i].objects)
      loaded.insert(o.name);
    EXPECT_EQ(named, loaded) << data_->scenes[i].id;
  }
}

TEST_F(SceneDatasetTest, SceneFilesGiveNoRoleOrTypeAway) {
  std::set<std::string> words;
  for (const auto& s : data_->scenes)
    for (const auto& o : s.objects) {
      words.insert(o.role);
      words.insert(o.type);
      for (std::size_t from = 0, at; from <= o.role.size(); from = at + 1) {
        at = std::min(o.role.find('_', from), o.role.size());
        if (at - from > 2) // the words of a role: "plate", "table"; not "on", "at"
          words.insert(o.role.substr(from, at - from));
      }
    }
  const std::regex object_name("object_[0-9]{2,}"), part_file("parts/part_[0-9]{4}\\.obj");
  std::size_t real = 0;
  for (std::size_t i = 0; i < data_->scenes.size(); ++i) {
    const fs::path file = *root_ / "a" / (data_->scenes[i].id + ".json");
    std::ifstream in(file);
    const auto j = nlohmann::json::parse(in);
    std::vector<std::string> names;
    for (const auto& o : j["objects"]) {
      const std::string name = o["name"], mesh = o["mesh"];
      names.push_back(name);
      EXPECT_TRUE(std::regex_match(name, object_name)) << name;
      if (mesh.rfind("parts/", 0) == 0) {
        EXPECT_TRUE(std::regex_match(mesh, part_file)) << mesh;
        // The part file's own text names nothing either.
        const std::string text = readFile(file.parent_path() / mesh);
        for (const auto& w : words)
          EXPECT_EQ(text.find(w), std::string::npos) << mesh << " says '" << w << "'";
      } else {
        // A real mesh by path (its file name may say what it is, never the role).
        ++real;
        EXPECT_TRUE(fs::is_regular_file(file.parent_path() / mesh)) << mesh;
        for (const auto& s : data_->scenes)
          for (const auto& o2 : s.objects)
            EXPECT_EQ(mesh.find(o2.role + "."), std::string::npos) << mesh;
      }
    }
    // Names in file order are object_00, object_01, ...; the roles behind them are shuffled.
    EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
    std::string without_meshes = j.dump();
    for (const auto& o : j["objects"])
      for (auto at = without_meshes.find(o["mesh"].get<std::string>()); at != std::string::npos;
           at = without_meshes.find(o["mesh"].get<std::string>()))
        without_meshes.erase(at, o["mesh"].get<std::string>().size());
    for (const auto& w : words)
      EXPECT_EQ(without_meshes.find(w), std::string::npos) << file << " says '" << w << "'";
    // The floor is not always object_00, the first part not always the first object.
    EXPECT_EQ(loaded_[i].objects.size(), names.size());
  }
  EXPECT_GT(real, 0u);
  std::set<std::string> first_roles;
  for (const auto& s : data_->scenes)
    first_roles.insert(s.objects.front().role);
  EXPECT_GE(first_roles.size(), 3u);
}

TEST_F(SceneDatasetTest, EveryItemTypeAppearsInSeveralRoles) {
  std::map<std::string, std::set<std::string>> roles_of;
  std::map<std::string, int> per_role;
  for (const auto& s : data_->scenes)
    for (const auto& o : s.objects) {
      roles_of[o.type].insert(o.role);
      ++per_role[o.role];
    }
  std::map<std::string, int> per_type;
  for (const auto& s : data_->scenes)
    for (const auto& o : s.objects)
      ++per_type[o.type];
  // The room's structure and the furniture whose role is what it is have one role each; the
  // other types have several wherever they are common enough to show it (8 objects or more:
  // a type seen 3 times in 10 scenes may have met one context only).
  const std::set<std::string> structural = {"floor", "wall", "shelf", "bed", "sofa"};
  const std::set<std::string> always = {"chair", "book", "lamp",  "cup",
                                        "plate", "box",  "table", "cabinet"};
  for (const auto& [type, roles] : roles_of) {
    if (structural.count(type) || (!always.count(type) && per_type[type] < 8))
      continue;
    std::string list;
    for (const auto& r : roles)
      list += r + " ";
    EXPECT_GE(roles.size(), 2u) << type << " (" << per_type[type] << " objects): " << list;
  }
  for (const char* type : {"chair", "book", "lamp", "cup", "plate", "box", "table", "cabinet"})
    EXPECT_TRUE(roles_of.count(type)) << type;
  for (const char* role : {"chair_at_desk", "chair_at_table", "book_on_shelf", "book_stacked",
                           "plate_on_table", "picture_on_wall", "cushion_on_sofa"})
    EXPECT_GT(per_role[role], 0) << role;
}

TEST_F(SceneDatasetTest, ABoxCarryingABoxIsLabelledApartFromTheBoxesThatCarryNone) {
  // Read off the supports the generator records, not its role rule: a box that some box rests
  // on is under a box whatever it stands on; a stacked box carries none; a box on the floor
  // stands on the floor and carries none.
  // Seed 1's six rooms of at most 40 objects hold a stack (seed 83's did under the narrow sizes).
  auto p = parameters(1);
  p.count = 6;
  p.max_objects = 40;
  const pcl::ibs::SceneDataset data = pcl::ibs::generateScenes(p);
  std::size_t under = 0, stacked = 0;
  for (const auto& s : data.scenes) {
    std::map<std::string, const pcl::ibs::GeneratedSceneObject*> by_name;
    std::set<std::string> carries_box;
    for (const auto& o : s.objects)
      by_name[o.name] = &o;
    for (const auto& o : s.objects)
      if (o.type == "box" && !o.support.empty() && by_name.at(o.support)->type == "box")
        carries_box.insert(o.support);
    for (const auto& o : s.objects) {
      if (o.type != "box")
        continue;
      const bool on_box = !o.support.empty() && by_name.at(o.support)->type == "box";
      if (carries_box.count(o.name)) {
        EXPECT_EQ(o.role, "box_under_box") << s.id << " " << o.name;
        ++under;
      } else if (on_box) {
        EXPECT_EQ(o.role, "box_stacked") << s.id << " " << o.name;
        ++stacked;
      } else {
        EXPECT_NE(o.role, "box_under_box") << s.id << " " << o.name;
        EXPECT_NE(o.role, "box_stacked") << s.id << " " << o.name;
      }
    }
  }
  EXPECT_GT(under, 0u);
  EXPECT_GT(stacked, 0u);
}

TEST_F(SceneDatasetTest, RestingObjectsStandJustAboveTheirSupportInsideItsFootprint) {
  std::size_t resting = 0, hanging = 0;
  std::set<float> units;
  for (std::size_t i = 0; i < loaded_.size(); ++i) {
    const auto all = solids(i);
    std::map<std::string, const Solid*> by_name;
    for (const auto& s : all)
      by_name[s.name] = &s;
    for (const auto& o : data_->scenes[i].objects) {
      const std::string where = data_->scenes[i].id + " " + o.name + " (" + o.role + ")";
      if (o.support.empty()) {
        EXPECT_EQ(o.type, "floor") << where;
        continue;
      }
      const Solid& item = *by_name.at(o.name);
      const Solid& support = *by_name.at(o.support);
      if (!o.resting) { // a picture: its back just off the wall's face, along the thin axis
        ++hanging;
        float separation = -1;
        for (int k = 0; k < 2; ++k)
          separation = std::max({separation, support.box.min()[k] - item.box.max()[k],
                                 item.box.min()[k] - support.box.max()[k]});
        EXPECT_GT(separation, 0.5f * kGap) << where;
        EXPECT_LT(separation, kSpacing) << where;
        continue;
      }
      ++resting;
      units.insert(loaded_[i].unit);
      expectRestsOn(item, support, kGap, 1e-4f, where);
    }
  }
  EXPECT_GT(resting, 100u);
  EXPECT_GT(hanging, 0u);
  EXPECT_GE(units.size(), 2u);
}

TEST_F(SceneDatasetTest, NoObjectReachesIntoAnother) {
  std::size_t pairs = 0, points = 0;
  for (std::size_t i = 0; i < loaded_.size(); ++i) {
    const auto all = solids(i);
    std::vector<pcl::ibs::WindingNumber> winding(all.size());
    for (std::size_t k = 0; k < all.size(); ++k)
      ASSERT_TRUE(winding[k].setMesh(all[k].mesh)) << all[k].name;
    for (std::size_t a = 0; a < all.size(); ++a)
      for (std::size_t b = 0; b < all.size(); ++b) {
        if (a == b || !all[a].box.intersects(all[b].box))
          continue;
        ++pairs;
        std::size_t inside = 0;
        const auto p = surfacePointsIn(all[a], all[b].box, 0.02f);
        points += p.size();
        for (const auto& q : p)
          inside += winding[b].isInside(q);
        EXPECT_EQ(inside, 0u) << data_->scenes[i].id << ": " << inside << " of " << p.size()
                              << " points of " << all[a].name << " are inside " << all[b].name;
      }
  }
  EXPECT_GT(pairs, 10u); // books in shelves, chairs under tables, cushions on sofas are checked
  std::printf("[ info ] %zu overlapping-box pairs, %zu surface points tested\n", pairs, points);
}

TEST(SceneDatasetScale, ScaledGroupsKeepEverySupportAndVaryTheirHeights) {
  // Groups scaled by 0.7-1.4 (SceneDatasetParameters::group_scale_min, _max): what rests on
  // something still stands on it, its gap scaled (0.7-1.4 mm) and inside its footprint, while the
  // tops that things stand on are no longer all at the 0.72-0.77 m of an unscaled desk or
  // dining table (as seed 2 unscaled with the narrow sizes: checked beside).
  auto tableTops = [](const pcl::ibs::SceneDataset& data, const std::vector<pcl::ibs::Scene>& in,
                      bool check_rest) {
    std::vector<float> tops;
    for (std::size_t i = 0; i < in.size(); ++i) {
      std::map<std::string, Solid> by_name;
      for (const auto& o : in[i].objects)
        by_name.emplace(o.name, solidOf(o, in[i].up));
      for (const auto& o : data.scenes[i].objects) {
        const Solid& item = by_name.at(o.name);
        if (o.role == "desk" || o.role == "dining_table")
          tops.push_back(item.box.max().z());
        if (!check_rest || !o.resting)
          continue;
        const std::string where = data.scenes[i].id + " " + o.name + " (" + o.role + ")";
        expectRestsOn(item, by_name.at(o.support), 0.7f * kGap, 2e-4f, where);
      }
    }
    return tops;
  };
  pcl_ibs_test::ScratchDir dir("scene_scale");
  auto generate = [&](float lo, float hi, const std::string& name) {
    pcl::ibs::SceneDatasetParameters p = parameters(2);
    p.count = 4;
    p.max_objects = 40;
    p.group_scale_min = lo;
    p.group_scale_max = hi;
    p.furniture_sizes = pcl::ibs::FurnitureSizes::Narrow; // the desks of the earlier generator
    const auto data = pcl::ibs::generateScenes(p);
    pcl::ibs::writeSceneDataset(data, (dir.path() / name).string(), false);
    std::vector<pcl::ibs::Scene> in;
    for (const auto& s : data.scenes)
      in.push_back(pcl::ibs::loadScene((dir.path() / name / (s.id + ".json")).string()));
    return std::make_pair(data, in);
  };
  const auto [plain, plain_in] = generate(1.f, 1.f, "plain");
  const auto plain_tops = tableTops(plain, plain_in, false);
  ASSERT_GE(plain_tops.size(), 2u);
  for (const float z : plain_tops) {
    EXPECT_GT(z, 0.72f);
    EXPECT_LT(z, 0.775f);
  }
  const auto [scaled, scaled_in] = generate(0.7f, 1.4f, "scaled");
  const auto tops = tableTops(scaled, scaled_in, true);
  ASSERT_GE(tops.size(), 3u);
  const auto [low, high] = std::minmax_element(tops.begin(), tops.end());
  EXPECT_GT(*high / *low, 1.15f) << "tops from " << *low << " to " << *high << " m";
  EXPECT_NE(readFile(dir.path() / "scaled" / "roles.json").find("group_scale"), std::string::npos);
  EXPECT_EQ(readFile(dir.path() / "plain" / "roles.json").find("group_scale"), std::string::npos);
}

TEST(SceneDatasetSizes, DeskAndDiningTopsShareHeightsAndVaryWithinATypeUnlessNarrow) {
  // With the default (varied) sizes the height of a top names no type of support, as in real
  // rooms: desk and dining-table tops (low desks, counter-height tables) share heights, and a
  // desk's or a dining table's top varies by more than the 5 cm of the narrow ranges. Heights are
  // read off the loaded files (metres, z up), whatever the unit.
  pcl_ibs_test::ScratchDir dir("scene_sizes");
  auto heights = [&](pcl::ibs::FurnitureSizes sizes, const std::string& name) {
    pcl::ibs::SceneDatasetParameters p = parameters(3);
    p.count = 8;
    p.max_objects = 40;
    p.furniture_sizes = sizes;
    const auto data = pcl::ibs::generateScenes(p);
    pcl::ibs::writeSceneDataset(data, (dir.path() / name).string(), false);
    std::map<std::string, std::vector<float>> tops; // role -> top heights
    for (const auto& s : data.scenes) {
      const auto in = pcl::ibs::loadScene((dir.path() / name / (s.id + ".json")).string());
      std::map<std::string, std::string> role;
      for (const auto& o : s.objects)
        role[o.name] = o.role;
      for (const auto& o : in.objects) {
        const std::string r = role.at(o.name);
        if (r == "desk" || r == "dining_table")
          tops[r].push_back(solidOf(o, in.up).box.max().z());
      }
    }
    return tops;
  };
  auto span = [](const std::vector<float>& v) {
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    return std::make_pair(*lo, *hi);
  };
  auto overlap = [&](const std::vector<float>& a, const std::vector<float>& b) {
    const auto [alo, ahi] = span(a);
    const auto [blo, bhi] = span(b);
    return std::min(ahi, bhi) - std::max(alo, blo);
  };
  auto tops = heights(pcl::ibs::FurnitureSizes::Varied, "varied");
  for (const char* r : {"desk", "dining_table"})
    ASSERT_GE(tops[r].size(), 2u) << r;
  const auto [desk_lo, desk_hi] = span(tops["desk"]);
  EXPECT_GT(desk_hi - desk_lo, 0.1f) << "desk tops from " << desk_lo << " to " << desk_hi;
  EXPECT_GT(overlap(tops["desk"], tops["dining_table"]), 0.05f);
  const auto [dining_lo, dining_hi] = span(tops["dining_table"]);
  EXPECT_GT(dining_hi - dining_lo, 0.1f) << "dining tops from " << dining_lo << " to " << dining_hi;
  // The narrow sizes, beside: every desk top within 0.72-0.77 m.
  auto narrow = heights(pcl::ibs::FurnitureSizes::Narrow, "narrow");
  const auto [ndesk_lo, ndesk_hi] = span(narrow["desk"]);
  EXPECT_LT(ndesk_hi - ndesk_lo, 0.06f);
}

} // namespace
