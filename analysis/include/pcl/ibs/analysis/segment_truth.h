#pragma once
/**
 * \file segment_truth.h
 * The truth of a scan's own segmentation, from a labelled copy of the same scan: which segment
 * of an unlabelled scan (TabletopSegmentation, as `classify scans` and `pcl_ibs segment` make
 * them) is which labelled object, by the labels of its points (the same pixels, matched by their
 * coordinates), and so which segment rests on which. What scores the unlabelled path of the
 * simulated scans (scripts/simulated_scans.sh) the way blind_scans.sh scores PCL's scans.
 *
 * A segment is the object most of its points are (0: the floor or no object: not an object);
 * of the segments of one object, the largest is it and the others are fragments. Strict truth:
 * a segment that is not an object or a fragment rests on nothing (a support claim on it is
 * false), as data/scans/blind_support_labels.json scores segmentation errors; errors excluded:
 * every pair with such a segment is uncertain (left out). A true relation whose object has no
 * segment of its own (merged into another's, or not found) is lost: no method can claim it.
 */
#include <pcl/ibs/analysis/scene_preparation.h>
#include <pcl/ibs/scene.h>
#include <pcl/ibs/scene_io.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief The segments of one scan against its labelled objects. */
struct SegmentTruth {
  /** Segment label -> the labelled object it is (0: none, not an object). */
  std::map<std::uint32_t, std::uint32_t> object_of;
  /** Labelled object -> its segment (the largest of those that are it). */
  std::map<std::uint32_t, std::uint32_t> segment_of;
  std::vector<std::uint32_t> fragments;   ///< segments of an object another segment is
  std::vector<std::uint32_t> not_objects; ///< segments mostly floor or no object
  /** [X, Y] between segments: X rests on Y. */
  std::vector<std::array<std::uint32_t, 2>> rests_on;
  /** True relations lost: an object of the pair has no segment because its points are mostly
   * in another object's segment (merged), or because no segment holds most of them (missed). */
  std::size_t lost_merged = 0, lost_missed = 0;
  /** The lost relations themselves, in the labelled objects' labels. */
  std::vector<std::array<std::uint32_t, 2>> lost;
};

/** \brief Maps a segmented scan onto a labelled copy of it.
 * \param[in] segmented the unlabelled scan as prepared (its objects the segments)
 * \param[in] labelled the same scan with labels (loadOrganizedScan, the same unit)
 * \param[in] truth the labelled objects' relations, [X, Y]: X rests on Y
 * \return the segments' truth.
 * \throws std::runtime_error (one line) if a segment's point is no pixel of the labelled scan
 * (the two are not the same scan). */
SegmentTruth segmentTruth(const Scene& segmented, const OrganizedScan& labelled,
                          const std::vector<std::array<std::uint32_t, 2>>& truth);

/** \brief The scan's entry in the form readSupportLabels reads (scan_evaluation.h):
 * {"rests_on": [[X, Y], ...], "uncertain": [...] (errors excluded only), "segments": the map
 * and the lost relations, for the record}.
 * \param[in] t the segments' truth
 * \param[in] errors_excluded pairs with a fragment or a non-object segment listed uncertain */
nlohmann::json segmentTruthJson(const SegmentTruth& t, bool errors_excluded);

/** \brief One scan of segmentSimulatedScans. */
struct SegmentTruthSummary {
  std::string scan;
  std::size_t segments = 0, objects = 0; ///< the scan's segments; its labelled objects (table too)
  SegmentTruth truth;
  /** Why the pipeline refused the unlabelled scan (SceneError), empty if it did not: then
   * every relation is lost (missed) and the scan is in the files' "refused", not "scans". */
  std::string refused;
};

/** \brief The unlabelled path's truth of a simulated scan folder (writeSimulatedScans,
 * generators/simulated_tabletop_scans.h): every DIR/unlabelled/ID.pcd segmented as `classify
 * scans` segments it (loadPreparedScene, default preparation), mapped onto DIR/labelled/ID.pcd
 * (label scheme mOSD) and DIR/truth.json; writes DIR/unlabelled/truth.json (strict) and
 * DIR/unlabelled/truth_errors_excluded.json, the form `classify scans --labels` reads (a scan
 * the pipeline refuses is listed under "refused" with the reason, for classify scans to skip).
 * \param[in] dir the folder
 * \param[in] preparation how each unlabelled scan is prepared: as `classify scans` will be
 * given it (split_touching: `--split-touching`)
 * \param[in] progress called after each scan with its summary (may be empty)
 * \return every scan's summary.
 * \throws SceneError / std::runtime_error (one line) on a missing or unreadable file. */
std::vector<SegmentTruthSummary>
writeSegmentTruths(const std::string& dir, const ScenePreparationParameters& preparation,
                   const std::function<void(const SegmentTruthSummary&)>& progress = {});
/** \brief writeSegmentTruths with the default preparation (the Euclidean clusters unsplit). */
std::vector<SegmentTruthSummary>
writeSegmentTruths(const std::string& dir,
                   const std::function<void(const SegmentTruthSummary&)>& progress = {});

} // namespace ibs
} // namespace pcl
