#pragma once
/**
 * \file retrieval_query.h
 * One retrieval query answered from an index's profiles (thesis 4.3): the query object found
 * by its scene's and its own name, its ranking (retrieve), and the answer as `pcl_ibs query`
 * writes it, so a library user asks the index the same way.
 */
#include <pcl/ibs/analysis/relation_retrieval.h>
#include <pcl/ibs/analysis/scene_contexts.h>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief The query object of a database by name.
 * \param[in] database the index's profiles (SceneIndex::loadAll)
 * \param[in] scene_name the query's scene (its file name without extension)
 * \param[in] object_name the query object's name in it
 * \param[in] index_path the index's file, for the error line
 * \return (scene, object) indices into the database
 * \throws std::runtime_error "index 'P' has no scene 'S' (it has: ...)" or "scene 'S' has no
 * object 'O' (it has: ...)" */
std::pair<std::size_t, std::size_t> findIndexedObject(const std::vector<SceneContexts>& database,
                                                      const std::string& scene_name,
                                                      const std::string& object_name,
                                                      const std::string& index_path);

/** \brief A query's answer as `pcl_ibs query` writes it.
 * \param[in] database the index's profiles
 * \param[in] scene the query's scene (index into database)
 * \param[in] object the query object (index into its scene's objects)
 * \param[in] params the measure and depth the results were ranked by
 * \param[in] results retrieve's ranking
 * \return {query: {scene, object}, measure, depth, results: [{scene, object, score}]} */
nlohmann::json retrievalAnswerJson(const std::vector<SceneContexts>& database, std::size_t scene,
                                   std::size_t object, const RetrievalParameters& params,
                                   const std::vector<RetrievalResult>& results);

} // namespace ibs
} // namespace pcl
