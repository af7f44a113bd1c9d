#include <pcl/ibs/analysis/box_baseline.h>
#include <pcl/ibs/analysis/community_relations.h>

#include <algorithm>
#include <stdexcept>

namespace pcl {
namespace ibs {
namespace {

/** Which side each label is on: 1 for `from`, 2 for `to`, 3 for every other label (a table
 * indexed by label, so a scene-wide IBS is scanned once per community pair, not once per
 * member). */
class Sides {
public:
  Sides(const std::vector<std::uint32_t>& from, const std::vector<std::uint32_t>& to) {
    for (const auto label : from)
      set(label, 1);
    for (const auto label : to)
      set(label, 2);
  }
  std::uint32_t operator()(std::uint32_t label) const {
    return label < side_.size() && side_[label] ? side_[label] : 3;
  }
  /** True for a polygon between the two communities. */
  bool between(const IBSPolygon& info) const {
    const std::uint32_t a = (*this)(info.label_a), b = (*this)(info.label_b);
    return (a == 1 && b == 2) || (a == 2 && b == 1);
  }

private:
  void set(std::uint32_t label, std::uint8_t value) {
    if (label >= side_.size())
      side_.resize(label + 1, 0);
    side_[label] = value;
  }
  std::vector<std::uint8_t> side_;
};

void checkCommunities(const std::vector<std::uint32_t>& from,
                      const std::vector<std::uint32_t>& to) {
  if (from.empty() || to.empty())
    throw std::runtime_error("community relation: a community is empty");
  for (const auto label : from)
    if (std::find(to.begin(), to.end(), label) != to.end())
      throw std::runtime_error("community relation: object " + std::to_string(label) +
                               " is in both communities");
}

} // namespace

bool shareIBS(const IBSMesh& ibs, const std::vector<std::uint32_t>& from,
              const std::vector<std::uint32_t>& to) {
  const Sides sides(from, to);
  return std::any_of(ibs.info.begin(), ibs.info.end(),
                     [&](const IBSPolygon& info) { return sides.between(info); });
}

CommunityIBS communityIBS(const IBSMesh& ibs, const pcl::PointCloud<pcl::PointXYZL>& samples,
                          const std::vector<std::uint32_t>& from,
                          const std::vector<std::uint32_t>& to) {
  checkCommunities(from, to);
  const Sides sides(from, to);
  // Only the two communities' samples, renumbered: their bounding box is then the "scene" of
  // eq. 3.3 (D = half its diagonal), as for a pair described alone (describeScenePair).
  CommunityIBS out;
  out.samples.reset(new pcl::PointCloud<pcl::PointXYZL>);
  std::vector<std::uint32_t> renumbered(samples.size(), 0);
  auto mesh = std::make_shared<IBSMesh>();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const std::uint32_t side = sides(samples[k].label);
    if (side == 3)
      continue;
    renumbered[k] = static_cast<std::uint32_t>(out.samples->size());
    pcl::PointXYZL p = samples[k];
    p.label = side;
    out.samples->push_back(p);
    mesh->sample_region.push_back(k < ibs.sample_region.size() ? ibs.sample_region[k] : -1);
  }
  mesh->vertices = ibs.vertices;
  mesh->num_regions = ibs.num_regions;
  for (std::size_t k = 0; k < ibs.size(); ++k) {
    IBSPolygon info = ibs.info[k];
    if (!sides.between(info) || info.sample_a >= samples.size() || info.sample_b >= samples.size())
      continue;
    pcl::Vertices polygon = ibs.polygons[k];
    if (sides(info.label_a) == 2) { // keep label_a < label_b, winding from a toward b
      std::swap(info.sample_a, info.sample_b);
      std::reverse(polygon.vertices.begin(), polygon.vertices.end());
    }
    info.label_a = 1;
    info.label_b = 2;
    info.sample_a = renumbered[info.sample_a];
    info.sample_b = renumbered[info.sample_b];
    mesh->polygons.push_back(std::move(polygon));
    mesh->info.push_back(info);
  }
  out.ibs = std::move(mesh);
  return out;
}

RelationDescriptor
describeCommunities(const IBSMesh& ibs, const pcl::PointCloud<pcl::PointXYZL>& samples,
                    const std::vector<std::uint32_t>& from, const std::vector<std::uint32_t>& to,
                    const Eigen::Vector3f& up, const RelationParameters& params) {
  const CommunityIBS pair = communityIBS(ibs, samples, from, to);
  RelationDescriptor d = describeRelation(pair.ibs, pair.samples, 1, 2, up, params);
  const auto a = pointsWithLabel(*pair.samples, 1), b = pointsWithLabel(*pair.samples, 2);
  // A baseline that cannot be computed (BOX of a community flat along up: no height ratio) stays
  // empty, and scores 0 in the baseline's s_sr; it must not cost the IBS descriptor its place.
  d.box = boxFeatures(*a, *b, up);
  d.dis_signed = signedDIS(*a, *b, up);
  return d;
}

} // namespace ibs
} // namespace pcl
