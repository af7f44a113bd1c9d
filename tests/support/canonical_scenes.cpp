#include "canonical_scenes.h"

#include <pcl/ibs/primitives.h>

namespace pcl_ibs_test {
namespace prim = pcl::ibs::primitives;
using V = Eigen::Vector3f;

namespace {
pcl::ibs::Scene twoObjects(pcl::PolygonMesh a, pcl::PolygonMesh b) {
  pcl::ibs::Scene s;
  s.objects.resize(2);
  s.objects[0].name = "a";
  s.objects[0].label = 1;
  s.objects[0].mesh.reset(new pcl::PolygonMesh(std::move(a)));
  s.objects[1].name = "b";
  s.objects[1].label = 2;
  s.objects[1].mesh.reset(new pcl::PolygonMesh(std::move(b)));
  return s;
}
} // namespace

CanonicalScene twoBoxesSideBySide() {
  return {"two_boxes",
          twoObjects(prim::makeBox(V(0, 0, 0), V(1, 1, 1)),
                     prim::makeBox(V(1.3f, 0, 0), V(2.3f, 1, 1))),
          {1, 0, 0},
          "Two separated convex bodies: the bisector is one sheet between them, trimmed by the "
          "sphere into a disk."};
}

CanonicalScene ballInClosedBox() {
  return {"ball_in_box",
          twoObjects(prim::makeSphere(V(0, 0, 0), 0.45f, 3),
                     prim::makeBoxShell(V(-1, -1, -1), V(1, 1, 1), 0.1f)),
          {1, 0, 1},
          "Everything inside the box's inner wall that is nearer the ball than the wall is a "
          "ball around the ball; its boundary is a closed sphere, one cavity. Outside the box "
          "there is no other object, so no other IBS."};
}

CanonicalScene ringAroundPole() {
  return {"ring_around_pole",
          twoObjects(prim::makeCylinder(V(0, 0, -1), V(0, 0, 1), 0.1f, 2.0f, 48, true),
                     prim::makeTorus(V(0, 0, 0), V(0, 0, 1), 0.5f, 0.08f, 64, 24)),
          {1, 1, 0},
          "Points near the pole's axis are nearer the pole, points beside the ring nearer the "
          "ring: the bisector is a band around the pole (a hyperboloid-like tube), open above "
          "and below where the trimming sphere takes over. A band has one loop."};
}

CanonicalScene houseInsideFence() {
  // Four walls meeting at the corners enclose the house on all sides but not above or below.
  std::vector<pcl::PolygonMesh> walls = {
      prim::makeBox(V(-1.05f, -1.05f, 0), V(1.05f, -0.95f, 0.6f)),
      prim::makeBox(V(-1.05f, 0.95f, 0), V(1.05f, 1.05f, 0.6f)),
      prim::makeBox(V(-1.05f, -0.95f, 0), V(-0.95f, 0.95f, 0.6f)),
      prim::makeBox(V(0.95f, -0.95f, 0), V(1.05f, 0.95f, 0.6f))};
  return {"house_inside_fence",
          twoObjects(prim::makeBox(V(-0.4f, -0.4f, 0), V(0.4f, 0.4f, 0.9f)), prim::merge(walls)),
          {1, 1, 0},
          "The fence surrounds the house laterally only: the bisector is a cylinder around the "
          "house, open at the top and bottom. A cylinder has one loop (thesis fig. 3.10c)."};
}

namespace {
std::vector<pcl::PolygonMesh> rodAndArms() {
  return {prim::makeCylinder(V(-0.75f, 0, 0), V(1, 0, 0), 0.1f, 1.5f, 32, true), // rod
          prim::makeBox(V(0.65f, -0.65f, -0.1f), V(0.75f, 0.05f, 0.1f)),         // arm +x
          prim::makeBox(V(-0.75f, -0.65f, -0.1f), V(-0.65f, 0.05f, 0.1f))};      // arm -x
}
} // namespace

pcl::PolygonMesh holderWithoutPlate() {
  return prim::merge(rodAndArms());
}

CanonicalScene rollOnHolder() {
  // A roll (hollow tube along x) on a rod; the rod's ends are held by two arms that reach back
  // to a plate behind the roll: rod + arms + plate form a closed loop through the roll's hole.
  std::vector<pcl::PolygonMesh> holder = rodAndArms();
  holder.push_back(prim::makeBox(V(-0.75f, -0.75f, -0.5f), V(0.75f, -0.65f, 0.5f))); // plate
  return {"roll_on_holder",
          twoObjects(prim::makeTube(V(-0.5f, 0, 0), V(1, 0, 0), 0.2f, 0.5f, 1.0f, 64),
                     prim::merge(holder)),
          {1, 2, 0},
          "The roll's region of space is a solid torus. Its boundary faces the holder along the "
          "hole (rod), the two ends (arms) and the back (plate), and open space elsewhere: front, "
          "top and bottom, one disk. A torus minus a disk has two loops (thesis fig. 3.10d)."};
}

std::vector<CanonicalScene> allCanonicalScenes() {
  return {twoBoxesSideBySide(), ballInClosedBox(), ringAroundPole(), houseInsideFence(),
          rollOnHolder()};
}

pcl::ibs::Scene transformed(const pcl::ibs::Scene& scene, const Eigen::Affine3f& t) {
  pcl::ibs::Scene out = scene;
  for (auto& o : out.objects)
    if (o.mesh)
      o.mesh.reset(new pcl::PolygonMesh(prim::transform(*o.mesh, t)));
  return out;
}

} // namespace pcl_ibs_test
