#include <pcl/ibs/motion/motion_ibs_stream.h>
#include <pcl/ibs/parallel_for.h>

#include <stdexcept>

namespace pcl {
namespace ibs {

MotionIBSStream::MotionIBSStream(std::shared_ptr<const Clip> clip, BodyModel::ConstPtr body,
                                 const MotionIBSStreamParameters& params)
    : ibs_(std::make_shared<const MotionIBS>(std::move(clip), std::move(body), params.ibs)) {
  start(params.threads, params.queue, params.reuse);
}

MotionIBSStream::MotionIBSStream(MotionIBS::ConstPtr ibs, unsigned threads, std::size_t queue,
                                 bool reuse)
    : ibs_(std::move(ibs)) {
  if (!ibs_)
    throw std::invalid_argument("motion IBS stream: no MotionIBS");
  start(threads, queue, reuse);
}

void MotionIBSStream::start(unsigned threads, std::size_t queue, bool reuse) {
  reuse_ = reuse;
  const unsigned n = effectiveThreads(threads);
  // At least one frame per worker in flight, else workers wait for the producer; more only
  // evens out frames of different cost.
  capacity_ = queue > 0 ? std::max<std::size_t>(queue, 1) : 2 * static_cast<std::size_t>(n);
  for (unsigned i = 0; i < n; ++i)
    workers_.emplace_back([this] { work(); });
}

MotionIBSStream::~MotionIBSStream() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (auto& t : workers_)
    t.join();
}

void MotionIBSStream::work() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    std::shared_ptr<Job> job;
    changed_.wait(lock, [&] {
      if (stopping_)
        return true;
      for (const auto& j : jobs_)
        if (!j->taken)
          return true;
      return false;
    });
    if (stopping_) // frames not started are dropped; those started finish before the join
      return;
    for (const auto& j : jobs_)
      if (!j->taken) {
        job = j;
        break;
      }
    job->taken = true;
    const auto guess = reuse_ ? guess_ : nullptr;
    lock.unlock();
    try {
      static const std::vector<std::uint32_t> kNone;
      if (job->frames.empty())
        jointFrames(ibs_->clip().motion, job->object_frame, ibs_->clip().pose, job->frames);
      job->result = ibs_->compute(job->frames, job->object_frame, guess ? *guess : kNone);
    } catch (...) {
      job->error = std::current_exception();
    }
    lock.lock();
    if (!job->error && reuse_) // the newest finished frame; any frame is a correct guess
      guess_ = std::make_shared<const std::vector<std::uint32_t>>(job->result.body_sources);
    job->done = true;
    changed_.notify_all();
  }
}

void MotionIBSStream::push(std::size_t frame) {
  push(JointFrames(), frame);
}

void MotionIBSStream::push(const JointFrames& frames, std::size_t object_frame) {
  auto job = std::make_shared<Job>();
  job->frames = frames; // empty: the clip's own frame object_frame
  job->object_frame = object_frame;
  std::unique_lock<std::mutex> lock(mutex_);
  // Waits for computing, never for the caller's pop (one thread pushes and pops): finished
  // frames wait in the queue until popped.
  changed_.wait(lock, [&] {
    std::size_t unfinished = 0;
    for (const auto& j : jobs_)
      unfinished += !j->done;
    return unfinished < capacity_;
  });
  jobs_.push_back(std::move(job));
  changed_.notify_all();
}

bool MotionIBSStream::pop(FrameIBS& out) {
  std::unique_lock<std::mutex> lock(mutex_);
  if (jobs_.empty())
    return false;
  const std::shared_ptr<Job> job = jobs_.front();
  changed_.wait(lock, [&] { return job->done; });
  jobs_.pop_front();
  lock.unlock();
  if (job->error)
    std::rethrow_exception(job->error);
  current_ = std::move(job->result);
  out = current_;
  return true;
}

std::size_t MotionIBSStream::pending() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return jobs_.size();
}

} // namespace ibs
} // namespace pcl
