#include <pcl/ibs/convex_hull_2d.h>
#include <pcl/ibs/filters/mesh_inside_test.h>
#include <pcl/ibs/filters/mesh_sampling.h>
#include <pcl/ibs/object_surface.h>
#include <pcl/ibs/synthesis/mesh_heights.h>
#include <pcl/ibs/synthesis/peg_linking.h>
#include <pcl/ibs/synthesis/placement_oracle.h>

#include <pcl/conversions.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace pcl {
namespace ibs {

const char* placementRelationName(PlacementRelation relation) {
  switch (relation) {
  case PlacementRelation::TuckedUnder:
    return "tucked_under";
  case PlacementRelation::HangingOn:
    return "hanging_on";
  case PlacementRelation::OnTopOf:
    return "on_top_of";
  }
  return "";
}

bool parsePlacementRelation(const std::string& name, PlacementRelation& relation) {
  for (const auto r :
       {PlacementRelation::TuckedUnder, PlacementRelation::HangingOn, PlacementRelation::OnTopOf})
    if (name == placementRelationName(r)) {
      relation = r;
      return true;
    }
  return false;
}

namespace {

using Point2 = Eigen::Vector2f;
using Polygon2 = std::vector<Point2, Eigen::aligned_allocator<Point2>>;

/** The scene's frame: heights along up, horizontal coordinates in the plane normal to it. */
struct Frame {
  Eigen::Vector3f up, e1, e2;
  explicit Frame(const Eigen::Vector3f& u) : up(u.normalized()) {
    e1 = up.unitOrthogonal();
    e2 = up.cross(e1);
  }
  float height(const Eigen::Vector3f& p) const { return up.dot(p); }
  Point2 flat(const Eigen::Vector3f& p) const { return {e1.dot(p), e2.dot(p)}; }
};

/** One object's surface samples, each with its polygon's unit normal, and its solid. */
struct Solid {
  std::vector<Eigen::Vector3f> points, normals;
  Eigen::Vector3f centre = Eigen::Vector3f::Zero(); ///< area-weighted: uniform samples' mean
  float low = 0.f, high = 0.f;                      ///< lowest and highest height
  MeshInsideTest inside;
  ObjectSurface::ConstPtr surface;
  std::string error;
};

void makeSolid(const pcl::PolygonMesh::ConstPtr& mesh, const Frame& frame,
               const PlacementOracleParameters& params, Solid& s) {
  MeshSampling sampling;
  sampling.setInputMesh(mesh);
  sampling.setTargetSamples(params.samples_per_object);
  sampling.setSeed(params.seed);
  pcl::PointCloud<pcl::PointXYZ> cloud, vertices;
  std::vector<std::uint32_t> polygon;
  if (!sampling.filter(cloud, polygon)) {
    s.error = "cannot sample the mesh";
    return;
  }
  pcl::fromPCLPointCloud2(mesh->cloud, vertices);
  s.inside.setOpenMeshesByWindingNumber(true);
  s.inside.setAcceptNonManifold(true);
  s.surface = ObjectSurface::fromMesh(*mesh);
  if (!s.inside.setMesh(*mesh) || !s.surface) {
    s.error = "cannot build the mesh's inside test";
    return;
  }
  s.low = std::numeric_limits<float>::max();
  s.high = -s.low;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const auto& idx = mesh->polygons[polygon[i]].vertices;
    const Eigen::Vector3f a = vertices[idx[0]].getVector3fMap(),
                          b = vertices[idx[1]].getVector3fMap(),
                          c = vertices[idx[2]].getVector3fMap();
    s.points.push_back(cloud[i].getVector3fMap());
    s.normals.push_back((b - a).cross(c - a).normalized());
    s.centre += s.points.back();
    s.low = std::min(s.low, frame.height(s.points.back()));
    s.high = std::max(s.high, frame.height(s.points.back()));
  }
  s.centre /= static_cast<float>(s.points.size());
}

bool horizontal(const Solid& s, std::size_t i, const Frame& frame,
                const PlacementOracleParameters& params) {
  return std::abs(s.normals[i].dot(frame.up)) >= params.facing_cos;
}

/** The convex hull, counter-clockwise (convex_hull_2d.h). */
Polygon2 convexHull(Polygon2 p) {
  return convexHull2D(std::move(p));
}

bool insideHull(const Polygon2& hull, const Point2& q) {
  return insideConvexHull2D(hull, q);
}

float hullArea(const Polygon2& hull) {
  float area = 0.f;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Point2 a = hull[i], b = hull[(i + 1) % hull.size()];
    area += a.x() * b.y() - a.y() * b.x();
  }
  return 0.5f * std::abs(area);
}

/** An object's dominant horizontal layer above `min_fraction` of its height: the 1 cm bin whose
 * window of three bins holds the most horizontal samples (of bins within 80 % of the best, the
 * highest: a top's or a seat's upper face, not its underside). `level` is the bin's centre,
 * `underside` the nearest bin below it within 10 cm holding half as many (else the level), and
 * `members` the horizontal samples within 1.5 cm of the level. */
struct Layer {
  float level = 0.f, underside = 0.f;
  std::vector<std::size_t> members;
};

Layer dominantLayer(const Solid& s, const Frame& frame, float min_fraction,
                    const PlacementOracleParameters& params) {
  const float bin = 0.01f, from = s.low + min_fraction * (s.high - s.low);
  std::map<int, int> count;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const float h = frame.height(s.points[i]);
    if (h >= from && horizontal(s, i, frame, params))
      ++count[static_cast<int>(std::floor(h / bin))];
  }
  Layer layer;
  if (count.empty())
    return layer;
  auto window = [&](int k) {
    int n = 0;
    for (int d = -1; d <= 1; ++d)
      n += count.count(k + d) ? count.at(k + d) : 0;
    return n;
  };
  int best = 0;
  for (const auto& [k, n] : count)
    best = std::max(best, window(k));
  int chosen = count.begin()->first;
  for (const auto& [k, n] : count)
    if (window(k) >= 0.8f * best)
      chosen = k; // ascending: the last is the highest
  layer.level = (chosen + 0.5f) * bin;
  layer.underside = layer.level;
  for (int k = chosen - 3; k >= chosen - 10; --k)
    if (count.count(k) && count.at(k) >= 0.5f * count.at(chosen)) {
      layer.underside = (k + 0.5f) * bin;
      break;
    }
  for (std::size_t i = 0; i < s.points.size(); ++i)
    if (horizontal(s, i, frame, params) &&
        std::abs(frame.height(s.points[i]) - layer.level) <= 1.5f * bin)
      layer.members.push_back(i);
  return layer;
}

Polygon2 flatHull(const Solid& s, const std::vector<std::size_t>& members, const Frame& frame) {
  Polygon2 flat;
  for (const std::size_t i : members)
    flat.push_back(frame.flat(s.points[i]));
  return convexHull(flat);
}

/** Samples of `a` inside `b`: the deepest (exact distance to b's surface) and their share. */
std::pair<float, float> inside(const Solid& a, const Solid& b) {
  float depth = 0.f;
  std::size_t n = 0;
  for (const auto& p : a.points)
    if (b.inside.isInside(p)) {
      ++n;
      depth = std::max(depth, b.surface->nearest(p).distance);
    }
  return {depth, static_cast<float>(n) / std::max<std::size_t>(a.points.size(), 1)};
}

void tuckedUnder(const Solid& a, const Solid& b, const Frame& frame,
                 const PlacementOracleParameters& params, PlacementVerdict& v) {
  const Layer seat = dominantLayer(a, frame, params.seat_min_height, params);
  const Layer top = dominantLayer(b, frame, params.top_min_height, params);
  v.seat_height = seat.level;
  v.top_underside = top.underside;
  if (seat.members.empty() || top.members.empty()) {
    v.reason = seat.members.empty() ? "no seat (no horizontal surface)" : "no top";
    return;
  }
  const Polygon2 hull = flatHull(b, top.members, frame);
  std::size_t under = 0;
  for (const std::size_t i : seat.members)
    under += frame.height(a.points[i]) < top.underside && insideHull(hull, frame.flat(a.points[i]));
  v.tucked_share = static_cast<float>(under) / seat.members.size();
  if (v.tucked_share < params.tucked_share)
    v.reason = "seat not under the top";
}

/** The earlier curve test, kept to report beside the linking test (PlacementVerdict::
 * gap_rule_valid): seen along the principal axis of b's samples within reach of a's top
 * handle_fraction, that quarter's samples leave one gap under 180 degrees, opening downward, and
 * a's centre of mass is below. Closed loops leave no real gap (its direction is then a few
 * samples' say) and a loop over a peg's end cap is round the peg's line too. */
void gapRule(const Solid& a, const Solid& b, const Frame& frame,
             const PlacementOracleParameters& params, PlacementVerdict& v) {
  const float from = a.high - params.handle_fraction * (a.high - a.low);
  std::vector<Eigen::Vector3f> handle;
  Eigen::AlignedBox3f reach;
  for (const auto& p : a.points)
    if (frame.height(p) >= from) {
      handle.push_back(p);
      reach.extend(p);
    }
  reach.min().array() -= params.contact_tolerance;
  reach.max().array() += params.contact_tolerance;
  std::vector<Eigen::Vector3f> peg;
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  for (const auto& p : b.points)
    if (reach.contains(p)) {
      peg.push_back(p);
      centre += p;
    }
  if (peg.size() < 3)
    return;
  centre /= static_cast<float>(peg.size());
  Eigen::Matrix3f cov = Eigen::Matrix3f::Zero();
  for (const auto& p : peg)
    cov += (p - centre) * (p - centre).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3f> pca(cov);
  const Eigen::Vector3f axis = pca.eigenvectors().col(2);
  // Seen along the peg: directions from its centre line to the handle's samples.
  const Eigen::Vector3f down = (-frame.up + frame.up.dot(axis) * axis).normalized();
  const Eigen::Vector3f side = axis.cross(down);
  std::vector<float> angles;
  for (const auto& p : handle) {
    const Eigen::Vector3f r = p - centre - axis.dot(p - centre) * axis;
    if (r.norm() > 1e-6f)
      angles.push_back(std::atan2(side.dot(r), down.dot(r)));
  }
  std::sort(angles.begin(), angles.end());
  float gap = 0.f, gap_middle = 0.f;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const float next = i + 1 < angles.size() ? angles[i + 1] : angles[0] + 2.f * float(M_PI);
    if (next - angles[i] > gap) {
      gap = next - angles[i];
      gap_middle = angles[i] + 0.5f * gap;
    }
  }
  v.gap_rule_gap_deg = gap * 180.f / float(M_PI);
  const float middle = std::remainder(gap_middle, 2.f * float(M_PI)); // 0 = straight down
  v.gap_rule_valid = !angles.empty() && v.gap_rule_gap_deg < 180.f &&
                     std::abs(middle) <= float(M_PI) / 2.f &&
                     frame.height(centre) > frame.height(a.centre);
}

/** The linking test (peg_linking.h): b's pegs among its samples within reach of a (a's box
 * grown by contact_tolerance), those rising at most peg_max_rise_deg; a hangs when its rim round
 * one of them links that peg's axis segment and its centre of mass is below the crossing. */
void hangingOn(const Solid& a, const Solid& b, const Frame& frame,
               const PlacementOracleParameters& params, PlacementVerdict& v) {
  gapRule(a, b, frame, params, v);
  Eigen::AlignedBox3f reach;
  for (const auto& p : a.points)
    reach.extend(p);
  const float size = reach.diagonal().norm();
  reach.min().array() -= params.contact_tolerance;
  reach.max().array() += params.contact_tolerance;
  std::vector<Eigen::Vector3f> points, normals;
  for (std::size_t i = 0; i < b.points.size(); ++i)
    if (reach.contains(b.points[i])) {
      points.push_back(b.points[i]);
      normals.push_back(b.normals[i]);
    }
  v.peg_samples = points.size();
  const auto pegs = findPegs(points, normals, params.peg_fit_distance, params.peg_fit_distance,
                             0.25f * size, params.max_pegs, params.peg_min_samples,
                             [&](const Eigen::Vector3f& p) { return b.inside.isInside(p); });
  const float max_rise = std::sin(params.peg_max_rise_deg * float(M_PI) / 180.f);
  bool any = false;
  for (const auto& peg : pegs) {
    if (std::abs(peg.direction.dot(frame.up)) > max_rise)
      continue; // a post: nothing hangs on it
    const PegLink link = linkWithPeg(a.points, peg, -frame.up);
    const bool linked = link.linking != 0;
    // The first peg, or one that does better: linked over not, then the narrower gap.
    if (any && !(linked && v.linking_number == 0) &&
        !((linked == (v.linking_number != 0)) && link.gap_deg < v.hanging_gap_deg))
      continue;
    any = true;
    v.linking_number = link.linking;
    v.hanging_gap_deg = link.gap_deg;
    v.peg_radius = peg.radius;
    const Eigen::Vector3f crossing = peg.point + link.crossing * peg.direction;
    v.peg_reach = std::min(link.crossing - peg.from, peg.to - link.crossing);
    v.com_below_peg = frame.height(crossing) - frame.height(a.centre);
  }
  if (!any)
    v.reason = "no peg in the handle's reach";
  else if (v.linking_number == 0)
    v.reason = "handle not round the peg";
  else if (v.com_below_peg <= 0.f)
    v.reason = "centre of mass not below the peg";
}

void onTopOf(const Solid& a, const Solid& b, const Frame& frame,
             const PlacementOracleParameters& params, PlacementVerdict& v) {
  Polygon2 touching;
  float gap = std::numeric_limits<float>::max();
  for (std::size_t i = 0; i < a.points.size(); ++i) {
    if (frame.height(a.points[i]) > a.low + params.contact_tolerance)
      continue;
    const SurfacePoint s = b.surface->nearest(a.points[i], 0.1f);
    if (!s.found || std::abs(s.normal.dot(frame.up)) < params.facing_cos)
      continue;
    gap = std::min(gap, s.distance);
    if (s.distance <= params.contact_tolerance)
      touching.push_back(frame.flat(a.points[i]));
  }
  v.contact_gap =
      gap == std::numeric_limits<float>::max() ? std::numeric_limits<float>::quiet_NaN() : gap;
  v.contact_area = touching.size() < 3 ? 0.f : hullArea(convexHull(touching));
  std::vector<std::size_t> support;
  for (std::size_t i = 0; i < b.points.size(); ++i)
    if (horizontal(b, i, frame, params) &&
        std::abs(frame.height(b.points[i]) - a.low) <= params.contact_tolerance)
      support.push_back(i);
  const Polygon2 support_hull = flatHull(b, support, frame);
  v.com_over_support = insideHull(support_hull, frame.flat(a.centre));
  // A scan's hidden contact: seen at the support's level, the footprint over it is the contact.
  if (params.hidden_contact_gap > 0.f && gap <= params.hidden_contact_gap) {
    Polygon2 over;
    for (const auto& p : a.points)
      if (insideHull(support_hull, frame.flat(p)))
        over.push_back(frame.flat(p));
    v.contact_area = std::max(v.contact_area, over.size() < 3 ? 0.f : hullArea(convexHull(over)));
  }
  if (v.contact_area < params.contact_area)
    v.reason = "no contact with the support's top";
  else if (!v.com_over_support)
    v.reason = "centre of mass not over the support";
}

const SceneObject* find(const Scene& scene, const std::string& name) {
  for (const auto& o : scene.objects)
    if (o.name == name)
      return &o;
  return nullptr;
}

} // namespace

PlacementVerdict judgePlacement(const Scene& result, const Scene& example, const std::string& a,
                                const std::string& b, PlacementRelation relation,
                                const PlacementOracleParameters& params) {
  PlacementVerdict v;
  const SceneObject *ra = find(result, a), *rb = find(result, b), *ea = find(example, a),
                    *eb = find(example, b);
  if (!ra || !rb || !ea || !eb) {
    v.reason = "no object named '" + (!ra || !ea ? a : b) + "' in the result and the example";
    return v;
  }
  if (!ra->mesh || !rb->mesh || !ea->mesh || !eb->mesh) {
    v.reason = "'" + a + "' or '" + b + "' is not a mesh";
    return v;
  }
  const Frame frame(result.up), example_frame(example.up);
  Solid sa, sb;
  makeSolid(ra->mesh, frame, params, sa);
  makeSolid(rb->mesh, frame, params, sb);
  if (!sa.error.empty() || !sb.error.empty()) {
    v.reason = sa.error.empty() ? b + ": " + sb.error : a + ": " + sa.error;
    return v;
  }
  v.floor_checked = std::abs(lowestHeight(*ea->mesh, example_frame.up) -
                             lowestHeight(*eb->mesh, example_frame.up)) <= params.floor_tolerance;
  v.floor_offset = lowestHeight(*ra->mesh, frame.up) - lowestHeight(*rb->mesh, frame.up);
  const auto ab = inside(sa, sb), ba = inside(sb, sa);
  v.penetration_depth = std::max(ab.first, ba.first);
  v.penetration_share = std::max(ab.second, ba.second);
  switch (relation) {
  case PlacementRelation::TuckedUnder:
    tuckedUnder(sa, sb, frame, params, v);
    break;
  case PlacementRelation::HangingOn:
    hangingOn(sa, sb, frame, params, v);
    break;
  case PlacementRelation::OnTopOf:
    onTopOf(sa, sb, frame, params, v);
    break;
  }
  if (v.floor_checked && std::abs(v.floor_offset) > params.floor_tolerance)
    v.reason = "not on one floor";
  else if (v.penetration_depth > params.penetration_depth)
    v.reason = "penetration";
  v.valid = v.reason.empty();
  return v;
}

} // namespace ibs
} // namespace pcl
