#pragma once
/**
 * \file json_matrix.h
 * Numbers and row-major 4x4 transforms in the project's JSON files (scenes, clips): read and
 * checked once, so every reader refuses the same mistakes with the same words.
 */
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace pcl {
namespace ibs {

/** `value` is an array of exactly `size` numbers. */
bool isNumberArray(const nlohmann::json& value, std::size_t size);

/** Reads `value` as a row-major 4x4 affine matrix into `m`. Returns "" when it is one, else
 * what is wrong, as a phrase to follow the field's name: "must have 16 numbers (a row-major 4x4
 * matrix)", "has non-finite numbers", or "must have last row 0 0 0 1 (row-major order)" (a
 * column-major matrix puts its translation in the last row: caught, not read as a shear). */
std::string readRowMajorAffine(const nlohmann::json& value, Eigen::Matrix4f& m);
/** The same in double: a translation of 4e5 (a survey's frame) keeps its millimetres. */
std::string readRowMajorAffine(const nlohmann::json& value, Eigen::Matrix4d& m);

/** \brief A 4x4 matrix as the project's files write it: 16 numbers, row-major (the order
 * readRowMajorAffine reads).
 * \param[in] m the matrix
 * \return [m(0,0), m(0,1), ..., m(3,3)] */
nlohmann::json rowMajorJson(const Eigen::Matrix4f& m);

/** Reads `value` as an up axis into `up`, normalised. Returns "" when it is one, else what is
 * wrong, as a phrase to follow the field's name: "must be an array of 3 numbers" or "must be a
 * non-zero vector". */
std::string readUpAxis(const nlohmann::json& value, Eigen::Vector3f& up);

} // namespace ibs
} // namespace pcl
