#pragma once
// Small procedural box scenes written to disk (JSON + one .obj per object), for the retrieval
// index tests: a table slab with boxes resting on it (1 mm gaps), varied by `variant`, quick to
// describe with few samples.
#include <pcl/ibs/analysis/scene_contexts.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

namespace pcl_ibs_test {

/** Writes `dir`/`name`.json and its meshes `dir`/`name`_<object>.obj; returns the JSON path.
 * Objects: table, box_a (on the table), box_b (on box_a), and for odd variants box_c (on the
 * table beside them). */
std::string writeBoxScene(const std::filesystem::path& dir, const std::string& name, int variant);

/** Parameters that describe such a scene in well under a second: `samples` per object, one
 * refinement round, one thread. */
pcl::ibs::SceneContextParameters quickContextParameters(std::size_t samples = 300);

/** Field-by-field equality of two SceneContexts (descriptor floats compared bit for bit, so NaN
 * equals NaN) as a gtest assertion naming the first difference. */
::testing::AssertionResult sameContexts(const pcl::ibs::SceneContexts& a,
                                        const pcl::ibs::SceneContexts& b);

} // namespace pcl_ibs_test
