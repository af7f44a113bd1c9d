#pragma once
// What the SCF commands (scf, scf-bands) read: the object(s) the rays hit and the query points.
#include "scene_pipeline.h"

#include <pcl/ibs/features/shape_coverage.h>
#include <pcl/ibs/ray_caster.h>
#include <pcl/ibs/scene.h>

#include <cstdint>
#include <string>
#include <vector>

namespace pcl_ibs_cli {

/** OBJECT as a scene: a mesh file is a scene of that one mesh; an unlabelled cloud is one
 * object; a labelled cloud or a JSON scene keeps its objects. Throws SceneError. */
pcl::ibs::Scene loadObjects(const std::string& path, const SceneRun& options);

/** The query points of a .pcd; SceneError unless there is one and every one is finite. */
pcl::ibs::ShapeCoverage::Points loadQueryPoints(const std::string& path);

/** The query points options (--points P.pcd | --open-space N [--seed S]): UsageError unless
 * exactly one is given and N is valid. Call before any work. */
void checkQueryPointOptions(const Options& opt);
/** The query points they ask for around `scene`'s objects; SceneError if they cannot be had. */
pcl::ibs::ShapeCoverage::Points queryPoints(const Options& opt, const pcl::ibs::Scene& scene);

/** One ray caster per object (SceneError naming the object if one cannot be built); `bytes`
 * gets Embree's memory for all of them. */
std::vector<pcl::ibs::RayCaster::ConstPtr> rayCasters(const pcl::ibs::Scene& scene,
                                                      std::size_t& bytes);

} // namespace pcl_ibs_cli
