#pragma once
// The pair generator's shape families (pair_dataset.h): every object is built from
// pcl/ibs/primitives.h with its base at z = 0, centred on the z axis, at a random size drawn from
// the Rng, and with the few measures (openings, tops, cavities) its relations need to place the
// other object without touching it.
#include "seeded_random.h"

#include <pcl/PolygonMesh.h>

#include <Eigen/Geometry>

#include <vector>

namespace pcl {
namespace ibs {
namespace pair_generator {

using V3 = Eigen::Vector3f;

/** Sides of the prisms standing in for round shapes. */
constexpr int kSeg = 32;

pcl::PolygonMesh box(const V3& lo, const V3& hi);
/** w x d x h box on the floor, centred on the z axis. */
pcl::PolygonMesh boxCentred(float w, float d, float h);
/** Capped vertical cylinder from height z0. */
pcl::PolygonMesh cylinder(float r, float h, float z0 = 0);
/** Sphere resting on the floor. */
pcl::PolygonMesh sphere(float r);
/** Torus lying flat on the floor. */
pcl::PolygonMesh torusFlat(float major, float minor);
/** Vertical tube (toilet roll) from height z0. */
pcl::PolygonMesh tube(float ri, float ro, float h, float z0 = 0);
/** Inradius of the regular kSeg-gon with circumradius r (the narrowest part of a prism). */
float inradius(float r);

/** An open container and the free space in it. */
struct Container {
  pcl::PolygonMesh mesh;
  float inner_radius = 0; ///< radius of the largest vertical cylinder fitting the opening
  float floor_z = 0;      ///< top of the bottom
  float rim_z = 0;        ///< top of the wall
};
/** An open round cup or square box of size factor s. */
Container randomContainer(Rng& r, float s);

/** A table and the free space under it. */
struct Table {
  pcl::PolygonMesh mesh;
  float underside = 0;    ///< z of the bottom of the top plate
  float top = 0;          ///< z of the top surface
  V3 top_half;            ///< half extents of the top plate (x, y)
  float inner_half_y = 0; ///< free half width between the legs along y
};
/** Top plate on four corner legs or on two side slabs (a desk). */
Table randomTable(Rng& r, float s);

/** Box cage: the 12 frame edges plus parallel bars on every face with free gaps of `gap`. */
pcl::PolygonMesh cage(const V3& lo, const V3& hi, float bar, float gap);

enum class Family { Box, Cylinder, Sphere, Torus, Tube, Cup, Table, Chair, BoxShell, Cage };

/** A member of the family at size factor s. */
pcl::PolygonMesh makeFamily(Rng& r, Family f, float s);
/** A member of one of the families, turned about its vertical axis by a random angle. */
pcl::PolygonMesh randomObject(Rng& r, const std::vector<Family>& from, float s);
Family pickFamily(Rng& r, const std::vector<Family>& from);

/** Every family. */
extern const std::vector<Family> kAnyFamily;
/** Families whose height is not tiny against their width (a torus lying flat is excluded from
 * the height-matching classes: matching its height would make it huge). */
extern const std::vector<Family> kUpright;

/** A support with a flat top: mesh (base at 0, axis-aligned) and its top rectangle. */
struct Support {
  pcl::PolygonMesh mesh;
  float top = 0;
  V3 half; ///< half extents of the flat top that can carry something
};
Support randomSupport(Rng& r, float s);

/** A closed container with a cavity ball (centre, radius) that anything of smaller circumradius
 * placed inside cannot touch. */
struct Enclosure {
  pcl::PolygonMesh mesh;
  V3 centre;
  float radius = 0;
  bool cage = false; ///< mesh left to the caller, whose clearance fixes the bar gaps
  V3 ext = V3::Zero();
};
Enclosure randomEnclosure(Rng& r, float s);

} // namespace pair_generator
} // namespace ibs
} // namespace pcl
