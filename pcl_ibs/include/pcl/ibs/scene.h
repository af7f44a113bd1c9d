#pragma once
/**
 * \file scene.h
 * The scene model every layer consumes: a set of labelled objects (meshes or raw clouds) in one
 * metric, axis-known frame. Loading (scene_io.h) does all unit and transform work up front so
 * that the IBS and everything above it can assume metres and never look at files again.
 */
#include <pcl/PolygonMesh.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief One object of a scene: a mesh or a cloud, in metres, with a name and a label. */
struct SceneObject {
  std::string name; ///< as the scene file names it ("object_3" for a cloud's label 3)
  /** Unique per scene; 0 is never produced by the JSON loader (labels start at 1). */
  std::uint32_t label = 0;
  /** Set for mesh objects (already transformed and scaled; vertex cloud has x y z only), else
   * null. */
  pcl::PolygonMesh::Ptr mesh;
  /** Raw points for cloud objects (finite only, unorganized), else null. */
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud;
};

/** \brief A scene: its objects (or an unlabelled scan) in metres, with the up axis. */
struct Scene {
  /** Unit up direction of the scene frame. */
  Eigen::Vector3f up = Eigen::Vector3f::UnitZ();
  /** Metres per file unit; already applied to every coordinate, kept for reporting. */
  float unit = 1.0f;
  std::vector<SceneObject> objects; ///< the objects, labels unique
  /** Set instead of objects when the input had no label field (an organized scan: its grid). */
  pcl::PointCloud<pcl::PointXYZ>::Ptr unlabelled;
  /** Path the scene was read from. */
  std::string source;
  /** Where this frame's 0 lies in the input's frame, metres: a point p of the scene is at
   * origin + p in the file (after the unit). Zero unless the input lies so far from 0 that
   * floats would quantise it (a survey's UTM frame; scene_origin.h): loadScene then subtracts
   * it from the double coordinates before they become floats, and whatever goes back to the
   * user's frame adds it, in double. */
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
};

/** \brief Axis-aligned bounds of a scene.
 * \param scene the scene
 * \return the bounds of every mesh vertex, object point and unlabelled point (an empty box if the
 * scene has no points) */
Eigen::AlignedBox3f sceneBounds(const Scene& scene);

} // namespace ibs
} // namespace pcl
