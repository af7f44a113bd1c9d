#pragma once
/**
 * \file geometric_hash_table.h
 * The preprocessing half of geometric hashing (thesis appendix G, fig. G.2): every point of a
 * cloud, in the frame of every sampled basis, quantised into a hash bin that remembers (basis,
 * point). Built once per target cloud and reused for every source matched against it.
 */
#include <pcl/ibs/registration/similarity_basis.h>

#include <Eigen/Core>

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

namespace pcl {
namespace ibs {

/** How frame coordinates become hash keys. */
struct HashQuantisation {
  /// Edge of a hash bin in basis units (the basis's RMS vertex-centroid distance).
  float bin_size = 0.4f;
  /// Only points within this many basis units of the basis centroid are hashed and voted: far
  /// points carry the frame's angular error times their distance, and partial overlap makes
  /// them unlikely to exist in the other cloud anyway.
  float radius = 3.f;
};

class GeometricHashTable {
public:
  struct Entry {
    std::uint32_t basis; ///< index into bases()
    std::uint32_t point; ///< index into the hashed cloud
  };

  /** Hashes `points` in the frame of each of `bases`. Non-finite points are left out. */
  void build(const std::vector<Eigen::Vector3f>& points, std::vector<SimilarityBasis> bases,
             const HashQuantisation& quantisation);

  /** The key of frame coordinates c, or false outside the hashed radius. */
  bool key(const Eigen::Vector3f& c, std::uint64_t& key) const;
  /** The entries in the bin of `key` (an empty range if none). */
  std::pair<const Entry*, const Entry*> bin(std::uint64_t key) const;

  const std::vector<SimilarityBasis>& bases() const { return bases_; }
  const HashQuantisation& quantisation() const { return quantisation_; }
  std::size_t entries() const { return entries_.size(); }
  bool empty() const { return bases_.empty(); }

private:
  std::vector<SimilarityBasis> bases_;
  HashQuantisation quantisation_;
  std::vector<Entry> entries_; ///< grouped by bin
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> bins_; ///< [b, e)
};

} // namespace ibs
} // namespace pcl
