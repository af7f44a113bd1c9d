#pragma once
/**
 * \file scene_origin.h
 * Far-from-origin coordinates (a survey's UTM frame, x = 4e5): a float there has a spacing of
 * 3 cm, so a scene must leave double before it is centred, or it is quantised before the IBS
 * sees it. These say when a scene is that far and which origin to subtract; loadScene
 * (scene_io.h) applies them while the coordinates are still doubles, and the IBS warns when it
 * is given float samples that far out.
 */
#include <Eigen/Geometry>

#include <string>

namespace pcl {
namespace ibs {

/** \brief Default of SceneLoadOptions::centre_beyond_diagonals: a scene whose largest
 * |coordinate| exceeds 64 of its diagonals has a float spacing there coarser than about
 * 2^-17 (7.6e-6) of its diagonal, i.e. 0.08 mm in a 10 m scene; nearer ones (every scan in
 * its sensor's frame, every scene of meshes around 0) keep their frame bit for bit. */
constexpr double kCentreBeyondDiagonals = 64.0;

/** \brief Whether points within \a bounds lose precision as floats.
 * \param[in] bounds the points' box, in double
 * \param[in] beyond_diagonals the limit, in diagonals of \a bounds (0: always far)
 * \return whether the largest |coordinate| of the box exceeds beyond_diagonals times its
 * diagonal (false for an empty box and for a box of one point: it has no size to spoil). */
bool isFarFromOrigin(const Eigen::AlignedBox3d& bounds, double beyond_diagonals);

/** \brief The origin to subtract from points within \a bounds so that they fit a float.
 * \param[in] bounds the points' box, in double
 * \param[in] beyond_diagonals as isFarFromOrigin
 * \return zero when the box is not far from 0; else its centre rounded to a multiple of the
 * largest power of ten not above its diagonal (so the origin reads as a round number, e.g.
 * 400000 for a 20 m scene at x = 400003.2). */
Eigen::Vector3d sceneOriginFor(const Eigen::AlignedBox3d& bounds, double beyond_diagonals);

/** \brief What is wrong with float samples within \a bounds, for a warning.
 * \param[in] bounds the samples' box
 * \return "" when they are not far from 0 (kCentreBeyondDiagonals); else one line naming the
 * float spacing there and the cure (subtract an origin in double, as loadScene does). */
std::string farFromOriginProblem(const Eigen::AlignedBox3f& bounds);

} // namespace ibs
} // namespace pcl
