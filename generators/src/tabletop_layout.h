#pragma once
// The scene of a simulated tabletop scan (simulated_tabletop_scans.h) built so that who rests on
// whom is known: the table, then groups of objects placed on it by construction (alone, stacked,
// side by side touching, near with a gap), each group apart from the others.
#include "seeded_random.h"

#include <pcl/ibs/generators/simulated_tabletop_scans.h>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {
namespace simulated_scans {

using UnitMesh = SimulatedTabletopScans::UnitMesh;

/** A stack's base box is at least this wide (metres), so that what stands on it fits inside its
 * top 1 cm in; SimulatedTabletopScans::setParameters refuses a max_size below it. */
constexpr float kStackBaseMinSide = 0.12f;

/** The table and the objects; false if fewer than params.min_objects could be placed. */
struct TabletopLayout {
  Eigen::AlignedBox3f top;
  std::vector<pcl::PolygonMesh> table_parts; ///< top, four legs
  std::vector<SimulatedObject> objects;      ///< labels 20 + 10 k
};

/** Draws a layout from r: the table's size, the object count, the groups and their places. */
bool drawLayout(pair_generator::Rng& r, const SimulatedScanParameters& params,
                const std::vector<UnitMesh>& meshes, TabletopLayout& layout);

} // namespace simulated_scans
} // namespace ibs
} // namespace pcl
