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
#include <pcl/ibs/synthesis/scan_example.h>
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
  std::string name;                ///< as in the example scene
  std::uint32_t label = 0;         ///< as in the example scene
  pcl::PolygonMesh::Ptr mesh;      ///< its surface (scene frame)
  ObjectSurface::ConstPtr surface; ///< nearest points on it
  /** Bounding-box diagonal of the object. */
  float diagonal = 0.f;
  /** Extent of the object along the scene's up (heightAlong). */
  float height = 0.f;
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
  float floor_height = 0.f; ///< see on_floor
  /** Index (into SynthesisExample::objects) of the object it rests on (support_contact.h;
   * SynthesisParameters::rest_tolerance), or -1; and its lowest point's height over that
   * support's surface under it. */
  int rests_on = -1;
  float rest_gap = 0.f; ///< see rests_on
  /** Its lowest point's height (along the scene's up) when it rests on another. */
  float rest_height = 0.f;
  /** Index of the object it hangs on, or -1: it stands on nothing (not on the floor, resting
   * on nothing) and an object it shares an IBS with, itself standing, has surface over part of
   * it (a bag's handle on a rack's peg; findHangs in synthesis_example.cpp). */
  int hangs_on = -1;
  /** Some object hangs on it (see hangs_on). */
  bool holds = false;
  /** Surface samples (scene frame), for the support tests. */
  pcl::PointCloud<pcl::PointXYZ> samples;
  /** From a scan: importance samples dropped because the scan is no evidence for them
   * (ScanEvidence; their ball of radius d_original is not all seen free space). */
  std::size_t unseen_feature_points = 0;
};

/** Two example objects that constrain each other, and the IBS between them. */
struct ExampleInteraction {
  std::uint32_t a = 0;          ///< label of one
  std::uint32_t b = 0;          ///< label of the other
  float gap = 0.f;              ///< closest distance between their surfaces (sampled)
  std::size_t ibs_polygons = 0; ///< polygons of IBS(a, b)
};

/** \brief An example scene prepared for synthesis: its objects as constraints, its IBSs. */
struct SynthesisExample {
  Scene scene;                                  ///< the example as loaded
  std::vector<ExampleObject> objects;           ///< the scene's order
  std::vector<ExampleInteraction> interactions; ///< the close pairs
  float diagonal = 0.f;                         ///< of the whole scene
  double ibs_ms = 0.0;                          ///< the example's IBSs
  double scf_ms = 0.0;                          ///< the feature points' SCF
  double total_ms = 0.0;                        ///< preparing the example

  /** Index into objects of the object called `name`, or -1. */
  int find(const std::string& name) const;
};

/**
 * The example's constraints: which pairs interact (closer than params.interaction_gap x the
 * scene's diagonal; every pair of a two-object scene), the IBS of each such pair alone
 * (isolatePair, as relations are described), params.feature_points importance samples on each
 * side (reference = that side's object, so the samples favour the IBS near it), their exact
 * distances and SCF; which objects stand on the floor (the lowest point of all the objects) and
 * which rest on another (ExampleObject::rests_on).
 * \throws SceneError (one line) for a scene of fewer than two objects, an object that is not a
 * mesh or interacts with nothing; std::runtime_error when an IBS or its sampling fails.
 */
SynthesisExample prepareSynthesisExample(const Scene& scene, const SynthesisParameters& params);

/** The same for an example read from a scan (scan_example.h): the floor is the scan's support
 * plane (an object stands on it when its lowest seen height is within params.floor_tolerance
 * of it), and only the feature points the scan is evidence for are kept (ScanEvidence: the
 * ball of radius d_original about each is seen free space), before their SCF is computed.
 * \throws as above, and when fewer than 3 feature points of an object are left. */
SynthesisExample prepareSynthesisExample(const ScanExample& scan,
                                         const SynthesisParameters& params);

} // namespace ibs
} // namespace pcl
