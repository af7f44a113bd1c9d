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
} // namespace

TableShape randomDesk(Rng& r) {
  const TableRanges desk = {{1.1f, 1.6f},    {0.6f, 0.8f},   {0.72f, 0.77f},
                            {0.025f, 0.04f}, {0.04f, 0.06f}, {0.02f, 0.06f}};
  return randomTable(r, desk);
}

TableShape randomDiningTable(Rng& r) {
  const TableRanges dining = {{1.2f, 2.2f},   {0.8f, 1.0f},   {0.72f, 0.77f},
                              {0.03f, 0.05f}, {0.05f, 0.08f}, {0.03f, 0.08f}};
  return randomTable(r, dining);
}

TableShape randomCoffeeTable(Rng& r) {
  const TableRanges coffee = {{0.8f, 1.2f},   {0.5f, 0.7f},   {0.35f, 0.45f},
                              {0.02f, 0.04f}, {0.04f, 0.06f}, {0.02f, 0.05f}};
  return randomTable(r, coffee);
}

Model randomChair(Rng& r) {
  const float w = r.uni(0.40f, 0.48f), d = r.uni(0.40f, 0.46f);
  const float seat = r.uni(0.42f, 0.47f), thick = r.uni(0.03f, 0.05f);
  const float leg = r.uni(0.03f, 0.04f), back = r.uni(0.02f, 0.04f);
  const float back_top = seat + r.uni(0.35f, 0.45f);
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

ShelfShape randomShelf(Rng& r, bool low) {
  ShelfShape s;
  s.width = r.uni(0.6f, 1.2f);
  s.depth = r.uni(0.28f, 0.38f);
  s.side = r.uni(0.015f, 0.025f);
  s.board = r.uni(0.015f, 0.025f);
  const int boards = low ? 2 : 3 + r.pick(3);
  const float spacing = r.uni(0.3f, 0.38f);
  const float base = r.uni(0.04f, 0.08f) + s.board;
  for (int i = 0; i < boards; ++i)
    s.levels.push_back(base + i * spacing);
  return s;
}

Model randomBed(Rng& r, BedShape& shape) {
  const float w = r.coin() ? r.uni(0.85f, 1.0f) : r.uni(1.35f, 1.8f);
  const float l = r.uni(1.95f, 2.15f), base = r.uni(0.2f, 0.3f), mat = r.uni(0.16f, 0.25f);
  const float head = r.uni(0.04f, 0.07f), head_h = base + mat + r.uni(0.3f, 0.6f);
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

Model randomSofa(Rng& r, SofaShape& shape) {
  const float w = r.uni(1.5f, 2.4f), d = r.uni(0.8f, 0.95f), seat = r.uni(0.4f, 0.46f);
  const float back = r.uni(0.15f, 0.22f), back_h = r.uni(0.78f, 0.9f);
  const float arm = r.uni(0.12f, 0.2f), arm_h = r.uni(0.55f, 0.65f);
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

Model randomCabinet(Rng& r) {
  const float w = r.uni(0.4f, 0.55f), d = r.uni(0.35f, 0.45f), h = r.uni(0.45f, 0.6f);
  // A carcass on a plinth, with a drawer front a little proud of it.
  return partModel(
      prim::merge({slab(w - 0.04f, d - 0.04f, 0, 0.06f), slab(w, d - 0.02f, 0.06f, h, 0, -0.01f),
                   slab(w - 0.06f, 0.02f, h - 0.18f, h - 0.04f, 0, d / 2 - 0.01f)}));
}

Model randomMonitor(Rng& r) {
  const float sw = r.uni(0.45f, 0.7f), sh = r.uni(0.28f, 0.42f), st = r.uni(0.02f, 0.04f);
  const float lift = r.uni(0.08f, 0.14f);
  return partModel(prim::merge({slab(r.uni(0.18f, 0.25f), r.uni(0.14f, 0.2f), 0, 0.015f),
                                slab(0.04f, 0.025f, 0.015f, lift + sh / 2, 0, -0.03f),
                                slab(sw, st, lift, lift + sh, 0, -0.03f + 0.0125f + st / 2)}));
}

Model randomKeyboard(Rng& r) {
  return boxModel(r.uni(0.38f, 0.46f), r.uni(0.12f, 0.16f), r.uni(0.018f, 0.03f));
}

Model randomLamp(Rng& r) {
  const float base_r = r.uni(0.06f, 0.09f), pole = r.uni(0.28f, 0.45f);
  const float shade_r = r.uni(0.09f, 0.14f), shade_h = r.uni(0.12f, 0.2f);
  return partModel(prim::merge({disc(base_r, 0, 0.02f),
                                prim::makeCylinder(V3(0, 0, 0.02f), V3::UnitZ(), 0.01f, pole, 16),
                                prim::makeSphere(V3(0, 0, 0.02f + pole), 0.03f, 2),
                                prim::makeTube(V3(0, 0, 0.02f + pole - shade_h / 2), V3::UnitZ(),
                                               shade_r - 0.006f, shade_r, shade_h, 32)}));
}

Model randomBookFlat(Rng& r) {
  return boxModel(r.uni(0.14f, 0.24f), r.uni(0.2f, 0.3f), r.uni(0.015f, 0.05f));
}

Model randomBookUpright(Rng& r, float max_h) {
  const float h = std::min(max_h, r.uni(0.18f, 0.3f));
  return boxModel(r.uni(0.015f, 0.06f), r.uni(0.14f, 0.24f), h);
}

Model randomPlate(Rng& r) {
  return partModel(disc(r.uni(0.1f, 0.14f), 0, r.uni(0.012f, 0.02f)));
}

Model randomCup(Rng& r) {
  return partModel(disc(r.uni(0.03f, 0.045f), 0, r.uni(0.07f, 0.11f), 24));
}

Model randomStorageBox(Rng& r, float max_h) {
  return boxModel(r.uni(0.18f, 0.45f), r.uni(0.18f, 0.4f), std::min(max_h, r.uni(0.12f, 0.4f)));
}

Model randomCushion(Rng& r) {
  return boxModel(r.uni(0.32f, 0.48f), r.uni(0.3f, 0.45f), r.uni(0.1f, 0.18f));
}

Model randomPictureFrame(Rng& r) {
  const float w = r.uni(0.1f, 0.22f), h = r.uni(0.12f, 0.25f);
  return partModel(
      prim::merge({slab(w, 0.015f, 0, h), slab(w * 0.6f, 0.06f, 0, 0.01f, 0, -0.0375f)}));
}

Model randomWallPicture(Rng& r) {
  return boxModel(r.uni(0.3f, 1.0f), r.uni(0.015f, 0.04f), r.uni(0.25f, 0.8f));
}

} // namespace scene_generator
} // namespace ibs
} // namespace pcl
