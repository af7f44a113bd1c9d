#pragma once
/**
 * \file scene_interactions.h
 * How much IBS each pair of a scene's objects shares, and which pairs touch: the two matrices
 * Algorithm 1 of thesis 4.2.2 builds its hierarchy from (M1 comes from the weights, M2 from the
 * contacts). Both are read off one IBS of the whole scene, so groups need no new diagram:
 * W(IBS(g_x, g_y)) is the sum of W(IBS(i, j)) over i in g_x, j in g_y.
 *
 * Weight. The thesis takes W(IBS(i, j)) = the number of importance samples (3.4.3) that fall on
 * IBS(i, j). Here W is the sum of the eq. 3.1 weights of the IBS(i, j) triangles (area x distance
 * falloff x angle term, before normalisation): the expected value of that count up to one factor
 * common to the whole scene, without the sampling noise a count of a few hundred samples carries
 * (and without a seed). The weight of a triangle does not depend on which side is the reference:
 * both generating samples are equally far from the bisector and make the same angle with it, so
 * W is symmetric (it is computed from both sides and averaged, which also absorbs rounding).
 *
 * Scale of the falloff. Eq. 3.3 divides the distance by D = half the "scene's" diagonal. For the
 * weight of IBS(i, j) the scene here is the pair i, j (the bounding box of their samples), as when
 * a pair is described alone (describeScenePair): with a room's diagonal, (1 - d / D)^20 is flat
 * at the centimetre scale and the weight is nearly the area, so in a generated dining room a cup
 * standing on a plate shared more weight with a chair's back 13 cm away (0.0106) than with the
 * plate under it (0.0054). pair_diagonal = false gives the literal reading (one D for the room).
 *
 * Contact. The thesis does not say when two objects "have contact(s)". Here: when the closest
 * pair of their samples is at most contact_spacings x the coarser of the two objects' sample
 * spacings apart (spacing = median distance from a sample to its nearest sample of the same
 * object), or at most contact_distance when that is set. The closest pair of samples of two
 * objects is a Delaunay edge, so its Voronoi face is an IBS(i, j) polygon and the gap is read off
 * the IBS polygons' generating samples exactly. Why spacings and not a share of the scene: two
 * surfaces that touch are sampled independently, so their closest samples are up to about one
 * spacing apart, whatever the scene's size; a gap smaller than the sampling cannot be seen.
 */
#include <pcl/ibs/ibs_mesh.h>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <vector>

namespace pcl {
namespace ibs {

struct InteractionParameters {
  /** Exponent n of the distance falloff (eq. 3.3; thesis: 20). */
  float exponent = 20.f;
  /** Angle (degrees) at which the angle term of eq. 3.2 reaches 0 (thesis: 45). */
  float max_angle = 45.f;
  /** D of eq. 3.3 from each pair's own bounding box (true) or the whole scene's (false). */
  bool pair_diagonal = true;
  /** Contact when the objects' closest samples are at most this many sample spacings apart:
   * touching surfaces sampled independently leave their closest samples up to about one
   * spacing apart, and a scan's noise adds as much again (mOSD: a box on a box 6 mm apart at
   * spacings of 2.5-3.4 mm). */
  float contact_spacings = 2.f;
  /** If > 0: contact when the closest samples are at most this far apart (metres), instead. */
  float contact_distance = 0.f;
};

/** The pairwise interaction matrices of a scene's objects (index i = labels[i]). */
struct SceneInteractions {
  std::vector<std::uint32_t> labels;
  /** W(IBS(i, j)), symmetric, zero diagonal; 0 for pairs that share no IBS. */
  Eigen::MatrixXd weight;
  /** Distance between the closest samples of i and j; infinity if they share no IBS. */
  Eigen::MatrixXd gap;
  /** 1 where i and j touch (gap within the contact tolerance), else 0; zero diagonal. */
  Eigen::MatrixXi contact;
  /** Each object's sample spacing (median nearest-neighbour distance among its samples). */
  std::vector<double> spacing;

  std::size_t size() const { return labels.size(); }
  /** Index of a label, or size() if the scene has no such object. */
  std::size_t indexOf(std::uint32_t label) const;
};

/**
 * The interaction matrices of every object that has samples, from the IBS of the whole scene
 * and the samples it was computed from (InteractionBisectorSurface::getSamples()).
 * \throws std::runtime_error (one line) if the IBS and the samples do not belong together, the
 * parameters are out of range, or fewer than two objects have samples.
 */
SceneInteractions measureInteractions(const std::shared_ptr<const IBSMesh>& ibs,
                                      const pcl::PointCloud<pcl::PointXYZL>::ConstPtr& samples,
                                      const InteractionParameters& params = {});

} // namespace ibs
} // namespace pcl
