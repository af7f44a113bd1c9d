#pragma once
/**
 * \file section_picture.h
 * A planar cut through a scene and its IBS (what `pcl_ibs section` draws): objects in colour
 * (mesh outlines, or the cloud points within half a contact distance of the plane), the IBS in
 * green, a caption with what refinement left.
 */
#include <pcl/ibs/analysis/scene_ibs.h>
#include <pcl/ibs/scene.h>

#include <opencv2/core.hpp>

#include <array>
#include <optional>
#include <string>

namespace pcl {
namespace ibs {

/** \brief Where the cut is and how it is drawn. */
struct SectionParameters {
  /** The plane's normal axis: 0 x, 1 y, 2 z. The picture's axes are the other two in order
   * (with y, x runs right and z up). */
  int axis = 1;
  /** The plane's offset along the axis; none: the scene's centre. */
  std::optional<float> at;
  /** The part of the plane to draw, {u0, v0, u1, v1} in its two other axes; none: the scene's
   * extent. */
  std::optional<std::array<double, 4>> window;
  int width = 1200; ///< image width in pixels
  /** A caption before the refinement's figures (three spaces apart); none: those alone. */
  std::optional<std::string> title;
};

/** \brief The segment where a triangle crosses an axis-aligned plane.
 * \param[in] a a corner
 * \param[in] b a corner
 * \param[in] c a corner
 * \param[in] axis the plane's normal axis (0, 1, 2)
 * \param[in] at the plane's offset along it
 * \param[out] out the segment's ends when it crosses
 * \return whether the triangle crosses the plane. */
bool cutTriangle(const Eigen::Vector3f& a, const Eigen::Vector3f& b, const Eigen::Vector3f& c,
                 int axis, float at, std::array<Eigen::Vector3f, 2>& out);

/** \brief Draws the cut of a scene and its IBS.
 * \param[in] scene the scene
 * \param[in] ibs its IBS (computeSceneIBS)
 * \param[in] params the plane and the picture
 * \return the picture, BGR (no display needed). */
cv::Mat drawSection(const pcl::ibs::Scene& scene, const SceneIBS& ibs,
                    const SectionParameters& params);

} // namespace ibs
} // namespace pcl
