#pragma once
/**
 * \file retrieval_evaluation.h
 * How well a retrieval measure finds objects of the same role (thesis 4.3.4): every object of a
 * role queries all other objects of the database, its ranked list is scored against the role
 * (relevant = same role), and the precision-recall curves of a role's queries are averaged.
 *
 * Precision at recall r is the interpolated precision (the largest precision at any recall >= r,
 * the usual convention, so a curve never rises with recall); the thesis quotes precision at 50 %
 * recall. The roles come from a ground-truth file the method never reads.
 */
#include <pcl/ibs/analysis/relation_retrieval.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace ibs {

/** Precision and recall after each rank of one query's ranked list (relevant[k]: is the k-th
 * result relevant), out of `relevant_total` relevant objects in the database. */
struct PrecisionRecall {
  std::vector<double> precision;
  std::vector<double> recall;
};
PrecisionRecall precisionRecall(const std::vector<bool>& relevant, std::size_t relevant_total);

/** Interpolated precision at the given recall (0 if the list never reaches it). */
double precisionAtRecall(const PrecisionRecall& pr, double recall);

/** The interpolated curve at recall 0, 0.05, ..., 1 (21 points). */
std::vector<double> interpolatedCurve(const PrecisionRecall& pr);

/** One role's result under one measure. */
struct RoleRetrieval {
  std::string role;
  std::size_t queries = 0;        ///< objects of this role (each one query)
  std::vector<double> curve;      ///< mean interpolated curve over the queries (21 points)
  double precision_at_half = 0.0; ///< mean over the queries of precision at 50 % recall
  std::vector<double> per_query;  ///< precision at 50 % recall of each query
  /** The query objects of per_query, in its order: (scene name, object name). Which queries
   * one measure gets right and another wrong is read off these. */
  std::vector<std::pair<std::string, std::string>> query_objects;
};

/** roles[scene name][object name] = role. Objects without a role are retrieved (they compete)
 * but never queried; a role needs at least two objects to be evaluated. */
using RoleTable = std::map<std::string, std::map<std::string, std::string>>;

/** The roles file of `pcl_ibs dataset scenes` ({"scenes": {scene: {object: role}}}).
 * \throws std::runtime_error (one line naming the file) if it cannot be read or has no
 * "scenes" object of objects of strings. */
RoleTable readRoleTable(const std::string& path);

/** The role of object `object` of scene `scene` ("" when it has none). */
std::string roleOf(const RoleTable& roles, const std::string& scene, const std::string& object);

/** One query and its best results. */
struct RetrievalQueryResults {
  bool found = false;                   ///< the role has an object in the database
  std::size_t scene = 0, object = 0;    ///< the query: indices into the database
  std::vector<RetrievalResult> results; ///< best first, at most `top`
};

/** The first object of `role` in database order (scenes, then objects) as the query, and its
 * `top` best results (the pictured queries of thesis 4.3.4). */
RetrievalQueryResults firstQueryOfRole(const std::vector<SceneContexts>& database,
                                       const RoleTable& roles, const std::string& role,
                                       const RetrievalParameters& params, std::size_t top);

/** Every role with at least two objects, evaluated over the database with the parameters. */
std::vector<RoleRetrieval> evaluateRetrieval(const std::vector<SceneContexts>& database,
                                             const RoleTable& roles,
                                             const RetrievalParameters& params);

/** The mean of the roles' precision_at_half (each role weighs the same). */
double meanPrecisionAtHalf(const std::vector<RoleRetrieval>& roles);

/** A 95 % interval of the mean of the roles' precision_at_half: the roles resampled with
 * replacement (2000 bootstrap draws, seeded), its 2.5 and 97.5 percentiles. */
std::pair<double, double> meanPrecisionInterval(const std::vector<RoleRetrieval>& roles,
                                                unsigned seed = 1);

} // namespace ibs
} // namespace pcl
