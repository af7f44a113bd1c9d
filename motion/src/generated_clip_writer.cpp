// Generated clips as clip files (clip.h): the BVH, each object's mesh in the file's units, and
// its placement (a transform, a track, or an attachment) in the file's axes.
#include <pcl/ibs/motion/bvh_writer.h>
#include <pcl/ibs/motion/interaction_clip_generator.h>

#include <pcl/common/transforms.h>
#include <pcl/conversions.h>
#include <pcl/io/ply_io.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace pcl {
namespace ibs {

namespace {

namespace fs = std::filesystem;

/** A row-major 4x4 with the translation in file units. */
nlohmann::json rowMajor(const Eigen::Isometry3f& t, float unit) {
  Eigen::Matrix4f m = t.matrix();
  m.topRightCorner<3, 1>() /= unit;
  nlohmann::json out = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      out.push_back(m(r, c));
  return out;
}

void writeJson(const nlohmann::json& doc, const fs::path& path) {
  std::ofstream out(path);
  out << doc.dump(1) << "\n";
  out.close();
  if (!out)
    throw std::runtime_error("cannot write '" + path.string() + "'");
}

} // namespace

std::string writeClipFile(const std::vector<GeneratedObject>& objects, const PoseParameters& pose,
                          const std::string& label, const std::string& skeleton,
                          const std::string& folder, const std::string& name) {
  const fs::path dir(folder);
  std::error_code error;
  fs::create_directories(dir, error);
  if (error)
    throw std::runtime_error("cannot create the folder '" + folder + "': " + error.message());
  const float unit = pose.unit;
  const Eigen::Isometry3f file_from_world = worldFromFile(pose).inverse();
  nlohmann::json entries = nlohmann::json::array();
  for (const GeneratedObject& o : objects) {
    const std::string mesh_name = name + "_" + o.name + ".ply";
    pcl::PolygonMesh mesh = o.mesh;
    pcl::PointCloud<pcl::PointXYZ> vertices;
    pcl::fromPCLPointCloud2(mesh.cloud, vertices);
    pcl::transformPointCloud(vertices, vertices, Eigen::Affine3f(Eigen::Scaling(1.f / unit)));
    pcl::toPCLPointCloud2(vertices, mesh.cloud);
    if (pcl::io::savePLYFileBinary((dir / mesh_name).string(), mesh) != 0)
      throw std::runtime_error("cannot write '" + (dir / mesh_name).string() + "'");
    nlohmann::json entry = {{"name", o.name}, {"mesh", mesh_name}};
    switch (o.placement) {
    case GeneratedObject::Placement::Fixed:
      entry["transform"] = rowMajor(file_from_world * o.transform, unit);
      break;
    case GeneratedObject::Placement::Attached:
      entry["attach"] = {{"joint", o.joint}, {"transform", rowMajor(o.transform, unit)}};
      break;
    case GeneratedObject::Placement::Track: {
      nlohmann::json poses = nlohmann::json::array();
      for (std::size_t f = 0; f < o.track.size(); ++f)
        if (f == 0 || !o.track[f].isApprox(o.track[f - 1], 1e-7f))
          poses.push_back(
              {{"frame", f}, {"transform", rowMajor(file_from_world * o.track[f], unit)}});
      const std::string track_name = name + "_" + o.name + "_track.json";
      writeJson({{"poses", poses}}, dir / track_name);
      entry["track"] = track_name;
      break;
    }
    }
    entries.push_back(entry);
  }
  nlohmann::json doc = {
      {"skeleton", skeleton}, {"unit", unit}, {"up", {pose.up.x(), pose.up.y(), pose.up.z()}}};
  if (!label.empty())
    doc["class"] = label;
  doc["objects"] = entries;
  const fs::path path = dir / (name + ".json");
  writeJson(doc, path);
  return path.string();
}

std::string writeGeneratedClip(const GeneratedClip& clip, const std::string& folder,
                               const std::string& name) {
  // The clip file first: it creates the folder the BVH goes to.
  const std::string path = writeClipFile(clip.objects, clip.pose, interactionClassName(clip.label),
                                         name + ".bvh", folder, name);
  writeBVH(clip.motion, (fs::path(folder) / (name + ".bvh")).string());
  return path;
}

std::vector<std::string> writeGeneratedClipSet(const InteractionClipGenerator& generator,
                                               std::size_t count, const std::string& folder,
                                               const std::function<void(std::size_t)>& progress) {
  std::vector<std::string> paths;
  nlohmann::json clips = nlohmann::json::array();
  for (std::size_t i = 0; i < count; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "clip_%04zu", i);
    const GeneratedClip clip = generator.generate(i);
    paths.push_back(writeGeneratedClip(clip, folder, name));
    clips.push_back({{"clip", std::string(name) + ".json"},
                     {"class", interactionClassName(clip.label)},
                     {"variant", clip.variant},
                     {"seed", clip.seed},
                     {"frames", clip.motion.frameCount()},
                     {"scale", clip.scale}});
    if (progress)
      progress(i + 1);
  }
  writeJson({{"seed", generator.parameters().seed},
             {"count", count},
             {"pooled", generator.parameters().pool_variants},
             {"clips", clips}},
            fs::path(folder) / "manifest.json");
  return paths;
}

} // namespace ibs
} // namespace pcl
