#pragma once
/**
 * \file box_baseline.h
 * What an object pair's bounding boxes alone say about its relation: the baselines issue 8 puts
 * beside the IBS descriptors. If a classifier on these numbers labels a data set as well as
 * PDDB, the data set does not test what the IBS adds.
 *
 * Both take the two objects' points (mesh vertices or scan points) and the scene's up axis, and
 * work in the up-aligned frame of dis.h (detail::upAlignedFrame), with A = a's axis-aligned box,
 * B = b's, s_A, s_B their sizes, c_A, c_B their centres, and u = (|s_A| + |s_B|) / 2 the mean
 * diagonal:
 *
 * BOX (16 numbers, a w.r.t. b), all dimensionless:
 *   0  (h_A - h_B) / (h_A + h_B)              height difference
 *   1  log(h_A / h_B)                         height ratio
 *   2  (min_z A - max_z B) / u                vertical gap, a above b
 *   3  (min_z B - max_z A) / u                vertical gap, b above a
 *   4-6  (c_A - c_B) / u, per axis            signed centre offsets
 *   7-9  overlap_k / min(s_A,k, s_B,k)        box overlap per axis (negative: apart)
 *   10-12 max(0, overlap_k) / s_A,k           how much of a lies within b's extent, per axis
 *   13-15 max(0, overlap_k) / s_B,k           how much of b lies within a's extent, per axis
 * with overlap_k = min(max_k A, max_k B) - max(min_k A, min_k B).
 *
 * DISN (2 numbers): DIS signed and normalised, {(c_A - c_B) . up, |horizontal (c_A - c_B)|} / u:
 * the thesis's DIS keeps absolute values in metres, so "a above b" and "b above a" look the same.
 */
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <vector>

namespace pcl {
namespace ibs {

/** BOX of a w.r.t. b; empty (PCL_ERROR) if either cloud has no finite point or a box is flat
 * along up (no height ratio). */
std::vector<float> boxFeatures(const pcl::PointCloud<pcl::PointXYZ>& a,
                               const pcl::PointCloud<pcl::PointXYZ>& b,
                               const Eigen::Vector3f& up = Eigen::Vector3f::UnitZ());

/** DISN of a w.r.t. b; empty (PCL_ERROR) if either cloud has no finite point. */
std::vector<float> signedDIS(const pcl::PointCloud<pcl::PointXYZ>& a,
                             const pcl::PointCloud<pcl::PointXYZ>& b,
                             const Eigen::Vector3f& up = Eigen::Vector3f::UnitZ());

} // namespace ibs
} // namespace pcl
