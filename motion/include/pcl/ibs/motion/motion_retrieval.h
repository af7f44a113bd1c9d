#pragma once
/**
 * \file motion_retrieval.h
 * Retrieval of interaction clips (thesis 5.5.3): every clip of a folder is described once
 * (describeClip on evenly spaced frames, keyframes by selectKeyframes) and the description cached
 * beside the clips, so a query or an evaluation costs DTW alone; clips are ranked by
 * motionDistance under a FrameMeasure (MULTI+PFH, the thesis's, or the baselines PFH and
 * POS+OBJ), and the ranking is scored against the clips' classes (the clip files' "class",
 * ground truth the measures never read): interpolated precision-recall per class and average
 * precision per query, as the project's relation retrieval scores roles (retrieval_evaluation.h).
 */
#include <pcl/ibs/motion/body_model.h>
#include <pcl/ibs/motion/clip_description.h>
#include <pcl/ibs/motion/keyframes.h>
#include <pcl/ibs/motion/motion_distance.h>
#include <pcl/ibs/motion/motion_ibs.h>

#include <Eigen/Core>

#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace pcl {
namespace ibs {

/** How a clip is described for retrieval. */
struct ClipRetrievalDescription {
  BodyModelParameters body;
  MotionIBSParameters ibs;
  KeyframeParameters keyframes;
  /** Frames described per clip, evenly spaced from the first to the last (a clip's interaction
   * spans it; the keyframes are chosen among them). */
  std::size_t frames_per_clip = 12;
  /** Threads over frames (0: every core). */
  unsigned threads = 0;

  /** Lighter than describe's defaults, so that a set of clips is described in minutes: 2,000
   * body and 500 object samples, no refinement (the plain Voronoi IBS of the samples). */
  ClipRetrievalDescription() {
    body.samples = 2000;
    ibs.object_samples = 500;
    ibs.ibs.max_refinement_rounds = 0;
  }
};

/** A clip as retrieval sees it. */
struct DescribedClip {
  /** The clip file's name (relative to the database folder). */
  std::string clip;
  /** Its "class" (evaluation only; may be empty). */
  std::string label;
  std::vector<FrameDescription> frames;
  /** Keyframes: indices into frames, in time order. */
  std::vector<std::size_t> keyframes;
};

/** Describes one clip file. \throws ClipError, std::runtime_error (one line) as loadClip and
 * describeClip do. */
DescribedClip describeClipForRetrieval(const std::string& clip_path,
                                       const ClipRetrievalDescription& params);

/** \brief The description of a query clip: its cached one when the file is a clip of the
 * database's folder (so retrieveClips leaves it out of its own results), else described now
 * and named by its path (never left out).
 * \param[in] query_path the query clip file
 * \param[in] folder the database's folder
 * \param[in] database the database (loadClipDatabase of folder)
 * \param[in] params how the database was described
 * \return the query's description.
 * \throws ClipError, std::runtime_error (one line) as describeClipForRetrieval. */
DescribedClip describeQueryClip(const std::string& query_path, const std::string& folder,
                                const std::vector<DescribedClip>& database,
                                const ClipRetrievalDescription& params);

/** The cache file of a clip: FOLDER/descriptions/NAME.json. */
std::string descriptionCachePath(const std::string& folder, const std::string& clip_name);

/** Writes / reads a description (the frames' V, "pfh", "pos_obj", the keyframes, and the
 * parameters it was made with as a string key). readClipDescription returns false if the file
 * is missing or was made with other parameters (\a key), true when \a out was read.
 * \throws std::runtime_error (one line) for a file that exists with that key but is malformed. */
void writeClipDescription(const DescribedClip& clip, const std::string& key,
                          const std::string& path);
bool readClipDescription(const std::string& path, const std::string& key, DescribedClip& out);
/** The cache key of the parameters (every number that changes a description). */
std::string descriptionKey(const ClipRetrievalDescription& params);

/** Every clip file of \a folder (NAME.json holding a "skeleton", in name order), described or
 * read from its cache, the cache written for the new ones. \a progress: clips done, total.
 * \throws std::runtime_error (one line) if the folder holds no clip, or what a clip's
 * description throws (naming it). */
std::vector<DescribedClip>
loadClipDatabase(const std::string& folder, const ClipRetrievalDescription& params,
                 const std::function<void(std::size_t, std::size_t)>& progress = {});

struct ClipMatch {
  std::size_t index = 0; ///< into the database
  double distance = 0.0;
};

/** The database ranked by distance from \a query, best first (ties by database order); a
 * database clip with the query's file name is left out (the query itself). */
std::vector<ClipMatch> retrieveClips(const DescribedClip& query,
                                     const std::vector<DescribedClip>& database,
                                     const MotionDistanceParameters& params = {});

/** The symmetric matrix of clip distances (0 on the diagonal), computed in parallel. */
Eigen::MatrixXd clipDistanceMatrix(const std::vector<DescribedClip>& database,
                                   const MotionDistanceParameters& params = {},
                                   unsigned threads = 0);

/** One class's retrieval under a measure: every clip of it queries all others. */
struct ClassRetrieval {
  std::string label;
  std::size_t queries = 0;
  /** Mean interpolated precision at recall 0, 0.05, ..., 1. */
  std::vector<double> curve;
  /** Mean average precision of its queries. */
  double mean_ap = 0.0;
};

struct RetrievalScores {
  std::vector<ClassRetrieval> classes;
  /** Average precision of every query (database order; clips without a class: NaN). */
  std::vector<double> average_precision;
  /** Mean over the queries with a class. */
  double mean_ap = 0.0;
  /** A 95 % bootstrap interval of mean_ap: queries resampled with replacement (2000 draws,
   * seeded), the 2.5 and 97.5 percentiles. */
  std::pair<double, double> interval{0.0, 0.0};
};

/** Scores a distance matrix against the clips' classes (a class needs two clips). */
RetrievalScores scoreClipRetrieval(const Eigen::MatrixXd& distances,
                                   const std::vector<std::string>& labels, unsigned seed = 1);

} // namespace ibs
} // namespace pcl
