#pragma once
/**
 * \file motion_ibs_stream.h
 * The per-frame IBS and correspondence vectors of thesis ch. 5 kept current while frames
 * arrive one by one (issue 19, item 7).
 *
 * What makes it fast, measured by bench_motion (motion/README.md, "Streaming and speed"):
 * - the Delaunay tetrahedralisation under the IBS is CGAL's (VoronoiEngine::CGAL), which gives
 *   the same IBS as Qhull in general position in a fraction of the time (Qhull was ~85 % of a
 *   frame);
 * - frames are computed by a pool of worker threads, several in flight, and handed out in the
 *   order they were pushed: the throughput of the cores, one frame of latency per worker;
 * - what does not change between frames is made once (MotionIBS: the objects' samples in their
 *   own frames, the body samples in bone coordinates, the dense reference body).
 * - unrefined, what changes little between frames is which body samples face the objects: a
 *   frame's Voronoi diagram is made of the objects' samples and the body samples that generated
 *   the last computed frame's IBS (with their neighbours on the bone), checked and grown until
 *   no left-out sample could generate a polygon (MotionIBS::compute with a guess; `reuse`).
 * What is carried from one frame to the next is only that guess: each frame's IBS polygons are
 * those of MotionIBS::compute from scratch (the check in motion/src/culled_ibs.h).
 * Memory is bounded by the queue (frames in flight) plus the results not yet popped, not by
 * the frames streamed.
 */
#include <pcl/ibs/motion/motion_ibs.h>

#include <condition_variable>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace pcl {
namespace ibs {

struct MotionIBSStreamParameters {
  /** The per-frame IBS. Its IBS engine is CGAL here, whatever the environment says. */
  MotionIBSParameters ibs;
  /** Worker threads computing frames (0: every core). */
  unsigned threads = 0;
  /** Frames pushed and not yet computed at most; push waits beyond it (0: 2 x the workers).
   * Computed frames wait until popped: memory is bounded when the caller pops as it pushes. */
  std::size_t queue = 0;
  /** Unrefined: start each frame's diagram from the last computed frame's body_sources. */
  bool reuse = true;
  MotionIBSStreamParameters() { ibs.ibs.engine = VoronoiEngine::CGAL; }
};

/** Takes frames (a clip's frame numbers or joint frames of one's own) one by one and gives
 * their FrameIBS in the same order. push and pop are meant for one producer thread. */
class MotionIBSStream {
public:
  using Ptr = std::shared_ptr<MotionIBSStream>;

  /** \throws what MotionIBS's constructor throws; std::invalid_argument for bad parameters. */
  MotionIBSStream(std::shared_ptr<const Clip> clip, BodyModel::ConstPtr body,
                  const MotionIBSStreamParameters& params = {});
  /** A stream over an existing MotionIBS (its parameters, its engine). */
  explicit MotionIBSStream(MotionIBS::ConstPtr ibs, unsigned threads = 0, std::size_t queue = 0,
                           bool reuse = true);
  /** Waits for the frames in flight and stops the workers. */
  ~MotionIBSStream();
  MotionIBSStream(const MotionIBSStream&) = delete;
  MotionIBSStream& operator=(const MotionIBSStream&) = delete;

  /** Queues a frame of the clip; waits while `queue` frames are being computed. */
  void push(std::size_t frame);
  /** Queues a pose (joint frames in metres, z up); \a object_frame places tracked objects. */
  void push(const JointFrames& frames, std::size_t object_frame);
  /** The oldest queued frame's result, waiting for it; false when nothing is queued.
   * \throws std::runtime_error (one line) if that frame's IBS could not be computed. */
  bool pop(FrameIBS& out);
  /** Frames pushed and not yet popped. */
  std::size_t pending() const;
  /** The last frame popped: the current IBS and V (empty before the first pop). */
  const FrameIBS& current() const { return current_; }
  const MotionIBS& motionIBS() const { return *ibs_; }
  unsigned threads() const { return static_cast<unsigned>(workers_.size()); }

private:
  struct Job {
    JointFrames frames;
    std::size_t object_frame = 0;
    bool taken = false, done = false;
    FrameIBS result;
    std::exception_ptr error;
  };
  void start(unsigned threads, std::size_t queue, bool reuse);
  void work();

  MotionIBS::ConstPtr ibs_;
  std::size_t capacity_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::shared_ptr<Job>> jobs_; // in push order; the front is popped next
  bool stopping_ = false;
  bool reuse_ = true;
  /** The last computed frame's body_sources (the next frame's guess). */
  std::shared_ptr<const std::vector<std::uint32_t>> guess_;
  std::vector<std::thread> workers_;
  FrameIBS current_;
};

} // namespace ibs
} // namespace pcl
