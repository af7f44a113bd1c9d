#include "mpi_world.h"

// The C API only: without these, mpi.h in a C++ file pulls in the deprecated C++ bindings, which
// need libmpi_cxx (MPI::MPI_C does not link it).
#define OMPI_SKIP_MPICXX 1
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>

#include <chrono>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>
#include <thread>

namespace pcl_ibs_cli {

bool MpiWorld::launchedByMpirun() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr;
}

MpiWorld::MpiWorld() {
  if (!launchedByMpirun())
    return;
  if (MPI_Init(nullptr, nullptr) != MPI_SUCCESS)
    throw std::runtime_error("MPI_Init failed");
  initialised_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiWorld::~MpiWorld() {
  if (initialised_)
    MPI_Finalize();
}

void MpiWorld::broadcast(std::string& bytes) const {
  if (!initialised_)
    return;
  unsigned long long n = bytes.size();
  MPI_Bcast(&n, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  bytes.resize(n);
  MPI_Bcast(bytes.data(), static_cast<int>(n), MPI_CHAR, 0, MPI_COMM_WORLD);
}

void MpiWorld::send(int to, const std::string& bytes) const {
  if (bytes.size() > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw std::runtime_error("an MPI message of " + std::to_string(bytes.size()) +
                             " bytes is too long");
  MPI_Send(bytes.data(), static_cast<int>(bytes.size()), MPI_CHAR, to, 0, MPI_COMM_WORLD);
}

bool MpiWorld::receive(std::string& bytes, int& from, bool wait) const {
  MPI_Status status;
  // Open MPI's blocking probe spins a core at 100 %: on a host whose cores the ranks share that
  // core is taken from the workers. Poll instead, and sleep between polls.
  for (int pending = 0;;) {
    MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &pending, &status);
    if (pending)
      break;
    if (!wait)
      return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  int n = 0;
  MPI_Get_count(&status, MPI_CHAR, &n);
  bytes.resize(static_cast<std::size_t>(n));
  from = status.MPI_SOURCE;
  MPI_Recv(bytes.data(), n, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return true;
}

} // namespace pcl_ibs_cli
