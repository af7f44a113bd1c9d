#pragma once
/**
 * \file scene_contexts.h
 * What retrieval compares (thesis 4.3): every object's profile at each depth of the scene's
 * hierarchy, i.e. the relations of its community with the communities it joins.
 *
 * Depths. The thesis defines the level-d profile of o (eq. 4.9) as the relations of o's level-d
 * community with the other communities of that level, while its example (fig. 4.5) and 4.3.2
 * take the local community: at depth 1 the relations of o with the other members of the first
 * community o joins. We follow the example, for every depth: an object's chain of communities
 * is C_1 = {o} and C_{k+1} = the first community strictly larger than C_k (carried-up nodes
 * skipped); the depth-k profile is the set of relations f(C_k, S) for every other community S
 * that joined C_k to make C_{k+1} (the siblings of C_k), where the two share IBS. So depth 1 is
 * s_local's profile (eq. 4.6), and depth k looks one community further out, as in fig. 4.5.
 * An object whose chain is shorter than k has an empty depth-k profile.
 *
 * Each relation f(C, S) is described on the IBS of the whole scene (community_relations.h), of
 * C with respect to S (directed, C the reference).
 *
 * Slivers are left out: a sibling enters the profile only if IBS(C, S) carries at least
 * min_relation_share of C's importance weight W(IBS(C, G \ C)). A table and the box on top of a
 * stack share a few IBS polygons seen past the lower box; described, such a sliver is sampling
 * noise (two samplings of it, in a scene and its copy turned and written in millimetres, had
 * s_sr = 0.20, below unrelated relations), and in the kernel of eq. 4.8 it would count as much
 * as the box's real support. The share is taken from either side (share_either_side): what
 * stands on a desk carries under 5 % of the desk's weight (the floor and the walls take most of
 * it) but most of its own, and with the reference's side alone a desk, a dining table or a
 * bedside table kept no depth-1 relation at all and scored 0 against every object (seed 23:
 * 6 of 171 objects; seed 41: 14 of 183). A sliver is small from both sides.
 */
#include <pcl/ibs/analysis/scene_hierarchy.h>
#include <pcl/ibs/features/relation_descriptor.h>
#include <pcl/ibs/progress.h>
#include <pcl/ibs/scene.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** f(from, to): the relation of community `from` with respect to `to` (labels ascending). */
struct CommunityRelation {
  std::vector<std::uint32_t> from;
  std::vector<std::uint32_t> to;
  RelationDescriptor descriptor;
};

struct ObjectContext {
  std::uint32_t label = 0;
  std::string name;
  /** profile[k]: indices into SceneContexts::relations of the depth-(k + 1) profile. */
  std::vector<std::vector<std::size_t>> profile;
};

/** A scene as retrieval sees it: its hierarchy, the community relations, each object's
 * profiles. Everything a query needs, so an index stores this and never recomputes an IBS. */
struct SceneContexts {
  std::string name; ///< the scene's file name without extension
  Hierarchy hierarchy;
  std::vector<CommunityRelation> relations;
  std::vector<ObjectContext> objects; ///< in the scene's object order
  /** Relations that could not be described (too little importance), left out of profiles. */
  std::size_t undescribed = 0;
};

/** Which relations make an object's depth-1 profile (the deeper depths are always the
 * siblings that joined its community).
 * Siblings: o's relation with each community that joined {o} into its first community (the
 * example of fig. 4.5). Neighbours (the default since issue 18's eighth pass): o's relation
 * with every other object of the scene, one by one, that passes the sliver test
 * (min_relation_share) and shares IBS with it: eq. 4.9 read at level 1, where every community
 * is one object (the leaves); with the default measure it measured higher than Siblings on
 * every seed it was run on
 * (131, 83, 41, 211, 173: +0.04 to +0.10 precision at 50 % recall;
 * docs/hierarchy_and_retrieval.md). Why: the first
 * community an object joins is the one it commits most of its IBS to, so a chair tucked under
 * a dining table, one at a desk and a free one all join the floor and keep one relation, the
 * same for all three, while the table or desk over the chair, which the role is about, is left
 * to depth 2, where the community is most of the room; and an object that joins only at the
 * root (a cup on a plate) is described against the whole room as one community. */
enum class LocalProfile { Siblings, Neighbours };
/** "siblings", "neighbours". */
const char* toString(LocalProfile profile);
/** Inverse of toString (case-insensitive); false for anything else. */
bool parseLocalProfile(const std::string& text, LocalProfile& profile);

struct SceneContextParameters {
  SceneHierarchyParameters hierarchy;
  /** The depth-1 profile (LocalProfile): every neighbour (default) or the siblings. */
  LocalProfile local_profile = LocalProfile::Neighbours;
  /** A sibling S enters C's profile if W(IBS(C, S)) / W(IBS(C, G \ C)) >= this (or, with
   * share_either_side, the same share of S's weight). */
  double min_relation_share = 0.05;
  /** Keep a sibling whose share passes on either side (true) or on C's side only (false). */
  bool share_either_side = true;
  /** Profiles are kept up to this depth (a query's d_depth cannot exceed it). */
  std::size_t max_depth = 4;
  /** Relations described in parallel; 0 = all cores. */
  unsigned threads = 0;
};

/** The chain of communities of `label` (C_1 = {label}, each strictly larger) and, for each
 * C_k but the last, the siblings that joined it into C_{k+1}. */
struct CommunityChain {
  std::vector<std::vector<std::uint32_t>> communities;
  std::vector<std::vector<std::vector<std::uint32_t>>> siblings;
};
CommunityChain communityChain(const Hierarchy& hierarchy, std::uint32_t label);

/**
 * Profiles of every object from a computed hierarchy (its IBS and samples); `name` is stored.
 * Progress: (relations described, relations in all).
 * \throws std::runtime_error (one line) if the hierarchy does not hold the scene's objects.
 */
SceneContexts describeContexts(const Scene& scene, const SceneHierarchyResult& hierarchy,
                               const std::string& name, const SceneContextParameters& params,
                               const ProgressCallback& progress = {});

/** The same from the parts of a computed hierarchy: the scene's IBS and its samples (polygon
 * sample indices refer to them), the interaction matrices and the hierarchy read off them. */
SceneContexts describeContexts(const Scene& scene, const IBSMesh& ibs,
                               const pcl::PointCloud<pcl::PointXYZL>& samples,
                               const SceneInteractions& interactions, const Hierarchy& hierarchy,
                               const std::string& name, const SceneContextParameters& params,
                               const ProgressCallback& progress = {});

/** Scene -> IBS -> hierarchy -> profiles; the name is the scene file's stem. */
SceneContexts describeContexts(const Scene& scene, const SceneContextParameters& params,
                               const ProgressCallback& progress = {});

} // namespace ibs
} // namespace pcl
