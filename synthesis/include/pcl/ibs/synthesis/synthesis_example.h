#pragma once
/**
 * \file synthesis_example.h
 * What an example scene asks of the objects that replace its own (thesis 6.4.1, fig. 6.13): for
 * each object, the IBS feature points on its side of every IBS it shares, the distance of each
 * to it (d_original of eq. 6.2) and the SCF of each with respect to it alone.
 */
#include <pcl/PolygonMesh.h>
#include <pcl/ibs/features/signature_types.h>
#include <pcl/ibs/object_surface.h>
#include <pcl/ibs/scene.h>
#include <pcl/ibs/synthesis/synthesis_parameters.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** One object of the example as constraints on its replacement (scene frame, metres). */
struct ExampleObject {
  std::string name;
  std::uint32_t label = 0;
  pcl::PolygonMesh::Ptr mesh;
  ObjectSurface::ConstPtr surface;
  /** Bounding-box diagonal of the object. */
  float diagonal = 0.f;
  /** Importance samples of its side of each IBS it shares (normals toward it), concatenated. */
  pcl::PointCloud<pcl::PointXYZ>::Ptr feature_points{new pcl::PointCloud<pcl::PointXYZ>};
  /** d_original: exact distance of each feature point to this object's surface. */
  std::vector<float> distances;
  /** SCF of each feature point with respect to this object alone (pole: the scene's up). */
  pcl::PointCloud<SCFSignature>::Ptr signatures{new pcl::PointCloud<SCFSignature>};
  /** Per feature point, the label of the other object of its IBS. */
  std::vector<std::uint32_t> partners;
  /** Its lowest point is level with the example's lowest (SynthesisParameters::
   * floor_tolerance): it stands on the floor, at floor_height along the scene's up. */
  bool on_floor = false;
  float floor_height = 0.f;
  /** Lowest height of its vertices along the scene's up. */
  float lowest = 0.f;
  /** Index into SynthesisExample::objects of the object it rests on (most of its vertices
   * within floor_tolerance of its lowest lie within floor_tolerance of that object's
   * surface), or -1: on the floor, hanging, or touching only at its side. */
  int resting_on = -1;
};

/** Two example objects that constrain each other, and the IBS between them. */
struct ExampleInteraction {
  std::uint32_t a = 0, b = 0; ///< labels
  float gap = 0.f;            ///< closest distance between their surfaces (sampled)
  std::size_t ibs_polygons = 0;
};

struct SynthesisExample {
  Scene scene;
  std::vector<ExampleObject> objects; ///< the scene's order
  std::vector<ExampleInteraction> interactions;
  float diagonal = 0.f; ///< of the whole scene
  double ibs_ms = 0.0, scf_ms = 0.0, total_ms = 0.0;

  /** Index into objects of the object called `name`, or -1. */
  int find(const std::string& name) const;
};

/**
 * The example's constraints: which pairs interact (closer than params.interaction_gap x the
 * scene's diagonal; every pair of a two-object scene), the IBS of each such pair alone
 * (isolatePair, as relations are described), params.feature_points importance samples on each
 * side (reference = that side's object, so the samples favour the IBS near it), their exact
 * distances and SCF; which objects stand on the floor (the lowest point of all the objects).
 * \throws SceneError (one line) for a scene of fewer than two objects, an object that is not a
 * mesh or interacts with nothing; std::runtime_error when an IBS or its sampling fails.
 */
SynthesisExample prepareSynthesisExample(const Scene& scene, const SynthesisParameters& params);

} // namespace ibs
} // namespace pcl
