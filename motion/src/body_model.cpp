#include <pcl/ibs/motion/body_model.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>

namespace pcl {
namespace ibs {

namespace {

const char* partName(BodyPart part) {
  switch (part) {
  case BodyPart::Head:
    return "head";
  case BodyPart::Torso:
    return "torso";
  case BodyPart::LeftArm:
    return "left arm";
  case BodyPart::RightArm:
    return "right arm";
  case BodyPart::LeftLeg:
    return "left leg";
  case BodyPart::RightLeg:
    return "right leg";
  }
  return "?";
}

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("body model: " + what);
}

std::string segmentName(const std::string& from, const std::string& to) {
  return "'" + from + "' -> " + (to.empty() ? "its End Site" : "'" + to + "'");
}

/** Region names of one row at every level, for one axial half and side (level 4 and 5 keys
 * depend on where on the bone a sample is). */
std::array<std::string, kBodyLevels> regionKeys(const BoneRegion& row, bool distal, bool front) {
  const bool lower = row.part == BodyPart::LeftLeg || row.part == BodyPart::RightLeg;
  std::array<std::string, kBodyLevels> keys;
  keys[0] = lower ? "lower" : "upper";
  keys[1] = partName(row.part);
  keys[2] = row.bone;
  keys[3] = row.bone + (distal ? " distal" : " proximal");
  keys[4] = keys[3] + (row.front_back ? (front ? " front" : " back") : "");
  return keys;
}

/** The halves and sides a row's samples can fall in. */
std::vector<std::pair<bool, bool>> rowCells(const BoneRegion& row) {
  std::vector<std::pair<bool, bool>> cells;
  for (bool distal : {false, true}) {
    if ((row.half == AxialHalf::Proximal && distal) || (row.half == AxialHalf::Distal && !distal))
      continue;
    for (bool front : {true, false}) {
      cells.emplace_back(distal, front);
      if (!row.front_back)
        break;
    }
  }
  return cells;
}

} // namespace

BodyModel::BodyModel(const Skeleton& skeleton, const PoseParameters& pose,
                     const BodyModelParameters& params)
    : params_(params) {
  worldFromFile(pose); // checks unit and up
  if (params.samples == 0 || params.samples > 10000000)
    fail("the sample count must be in 1..10^7");
  if (!params.forward.allFinite() || params.forward.norm() < 1e-6f)
    fail("the forward direction must be a non-zero finite vector");
  if (!(std::isfinite(params.min_bone_length) && params.min_bone_length >= 0.f))
    fail("the minimum bone length must be finite and >= 0");
  const auto& table = params.regions;
  const Eigen::Vector3f forward = params.forward.normalized();

  // Regions: names in table order, and each region's parent one level up.
  std::array<std::map<std::string, std::size_t>, kBodyLevels> ids;
  std::map<std::string, bool> cut_around; // level-4 region -> front/back cut at level 5
  for (const BoneRegion& row : table) {
    if (!(std::isfinite(row.radius) && row.radius > 0.f))
      fail("bone " + segmentName(row.from, row.to) + ": the radius must be > 0");
    for (const auto& [distal, front] : rowCells(row)) {
      const auto keys = regionKeys(row, distal, front);
      const auto cut = cut_around.emplace(keys[3], row.front_back);
      if (cut.first->second != row.front_back)
        fail("region '" + keys[3] + "' is cut front/back for some of its bones only");
      for (int level = 0; level < kBodyLevels; ++level) {
        const auto inserted = ids[level].emplace(keys[level], names_[level].size());
        if (inserted.second) {
          names_[level].push_back(keys[level]);
          parents_[level].push_back(level == 0 ? 0 : ids[level - 1].at(keys[level - 1]));
        } else if (level > 0 &&
                   parents_[level][inserted.first->second] != ids[level - 1].at(keys[level - 1])) {
          fail("region '" + keys[level] + "' lies in two regions of the level above");
        }
      }
    }
  }

  // Capsules: every segment of the skeleton long enough to be a bone, with its table row.
  std::vector<bool> row_used(table.size(), false);
  for (std::size_t r = 0; r < table.size(); ++r)
    for (std::size_t q = 0; q < r; ++q)
      if (table[q].from == table[r].from && table[q].to == table[r].to)
        fail("bone " + segmentName(table[r].from, table[r].to) +
             " has two rows in the body region table");
  const auto rowOf = [&](const std::string& from, const std::string& to) {
    for (std::size_t r = 0; r < table.size(); ++r)
      if (table[r].from == from && table[r].to == to) {
        row_used[r] = true;
        return r;
      }
    fail("bone " + segmentName(from, to) +
         " has no row in the body region table (is this the "
         "skeleton the table is for?)");
  };
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const Joint& joint = skeleton.joints[j];
    std::vector<std::pair<std::string, Eigen::Vector3f>> ends;
    for (int c : joint.children)
      ends.emplace_back(skeleton.joints[c].name, skeleton.joints[c].offset);
    if (joint.has_end_site)
      ends.emplace_back("", joint.end_site);
    for (const auto& [to, offset] : ends) {
      const Eigen::Vector3f b = pose.unit * offset;
      if (b.norm() < params.min_bone_length)
        continue;
      Capsule capsule;
      capsule.joint = static_cast<int>(j);
      capsule.b = b;
      capsule.table_row = rowOf(joint.name, to);
      capsule.radius = table[capsule.table_row].radius;
      capsules_.push_back(capsule);
    }
  }
  for (std::size_t r = 0; r < table.size(); ++r)
    if (!row_used[r])
      fail("row " + segmentName(table[r].from, table[r].to) +
           " of the body region table names no bone of the skeleton");
  if (capsules_.empty())
    fail("the skeleton has no bones");

  // Samples per capsule in proportion to its area 2 pi r (L + 2 r), largest remainders first.
  std::vector<double> area(capsules_.size());
  for (std::size_t c = 0; c < capsules_.size(); ++c)
    area[c] = 2.0 * M_PI * capsules_[c].radius *
              ((capsules_[c].b - capsules_[c].a).norm() + 2.0 * capsules_[c].radius);
  const double total = std::accumulate(area.begin(), area.end(), 0.0);
  std::vector<std::size_t> count(capsules_.size());
  std::vector<std::pair<double, std::size_t>> remainder;
  std::size_t given = 0;
  for (std::size_t c = 0; c < capsules_.size(); ++c) {
    const double quota = params.samples * area[c] / total;
    count[c] = static_cast<std::size_t>(std::floor(quota));
    given += count[c];
    remainder.emplace_back(quota - count[c], c);
  }
  std::sort(remainder.begin(), remainder.end(), [](const auto& x, const auto& y) {
    return x.first > y.first || (x.first == y.first && x.second < y.second);
  });
  for (std::size_t k = 0; given < params.samples; ++k, ++given)
    ++count[remainder[k % remainder.size()].second];

  const double golden_angle = M_PI * (3.0 - std::sqrt(5.0));
  samples_.reserve(params.samples);
  for (std::size_t c = 0; c < capsules_.size(); ++c) {
    const Capsule& capsule = capsules_[c];
    const BoneRegion& row = table[capsule.table_row];
    const Eigen::Vector3f axis = capsule.b - capsule.a;
    const float length = axis.norm();
    const Eigen::Vector3f d = axis / length;
    // u: the front of the bone (forward without its axial part), v completes the frame.
    Eigen::Vector3f u = forward - forward.dot(d) * d;
    if (u.norm() < 0.1f) {
      if (row.front_back)
        fail("bone " + segmentName(row.from, row.to) +
             " runs along the forward direction: it has no front and back to cut");
      u = d.unitOrthogonal();
    }
    u.normalize();
    const Eigen::Vector3f v = d.cross(u);
    const double r = capsule.radius;
    for (std::size_t i = 0; i < count[c]; ++i) {
      const double s = -r + (i + 0.5) / count[c] * (length + 2.0 * r);
      const double phi = golden_angle * static_cast<double>(i);
      const Eigen::Vector3f radial =
          static_cast<float>(std::cos(phi)) * u + static_cast<float>(std::sin(phi)) * v;
      BodySample sample;
      sample.joint = capsule.joint;
      sample.capsule = static_cast<int>(c);
      if (s < 0.0 || s > length) { // a cap: the sphere's zone at height h from its centre
        const Eigen::Vector3f centre = s < 0.0 ? capsule.a : capsule.b;
        const double h = s < 0.0 ? s : s - length;
        const double ring = std::sqrt(std::max(0.0, r * r - h * h));
        sample.normal = (static_cast<float>(h / r) * d + static_cast<float>(ring / r) * radial);
        sample.normal.normalize();
        sample.position = centre + static_cast<float>(r) * sample.normal;
      } else {
        sample.normal = radial;
        sample.position = capsule.a + static_cast<float>(s) * d + static_cast<float>(r) * radial;
      }
      const bool distal =
          row.half == AxialHalf::Distal || (row.half == AxialHalf::Split && s >= 0.5 * length);
      const bool front = std::cos(phi) >= 0.0;
      const auto keys = regionKeys(row, distal, front);
      for (int level = 0; level < kBodyLevels; ++level)
        sample.region[level] = static_cast<std::uint16_t>(ids[level].at(keys[level]));
      samples_.push_back(sample);
    }
  }
}

void BodyModel::pose(const JointFrames& frames, pcl::PointCloud<pcl::PointNormal>& out) const {
  out.resize(samples_.size());
  out.width = static_cast<std::uint32_t>(samples_.size());
  out.height = 1;
  out.is_dense = true;
  for (std::size_t i = 0; i < samples_.size(); ++i) {
    const BodySample& s = samples_[i];
    const Eigen::Isometry3f& frame = frames.at(s.joint);
    out[i].getVector3fMap() = frame * s.position;
    out[i].getNormalVector3fMap() = frame.linear() * s.normal;
    out[i].curvature = 0.f;
  }
}

} // namespace ibs
} // namespace pcl
