#pragma once
// The query point options of the SCF commands (scf, scf-bands); what they read and sample is
// the analysis module's (pcl/ibs/analysis/scf_inputs.h).
#include "options.h"
#include "scene_pipeline.h"

#include <pcl/ibs/analysis/scf_inputs.h>

namespace pcl_ibs_cli {

/** The query points options (--points P.pcd | --open-space N [--seed S]): UsageError unless
 * exactly one is given and N is valid. Call before any work. */
void checkQueryPointOptions(const Options& opt);
/** The objects of the run's OBJECT file (a mesh, cloud or scene: loadObjectScene), only the one
 * --object names when given (UsageError naming the objects if none has that name). */
pcl::ibs::Scene loadSCFObjects(const Options& opt, const SceneRun& run);
/** The query points they ask for around `scene`'s objects; SceneError if they cannot be had. */
pcl::ibs::ShapeCoverage::Points queryPoints(const Options& opt, const pcl::ibs::Scene& scene);

} // namespace pcl_ibs_cli
