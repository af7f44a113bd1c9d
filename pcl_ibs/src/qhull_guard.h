#pragma once
// Qhull's error exit for calls after qh_new_qhull. qh_new_qhull catches its own errors with
// setjmp(qh->errexit) and then sets qh->NOerrexit, so an error in any later call
// (qh_vertexneighbors, qh_eachvoronoi, qh_detvridge3, ...) makes qh_errexit call exit(): the
// process ends instead of the IBS reporting a reason. Private to the core library.
#include <libqhull_r/qhull_ra.h>

#include <csetjmp>

namespace pcl {
namespace ibs {
namespace detail {

/**
 * Runs call() with Qhull's error exit armed, as qh_new_qhull does for its own work: false when
 * Qhull raised an error (its message is in qh's error stream). The frames between here and the
 * error are skipped by longjmp, so call() must only call Qhull (and callbacks whose locals need
 * no destructor).
 */
template <typename F>
bool qhullGuarded(qhT* qh, F&& call) {
  qh->NOerrexit = False;
  if (setjmp(qh->errexit) != 0) {
    qh->NOerrexit = True;
    return false;
  }
  call();
  qh->NOerrexit = True;
  return true;
}

} // namespace detail
} // namespace ibs
} // namespace pcl
