// findPegs and linkWithPeg (peg_linking.h, the oracle's hanging test) on their own, on analytic
// geometry whose answer is known by construction: a rack (a base, a post, two pegs of known
// root, direction, radius and length), its surface sampled exactly (random points on the
// cylinders at one sample per 4 mm^2, a 2 mm spacing, with their true normals; the parts of a
// surface hidden inside another part left out, as a scan or a closed union would show it), and
// a ring (a torus) placed by hand round a peg, hooked past its free end, or beside it.
#include <pcl/ibs/synthesis/peg_linking.h>

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <vector>

namespace {

using pcl::ibs::PegAxis;
using V = Eigen::Vector3f;
const V kUp = V::UnitZ();
constexpr float kPi = static_cast<float>(M_PI);
/** One sample per kSpacing^2 of surface. */
constexpr float kSpacing = 0.002f;

struct Cylinder {
  V root;        ///< the axis's start
  V axis;        ///< unit
  float radius;  ///< its section's
  float length;  ///< along axis from root
  bool cap_root; ///< the disc at the root is a face (the post's foot stands on the base)
};

bool insideCylinder(const Cylinder& c, const V& p) {
  const V w = p - c.root;
  const float t = c.axis.dot(w);
  return t >= 0.f && t <= c.length && (w - t * c.axis).norm() <= c.radius;
}

/** A base disc, a post, and two pegs: horizontal 6 mm along +x from 25 cm, and 5 mm rising
 * 45 degrees at 120 degrees of azimuth from 18 cm, both 11.5 cm long from the post's axis. */
struct Rack {
  static constexpr float kPost = 0.015f, kPegLength = 0.115f;
  std::vector<Cylinder> parts;
  Rack() {
    const float a = 120.f * kPi / 180.f, e = 45.f * kPi / 180.f;
    parts = {{V::Zero(), kUp, 0.06f, 0.01f, true},
             {V(0.f, 0.f, 0.01f), kUp, kPost, 0.34f, false},
             {V(0.f, 0.f, 0.25f), V::UnitX(), 0.006f, kPegLength, false},
             {V(0.f, 0.f, 0.18f),
              V(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e)), 0.005f,
              kPegLength, false}};
  }
  const Cylinder& peg(int k) const { return parts[2 + k]; }
  bool inside(const V& p) const {
    for (const auto& c : parts)
      if (insideCylinder(c, p))
        return true;
    return false;
  }
};

/** Exact surface samples of the rack's cylinders (sides and end discs) with their normals, those
 * inside another part left out. */
void sampleRack(const Rack& rack, std::vector<V>& points, std::vector<V>& normals) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  const auto keep = [&](const V& p, const V& n, std::size_t own) {
    for (std::size_t k = 0; k < rack.parts.size(); ++k)
      if (k != own && insideCylinder(rack.parts[k], p))
        return;
    points.push_back(p);
    normals.push_back(n);
  };
  for (std::size_t k = 0; k < rack.parts.size(); ++k) {
    const Cylinder& c = rack.parts[k];
    const V e1 = c.axis.unitOrthogonal(), e2 = c.axis.cross(e1);
    const float side = 2.f * kPi * c.radius * c.length, disc = kPi * c.radius * c.radius;
    for (int i = 0; i < static_cast<int>(side / (kSpacing * kSpacing)); ++i) {
      const float angle = 2.f * kPi * u(rng);
      const V radial = std::cos(angle) * e1 + std::sin(angle) * e2;
      keep(c.root + u(rng) * c.length * c.axis + c.radius * radial, radial, k);
    }
    for (const bool at_root : {false, true}) {
      if (at_root && !c.cap_root)
        continue;
      for (int i = 0; i < static_cast<int>(disc / (kSpacing * kSpacing)); ++i) {
        const float angle = 2.f * kPi * u(rng), r = c.radius * std::sqrt(u(rng));
        const V q = (at_root ? c.root : V(c.root + c.length * c.axis)) +
                    r * (std::cos(angle) * e1 + std::sin(angle) * e2);
        keep(q, at_root ? V(-c.axis) : c.axis, k);
      }
    }
  }
}

/** Area-uniform samples of a torus (its hole `major - minor`) round `axis` at `centre`. */
std::vector<V> ringSamples(const V& centre, const V& axis, float major, float minor) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0.f, 1.f);
  const V e1 = axis.unitOrthogonal(), e2 = axis.cross(e1);
  std::vector<V> out;
  const int n = static_cast<int>(4.f * kPi * kPi * major * minor / (kSpacing * kSpacing));
  while (static_cast<int>(out.size()) < n) {
    const float phi = 2.f * kPi * u(rng), theta = 2.f * kPi * u(rng);
    // Area element (major + minor cos theta): rejection against its largest.
    if (u(rng) * (major + minor) > major + minor * std::cos(theta))
      continue;
    const V radial = std::cos(phi) * e1 + std::sin(phi) * e2;
    out.push_back(centre + (major + minor * std::cos(theta)) * radial +
                  minor * std::sin(theta) * axis);
  }
  return out;
}

/** Distance from p to the line through `point` along the unit `direction`. */
float offLine(const V& p, const V& point, const V& direction) {
  const V w = p - point;
  return (w - direction.dot(w) * direction).norm();
}

/** The peg as the rack makes it: its axis from the root to the free end, run back through the
 * post to where the line leaves it (the post's radius over the peg's horizontal share). */
PegAxis knownPeg(const Cylinder& c) {
  PegAxis peg;
  peg.point = c.root;
  peg.direction = c.axis;
  peg.radius = c.radius;
  const V flat = c.axis - kUp.dot(c.axis) * kUp;
  peg.from = -Rack::kPost / flat.norm();
  peg.to = c.length;
  return peg;
}

/** Down, square to the peg: where a ring hung on it sits off its axis. */
V downAcross(const V& axis) {
  return (kUp.dot(axis) * axis - kUp).normalized();
}

std::vector<PegAxis> foundPegs(const Rack& rack) {
  std::vector<V> points, normals;
  sampleRack(rack, points, normals);
  return pcl::ibs::findPegs(points, normals, 0.001f, 0.001f, 0.02f, 6, 30,
                            [&](const V& p) { return rack.inside(p); });
}

// Both pegs are found, each axis within a sample spacing of the true one along its whole visible
// length, its radius within 0.5 mm, and its segment from the free end (within a walking step, a
// quarter radius, and a spacing) back to where the axis leaves the post.
TEST(PegLinking, BothPegsOfARackAreFoundWithTheirAxesAndEnds) {
  const Rack rack;
  const auto pegs = foundPegs(rack);
  for (int k = 0; k < 2; ++k) {
    const PegAxis truth = knownPeg(rack.peg(k));
    const V tip = truth.point + truth.to * truth.direction,
            back = truth.point + truth.from * truth.direction;
    const PegAxis* match = nullptr;
    for (const auto& p : pegs)
      if (std::abs(p.direction.dot(truth.direction)) > 0.99f &&
          offLine(tip, p.point, p.direction) < kSpacing)
        match = &p;
    ASSERT_NE(match, nullptr) << "peg " << k << " not found among " << pegs.size();
    EXPECT_LT(offLine(back, match->point, match->direction), kSpacing) << "peg " << k;
    EXPECT_NEAR(match->radius, truth.radius, 0.0005f) << "peg " << k;
    const V a = match->point + match->from * match->direction,
            b = match->point + match->to * match->direction;
    const float slack = 0.25f * match->radius + kSpacing;
    const bool a_is_tip = (a - tip).norm() < (b - tip).norm();
    EXPECT_LT(((a_is_tip ? a : b) - tip).norm(), slack) << "peg " << k << ": its free end";
    EXPECT_LT(((a_is_tip ? b : a) - back).norm(), slack)
        << "peg " << k << ": where it leaves the post";
  }
  // Every axis kept runs inside the rack's solid, end to end (the post's, and cylinders lying
  // in the 1 cm base plate, whose faces are tangent to any 5 mm cylinder inside it: PCL's
  // cylinder model takes a slab of twice the radius for one; the oracle only looks within the
  // hung object's reach).
  for (const auto& p : pegs)
    for (int i = 0; i <= 10; ++i)
      EXPECT_TRUE(rack.inside(p.point + (p.from + 0.1f * i * (p.to - p.from)) * p.direction))
          << "an axis leaves the solid at " << i << "/10, radius " << p.radius;
}

/** A ring (hole 1.2 cm, tube 1.2 cm thick) square to peg `k`, its centre 4 mm under the axis
 * (the hole's top 2 mm over a 6 mm peg, 3 mm over a 5 mm one, its bottom 1 cm under either),
 * at `s` along the peg from its root and `aside` off it. */
std::vector<V> ringOn(const Cylinder& c, float s, const V& aside) {
  return ringSamples(c.root + s * c.axis + 0.004f * downAcross(c.axis) + aside, c.axis, 0.018f,
                     0.006f);
}

void expectRingVerdicts(const Cylinder& c, const PegAxis& peg, const char* which) {
  const V side = c.axis.cross(kUp).normalized();
  // Round the peg 7.5 cm out: linked, its cone crossed where the ring's plane is.
  const auto round = pcl::ibs::linkWithPeg(ringOn(c, 0.075f, V::Zero()), peg, -kUp);
  EXPECT_TRUE(round.closed) << which;
  EXPECT_EQ(std::abs(round.linking), 1) << which;
  const V at = peg.point + round.crossing * peg.direction;
  EXPECT_LT((at - (c.root + 0.075f * c.axis)).norm(), kSpacing) << which;
  // Its plane 4 mm past the free end: round the axis line, but the segment stops short of it.
  const auto hooked = pcl::ibs::linkWithPeg(ringOn(c, c.length + 0.004f, V::Zero()), peg, -kUp);
  EXPECT_TRUE(hooked.closed) << which;
  EXPECT_EQ(hooked.linking, 0) << which;
  EXPECT_GT((peg.point + hooked.crossing * peg.direction - c.root).dot(c.axis), c.length) << which;
  // 6 cm beside the peg: the axis line does not pass through its hole.
  const auto beside = pcl::ibs::linkWithPeg(ringOn(c, 0.075f, 0.06f * side), peg, -kUp);
  EXPECT_FALSE(beside.closed) << which;
  EXPECT_EQ(beside.linking, 0) << which;
  EXPECT_GT(beside.gap_deg, 180.f) << which;
}

// The rim test alone, on each peg's known axis: round it linked, past its free end or beside it
// not.
TEST(PegLinking, ARingRoundAPegLinksItPastItsEndOrBesideItDoesNot) {
  const Rack rack;
  for (int k = 0; k < 2; ++k)
    expectRingVerdicts(rack.peg(k), knownPeg(rack.peg(k)), k ? "45-degree peg" : "level peg");
}

// A second, smaller loop of the same object 3 cm past the free end, round the axis's line run
// on (a bag's other handle beyond a short peg's tip; its hole 6 mm in radius, 1 mm off the
// line, nearer the line than the ring round the peg in every direction): the rim is the ring
// round the peg, nearest the segment, and the object hangs by it. Taken by nearness to the
// line, the rim was the loop past the end, and the ring round the peg was not linked.
TEST(PegLinking, TheRimIsTheLoopRoundThePegNotANearerOnePastItsEnd) {
  const Rack rack;
  for (int k = 0; k < 2; ++k) {
    const Cylinder& c = rack.peg(k);
    auto hung = ringOn(c, 0.075f, V::Zero());
    const auto beyond = ringSamples(
        c.root + (c.length + 0.03f) * c.axis + 0.001f * downAcross(c.axis), c.axis, 0.009f, 0.003f);
    hung.insert(hung.end(), beyond.begin(), beyond.end());
    const auto link = pcl::ibs::linkWithPeg(hung, knownPeg(c), -kUp);
    EXPECT_TRUE(link.closed) << "peg " << k;
    EXPECT_EQ(std::abs(link.linking), 1) << "peg " << k;
    EXPECT_NEAR(link.crossing, 0.075f, kSpacing) << "peg " << k;
  }
}

// The two together, as the oracle uses them: the same verdicts on the axes findPegs found.
TEST(PegLinking, TheSameVerdictsOnTheFoundPegs) {
  const Rack rack;
  const auto pegs = foundPegs(rack);
  for (int k = 0; k < 2; ++k) {
    const Cylinder& c = rack.peg(k);
    const PegAxis* match = nullptr;
    for (const auto& p : pegs)
      if (std::abs(p.direction.dot(c.axis)) > 0.99f &&
          offLine(c.root + c.length * c.axis, p.point, p.direction) < kSpacing)
        match = &p;
    ASSERT_NE(match, nullptr) << "peg " << k;
    expectRingVerdicts(c, *match, k ? "45-degree peg, found" : "level peg, found");
  }
}

} // namespace
