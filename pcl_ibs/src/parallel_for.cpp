#include <pcl/ibs/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace pcl {
namespace ibs {

unsigned effectiveThreads(unsigned requested) {
  if (requested > 0)
    return requested;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw > 0 ? hw : 1;
}

void parallelFor(std::size_t n, unsigned threads, const std::function<void(std::size_t)>& job) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (std::size_t i; !failed && (i = next++) < n;) {
      try {
        job(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error)
          error = std::current_exception();
        failed = true;
      }
    }
  };
  const std::size_t count = std::min<std::size_t>(n, effectiveThreads(threads));
  if (count <= 1) {
    worker();
  } else {
    std::vector<std::thread> pool;
    try {
      for (std::size_t t = 0; t < count; ++t)
        pool.emplace_back(worker);
    } catch (...) { // no more threads: the ones running finish the jobs, or stop on the error
      if (pool.empty()) {
        failed = true;
        error = std::current_exception();
      }
    }
    for (auto& t : pool)
      t.join();
  }
  if (error)
    std::rethrow_exception(error);
}

} // namespace ibs
} // namespace pcl
