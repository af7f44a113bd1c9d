#pragma once
/**
 * \file community_relations.h
 * The relation of one community (a set of objects) with respect to another, read off the IBS of
 * the whole scene (thesis 3.2, 4.3.3): IBS(g_x, g_y) is the union of IBS(i, j) over i in g_x,
 * j in g_y, so no new Voronoi diagram is needed.
 *
 * How: the scene's IBS and samples are relabelled, every object of g_x becoming object 1 and of
 * g_y object 2, the other objects' samples dropped (the rest renumbered) and the polygons of
 * IBS(g_x, g_y) kept. That is a two-object IBS of the same geometry, which describeRelation
 * (relation_extraction.h) describes like any pair: importance samples weighed against the two
 * communities' own diagonal (D of eq. 3.3, as for a pair described alone), PFH shape,
 * direction, distance, the Betti numbers of the union (the complement regions of the scene's
 * IBS are kept, so they stay right), DIS; plus the box baselines of the two communities' samples.
 * For single objects it is the pair's relation in the context of the scene (a third object
 * takes its part of the pair's bisector), unlike describeScenePair, which isolates the pair.
 */
#include <pcl/ibs/analysis/relation_extraction.h>
#include <pcl/ibs/features/relation_descriptor.h>
#include <pcl/ibs/ibs_mesh.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <vector>

namespace pcl {
namespace ibs {

/** IBS(g_x, g_y) as a two-object IBS (g_x = label 1, g_y = label 2, only their samples). */
struct CommunityIBS {
  std::shared_ptr<const IBSMesh> ibs;
  pcl::PointCloud<pcl::PointXYZL>::Ptr samples;
};

/** \throws std::runtime_error if a community is empty or the two overlap. The result has no
 * polygon when they share no IBS. */
CommunityIBS communityIBS(const IBSMesh& ibs, const pcl::PointCloud<pcl::PointXYZL>& samples,
                          const std::vector<std::uint32_t>& from,
                          const std::vector<std::uint32_t>& to);

/** True if some object of `from` shares IBS with some object of `to`. */
bool shareIBS(const IBSMesh& ibs, const std::vector<std::uint32_t>& from,
              const std::vector<std::uint32_t>& to);

/** The descriptor of community `from` with respect to `to` (reference 1, other 2), with the
 * BOX and DISN baselines of their samples filled in (left empty where they cannot be computed,
 * e.g. BOX of a community flat along up).
 * \throws std::runtime_error (one line) as describeRelation does. */
RelationDescriptor describeCommunities(const IBSMesh& ibs,
                                       const pcl::PointCloud<pcl::PointXYZL>& samples,
                                       const std::vector<std::uint32_t>& from,
                                       const std::vector<std::uint32_t>& to,
                                       const Eigen::Vector3f& up, const RelationParameters& params);

} // namespace ibs
} // namespace pcl
