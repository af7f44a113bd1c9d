#pragma once
/**
 * \file keyframes.h
 * Keyframes of a clip by the farthest-point strategy on d_multi (thesis 5.4.1).
 *
 * The thesis: "The first two keyframes are the two frames with the maximum distance. To add
 * another keyframe, we use the farthest point strategy, which is finding the frame farthest ...
 * from existing keyframes. If this distance is greater than a threshold, it is chosen as a
 * keyframe. This process comes to an end when no more frame can be added" (threshold 0.15, the
 * distance eq. 5.2). Read here as:
 *
 * - the distance of a frame from the keyframes is its distance to the nearest keyframe (the
 *   farthest-point strategy's meaning);
 * - "greater than" is strict, and holds for the first pair too: if no two frames are more than
 *   the threshold apart the clip is one keyframe, the earlier frame of the farthest pair (the
 *   thesis does not say; keeping the pair anyway would give two keyframes closer than the
 *   threshold, which the rule refuses to every later one);
 * - ties go to the earlier frame (the farthest pair: the first in (i, j) order);
 * - the keyframes are returned in time order, the order DTW needs, and the order they were
 *   chosen in beside it.
 *
 * So every frame is within the threshold of some keyframe, and no two keyframes are within it of
 * each other. Each chosen frame is no farther from the others than the one before (the farthest
 * distance only falls as keyframes are added), so the choice is the same for every threshold up
 * to where it stops: a smaller threshold gives the same keyframes and more.
 */
#include <pcl/ibs/motion/clip_description.h>
#include <pcl/ibs/motion/motion_ibs.h>

#include <functional>
#include <vector>

namespace pcl {
namespace ibs {

struct KeyframeParameters {
  /** A frame farther than this (d_multi) from every keyframe becomes one (thesis: 0.15). */
  double threshold = 0.15;
  /** The w_r of d_multi (eq. 5.2). */
  MultiDistanceParameters multi;
  /** Keep both frames of the farthest pair whatever their distance (two distinct frames), as
   * the thesis words it: "the first two keyframes are the two frames with the maximum
   * distance"; the later ones still need the threshold. Off (the earlier reading: the pair
   * too must be farther apart than the threshold, so a clip whose frames all lie within it is
   * one keyframe) so that the figures made with it stand. Issue 19, motion36: at 0.15 most
   * generated clips were one keyframe, the standing start two classes share; with the pair a
   * clip's end (the object held or left) is compared too (motion/README.md). */
  bool keep_pair = false;
};

struct KeyframeSelection {
  /** The keyframes, indices into the frames given, in time order. */
  std::vector<std::size_t> indices;
  /** The same in the order they were chosen (the farthest pair first). */
  std::vector<std::size_t> chosen;
  /** Per entry of chosen: its distance from the keyframes chosen before it (the first two: the
   * pair's distance; a lone keyframe: the farthest pair's, which did not pass the threshold).
   * Not increasing. */
  std::vector<double> distance;
  /** The largest distance of any frame from its nearest keyframe (<= the threshold). */
  double coverage = 0.0;
};

/** Farthest-point keyframes of \a count frames whose pairwise distance is \a distance (called
 * with i < j; O(count^2) calls, no table is kept). Empty for no frame. \a keep_pair:
 * KeyframeParameters::keep_pair.
 * \throws std::invalid_argument for a negative or non-finite threshold, or a distance that is
 * negative or not finite. */
KeyframeSelection selectKeyframes(std::size_t count,
                                  const std::function<double(std::size_t, std::size_t)>& distance,
                                  double threshold, bool keep_pair = false);

/** Keyframes of a clip's described frames (describeClip) by d_multi of their V. */
KeyframeSelection selectKeyframes(const std::vector<FrameDescription>& frames,
                                  const KeyframeParameters& params = {});

/** The same over correspondence vectors (V of FrameIBS or FrameDescription). */
KeyframeSelection selectKeyframes(const std::vector<CorrespondenceVectors>& vectors,
                                  const KeyframeParameters& params = {});

} // namespace ibs
} // namespace pcl
