#pragma once
/**
 * \file union_find.h
 * Disjoint sets with path halving and union by size (core: Betti numbers, facet merging;
 * analysis: merging the communities of a scene hierarchy).
 */
#include <cstdint>
#include <numeric>
#include <vector>

namespace pcl {
namespace ibs {
namespace detail {

/** \brief Disjoint sets of the elements 0..n-1. */
class UnionFind {
public:
  /** \brief n singleton sets. \param n number of elements */
  explicit UnionFind(std::size_t n) : parent_(n), size_(n, 1) {
    std::iota(parent_.begin(), parent_.end(), std::uint32_t{0});
  }
  /** \brief The representative of x's set (halving the path to it).
   * \param x an element \return its set's representative */
  std::uint32_t find(std::uint32_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  /** Joins the sets of a and b; returns false when they were already one set. */
  bool unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b)
      return false;
    if (size_[a] < size_[b])
      std::swap(a, b);
    parent_[b] = a;
    size_[a] += size_[b];
    return true;
  }
  /** \brief Number of elements. \return n */
  std::size_t size() const { return parent_.size(); }

private:
  std::vector<std::uint32_t> parent_;
  std::vector<std::uint32_t> size_;
};

} // namespace detail
} // namespace ibs
} // namespace pcl
