#pragma once
/**
 * \file scf_inputs.h
 * What the shape coverage feature (thesis 6.3) is computed from: the object(s) the rays hit,
 * read from a mesh, a cloud or a scene; the query points, read from a .pcd or sampled in the
 * open space around the objects; one ray caster per object.
 */
#include <pcl/ibs/features/shape_coverage.h>
#include <pcl/ibs/ray_caster.h>
#include <pcl/ibs/scene.h>
#include <pcl/ibs/scene_io.h>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief A file's objects as a scene: a mesh file is a scene of that one mesh; an unlabelled
 * cloud is one object; a labelled cloud or a JSON scene keeps its objects.
 * \param[in] path the file
 * \param[in] load how a cloud or scene is read (label scheme)
 * \return the scene; its lone object is named by the file's stem, label 1.
 * \throws SceneError (one line) if it cannot be read. */
Scene loadObjectScene(const std::string& path, const SceneLoadOptions& load = {});

/** \brief The query points of a .pcd.
 * \param[in] path the file (fields x, y, z)
 * \return the points.
 * \throws SceneError unless there is at least one and every one is finite. */
ShapeCoverage::Points loadQueryPoints(const std::string& path);

/** \brief Blue-noise query points in the open space around the scene's objects
 * (OpenSpaceSampling with its defaults).
 * \param[in] scene the objects
 * \param[in] count points wanted
 * \param[in] seed the sampling's seed
 * \return the points.
 * \throws SceneError with the sampling's reason if it cannot. */
ShapeCoverage::Points openSpaceQueryPoints(const Scene& scene, std::size_t count, unsigned seed);

/** \brief One ray caster per object, in the scene's order.
 * \param[in] scene the objects (meshes as triangles, clouds as points)
 * \param[out] bytes Embree's memory for all of them
 * \return the casters.
 * \throws SceneError naming the object if one cannot be built. */
std::vector<RayCaster::ConstPtr> objectRayCasters(const Scene& scene, std::size_t& bytes);

} // namespace ibs
} // namespace pcl
