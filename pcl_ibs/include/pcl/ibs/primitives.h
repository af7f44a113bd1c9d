#pragma once
/**
 * \file primitives.h
 * Procedural closed triangle meshes with known closed-form area, volume and topology. They are
 * the ground truth for the samplers and the IBS: a box in a box shell, a rod through a tube or a
 * torus are the canonical "enclosure" and "hanging" configurations of the thesis (ch. 3-4).
 *
 * Every mesh is a real connected mesh: vertices are shared between triangles (no soup), every
 * undirected edge is used by exactly two triangles in opposite directions, and triangles wind
 * counter-clockwise seen from outside (normals point out of the solid). The cloud holds
 * pcl::PointXYZ.
 */
#include <pcl/PolygonMesh.h>

#include <Eigen/Geometry>

#include <vector>

namespace pcl {
namespace ibs {
namespace primitives {

/** Axis-aligned box [min, max]: 8 vertices, 12 triangles. Empty mesh if max <= min on an axis. */
pcl::PolygonMesh makeBox(const Eigen::Vector3f& min, const Eigen::Vector3f& max);

/**
 * Closed box with a hollow interior: the outer surface of [min, max] plus the inner surface of
 * [min + wall, max - wall] wound inwards, so the solid is the wall itself and something can sit
 * inside. Two components, each a sphere: Euler characteristic 4. Empty mesh if the wall is not
 * positive or leaves no cavity.
 */
pcl::PolygonMesh makeBoxShell(const Eigen::Vector3f& min, const Eigen::Vector3f& max, float wall);

/** Icosphere: an icosahedron whose faces are split 4-to-1 subdivisions times, 20 * 4^s faces. */
pcl::PolygonMesh makeSphere(const Eigen::Vector3f& centre, float radius, int subdivisions = 3);

/**
 * Cylinder from base_centre along axis (normalised here) with the given radius and height,
 * approximated by a regular prism with segments sides. Uncapped, it is an open tube surface
 * (not closed); capped, each cap is a fan around a centre vertex.
 */
pcl::PolygonMesh makeCylinder(const Eigen::Vector3f& base_centre, const Eigen::Vector3f& axis,
                              float radius, float height, int segments = 48, bool capped = true);

/**
 * Closed hollow cylinder (a toilet roll): outer wall, inner wall, two annular end caps. Genus 1,
 * Euler characteristic 0.
 */
pcl::PolygonMesh makeTube(const Eigen::Vector3f& base_centre, const Eigen::Vector3f& axis,
                          float inner_radius, float outer_radius, float height, int segments = 48);

/** Torus around axis through centre: the tube circle (minor_radius) swept along major_radius. */
pcl::PolygonMesh makeTorus(const Eigen::Vector3f& centre, const Eigen::Vector3f& axis,
                           float major_radius, float minor_radius, int major_segments = 48,
                           int minor_segments = 24);

/** Concatenation of the parts into one mesh (PointXYZ cloud), polygon indices re-based. */
pcl::PolygonMesh merge(const std::vector<pcl::PolygonMesh>& parts);

/**
 * The mesh turned inside out: every polygon's winding reversed (its first vertex kept), so its
 * normals point into the solid. Merged inside a larger closed mesh, it is the wall of a cavity
 * (a hollow ball, a closed can), as the inner box of makeBoxShell is.
 */
pcl::PolygonMesh flip(const pcl::PolygonMesh& mesh);

/**
 * The mesh with its vertices transformed by t (the cloud becomes PointXYZ), each as Eigen's
 * `t * p` in single precision. A reflection (det < 0) would turn outward normals inward, so the
 * mesh is then flipped to keep them out.
 */
pcl::PolygonMesh transform(const pcl::PolygonMesh& mesh, const Eigen::Affine3f& t);

/**
 * Total area of the mesh; polygons with more than 3 vertices are fan-triangulated. Polygons with
 * out-of-range indices or non-finite vertices are skipped.
 */
double surfaceArea(const pcl::PolygonMesh& mesh);

} // namespace primitives
} // namespace ibs
} // namespace pcl
