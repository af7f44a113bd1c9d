#pragma once
/**
 * \file similarity_matrix.h
 * The similarity matrix of a retrieval (thesis fig. 5.14): the similarity 1 - d / max d of every
 * pair of items, grouped by class (white lines between classes, class names on the left),
 * brighter = more similar.
 */
#include <Eigen/Core>

#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief Draws the matrix into a PNG.
 * \param[in] d the distances, one row and column per item
 * \param[in] labels each item's class (items are shown grouped by it, then in their order)
 * \param[in] title over the matrix
 * \param[in] png the file
 * \throws std::runtime_error (one line) if it cannot be written. */
void writeSimilarityMatrix(const Eigen::MatrixXd& d, const std::vector<std::string>& labels,
                           const std::string& title, const std::string& png);

} // namespace ibs
} // namespace pcl
