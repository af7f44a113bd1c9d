#include "scene_parts.h"

#include <pcl/ibs/primitives.h>

#include <memory>

namespace pcl {
namespace ibs {
namespace scene_generator {
namespace {

namespace prim = pcl::ibs::primitives;

pcl::PolygonMesh box(const V3& lo, const V3& hi) {
  return prim::makeBox(lo, hi);
}

/** A box centred on the vertical axis from z0 to z1. */
pcl::PolygonMesh slab(float w, float d, float z0, float z1, float cx = 0, float cy = 0) {
  return box(V3(cx - w / 2, cy - d / 2, z0), V3(cx + w / 2, cy + d / 2, z1));
}

pcl::PolygonMesh disc(float radius, float z0, float h, int segments = 32) {
  return prim::makeCylinder(V3(0, 0, z0), V3::UnitZ(), radius, h, segments);
}

} // namespace

Model partModel(pcl::PolygonMesh mesh) {
  Model m;
  m.mesh = std::move(mesh);
  m.part = std::make_shared<const pcl::PolygonMesh>(m.mesh);
  return m;
}

Model boxModel(float w, float d, float h) {
  return partModel(slab(w, d, 0, h));
}

Model tableModel(const TableShape& t) {
  std::vector<pcl::PolygonMesh> parts = {slab(t.width, t.depth, t.underside(), t.height)};
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      parts.push_back(slab(t.leg, t.leg, 0, t.underside(), sx * (t.width / 2 - t.inset - t.leg / 2),
                           sy * (t.depth / 2 - t.inset - t.leg / 2)));
  return partModel(prim::merge(parts));
}

namespace {
/** Ranges of width, depth, height, top thickness, leg side and leg inset, in that order. */
using TableRanges = float[6][2];

TableShape randomTable(Rng& r, const TableRanges& range) {
  float v[6];
  for (int k = 0; k < 6; ++k)
    v[k] = r.uni(range[k][0], range[k][1]);
  TableShape t;
  t.width = v[0];
  t.depth = v[1];
  t.height = v[2];
  t.top = v[3];
  t.leg = v[4];
  t.inset = v[5];
  return t;
}

bool varied(FurnitureSizes s) {
  return s == FurnitureSizes::Varied;
}

/** One draw from the narrow or the varied range of a size (the same number of draws either
 * way, so the layout a seed draws changes only where the sizes make things fit otherwise). */
float size(Rng& r, FurnitureSizes s, float narrow_lo, float narrow_hi, float varied_lo,
           float varied_hi) {
  return varied(s) ? r.uni(varied_lo, varied_hi) : r.uni(narrow_lo, narrow_hi);
}
} // namespace

// Where a size was drawn in a call's arguments the draws here follow the order GCC evaluated
// them in (last argument first), so that FurnitureSizes::Narrow gives the earlier generator's
// scenes byte for byte (test_scene_dataset).
//
// The varied ranges are those of furniture in real rooms (common catalogue and ergonomics
// figures): a type's height spans what one finds of it, so that the heights of different
// supports overlap (a coffee table, a sofa seat, a bed and a bedside table; a low desk, a dining
// table and a counter-height one) and vary within one type, as they do between real rooms.

TableShape randomDesk(Rng& r, FurnitureSizes s) {
  // Children's and low desks from 0.62 m, the 0.72-0.76 m standard, sit-stand desks raised.
  const TableRanges narrow = {{1.1f, 1.6f},    {0.6f, 0.8f},   {0.72f, 0.77f},
                              {0.025f, 0.04f}, {0.04f, 0.06f}, {0.02f, 0.06f}};
  const TableRanges wide = {{0.8f, 1.8f},    {0.5f, 0.85f},  {0.62f, 1.05f},
                            {0.018f, 0.05f}, {0.03f, 0.07f}, {0.01f, 0.08f}};
  return randomTable(r, varied(s) ? wide : narrow);
}

TableShape randomDiningTable(Rng& r, FurnitureSizes s) {
  // Low dining tables, the 0.72-0.76 m standard, counter (0.9 m) and bar (1.0 m) heights.
  const TableRanges narrow = {{1.2f, 2.2f},   {0.8f, 1.0f},   {0.72f, 0.77f},
                              {0.03f, 0.05f}, {0.05f, 0.08f}, {0.03f, 0.08f}};
  const TableRanges wide = {{1.0f, 2.4f},   {0.75f, 1.1f},  {0.68f, 1.02f},
                            {0.02f, 0.06f}, {0.04f, 0.09f}, {0.02f, 0.1f}};
  return randomTable(r, varied(s) ? wide : narrow);
}

TableShape randomCoffeeTable(Rng& r, FurnitureSizes s) {
  const TableRanges narrow = {{0.8f, 1.2f},   {0.5f, 0.7f},   {0.35f, 0.45f},
                              {0.02f, 0.04f}, {0.04f, 0.06f}, {0.02f, 0.05f}};
  const TableRanges wide = {{0.6f, 1.3f},   {0.4f, 0.8f},   {0.3f, 0.5f},
                            {0.02f, 0.05f}, {0.03f, 0.07f}, {0.02f, 0.06f}};
  return randomTable(r, varied(s) ? wide : narrow);
}

Model randomChair(Rng& r, FurnitureSizes s) {
  const float w = size(r, s, 0.40f, 0.48f, 0.38f, 0.52f);
  const float d = size(r, s, 0.40f, 0.46f, 0.38f, 0.50f);
  const float seat = size(r, s, 0.42f, 0.47f, 0.38f, 0.52f);
  const float thick = size(r, s, 0.03f, 0.05f, 0.02f, 0.06f);
  const float leg = size(r, s, 0.03f, 0.04f, 0.025f, 0.045f);
  const float back = size(r, s, 0.02f, 0.04f, 0.02f, 0.05f);
  const float back_top = seat + size(r, s, 0.35f, 0.45f, 0.3f, 0.5f);
  std::vector<pcl::PolygonMesh> parts = {slab(w, d, seat - thick, seat),
                                         slab(w, back, seat, back_top, 0, -d / 2 + back / 2)};
  for (int sx : {-1, 1})
    for (int sy : {-1, 1})
      parts.push_back(
          slab(leg, leg, 0, seat - thick, sx * (w / 2 - leg / 2), sy * (d / 2 - leg / 2)));
  return partModel(prim::merge(parts));
}

Model shelfModel(const ShelfShape& s) {
  const float top = s.levels.back();
  std::vector<pcl::PolygonMesh> parts;
  for (int sx : {-1, 1})
    parts.push_back(slab(s.side, s.depth, 0, top, sx * (s.width / 2 - s.side / 2)));
  for (float level : s.levels)
    parts.push_back(slab(s.width - 2 * s.side, s.depth, level - s.board, level));
  return partModel(prim::merge(parts));
}

ShelfShape randomShelf(Rng& r, bool low, FurnitureSizes sizes) {
  ShelfShape s;
  s.width = size(r, sizes, 0.6f, 1.2f, 0.5f, 1.6f);
  s.depth = size(r, sizes, 0.28f, 0.38f, 0.24f, 0.45f);
  s.side = size(r, sizes, 0.015f, 0.025f, 0.015f, 0.03f);
  s.board = size(r, sizes, 0.015f, 0.025f, 0.015f, 0.03f);
  const int boards = low ? 2 : 3 + r.pick(3);
  // Paperback to folio boards.
  const float spacing = size(r, sizes, 0.3f, 0.38f, 0.24f, 0.45f);
  const float base = size(r, sizes, 0.04f, 0.08f, 0.03f, 0.12f) + s.board;
  for (int i = 0; i < boards; ++i)
    s.levels.push_back(base + i * spacing);
  return s;
}

Model randomBed(Rng& r, BedShape& shape, FurnitureSizes s) {
  const float w =
      r.coin() ? size(r, s, 0.85f, 1.0f, 0.8f, 1.0f) : size(r, s, 1.35f, 1.8f, 1.35f, 1.9f);
  const float l = size(r, s, 1.95f, 2.15f, 1.9f, 2.2f);
  // Platform beds to tall frames: a mattress top from 0.26 to 0.7 m.
  const float base = size(r, s, 0.2f, 0.3f, 0.1f, 0.4f),
              mat = size(r, s, 0.16f, 0.25f, 0.14f, 0.3f);
  const float head = size(r, s, 0.04f, 0.07f, 0.03f, 0.08f);
  const float head_h = base + mat + size(r, s, 0.3f, 0.6f, 0.2f, 0.7f);
  const float mat_y0 = -l / 2 + head + 0.01f;
  shape.width = w;
  shape.length = l;
  shape.mattress_top = base + mat;
  shape.mattress =
      Rect(Eigen::Vector2f(-w / 2 + 0.02f, mat_y0), Eigen::Vector2f(w / 2 - 0.02f, l / 2 - 0.02f));
  return partModel(prim::merge({slab(w, l - head, 0, base, 0, head / 2),
                                box(V3(shape.mattress.min().x(), mat_y0, base),
                                    V3(shape.mattress.max().x(), l / 2 - 0.02f, base + mat)),
                                slab(w, head, 0, head_h, 0, -l / 2 + head / 2)}));
}

Model randomSofa(Rng& r, SofaShape& shape, FurnitureSizes s) {
  const float w = size(r, s, 1.5f, 2.4f, 1.3f, 2.6f), d = size(r, s, 0.8f, 0.95f, 0.75f, 1.05f);
  const float seat = size(r, s, 0.4f, 0.46f, 0.36f, 0.5f);
  const float back = size(r, s, 0.15f, 0.22f, 0.12f, 0.25f);
  const float back_h = size(r, s, 0.78f, 0.9f, 0.72f, 1.0f);
  const float arm = size(r, s, 0.12f, 0.2f, 0.08f, 0.25f);
  const float arm_h = size(r, s, 0.55f, 0.65f, 0.52f, 0.7f);
  shape.width = w;
  shape.depth = d;
  shape.seat = seat;
  shape.seat_area = Rect(Eigen::Vector2f(-w / 2 + arm + 0.01f, -d / 2 + back + 0.01f),
                         Eigen::Vector2f(w / 2 - arm - 0.01f, d / 2 - 0.02f));
  return partModel(prim::merge({slab(w - 2 * arm, d - back, 0, seat, 0, back / 2),
                                slab(w, back, 0, back_h, 0, -d / 2 + back / 2),
                                slab(arm, d - back, 0, arm_h, -w / 2 + arm / 2, back / 2),
                                slab(arm, d - back, 0, arm_h, w / 2 - arm / 2, back / 2)}));
}

Model randomCabinet(Rng& r, FurnitureSizes s) {
  // Bedside and side tables from 0.4 to 0.8 m: under and over a mattress's or a sofa arm's top.
  const float w = size(r, s, 0.4f, 0.55f, 0.35f, 0.65f), d = size(r, s, 0.35f, 0.45f, 0.3f, 0.5f);
  const float h = size(r, s, 0.45f, 0.6f, 0.4f, 0.8f);
  // A carcass on a plinth, with a drawer front a little proud of it.
  return partModel(
      prim::merge({slab(w - 0.04f, d - 0.04f, 0, 0.06f), slab(w, d - 0.02f, 0.06f, h, 0, -0.01f),
                   slab(w - 0.06f, 0.02f, h - 0.18f, h - 0.04f, 0, d / 2 - 0.01f)}));
}

Model randomMonitor(Rng& r, FurnitureSizes s) {
  // 17" to 34" screens.
  const float sw = size(r, s, 0.45f, 0.7f, 0.35f, 0.78f),
              sh = size(r, s, 0.28f, 0.42f, 0.22f, 0.48f);
  const float st = size(r, s, 0.02f, 0.04f, 0.015f, 0.05f);
  const float lift = size(r, s, 0.08f, 0.14f, 0.05f, 0.18f);
  const float foot_d = size(r, s, 0.14f, 0.2f, 0.12f, 0.22f);
  const float foot_w = size(r, s, 0.18f, 0.25f, 0.15f, 0.28f);
  return partModel(prim::merge({slab(foot_w, foot_d, 0, 0.015f),
                                slab(0.04f, 0.025f, 0.015f, lift + sh / 2, 0, -0.03f),
                                slab(sw, st, lift, lift + sh, 0, -0.03f + 0.0125f + st / 2)}));
}

Model randomKeyboard(Rng& r, FurnitureSizes s) {
  // Compact to full size.
  const float h = size(r, s, 0.018f, 0.03f, 0.015f, 0.035f);
  const float d = size(r, s, 0.12f, 0.16f, 0.1f, 0.18f), w = size(r, s, 0.38f, 0.46f, 0.28f, 0.48f);
  return boxModel(w, d, h);
}

Model randomLamp(Rng& r, FurnitureSizes s) {
  const float base_r = size(r, s, 0.06f, 0.09f, 0.05f, 0.11f);
  const float pole = size(r, s, 0.28f, 0.45f, 0.2f, 0.6f);
  const float shade_r = size(r, s, 0.09f, 0.14f, 0.07f, 0.18f);
  const float shade_h = size(r, s, 0.12f, 0.2f, 0.1f, 0.25f);
  return partModel(prim::merge({disc(base_r, 0, 0.02f),
                                prim::makeCylinder(V3(0, 0, 0.02f), V3::UnitZ(), 0.01f, pole, 16),
                                prim::makeSphere(V3(0, 0, 0.02f + pole), 0.03f, 2),
                                prim::makeTube(V3(0, 0, 0.02f + pole - shade_h / 2), V3::UnitZ(),
                                               shade_r - 0.006f, shade_r, shade_h, 32)}));
}

Model randomBookFlat(Rng& r, FurnitureSizes s) {
  const float h = size(r, s, 0.015f, 0.05f, 0.01f, 0.06f);
  const float d = size(r, s, 0.2f, 0.3f, 0.17f, 0.34f), w = size(r, s, 0.14f, 0.24f, 0.12f, 0.3f);
  return boxModel(w, d, h);
}

Model randomBookUpright(Rng& r, float max_h, FurnitureSizes s) {
  const float h = std::min(max_h, size(r, s, 0.18f, 0.3f, 0.15f, 0.38f));
  const float d = size(r, s, 0.14f, 0.24f, 0.12f, 0.3f),
              t = size(r, s, 0.015f, 0.06f, 0.01f, 0.07f);
  return boxModel(t, d, h);
}

Model randomPlate(Rng& r, FurnitureSizes s) {
  // Side plates to chargers.
  const float thick = size(r, s, 0.012f, 0.02f, 0.01f, 0.025f);
  return partModel(disc(size(r, s, 0.1f, 0.14f, 0.08f, 0.16f), 0, thick));
}

Model randomCup(Rng& r, FurnitureSizes s) {
  // Espresso cups to tall glasses.
  const float h = size(r, s, 0.07f, 0.11f, 0.06f, 0.14f);
  return partModel(disc(size(r, s, 0.03f, 0.045f, 0.028f, 0.05f), 0, h, 24));
}

Model randomStorageBox(Rng& r, float max_h, FurnitureSizes s) {
  const float h = std::min(max_h, size(r, s, 0.12f, 0.4f, 0.1f, 0.45f));
  const float d = size(r, s, 0.18f, 0.4f, 0.15f, 0.45f), w = size(r, s, 0.18f, 0.45f, 0.15f, 0.5f);
  return boxModel(w, d, h);
}

Model randomCushion(Rng& r, FurnitureSizes s) {
  const float h = size(r, s, 0.1f, 0.18f, 0.08f, 0.2f);
  const float d = size(r, s, 0.3f, 0.45f, 0.28f, 0.5f), w = size(r, s, 0.32f, 0.48f, 0.3f, 0.55f);
  return boxModel(w, d, h);
}

Model randomPictureFrame(Rng& r, FurnitureSizes s) {
  const float w = size(r, s, 0.1f, 0.22f, 0.08f, 0.28f), h = size(r, s, 0.12f, 0.25f, 0.1f, 0.3f);
  return partModel(
      prim::merge({slab(w, 0.015f, 0, h), slab(w * 0.6f, 0.06f, 0, 0.01f, 0, -0.0375f)}));
}

Model randomWallPicture(Rng& r, FurnitureSizes s) {
  const float h = size(r, s, 0.25f, 0.8f, 0.2f, 0.9f);
  const float t = size(r, s, 0.015f, 0.04f, 0.01f, 0.05f), w = size(r, s, 0.3f, 1.0f, 0.25f, 1.2f);
  return boxModel(w, t, h);
}

} // namespace scene_generator
} // namespace ibs
} // namespace pcl
