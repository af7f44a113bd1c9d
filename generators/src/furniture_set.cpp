// Seeded new shapes for the synthesis experiments (furniture_set.h): canonical shapes (metres,
// z up, base centred on the origin, front +y) from closed primitives, then each put in its own
// unit, yaw, offset and up axis.
#include <pcl/ibs/generators/furniture_set.h>

#include "scene_parts.h"

#include <pcl/ibs/primitives.h>

#include <Eigen/Geometry>

#include <cmath>
#include <cstdio>
#include <functional>

namespace pcl {
namespace ibs {
namespace {

namespace prim = pcl::ibs::primitives;
using scene_generator::kPi;
using scene_generator::Rng;
using scene_generator::V3;
using Mesh = pcl::PolygonMesh;

/** A box of w x d from z0 to z1, centred on (cx, cy). */
Mesh slab(float w, float d, float z0, float z1, float cx = 0, float cy = 0) {
  return prim::makeBox(V3(cx - w / 2, cy - d / 2, z0), V3(cx + w / 2, cy + d / 2, z1));
}

Mesh yawed(const Mesh& m, float yaw) {
  return prim::transform(m, Eigen::Affine3f(Eigen::AngleAxisf(yaw, V3::UnitZ())));
}

/** Unit direction at `rise` above the horizontal, toward azimuth `azimuth`. */
V3 rising(float azimuth, float rise) {
  return V3(std::cos(azimuth) * std::cos(rise), std::sin(azimuth) * std::cos(rise), std::sin(rise));
}

// Desks: a top at 0.70-0.78 m over a knee space for a chair.
struct DeskTop {
  float width, depth, height, top;
  float underside() const { return height - top; }
};

DeskTop randomDeskTop(Rng& r) {
  return {r.uni(1.1f, 1.6f), r.uni(0.6f, 0.8f), r.uni(0.70f, 0.78f), r.uni(0.02f, 0.045f)};
}

Mesh deskFourLegs(Rng& r) {
  scene_generator::TableShape t;
  const DeskTop d = randomDeskTop(r);
  t.width = d.width;
  t.depth = d.depth;
  t.height = d.height;
  t.top = d.top;
  t.leg = r.uni(0.035f, 0.06f);
  t.inset = r.uni(0.01f, 0.06f);
  return scene_generator::tableModel(t).mesh;
}

Mesh deskPanels(Rng& r) {
  const DeskTop d = randomDeskTop(r);
  const float side = r.uni(0.018f, 0.035f), modesty = r.uni(0.012f, 0.02f);
  // The top overhangs the panels, so no corner of a panel is one of the top's (a shared edge of
  // four triangles would make the mesh non-manifold).
  const float overhang = r.uni(0.005f, 0.03f), panel_depth = d.depth - 2 * r.uni(0.005f, 0.02f);
  const float inner = d.width / 2 - overhang - side;
  return prim::merge({slab(d.width, d.depth, d.underside(), d.height),
                      slab(side, panel_depth, 0, d.underside(), -inner - side / 2),
                      slab(side, panel_depth, 0, d.underside(), inner + side / 2),
                      slab(2 * inner - 0.002f, modesty, r.uni(0.25f, 0.4f), d.underside(), 0,
                           -panel_depth / 2 + r.uni(0.0f, 0.05f) + modesty / 2)});
}

Mesh deskPedestal(Rng& r) {
  const DeskTop d = randomDeskTop(r);
  const float pedestal = r.uni(0.34f, 0.44f), leg = r.uni(0.035f, 0.055f);
  const float inset = r.uni(0.01f, 0.05f);
  const float side = r.coin() ? 1.f : -1.f; // which side the drawers are on
  const float legs_x = -side * (d.width / 2 - inset - leg / 2);
  const float legs_y = d.depth / 2 - inset - leg / 2;
  return prim::merge(
      {slab(d.width, d.depth, d.underside(), d.height),
       slab(pedestal, d.depth - 2 * inset, 0, d.underside(), side * (d.width / 2 - pedestal / 2)),
       slab(leg, leg, 0, d.underside(), legs_x, legs_y),
       slab(leg, leg, 0, d.underside(), legs_x, -legs_y)});
}

// Chairs: a seat at 0.42-0.48 m facing +y, at most 0.5 wide.
/** A seat on four legs (inset from its corners) and a back (narrower than the seat): no corner
 * of one part is a corner of another. */
Mesh chairFourLegs(Rng& r) {
  const float w = r.uni(0.40f, 0.48f), d = r.uni(0.40f, 0.46f);
  const float seat = r.uni(0.42f, 0.47f), thick = r.uni(0.03f, 0.05f);
  const float leg = r.uni(0.03f, 0.04f), back = r.uni(0.02f, 0.04f), inset = r.uni(0.003f, 0.02f);
  const float back_top = seat + r.uni(0.35f, 0.45f);
  std::vector<Mesh> parts = {
      slab(w, d, seat - thick, seat),
      slab(w - 2 * inset, back, seat, back_top, 0, -d / 2 + back / 2 + inset)};
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      parts.push_back(slab(leg, leg, 0, seat - thick, sx * (w / 2 - leg / 2 - inset),
                           sy * (d / 2 - leg / 2 - inset)));
  return prim::merge(parts);
}

Mesh chairStool(Rng& r) {
  const float seat = r.uni(0.42f, 0.48f), thick = r.uni(0.03f, 0.05f);
  if (r.coin()) { // round seat on a column and a disc foot
    const float radius = r.uni(0.15f, 0.2f);
    return prim::merge(
        {prim::makeCylinder(V3(0, 0, seat - thick), V3::UnitZ(), radius, thick, 32),
         prim::makeCylinder(V3(0, 0, 0.02f), V3::UnitZ(), r.uni(0.02f, 0.035f),
                            seat - thick - 0.02f, 16),
         prim::makeCylinder(V3::Zero(), V3::UnitZ(), r.uni(0.16f, 0.22f), 0.02f, 32)});
  }
  const float w = r.uni(0.32f, 0.42f), leg = r.uni(0.025f, 0.04f);
  std::vector<Mesh> parts = {slab(w, w, seat - thick, seat)};
  const float at = w / 2 - leg / 2 - r.uni(0.003f, 0.03f);
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      parts.push_back(slab(leg, leg, 0, seat - thick, sx * at, sy * at));
  return prim::merge(parts);
}

Mesh chairOffice(Rng& r) {
  const float seat = r.uni(0.42f, 0.48f), thick = r.uni(0.05f, 0.08f);
  const float w = r.uni(0.44f, 0.5f), d = r.uni(0.42f, 0.48f);
  const float foot = r.uni(0.25f, 0.32f), foot_h = r.uni(0.03f, 0.05f);
  std::vector<Mesh> parts = {slab(w, d, seat - thick, seat)};
  const float start = r.angle();
  for (int k = 0; k < 5; ++k) // five feet, a fifth of a turn apart
    parts.push_back(yawed(slab(foot, 0.04f, 0, foot_h, foot / 2), start + k * 2 * kPi / 5));
  parts.push_back(prim::makeCylinder(V3(0, 0, foot_h), V3::UnitZ(), r.uni(0.02f, 0.03f),
                                     seat - thick - foot_h, 16));
  const float post = 0.03f, back_low = seat + r.uni(0.08f, 0.14f);
  parts.push_back(slab(0.06f, post, seat, back_low, 0, -d / 2 + post / 2));
  parts.push_back(slab(w * r.uni(0.8f, 0.95f), r.uni(0.03f, 0.05f), back_low,
                       back_low + r.uni(0.3f, 0.4f), 0, -d / 2 + post / 2));
  return prim::merge(parts);
}

Mesh chairSled(Rng& r) {
  const float seat = r.uni(0.42f, 0.48f), thick = r.uni(0.03f, 0.05f);
  const float w = r.uni(0.42f, 0.5f), d = r.uni(0.42f, 0.5f), bar = r.uni(0.02f, 0.03f);
  const float back_top = seat + r.uni(0.35f, 0.45f), back = r.uni(0.02f, 0.035f);
  const float inset = r.uni(0.003f, 0.02f); // uprights and back clear of the seat's corners
  std::vector<Mesh> parts = {
      slab(w, d, seat - thick, seat),
      slab(w - 2 * inset, back, seat, back_top, 0, -d / 2 + back / 2 + inset)};
  for (int sx : {-1, 1}) { // a runner each side: a floor bar and two uprights
    const float x = sx * (w / 2 - bar / 2 - inset);
    const float y = d / 2 - bar / 2 - inset;
    parts.push_back(slab(bar, d - 2 * inset + 0.004f, 0, bar, x));
    parts.push_back(slab(bar, bar, bar, seat - thick, x, y));
    parts.push_back(slab(bar, bar, bar, seat - thick, x, -y));
  }
  return prim::merge(parts);
}

// Lamps: something standing on a desk's top, 0.3-0.6 m tall.
Mesh lampPole(Rng& r) {
  return scene_generator::randomLamp(r, FurnitureSizes::Narrow).mesh; // its sizes as before
}

Mesh lampArm(Rng& r) {
  const float base_r = r.uni(0.06f, 0.09f), base_h = r.uni(0.015f, 0.03f);
  const float lower = r.uni(0.22f, 0.32f), upper = r.uni(0.18f, 0.28f), arm_r = 0.01f;
  const V3 elbow_dir = rising(kPi, r.uni(1.2f, 1.4f)); // leaning back
  const V3 elbow = V3(0, 0, base_h) + lower * elbow_dir;
  const V3 hand_dir = rising(0.f, r.uni(-0.3f, 0.2f)); // reaching forward
  const V3 hand = elbow + upper * hand_dir;
  const float shade_r = r.uni(0.05f, 0.08f), shade_h = r.uni(0.08f, 0.12f);
  // Each part starts 5 mm inside the one it joins, so no two caps share their centre vertex.
  constexpr float kInside = 0.005f;
  return prim::merge(
      {prim::makeCylinder(V3::Zero(), V3::UnitZ(), base_r, base_h, 32),
       prim::makeCylinder(V3(0, 0, base_h) - kInside * elbow_dir, elbow_dir, arm_r, lower + kInside,
                          12),
       prim::makeSphere(elbow, 0.018f, 2),
       prim::makeCylinder(elbow - kInside * hand_dir, hand_dir, arm_r, upper + kInside, 12),
       prim::makeCylinder(hand - V3(0, 0, shade_h - kInside), V3::UnitZ(), shade_r, shade_h, 24)});
}

Mesh lampBlock(Rng& r) {
  const float base = r.uni(0.1f, 0.16f), base_h = r.uni(0.03f, 0.05f);
  const float pole = r.uni(0.2f, 0.35f), shade = r.uni(0.14f, 0.22f), shade_h = r.uni(0.12f, 0.2f);
  return prim::merge(
      {slab(base, base, 0, base_h),
       prim::makeCylinder(V3(0, 0, base_h), V3::UnitZ(), r.uni(0.008f, 0.015f), pole, 12),
       slab(shade, shade, base_h + pole - shade_h * 0.3f, base_h + pole + shade_h * 0.7f)});
}

// Racks and bags, at the size of the mug tree of ../shared/data/meshes/hanging.
Mesh rackMugTree(Rng& r) {
  const float base_r = r.uni(0.05f, 0.08f), base_h = r.uni(0.006f, 0.014f);
  const float post_r = r.uni(0.01f, 0.025f), post_h = r.uni(0.25f, 0.45f);
  const float peg_r = r.uni(0.005f, 0.01f);
  std::vector<Mesh> parts = {prim::makeCylinder(V3::Zero(), V3::UnitZ(), base_r, base_h, 32),
                             prim::makeCylinder(V3(0, 0, base_h), V3::UnitZ(), post_r, post_h, 24)};
  const int pegs = 1 + r.pick(3);
  const float start = r.angle();
  for (int k = 0; k < pegs; ++k) {
    const float azimuth = start + k * 2 * kPi / pegs + r.uni(-0.3f, 0.3f);
    const V3 dir = rising(azimuth, r.uni(0.52f, 1.05f)); // 30-60 degrees
    const float h = base_h + post_h * r.uni(0.4f, 0.75f);
    parts.push_back(prim::makeCylinder(V3(0, 0, h), dir, peg_r, post_r + r.uni(0.08f, 0.13f), 16));
  }
  return prim::merge(parts);
}

Mesh bagWithHandle(Rng& r) {
  const float w = r.uni(0.08f, 0.16f), d = r.uni(0.03f, 0.06f), h = r.uni(0.08f, 0.16f);
  // The handle: a torus in the x-z plane about the top's centre, its lower half in the body;
  // its hole (major - minor radius) at least 2.5 cm, wider than the thickest peg (2 cm).
  const float minor = r.uni(0.004f, 0.008f);
  const float major = std::min(w / 2 - minor, r.uni(0.03f, 0.05f)) + minor;
  return prim::merge(
      {slab(w, d, 0, h), prim::makeTorus(V3(0, 0, h), V3::UnitY(), major, minor, 48, 12)});
}

struct Kind {
  const char* name;
  std::size_t count;
  std::vector<std::pair<const char*, std::function<Mesh(Rng&)>>> variants;
};

} // namespace

FurnitureSet generateFurnitureSet(const FurnitureSetParameters& params) {
  const std::vector<Kind> kinds = {
      {"desk",
       params.desks,
       {{"four_legs", deskFourLegs}, {"panels", deskPanels}, {"pedestal", deskPedestal}}},
      {"chair",
       params.chairs,
       {{"four_legs", chairFourLegs},
        {"stool", chairStool},
        {"office", chairOffice},
        {"sled", chairSled}}},
      {"lamp", params.lamps, {{"pole", lampPole}, {"arm", lampArm}, {"block", lampBlock}}},
      {"rack", params.racks, {{"mug_tree", rackMugTree}}},
      {"bag", params.bags, {{"handle", bagWithHandle}}}};
  FurnitureSet set;
  set.seed = params.seed;
  Rng r(params.seed);
  for (const Kind& kind : kinds) {
    // Variants in turn from a random first one, so a set of n holds min(n, variants) of them.
    const std::size_t first = static_cast<std::size_t>(r.pick(kind.variants.size()));
    for (std::size_t i = 0; i < kind.count; ++i) {
      const auto& variant = kind.variants[(first + i) % kind.variants.size()];
      FurnitureShape shape;
      char name[64];
      std::snprintf(name, sizeof name, "%s_%02zu", kind.name, i + 1);
      shape.name = name;
      shape.kind = kind.name;
      shape.variant = variant.first;
      const Mesh canonical = variant.second(r);
      Eigen::Affine3f pose = Eigen::Affine3f::Identity();
      if (params.vary_units) {
        static const double units[] = {1.0, 0.01, 0.001};
        shape.metres_per_unit = units[r.pick(3)];
      }
      if (params.vary_pose) {
        const float yaw = r.angle();
        const V3 offset(r.uni(-0.5f, 0.5f), r.uni(-0.5f, 0.5f), r.uni(-0.5f, 0.5f));
        pose = Eigen::Translation3f(offset) * Eigen::AngleAxisf(yaw, V3::UnitZ());
        if (r.coin()) { // y up: canonical z to file y, (x, y, z) -> (x, z, -y)
          pose = Eigen::AngleAxisf(-kPi / 2, V3::UnitX()) * pose;
          shape.up = V3::UnitY();
        }
      }
      pose = Eigen::Scaling(static_cast<float>(1.0 / shape.metres_per_unit)) * pose;
      shape.mesh = prim::transform(canonical, pose);
      set.shapes.push_back(std::move(shape));
    }
  }
  return set;
}

} // namespace ibs
} // namespace pcl
