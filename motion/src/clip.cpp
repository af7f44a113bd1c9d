#include <pcl/ibs/json_matrix.h>
#include <pcl/ibs/motion/bvh_reader.h>
#include <pcl/ibs/motion/clip.h>
#include <pcl/ibs/scene_io.h>

#include <pcl/common/transforms.h>
#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/io/pcd_io.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <stdexcept>

namespace pcl {
namespace ibs {

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw ClipError(oneLine("'" + file + "': " + what));
}

json readJson(const std::string& path, const std::string& context) {
  std::ifstream in(path);
  if (!in)
    throw ClipError(oneLine(context + "cannot open '" + path + "'"));
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw ClipError(oneLine(context + "'" + path + "' is not valid JSON: " + e.what()));
  }
}

/** A rigid row-major 4x4 in file units, as an isometry in metres (translation times unit). */
Eigen::Isometry3f parseRigid(const json& value, float unit, const std::string& file,
                             const std::string& where) {
  Eigen::Matrix4f m;
  const std::string problem = readRowMajorAffine(value, m);
  if (!problem.empty())
    fail(file, where + " " + problem);
  const Eigen::Matrix3f r = m.topLeftCorner<3, 3>();
  // The body samples and the IBS assume rigid objects; a scaled or sheared transform would
  // make "the object" change shape between keys.
  if ((r.transpose() * r - Eigen::Matrix3f::Identity()).cwiseAbs().maxCoeff() > 1e-4f ||
      r.determinant() < 0.f)
    fail(file, where + " must be rigid (a rotation and a translation; scale the mesh file "
                       "instead)");
  Eigen::Isometry3f t = Eigen::Isometry3f::Identity();
  t.linear() = r;
  t.translation() = unit * m.topRightCorner<3, 1>();
  return t;
}

std::string resolve(const fs::path& folder, const std::string& name) {
  const fs::path p(name);
  return (p.is_absolute() ? p : folder / p).string();
}

void warnUnknownKeys(const json& object, std::initializer_list<const char*> known,
                     const std::string& file, const std::string& where) {
  for (const auto& item : object.items())
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return item.key() == k; }))
      PCL_WARN("[pcl::ibs::loadClip] '%s': %signoring unknown key '%s'\n", file.c_str(),
               where.c_str(), item.key().c_str());
}

void loadGeometry(const json& entry, const fs::path& folder, float unit, const std::string& file,
                  const std::string& where, ClipObject& object) {
  const bool has_mesh = entry.contains("mesh"), has_cloud = entry.contains("cloud");
  if (has_mesh == has_cloud)
    fail(file, where + " must have exactly one of \"mesh\" and \"cloud\"");
  const json& name = has_mesh ? entry["mesh"] : entry["cloud"];
  if (!name.is_string())
    fail(file, where + (has_mesh ? ".mesh" : ".cloud") + " must be a file name");
  const std::string path = resolve(folder, name.get<std::string>());
  const Eigen::Affine3f to_metres(Eigen::Scaling(unit));
  if (has_mesh) {
    try {
      object.mesh = loadMesh(path);
    } catch (const SceneError& e) {
      fail(file, where + ": " + e.what());
    }
    pcl::PointCloud<pcl::PointXYZ> vertices;
    pcl::fromPCLPointCloud2(object.mesh->cloud, vertices);
    pcl::transformPointCloud(vertices, vertices, to_metres);
    pcl::toPCLPointCloud2(vertices, object.mesh->cloud);
    return;
  }
  pcl::PointCloud<pcl::PointXYZ> raw;
  if (!fs::exists(path) || pcl::io::loadPCDFile(path, raw) < 0)
    fail(file, where + ": cannot read the cloud '" + path + "' (a .pcd file)");
  object.cloud.reset(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : raw)
    if (std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z))
      object.cloud->push_back(p);
  if (object.cloud->empty())
    fail(file, where + ": the cloud '" + path + "' has no finite points");
  pcl::transformPointCloud(*object.cloud, *object.cloud, to_metres);
}

void loadTrack(const std::string& path, std::size_t frames, float unit,
               const Eigen::Isometry3f& world, ClipObject& object) {
  const json root = readJson(path, "");
  if (!root.is_object() || !root.contains("poses") || !root["poses"].is_array() ||
      root["poses"].empty())
    fail(path, "a track must be {\"poses\": [{\"frame\": 0, \"transform\": [16 numbers]}, ...]}");
  const json& poses = root["poses"];
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const std::string where = "poses[" + std::to_string(k) + "]";
    const json& key = poses[k];
    if (!key.is_object() || !key.contains("frame") || !key["frame"].is_number_unsigned())
      fail(path, where + ".frame must be a whole number >= 0");
    const std::size_t frame = key["frame"].get<std::size_t>();
    if (k == 0 && frame != 0)
      fail(path, "the first pose must be at frame 0 (found " + std::to_string(frame) + ")");
    if (k > 0 && frame <= object.track.back().first)
      fail(path, where + ": frames must increase (" + std::to_string(frame) + " after " +
                     std::to_string(object.track.back().first) + ")");
    if (frame >= frames)
      fail(path, where + ": frame " + std::to_string(frame) + " is beyond the motion's " +
                     std::to_string(frames) + " frames");
    if (!key.contains("transform"))
      fail(path, where + " has no transform");
    object.track.emplace_back(
        frame, world * parseRigid(key["transform"], unit, path, where + ".transform"));
  }
}

} // namespace

Eigen::Isometry3f Clip::objectPose(std::size_t i, std::size_t frame,
                                   const JointFrames& frames) const {
  const ClipObject& object = objects.at(i);
  switch (object.placement) {
  case ClipObject::Placement::Attached:
    return frames.at(object.joint) * object.transform;
  case ClipObject::Placement::Track: {
    // The last key at or before the frame (keys start at 0).
    const auto after =
        std::upper_bound(object.track.begin(), object.track.end(), frame,
                         [](std::size_t f, const std::pair<std::size_t, Eigen::Isometry3f>& key) {
                           return f < key.first;
                         });
    if (after == object.track.begin()) // a track built in code that starts after this frame
      throw std::out_of_range("clip: object '" + object.name + "' has no pose at frame " +
                              std::to_string(frame));
    return std::prev(after)->second;
  }
  case ClipObject::Placement::Fixed:
    break;
  }
  return object.transform;
}

Clip loadClip(const std::string& path) {
  const json root = readJson(path, "");
  if (!root.is_object())
    fail(path, "a clip must be a JSON object");
  warnUnknownKeys(root, {"skeleton", "unit", "up", "objects", "class"}, path, "");
  Clip clip;
  clip.source = path;
  const fs::path folder = fs::path(path).parent_path();
  if (root.contains("unit")) {
    const json& unit = root["unit"];
    if (!unit.is_number() || !(unit.get<double>() > 0) || !std::isfinite(unit.get<double>()))
      fail(path, "unit must be a positive number (metres per file unit)");
    clip.pose.unit = unit.get<float>();
  }
  if (root.contains("up")) {
    const std::string problem = readUpAxis(root["up"], clip.pose.up);
    if (!problem.empty())
      fail(path, "up " + problem);
  }
  if (root.contains("class")) {
    if (!root["class"].is_string())
      fail(path, "class must be a string");
    clip.label = root["class"].get<std::string>();
  }
  if (!root.contains("skeleton") || !root["skeleton"].is_string())
    fail(path, "skeleton must name a BVH file");
  try {
    clip.motion = readBVH(resolve(folder, root["skeleton"].get<std::string>()));
  } catch (const BVHError& e) {
    fail(path, std::string("skeleton: ") + e.what());
  }
  const Eigen::Isometry3f world = worldFromFile(clip.pose);
  const float unit = clip.pose.unit;

  if (root.contains("objects") && !root["objects"].is_array())
    fail(path, "objects must be an array");
  const json objects = root.value("objects", json::array());
  std::set<std::string> names;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const std::string where = "objects[" + std::to_string(i) + "]";
    const json& entry = objects[i];
    if (!entry.is_object())
      fail(path, where + " must be a JSON object");
    warnUnknownKeys(entry, {"name", "mesh", "cloud", "transform", "track", "attach"}, path,
                    where + ": ");
    ClipObject object;
    if (!entry.contains("name") || !entry["name"].is_string() ||
        entry["name"].get<std::string>().empty())
      fail(path, where + ".name must be a non-empty string");
    object.name = entry["name"].get<std::string>();
    if (!names.insert(object.name).second)
      fail(path, where + ": the name '" + object.name + "' is used twice");
    const int placements = static_cast<int>(entry.contains("transform")) +
                           static_cast<int>(entry.contains("track")) +
                           static_cast<int>(entry.contains("attach"));
    if (placements > 1)
      fail(path, where + " must have at most one of \"transform\", \"track\" and \"attach\"");
    loadGeometry(entry, folder, unit, path, where, object);
    if (entry.contains("track")) {
      if (!entry["track"].is_string())
        fail(path, where + ".track must be a file name");
      object.placement = ClipObject::Placement::Track;
      loadTrack(resolve(folder, entry["track"].get<std::string>()), clip.motion.frameCount(), unit,
                world, object);
    } else if (entry.contains("attach")) {
      const json& attach = entry["attach"];
      if (!attach.is_object() || !attach.contains("joint") || !attach["joint"].is_string())
        fail(path, where + ".attach must be {\"joint\": name, \"transform\": [16 numbers]}");
      object.placement = ClipObject::Placement::Attached;
      object.joint = clip.motion.skeleton.find(attach["joint"].get<std::string>());
      if (object.joint < 0)
        fail(path, where + ".attach: the skeleton has no joint '" +
                       attach["joint"].get<std::string>() + "'");
      if (attach.contains("transform"))
        object.transform = parseRigid(attach["transform"], unit, path, where + ".attach.transform");
    } else {
      object.placement = ClipObject::Placement::Fixed;
      object.transform =
          world * (entry.contains("transform")
                       ? parseRigid(entry["transform"], unit, path, where + ".transform")
                       : Eigen::Isometry3f::Identity());
    }
    clip.objects.push_back(std::move(object));
  }
  return clip;
}

} // namespace ibs
} // namespace pcl
