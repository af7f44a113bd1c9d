#pragma once
/**
 * \file pair_dataset.h
 * A seeded, reproducible generator of labelled object pairs for the 16 pairwise relationship
 * classes of the thesis (table 4.1, section 4.1.1), built from the procedural primitives of
 * pcl/ibs/primitives.h with ground truth known by construction.
 *
 * Object "a" (label 1) is the reference object, "b" (label 2) the other one; the class says what
 * a is to b ("a enclosed_by b"). Directed classes come in pairs: class 2k is class 2k-1 with the
 * same two meshes and a/b swapped (not 5 `interlocked` and 6 `side_by_side_similar`, which are
 * symmetric). Classes 1-5 are the complex relations (non-zero Betti numbers of the IBS), 6-16 the
 * simple ones. Meshes are in the scene frame (z up, metres); objects never interpenetrate and
 * resting contacts keep a gap of 0.5-2 % of the resting object's size, so the IBS is defined.
 *
 * The same shape families (boxes, cylinders, spheres, tori, tubes, open cups, table- and
 * chair-like shapes, closed box shells, bar cages) appear in several classes, so a class cannot
 * be told by its objects alone, only by their arrangement.
 */
#include <pcl/ibs/progress.h>
#include <pcl/ibs/scene.h>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief One labelled pair of the relation data set (thesis 4.1.1). */
struct PairSample {
  /** Unique within a dataset, also the scene file stem ("pair_00042"). */
  std::string id;
  /** 1..16, thesis table 4.1. */
  int class_id = 0;
  /** relationClassNames()[class_id - 1]. */
  std::string class_name;
  /** Objects "a" (label 1) and "b" (label 2), both meshes. */
  pcl::ibs::Scene scene;
  /** Class 1-5 (a complex relation: b1 or b2 of the IBS non-zero). */
  bool complex = false;
  /** The seed of the generatePairDataset call that made it (index.json records it, so a test
   * set can be checked to come from a seed the training set did not use). */
  unsigned seed = 0;
  /** Pairs that must stay on one side of every split (a pair and its mirrored twin, a
   * hard-negative group). Empty: the pair is a group of its own (the thesis generator). */
  std::string group;
  /** Where the pair's shapes come from ("primitive", or the real-mesh folder: "classic",
   * "household", "furniture", "hanging"), and its size factor: what an out-of-distribution split
   * divides by. Empty / 0 when the generator does not record them. */
  std::string family;
  float scale = 0.f; ///< see family
  /** Where object a comes from: "primitive", or the real mesh file as "category/name"
   * ("household/mug"). A split keeps every mesh file on one side (relation_benchmark.h). Empty
   * when the generator does not record it. */
  std::string source_a;
  std::string source_b; ///< where object b comes from, as source_a
  /** Which hard group's distinctive shape object a is ("cut_torus", "holed_table", "open_box",
   * "closed_box"; built as in the hard groups), empty for any other object: lets a test check
   * that those shapes also occur in plain pairs, under more than one relation. */
  std::string shape_a;
  std::string shape_b; ///< as shape_a, for object b
  /** The hard-negative kind of the pair's group ("lid", "ring", "link", "cutout"), empty for
   * the plain pairs. */
  std::string hard;
};

/** The 16 class names; index 0 is class 1 (`enclosed_by`), index 15 class 16
 * (`partially_contains`). */
const std::vector<std::string>& relationClassNames();

/** The file in a data set folder where the analysis layer caches the pairs' descriptors
 * (dataset_features.h). Part of the folder's layout, so it is named here: writePairDataset
 * removes it when it rewrites a data set, as the cache describes the old pairs. */
inline constexpr const char* kFeatureCacheFile = "features.cache.json";

/**
 * Generate at least `count` labelled pairs, at least `min_complex` of them from classes 1-5
 * (thesis: 1381 pairs, 92 complex). Every class is represented; the complex classes share
 * min_complex evenly (rounded up), classes 6-16 share the rest evenly (rounded up). Mirrored
 * classes have exactly as many pairs as their odd partner. Everything is drawn from one
 * std::mt19937 seeded with `seed` with its raw output only (no std distributions), so a seed
 * gives the same vertex data on every platform.
 */
std::vector<PairSample> generatePairDataset(std::size_t count, unsigned seed,
                                            std::size_t min_complex = 92);

/**
 * Write every sample as `<dir>/<id>.json` (the JSON scene format of scene_io.h) with its meshes
 * `<id>_a.obj` and `<id>_b.obj`, plus `<dir>/index.json` mapping each scene file to its class
 * id, class name and complex flag, and the generator seed. The folder is created if missing. A
 * non-empty folder is only written into when it holds an index.json written by this function (its
 * old pair files and feature cache are then removed first; other files are left alone).
 *
 * progress is called with (pairs written, pairs in all).
 *
 * \throws std::runtime_error (one-line message) if dir is a non-empty folder that is not a
 * previous pair dataset, is not a folder, or a file cannot be written.
 */
void writePairDataset(const std::vector<PairSample>& samples, const std::string& dir,
                      const ProgressCallback& progress = {});

/** The same, recording `generator_name` in index.json ("honest" for honest_pair_dataset.h); the
 * pairs' group, family, scale, hard-negative, source and shape fields are written when set
 * (sources as "sources": [a, b], shapes as "shapes": [a, b]). */
void writePairDataset(const std::vector<PairSample>& samples, const std::string& dir,
                      const std::string& generator_name, const ProgressCallback& progress = {});

/** One pair of a data set's index.json. */
struct PairIndexEntry {
  std::string scene_file; ///< relative to the data set folder ("pair_00042.json")
  std::string id;         ///< PairSample::id
  int class_id = 0;       ///< PairSample::class_id
  std::string class_name; ///< PairSample::class_name
  bool complex = false;   ///< PairSample::complex
  std::string group;      ///< PairSample::group (empty: the pair is its own group)
  std::string family;     ///< PairSample::family
  float scale = 0.f;      ///< PairSample::scale
  std::string hard;       ///< PairSample::hard
  std::string source_a;   ///< PairSample::source_a
  std::string source_b;   ///< PairSample::source_b
  std::string shape_a;    ///< PairSample::shape_a
  std::string shape_b;    ///< PairSample::shape_b
};

/** A data set's index: what writePairDataset records in `<dir>/index.json`. */
struct PairIndex {
  std::vector<PairIndexEntry> pairs; ///< in scene file order
  std::vector<std::string> classes;  ///< class names, index 0 = class 1
  long long seed = -1;               ///< the generator seed, -1 if the index does not say
  std::string generator;             ///< index.json's "generator_name" ("thesis" if absent)
};

/**
 * The index of the data set in `dir`. An index written by hand is accepted as long as it lists
 * pairs with class ids of at least 1 (id, class name and complex flag have defaults: the scene
 * file's stem, empty, false).
 *
 * \throws std::runtime_error (one line) if `dir` holds no readable pair index.
 */
PairIndex readPairIndex(const std::string& dir);

} // namespace ibs
} // namespace pcl
