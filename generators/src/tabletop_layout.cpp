#include "tabletop_layout.h"

#include "mesh_placement.h"

#include <pcl/ibs/primitives.h>

#include <algorithm>
#include <cmath>

namespace pcl {
namespace ibs {
namespace simulated_scans {
namespace {

namespace prim = pcl::ibs::primitives;
using pair_generator::Rng;
using V3 = Eigen::Vector3f;

/** A group in its own frame: z = 0 the table's top, the pair axis x. Indices are the group's. */
struct Group {
  std::vector<SimulatedObject> objects;
};

float radiusOf(const Group& g) {
  float r = 0.f;
  for (const auto& o : g.objects)
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector2f corner((c & 1) ? o.bounds.max().x() : o.bounds.min().x(),
                                   (c & 2) ? o.bounds.max().y() : o.bounds.min().y());
      r = std::max(r, corner.norm());
    }
  return r;
}

SimulatedObject made(pcl::PolygonMesh mesh, const std::string& source) {
  SimulatedObject o;
  o.source = source;
  o.bounds = pair_generator::bounds(mesh);
  o.mesh = std::move(mesh);
  return o;
}

/** A box of sides x, y and height z, its base centred at (cx, cy, base). Boxes keep the group's
 * axes, so two of them side by side touch face to face. */
SimulatedObject box(const V3& size, float cx, float cy, float base) {
  return made(prim::makeBox(V3(cx - size.x() / 2, cy - size.y() / 2, base),
                            V3(cx + size.x() / 2, cy + size.y() / 2, base + size.z())),
              "box");
}

V3 drawBoxSize(Rng& r, const SimulatedScanParameters& p, float max_side) {
  const float hi = std::min(max_side, p.max_size);
  V3 s(r.uni(p.min_size, hi), r.uni(p.min_size, hi), r.uni(std::max(0.03f, p.min_size * 0.8f), hi));
  return s;
}

/** A real mesh turned by a random yaw, scaled to a largest extent in [min_size, max_size] (and
 * a horizontal extent of at most max_footprint), its base centred at (cx, cy, base). */
SimulatedObject mesh(Rng& r, const SimulatedScanParameters& p, const std::vector<UnitMesh>& meshes,
                     float max_footprint, float cx, float cy, float base) {
  const UnitMesh& m = meshes[static_cast<std::size_t>(r.pick(static_cast<int>(meshes.size())))];
  pcl::PolygonMesh turned = pair_generator::yawedAbout(m.mesh, V3::Zero(), r.angle());
  const Eigen::AlignedBox3f b = pair_generator::bounds(turned);
  const float footprint = std::max(b.sizes().x(), b.sizes().y());
  const float hi = std::min(p.max_size, max_footprint / std::max(footprint, 1e-6f));
  const float size = r.uni(std::min(p.min_size, hi), hi);
  turned = pair_generator::scaledAbout(turned, V3::Zero(), size);
  const Eigen::AlignedBox3f sb = pair_generator::bounds(turned);
  // Centre its bounds over (cx, cy); its base (lowest vertex, z = 0 after scaling) at `base`.
  turned = pair_generator::translated(
      turned, V3(cx - sb.center().x(), cy - sb.center().y(), base - sb.min().z()));
  return made(std::move(turned), m.source);
}

SimulatedObject item(Rng& r, const SimulatedScanParameters& p, const std::vector<UnitMesh>& meshes,
                     float cx, float cy) {
  if (r.coin(p.box_share))
    return box(drawBoxSize(r, p, p.max_size), cx, cy, 0.f);
  return mesh(r, p, meshes, p.max_size, cx, cy, 0.f);
}

/** A stack: a box on the table, on it a box or a mesh (inside its top, 1 cm in), and when
 * `levels` is 3 and the second is a box, a third on that. */
Group stack(Rng& r, const SimulatedScanParameters& p, const std::vector<UnitMesh>& meshes,
            int levels) {
  Group g;
  const float side = std::max(p.min_size, kStackBaseMinSide);
  V3 s(r.uni(side, p.max_size), r.uni(side, p.max_size), r.uni(0.04f, 0.15f));
  g.objects.push_back(box(s, 0.f, 0.f, 0.f));
  for (int level = 1; level < levels; ++level) {
    const SimulatedObject& below = g.objects.back();
    if (below.source != "box")
      break;
    const Eigen::AlignedBox3f& b = below.bounds;
    const float room = std::min(b.sizes().x(), b.sizes().y()) - 0.02f;
    if (room < p.min_size)
      break;
    SimulatedObject top;
    const bool as_box = level + 1 < levels || r.coin(0.5f);
    if (as_box) {
      const V3 t(r.uni(p.min_size, b.sizes().x() - 0.02f), r.uni(p.min_size, b.sizes().y() - 0.02f),
                 r.uni(0.03f, 0.12f));
      const float cx = b.center().x() + r.uni(-1.f, 1.f) * (b.sizes().x() - 0.02f - t.x()) / 2;
      const float cy = b.center().y() + r.uni(-1.f, 1.f) * (b.sizes().y() - 0.02f - t.y()) / 2;
      top = box(t, cx, cy, b.max().z());
    } else {
      top = mesh(r, p, meshes, room, b.center().x(), b.center().y(), b.max().z());
    }
    top.placement = Placement::Stacked;
    top.support = static_cast<int>(g.objects.size()) - 1;
    g.objects.push_back(std::move(top));
  }
  return g;
}

/** Two objects on the table side by side along x, the second's bounds `gap` from the first's
 * (0: touching), overlapping in y. */
Group pair(Rng& r, const SimulatedScanParameters& p, const std::vector<UnitMesh>& meshes,
           float gap) {
  Group g;
  g.objects.push_back(item(r, p, meshes, 0.f, 0.f));
  SimulatedObject b = item(r, p, meshes, 0.f, 0.f);
  const Eigen::AlignedBox3f& a = g.objects[0].bounds;
  // y: the smaller of the two lies within the larger's span, so their faces meet along x.
  const float slack = std::abs(a.sizes().y() - b.bounds.sizes().y()) / 2;
  const V3 shift(a.max().x() + gap - b.bounds.min().x(),
                 a.center().y() - b.bounds.center().y() + r.uni(-1.f, 1.f) * slack, 0.f);
  b.mesh = pair_generator::translated(b.mesh, shift);
  b.bounds.translate(shift);
  b.placement = gap > 0.f ? Placement::BesideNear : Placement::BesideTouching;
  b.neighbour = 0;
  b.gap = gap;
  g.objects[0].placement = b.placement;
  g.objects[0].neighbour = 1;
  g.objects[0].gap = gap;
  g.objects.push_back(std::move(b));
  // Centre the group on its origin (its radius is measured from there).
  Eigen::AlignedBox3f all = g.objects[0].bounds;
  all.extend(g.objects[1].bounds);
  const V3 c(-all.center().x(), -all.center().y(), 0.f);
  for (auto& o : g.objects) {
    o.mesh = pair_generator::translated(o.mesh, c);
    o.bounds.translate(c);
  }
  return g;
}

Group drawGroup(Rng& r, const SimulatedScanParameters& p, const std::vector<UnitMesh>& meshes,
                std::size_t budget) {
  const int kind = budget >= 2 ? r.pick(4) : 0;
  switch (kind) {
  case 1:
    return stack(r, p, meshes, budget >= 3 && r.coin(0.3f) ? 3 : 2);
  case 2:
    return pair(r, p, meshes, 0.f);
  case 3:
    return pair(r, p, meshes, r.uni(p.min_gap, p.max_gap));
  default: {
    Group g;
    g.objects.push_back(item(r, p, meshes, 0.f, 0.f));
    return g;
  }
  }
}

} // namespace

bool drawLayout(Rng& r, const SimulatedScanParameters& p, const std::vector<UnitMesh>& meshes,
                TabletopLayout& layout) {
  const float w = r.uni(0.9f, 1.4f), d = r.uni(0.6f, 0.9f), h = r.uni(0.70f, 0.78f);
  const float thick = 0.03f, leg = 0.05f, inset = 0.03f;
  layout = TabletopLayout();
  layout.top = Eigen::AlignedBox3f(V3(-w / 2, -d / 2, h - thick), V3(w / 2, d / 2, h));
  layout.table_parts.push_back(prim::makeBox(layout.top.min(), layout.top.max()));
  for (int c = 0; c < 4; ++c) {
    const float x = (c & 1) ? w / 2 - inset - leg : -w / 2 + inset;
    const float y = (c & 2) ? d / 2 - inset - leg : -d / 2 + inset;
    layout.table_parts.push_back(prim::makeBox(V3(x, y, 0.f), V3(x + leg, y + leg, h - thick)));
  }
  const std::size_t n =
      p.min_objects +
      static_cast<std::size_t>(r.pick(static_cast<int>(p.max_objects - p.min_objects + 1)));
  struct Placed {
    Eigen::Vector2f centre;
    float radius;
  };
  std::vector<Placed> placed;
  // Objects stay within the middle of the table (5 cm in from its edge), so each rests on it.
  const float margin = 0.05f;
  int failures = 0;
  while (layout.objects.size() < n && failures < 40) {
    Group g = drawGroup(r, p, meshes, n - layout.objects.size());
    if (layout.objects.size() + g.objects.size() > n) {
      ++failures;
      continue;
    }
    const float radius = radiusOf(g);
    bool ok = false;
    Eigen::Vector2f c;
    for (int attempt = 0; attempt < 60 && !ok; ++attempt) {
      c = Eigen::Vector2f(r.uni(-w / 2 + margin + radius, w / 2 - margin - radius),
                          r.uni(-d / 2 + margin + radius, d / 2 - margin - radius));
      if (w / 2 - margin - radius <= -w / 2 + margin + radius ||
          d / 2 - margin - radius <= -d / 2 + margin + radius)
        break;
      ok = std::all_of(placed.begin(), placed.end(), [&](const Placed& q) {
        return (q.centre - c).norm() >= q.radius + radius + p.group_clearance;
      });
    }
    if (!ok) {
      ++failures;
      continue;
    }
    placed.push_back({c, radius});
    const Eigen::Affine3f pose =
        Eigen::Translation3f(c.x(), c.y(), h) * Eigen::AngleAxisf(r.angle(), V3::UnitZ());
    const int first = static_cast<int>(layout.objects.size());
    for (auto& o : g.objects) {
      o.mesh = prim::transform(o.mesh, pose);
      o.bounds = pair_generator::bounds(o.mesh);
      if (o.support >= 0)
        o.support += first;
      if (o.neighbour >= 0)
        o.neighbour += first;
      o.label = static_cast<std::uint32_t>(20 + 10 * layout.objects.size());
      layout.objects.push_back(std::move(o));
    }
  }
  return layout.objects.size() >= p.min_objects;
}

} // namespace simulated_scans
} // namespace ibs
} // namespace pcl
