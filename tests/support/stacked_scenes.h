#pragma once
/**
 * Procedural multi-object scenes whose contacts are known by construction (what rests on what),
 * for the scene hierarchy and retrieval tests: two tables 3.5 m apart, a stack of two boxes on
 * the first, one box on the second, every resting gap 1 mm.
 */
#include <pcl/ibs/scene.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <set>
#include <utility>

namespace pcl_ibs_test {

/** Labels of twoTablesWithStacks: 1 table_a, 2 box_a1 (on table_a), 3 box_a2 (on box_a1),
 * 4 table_b, 5 box_b1 (on table_b). */
pcl::ibs::Scene twoTablesWithStacks(float file_units_per_metre = 1.f, float yaw_radians = 0.f);

/** A box's sides and top as a cloud at 2 mm (no bottom: a camera above does not see it). */
pcl::ibs::SceneObject seenBox(std::uint32_t label, const Eigen::Vector3f& lo,
                              const Eigen::Vector3f& hi);

/** Turns every object's cloud and the scene's up by \p turn (the same scene seen turned). */
void turnScene(pcl::ibs::Scene& scene, const Eigen::Affine3f& turn);

/** The pairs (lower label first) that rest on each other in twoTablesWithStacks. */
std::set<std::pair<std::uint32_t, std::uint32_t>> twoTablesResting();

} // namespace pcl_ibs_test
