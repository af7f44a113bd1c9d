#pragma once
/**
 * \file distributed_index.h
 * An index run shared out over the ranks of a message-passing world (`pcl_ibs index add` under
 * mpirun): rank r prepares the scenes i with i % size == r and sends them to rank 0, which
 * writes each in its own transaction as it arrives (between its own scenes, then waiting for
 * the rest). Workers never open the database, so it need not be on a shared file system. The
 * world is an interface (IndexMessaging), so the library needs no MPI: the command gives it
 * Open MPI's, a test can give it threads.
 */
#include <pcl/ibs/analysis/scene_index.h>

#include <functional>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief What a distributed index run needs of a message-passing world: its ranks, rank 0's
 * bytes to all, and byte strings between two ranks. */
class IndexMessaging {
public:
  virtual ~IndexMessaging() = default;
  /** \brief This process's rank, 0 <= rank < size(). \return the rank */
  virtual int rank() const = 0;
  /** \brief The number of ranks. \return at least 1 */
  virtual int size() const = 0;
  /** \brief Rank 0's `bytes` to every rank (a collective call).
   * \param[in,out] bytes rank 0's bytes; on the others, replaced by them */
  virtual void broadcast(std::string& bytes) const = 0;
  /** \brief Sends bytes to a rank.
   * \param[in] to the rank \param[in] bytes the message */
  virtual void send(int to, const std::string& bytes) const = 0;
  /** \brief A message from any rank.
   * \param[out] bytes the message \param[out] from its sender's rank
   * \param[in] wait block until one arrives; else return false when none is pending
   * \return whether a message was received */
  virtual bool receive(std::string& bytes, int& from, bool wait) const = 0;
};

/** \brief Called on rank 0 with each scene's outcome and the rank that prepared it. */
using RankedOutcomeCallback = std::function<void(const IndexOutcome&, int rank)>;

/** \brief indexScenes over the ranks of `world` (see the file comment); every rank calls it.
 * \param[in] world the ranks
 * \param[in] db the index's file (rank 0 creates or opens it)
 * \param[in] paths the scenes, the same on every rank
 * \param[in] params how they are described
 * \param[in] on_scene rank 0's callback after each scene is written, may be empty
 * \return on rank 0 the run (each scene in the order given); on the others an empty run
 * \throws std::runtime_error on every rank when rank 0 cannot open `db` (its reason), and on
 * rank 0 when a rank sends a malformed message */
IndexRun indexScenesDistributed(const IndexMessaging& world, const std::string& db,
                                const std::vector<std::string>& paths,
                                const IndexParameters& params,
                                const RankedOutcomeCallback& on_scene = {});

} // namespace ibs
} // namespace pcl
