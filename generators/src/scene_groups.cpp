#include "scene_groups.h"

#include "scene_parts.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace pcl {
namespace ibs {
namespace scene_generator {
namespace {

using pair_generator::bounds;
using pair_generator::verticesOf;

bool full(const Group& g, int budget) {
  return static_cast<int>(g.items.size()) >= budget;
}

/** A real mesh of the type (if there is one, at the context's share) or the procedural one. */
template <typename Procedural>
Model pickModel(GroupContext& c, const std::string& type, Procedural procedural) {
  if (c.real.has(type) && c.r.coin(c.real_share))
    return c.real.pick(type, c.r);
  return procedural();
}

/** The top of an item standing in the group unturned (a cabinet, a table): its box's top. */
Surface topOf(const Group& g, int index, float margin = 0.01f) {
  const auto& b = g.items[index].box;
  return {index,
          Rect(b.min().head<2>() + Eigen::Vector2f::Constant(margin),
               b.max().head<2>() - Eigen::Vector2f::Constant(margin)),
          b.max().z()};
}

Surface within(Surface s, const Rect& region) {
  s.area = s.area.intersection(region);
  return s;
}

float smallYaw(Rng& r, float range) {
  return r.uni(-range, range);
}

/** The model stood on another item (a book on a book, a cup on a plate), in that item's frame:
 * its box inside the lower one's top. The index, or -1. */
int stackOn(Group& g, int lower, const std::string& type, const std::string& role,
            const Model& model, GroupContext& c) {
  if (lower < 0)
    return -1;
  const Eigen::AlignedBox3f lb = bounds(g.items[lower].model.mesh), ub = bounds(model.mesh);
  const Eigen::Vector2f lo = lb.min().head<2>() - ub.min().head<2>();
  const Eigen::Vector2f hi = lb.max().head<2>() - ub.max().head<2>();
  if ((hi.array() < lo.array()).any())
    return -1;
  // Half way to the lower one's edges at most: a round cup stays well on a round plate.
  const Eigen::Vector2f mid = (lo + hi) / 2, half = (hi - lo) / 4;
  const V3 at(c.r.uni(mid.x() - half.x(), mid.x() + half.x()),
              c.r.uni(mid.y() - half.y(), mid.y() + half.y()), lb.max().z() + c.gap);
  return tryAdd(g, makeItem(type, role, model, g.items[lower].pose * poseAt(at), lower));
}

/** A flat book on the surface or, at the given chance, on a book already there. */
int addBook(Group& g, const Surface& s, const std::string& role, int& last_book, float stack,
            GroupContext& c) {
  Model book = randomBookFlat(c.r, c.sizes);
  int at = -1;
  if (last_book >= 0 && c.r.coin(stack))
    at = stackOn(g, last_book, "book", "book_stacked", book, c);
  if (at < 0)
    at = placeOn(g, s, "book", role, book, smallYaw(c.r, 0.4f), c.gap, c.r);
  if (at >= 0)
    last_book = at;
  return at;
}

// --- chairs under tables --------------------------------------------------------------------

/** Max y of the chair (facing +y) at or above height z: over its vertices above z and its
 * edges' crossings of z. A triangle's part above z is the convex hull of those points, so every
 * point of the chair above z has y at most this. -inf if none. */
float frontOfTallPart(const pcl::PolygonMesh& mesh, float z) {
  const auto v = verticesOf(mesh);
  float e = -std::numeric_limits<float>::infinity();
  for (const auto& poly : mesh.polygons)
    for (std::size_t k = 0; k < poly.vertices.size(); ++k) {
      const V3 a = v[poly.vertices[k]].getVector3fMap();
      const V3 b = v[poly.vertices[(k + 1) % poly.vertices.size()]].getVector3fMap();
      if (a.z() >= z)
        e = std::max(e, a.y());
      if ((a.z() - z) * (b.z() - z) < 0)
        e = std::max(e, a.y() + (b.y() - a.y()) * (z - a.z()) / (b.z() - a.z()));
    }
  return e;
}

/**
 * The chair tucked under the table's edge whose outward normal is `n` (±x or ±y of the table
 * frame), centred at `t` along it: what is below the table's underside goes under it (between
 * the legs), what is above stays outside the edge. The index, or -1 if it does not fit.
 */
int tuckChair(Group& g, int table, const TableShape& shape, const Eigen::Vector2f& n, float t,
              Model chair, const std::string& role, GroupContext& c) {
  const Eigen::AlignedBox3f cb = bounds(chair.mesh);
  const float below = shape.underside() - 2 * c.gap - 0.01f; // chair frame, as it stands on gap
  const float tall_front = std::max(frontOfTallPart(chair.mesh, below), cb.min().y());
  const bool along_y = n.x() == 0;
  const float knee = along_y ? shape.kneeHalfX() : shape.kneeHalfY();
  const float half_width = std::max(-cb.min().x(), cb.max().x());
  if (std::abs(t) + half_width > knee - 0.01f)
    return -1;
  const float dist = along_y ? shape.depth / 2 : shape.width / 2;
  float clear = c.r.uni(0.01f, 0.06f);
  const float limit = dist - 0.05f; // the chair's front stays short of the table's middle
  clear += std::max(0.f, cb.max().y() - (tall_front + clear) - limit);
  chair.cover = {Eigen::AlignedBox3f(cb.min(), V3(cb.max().x(), cb.max().y(), below)),
                 Eigen::AlignedBox3f(V3(cb.min().x(), cb.min().y(), below),
                                     V3(cb.max().x(), tall_front, cb.max().z()))};
  const float yaw = std::atan2(n.x(), -n.y()); // turns the chair's +y to -n
  const Eigen::Vector2f tangent(-n.y(), n.x());
  const Eigen::Vector2f at = n * (dist + tall_front + clear) + tangent * t;
  Item it =
      makeItem("chair", role, chair, g.items[table].pose * poseAt(V3(at.x(), at.y(), c.gap), yaw));
  it.tucked = table;
  return tryAdd(g, std::move(it));
}

Model chairModel(GroupContext& c) {
  return pickModel(c, "chair", [&] { return randomChair(c.r, c.sizes); });
}

int addTable(Group& g, const TableShape& t, const std::string& role, GroupContext& c) {
  return tryAdd(g, makeItem("table", role, tableModel(t), poseAt(V3(0, 0, c.gap))));
}

/** A cabinet beside the group's furniture, its back flush with the group's back line. */
int addCabinet(Group& g, float x_edge, float side, float back_y, const std::string& role,
               GroupContext& c) {
  const Model cab = pickModel(c, "cabinet", [&] { return randomCabinet(c.r, c.sizes); });
  const Eigen::AlignedBox3f b = bounds(cab.mesh);
  const float x = x_edge + side * (c.r.uni(0.03f, 0.1f) + b.sizes().x() / 2);
  return tryAdd(g, makeItem("cabinet", role, cab, poseAt(V3(x, back_y - b.min().y(), c.gap))));
}

// --- the groups ------------------------------------------------------------------------------

Group desk(GroupContext& c, int budget) {
  Group g;
  g.against_wall = c.r.coin(0.6f);
  const TableShape t = randomDesk(c.r, c.sizes);
  const int desk = addTable(g, t, "desk", c);
  if (!full(g, budget) && c.r.coin(0.85f))
    tuckChair(g, desk, t, Eigen::Vector2f(0, 1), c.r.uni(-0.2f, 0.2f), chairModel(c),
              "chair_at_desk", c);
  const Surface top = topOf(g, desk);
  const Rect back(Eigen::Vector2f(-0.4f, top.area.min().y()), Eigen::Vector2f(0.4f, 0.f));
  const Rect front(Eigen::Vector2f(-0.35f, 0.f), Eigen::Vector2f(0.35f, top.area.max().y()));
  if (!full(g, budget)) {
    if (c.real.has("laptop") && c.r.coin(0.3f))
      placeOn(g, within(top, front), "laptop", "laptop_on_desk", c.real.pick("laptop", c.r),
              smallYaw(c.r, 0.2f), c.gap, c.r);
    else if (placeOn(g, within(top, back), "monitor", "monitor_on_desk",
                     randomMonitor(c.r, c.sizes), smallYaw(c.r, 0.1f), c.gap, c.r) >= 0 &&
             !full(g, budget) && c.r.coin(0.8f))
      placeOn(g, within(top, front), "keyboard", "keyboard_on_desk", randomKeyboard(c.r, c.sizes),
              smallYaw(c.r, 0.1f), c.gap, c.r);
  }
  if (!full(g, budget) && c.r.coin(0.55f))
    placeOn(g, top, "lamp", "lamp_on_desk",
            pickModel(c, "lamp", [&] { return randomLamp(c.r, c.sizes); }), c.r.angle(), c.gap,
            c.r);
  int last_book = -1;
  for (int books = c.r.pick(4); books > 0 && !full(g, budget); --books)
    addBook(g, top, "book_on_desk", last_book, 0.5f, c);
  if (!full(g, budget) && c.r.coin(0.5f))
    placeOn(g, top, "cup", "cup_on_desk", randomCup(c.r, c.sizes), 0, c.gap, c.r);
  if (!full(g, budget) && c.r.coin(0.45f))
    placeOn(g, top, "picture", "picture_on_desk", randomPictureFrame(c.r, c.sizes),
            smallYaw(c.r, 0.5f), c.gap, c.r);
  if (!full(g, budget) && c.real.has("plant") && c.r.coin(0.25f))
    placeOn(g, top, "plant", "plant_on_desk", c.real.pick("plant", c.r), c.r.angle(), c.gap, c.r);
  return g;
}

Group dining(GroupContext& c, int budget) {
  Group g;
  const TableShape t = randomDiningTable(c.r, c.sizes);
  const int table = addTable(g, t, "dining_table", c);
  const Surface top = topOf(g, table);
  struct Place {
    Eigen::Vector2f n;
    float t;
  };
  std::vector<Place> places;
  const int per_side = std::min(3, static_cast<int>(2 * t.kneeHalfX() / 0.56f));
  for (float side : {1.f, -1.f})
    if (c.r.coin(0.9f))
      for (int k = 0; k < per_side; ++k)
        places.push_back(
            {Eigen::Vector2f(0, side), (k + 0.5f) * 2 * t.kneeHalfX() / per_side - t.kneeHalfX()});
  for (float side : {1.f, -1.f})
    if (c.r.coin(0.3f))
      places.push_back({Eigen::Vector2f(side, 0), 0.f});
  for (const auto& p : places) {
    if (full(g, budget))
      break;
    if (tuckChair(g, table, t, p.n, p.t, chairModel(c), "chair_at_table", c) < 0)
      continue;
    // The place setting in front of the chair.
    const Eigen::Vector2f tangent(-p.n.y(), p.n.x());
    const Eigen::Vector2f centre =
        p.n * ((p.n.x() == 0 ? t.depth : t.width) / 2 - 0.2f) + tangent * p.t;
    const Eigen::Vector2f half = (tangent.cwiseAbs() * 0.22f + p.n.cwiseAbs() * 0.19f);
    const Surface setting = within(top, Rect(centre - half, centre + half));
    int plate = -1;
    if (!full(g, budget) && c.r.coin(0.7f))
      plate =
          placeOn(g, setting, "plate", "plate_on_table", randomPlate(c.r, c.sizes), 0, c.gap, c.r);
    if (!full(g, budget) && c.r.coin(0.6f)) {
      const Model cup = randomCup(c.r, c.sizes);
      if (plate < 0 || c.r.coin(0.5f) || stackOn(g, plate, "cup", "cup_on_plate", cup, c) < 0)
        placeOn(g, setting, "cup", "cup_on_table", cup, 0, c.gap, c.r);
    }
  }
  if (!full(g, budget) && c.r.coin(0.2f)) {
    int last_book = -1;
    addBook(g, top, "book_on_table", last_book, 0.f, c);
  }
  if (!full(g, budget) && c.real.has("laptop") && c.r.coin(0.3f))
    placeOn(g, top, "laptop", "laptop_on_table", c.real.pick("laptop", c.r), c.r.angle(), c.gap,
            c.r);
  return g;
}

/** A row of upright books, boxes, plates and book piles along one shelf board. */
void fillBoard(Group& g, int shelf, const ShelfShape& s, float level, float clearance, int budget,
               GroupContext& c) {
  float x = -s.innerHalfX() + c.gap + c.r.uni(0.f, 0.1f);
  const float back = -s.depth / 2 + 0.01f, front = s.depth / 2 - 0.01f;
  while (!full(g, budget)) {
    const float kind = c.r.uni(0, 1);
    Model m;
    std::string type = "book", role = "book_on_shelf";
    if (kind < 0.72f) {
      m = randomBookUpright(c.r, clearance, c.sizes);
    } else if (kind < 0.86f) {
      m = randomStorageBox(c.r, clearance, c.sizes);
      type = "box";
      role = "box_on_shelf";
    } else if (kind < 0.93f) {
      m = randomPlate(c.r, c.sizes);
      type = "plate";
      role = "plate_on_shelf";
    } else {
      m = randomBookFlat(c.r, c.sizes);
    }
    const Eigen::AlignedBox3f b = bounds(m.mesh);
    if (b.sizes().y() > front - back || b.sizes().z() > clearance)
      continue;
    const float cx = x - b.min().x();
    if (cx + b.max().x() > s.innerHalfX() - c.gap)
      return;
    const float cy = back - b.min().y() + c.r.uni(0, front - back - b.sizes().y());
    const int at = tryAdd(g, makeItem(type, role, m, poseAt(V3(cx, cy, level + c.gap)), shelf));
    x = cx + b.max().x() + c.r.uni(0.004f, 0.02f) + (c.r.coin(0.15f) ? c.r.uni(0.05f, 0.2f) : 0);
    // A pile: more flat books on the first.
    if (at >= 0 && role == "book_on_shelf" && b.sizes().z() < 0.06f)
      for (int up = at; !full(g, budget) && c.r.coin(0.5f);) {
        const Model book = randomBookFlat(c.r, c.sizes);
        if (g.items[up].box.max().z() + c.gap + bounds(book.mesh).sizes().z() > level + clearance)
          break;
        up = stackOn(g, up, "book", "book_stacked", book, c);
        if (up < 0)
          break;
      }
  }
}

Group shelf(GroupContext& c, int budget) {
  Group g;
  g.against_wall = true;
  const bool low = c.r.coin(0.5f);
  const ShelfShape s = randomShelf(c.r, low, c.sizes);
  const int shelf = tryAdd(g, makeItem("shelf", "shelf", shelfModel(s), poseAt(V3(0, 0, c.gap))));
  for (std::size_t i = 0; i + 1 < s.levels.size() && !full(g, budget); ++i) {
    const float clearance = s.levels[i + 1] - s.board - s.levels[i] - 2 * c.gap - 0.01f;
    fillBoard(g, shelf, s, s.levels[i] + c.gap, clearance,
              std::min(budget, static_cast<int>(g.items.size()) + 2 + c.r.pick(10)), c);
  }
  const Surface top = topOf(g, shelf);
  // A low shelf as a screen's stand, its keyboard put away beside it.
  const bool screen = low && !full(g, budget) && c.r.coin(0.6f) &&
                      placeOn(g, top, "monitor", "monitor_on_shelf", randomMonitor(c.r, c.sizes), 0,
                              c.gap, c.r) >= 0;
  if (low && !full(g, budget) && c.r.coin(screen ? 0.7f : 0.2f))
    placeOn(g, top, "keyboard", "keyboard_on_shelf", randomKeyboard(c.r, c.sizes),
            smallYaw(c.r, 0.1f), c.gap, c.r);
  if (!full(g, budget) && c.r.coin(low ? 0.5f : 0.2f))
    placeOn(g, top, "lamp", "lamp_on_shelf",
            pickModel(c, "lamp", [&] { return randomLamp(c.r, c.sizes); }), c.r.angle(), c.gap,
            c.r);
  if (!full(g, budget) && c.r.coin(0.4f))
    placeOn(g, top, "box", "box_on_shelf", randomStorageBox(c.r, 0.3f, c.sizes), 0, c.gap, c.r);
  if (!full(g, budget) && c.real.has("plant") && c.r.coin(0.3f))
    placeOn(g, top, "plant", "plant_on_shelf", c.real.pick("plant", c.r), c.r.angle(), c.gap, c.r);
  return g;
}

/** Lamps, books and cups on a cabinet's top. */
void dressCabinet(Group& g, int cabinet, const std::string& where, int budget, GroupContext& c) {
  if (cabinet < 0)
    return;
  const Surface top = topOf(g, cabinet);
  if (!full(g, budget) && c.r.coin(0.65f))
    placeOn(g, top, "lamp", "lamp_on_" + where,
            pickModel(c, "lamp", [&] { return randomLamp(c.r, c.sizes); }), c.r.angle(), c.gap,
            c.r);
  int last_book = -1;
  if (!full(g, budget) && c.r.coin(0.4f))
    addBook(g, top, "book_on_" + where, last_book, 0.f, c);
  if (!full(g, budget) && c.r.coin(0.3f))
    placeOn(g, top, "cup", "cup_on_" + where, randomCup(c.r, c.sizes), 0, c.gap, c.r);
}

Group bed(GroupContext& c, int budget) {
  Group g;
  g.against_wall = true;
  BedShape shape;
  const bool real = c.real.has("bed") && c.r.coin(c.real_share);
  Model m = real ? c.real.pick("bed", c.r) : randomBed(c.r, shape, c.sizes);
  const Eigen::AlignedBox3f b = bounds(m.mesh);
  const int bed = tryAdd(g, makeItem("bed", "bed", m, poseAt(V3(0, 0, c.gap))));
  for (float side : {-1.f, 1.f})
    if (!full(g, budget) && c.r.coin(0.75f))
      dressCabinet(g,
                   addCabinet(g, side < 0 ? b.min().x() : b.max().x(), side, b.min().y(),
                              "bedside_table", c),
                   "bedside", budget, c);
  if (real)
    return g;
  const Surface mattress{bed, shape.mattress, shape.mattress_top + c.gap};
  const Rect head(shape.mattress.min(),
                  Eigen::Vector2f(shape.mattress.max().x(), shape.mattress.min().y() + 0.6f));
  for (int k = c.r.pick(4); k > 0 && !full(g, budget); --k)
    placeOn(g, within(mattress, head), "cushion", "cushion_on_bed", randomCushion(c.r, c.sizes),
            smallYaw(c.r, 0.2f), c.gap, c.r);
  int last_book = -1;
  if (!full(g, budget) && c.r.coin(0.2f))
    addBook(g, mattress, "book_on_bed", last_book, 0.f, c);
  if (!full(g, budget) && c.real.has("laptop") && c.r.coin(0.3f))
    placeOn(g, mattress, "laptop", "laptop_on_bed", c.real.pick("laptop", c.r), c.r.angle(), c.gap,
            c.r);
  return g;
}

Group sofa(GroupContext& c, int budget) {
  Group g;
  g.against_wall = c.r.coin(0.5f);
  SofaShape shape;
  const int sofa =
      tryAdd(g, makeItem("sofa", "sofa", randomSofa(c.r, shape, c.sizes), poseAt(V3(0, 0, c.gap))));
  const Surface seat{sofa, shape.seat_area, shape.seat + c.gap};
  for (int k = 1 + c.r.pick(4); k > 0 && !full(g, budget); --k)
    placeOn(g, seat, "cushion", "cushion_on_sofa", randomCushion(c.r, c.sizes),
            smallYaw(c.r, 0.25f), c.gap, c.r);
  if (!full(g, budget) && c.r.coin(0.6f)) {
    const TableShape t = randomCoffeeTable(c.r, c.sizes);
    const float y = shape.depth / 2 + c.r.uni(0.3f, 0.45f) + t.depth / 2;
    const int table = tryAdd(g, makeItem("table", "coffee_table", tableModel(t),
                                         poseAt(V3(c.r.uni(-0.2f, 0.2f), y, c.gap))));
    if (table >= 0) {
      const Surface top = topOf(g, table);
      int last_book = -1;
      for (int k = c.r.pick(3); k > 0 && !full(g, budget); --k)
        addBook(g, top, "book_on_coffee_table", last_book, 0.4f, c);
      if (!full(g, budget) && c.r.coin(0.5f))
        placeOn(g, top, "cup", "cup_on_coffee_table", randomCup(c.r, c.sizes), 0, c.gap, c.r);
      if (!full(g, budget) && c.r.coin(0.25f))
        placeOn(g, top, "keyboard", "keyboard_on_coffee_table", randomKeyboard(c.r, c.sizes),
                c.r.angle(), c.gap, c.r);
      if (!full(g, budget) && c.real.has("laptop") && c.r.coin(0.2f))
        placeOn(g, top, "laptop", "laptop_on_coffee_table", c.real.pick("laptop", c.r), c.r.angle(),
                c.gap, c.r);
    }
  }
  if (!full(g, budget) && c.r.coin(0.5f)) {
    const float side = c.r.coin() ? 1.f : -1.f;
    dressCabinet(g, addCabinet(g, side * shape.width / 2, side, -shape.depth / 2, "side_table", c),
                 "side_table", budget, c);
  }
  return g;
}

Group freeChair(GroupContext& c) {
  Group g;
  g.against_wall = c.r.coin(0.6f);
  tryAdd(g, makeItem("chair", "chair_free", chairModel(c), poseAt(V3(0, 0, c.gap))));
  return g;
}

Group floorBoxes(GroupContext& c, int budget) {
  Group g;
  g.against_wall = c.r.coin(0.5f);
  float x = 0;
  for (int k = 1 + c.r.pick(3); k > 0 && !full(g, budget); --k) {
    const Model m = randomStorageBox(c.r, 0.5f, c.sizes);
    const Eigen::AlignedBox3f b = bounds(m.mesh);
    int at = tryAdd(g, makeItem("box", "box_on_floor", m,
                                poseAt(V3(x - b.min().x(), 0, c.gap), smallYaw(c.r, 0.05f))));
    x += b.sizes().x() + c.r.uni(0.02f, 0.15f);
    while (at >= 0 && !full(g, budget) && c.r.coin(0.35f)) {
      const int below = at;
      at = stackOn(g, at, "box", "box_stacked", randomStorageBox(c.r, 0.4f, c.sizes), c);
      // A box carrying a box relates to the stack on it as much as to what it stands on (its
      // first community in the hierarchy is the stack above: seed 83, scene_0003), so it is
      // not in the context of a box on the floor or the top of a stack: its own role. Only the
      // label changes; the geometry and the random draws are those of before.
      if (at >= 0)
        g.items[below].role = "box_under_box";
    }
  }
  return g;
}

Group plant(GroupContext& c) {
  Group g;
  g.against_wall = c.r.coin(0.5f);
  if (c.real.has("plant"))
    tryAdd(g, makeItem("plant", "plant_on_floor", c.real.pick("plant", c.r),
                       poseAt(V3(0, 0, c.gap), c.r.angle())));
  return g;
}

} // namespace

void scaleGroup(Group& g, float s) {
  for (auto& it : g.items) {
    Model m = it.model;
    m.mesh = pair_generator::scaledAbout(m.mesh, V3::Zero(), s);
    if (m.real >= 0)
      m.canonical = Eigen::Affine3f(Eigen::Scaling(s)) * m.canonical;
    else if (m.part)
      m.part = std::make_shared<const pcl::PolygonMesh>(
          pair_generator::scaledAbout(*m.part, V3::Zero(), s));
    for (auto& box : m.cover)
      box = Eigen::AlignedBox3f(box.min() * s, box.max() * s);
    Eigen::Affine3f pose = it.pose;
    pose.translation() *= s;
    Item scaled = makeItem(it.type, it.role, std::move(m), pose, it.support);
    scaled.tucked = it.tucked;
    scaled.resting = it.resting;
    it = std::move(scaled);
  }
}

Group buildGroup(GroupKind kind, GroupContext& c, int budget) {
  switch (kind) {
  case GroupKind::Desk:
    return desk(c, budget);
  case GroupKind::Dining:
    return dining(c, budget);
  case GroupKind::Shelf:
    return shelf(c, budget);
  case GroupKind::Bed:
    return bed(c, budget);
  case GroupKind::Sofa:
    return sofa(c, budget);
  case GroupKind::FreeChair:
    return freeChair(c);
  case GroupKind::FloorBoxes:
    return floorBoxes(c, budget);
  default:
    return plant(c);
  }
}

} // namespace scene_generator
} // namespace ibs
} // namespace pcl
