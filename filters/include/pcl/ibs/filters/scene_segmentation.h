#pragma once
// Turning an unlabelled scan (Scene::unlabelled) into a labelled scene with TabletopSegmentation,
// so a raw .pcd of a table top can go straight into the IBS pipeline.
#include <pcl/ibs/filters/tabletop_segmentation.h>
#include <pcl/ibs/scene.h>

namespace pcl {
namespace ibs {

/** Segment \a scene.unlabelled with a default TabletopSegmentation: the result has the objects
 * "table" (label 1) and "object_1", "object_2", ... (labels 2, 3, ..., by decreasing size) and no
 * unlabelled cloud; up, unit and source are kept.
 * \throws SceneError if the scene has no unlabelled cloud or the segmentation finds no plane or
 * no object on it. */
Scene segmentUnlabelledScene(const Scene& scene);

/** As above with a configured segmenter (its input is replaced by the scene's cloud). */
Scene segmentUnlabelledScene(const Scene& scene, TabletopSegmentation<pcl::PointXYZ> segmenter);

} // namespace ibs
} // namespace pcl
