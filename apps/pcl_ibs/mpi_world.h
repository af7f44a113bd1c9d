#pragma once
// Open MPI for `pcl_ibs index add` under mpirun: initialised only when the process was launched
// by mpirun (OMPI_COMM_WORLD_SIZE set), so plain runs never touch MPI. Byte-string messages.
#include <pcl/ibs/analysis/distributed_index.h>

#include <string>

namespace pcl_ibs_cli {

class MpiWorld : public pcl::ibs::IndexMessaging {
public:
  /** MPI_Init when launched by mpirun; otherwise a world of one rank. */
  MpiWorld();
  /** MPI_Finalize if initialised. */
  ~MpiWorld() override;
  MpiWorld(const MpiWorld&) = delete;
  MpiWorld& operator=(const MpiWorld&) = delete;

  /** True when launched by mpirun (without calling MPI: reads the environment). */
  static bool launchedByMpirun();

  int rank() const override { return rank_; }
  int size() const override { return size_; }

  /** Rank 0's bytes to every rank. */
  void broadcast(std::string& bytes) const override;
  void send(int to, const std::string& bytes) const override;
  /** A message from any rank (its rank in `from`): blocks when `wait`, else returns false if
   * none is pending. */
  bool receive(std::string& bytes, int& from, bool wait) const override;

private:
  bool initialised_ = false;
  int rank_ = 0, size_ = 1;
};

} // namespace pcl_ibs_cli
