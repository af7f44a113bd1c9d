#include "scene_model.h"

#include <pcl/ibs/primitives.h>

#include <set>

namespace pcl {
namespace ibs {
namespace scene_generator {

namespace prim = pcl::ibs::primitives;
using pair_generator::bounds;

Eigen::AlignedBox3f Group::bounds() const {
  Eigen::AlignedBox3f b;
  for (const auto& it : items)
    b.extend(it.box);
  return b;
}

namespace {

Eigen::AlignedBox3f posedBox(const Eigen::AlignedBox3f& b, const Eigen::Affine3f& t) {
  Eigen::AlignedBox3f out;
  for (int c = 0; c < 8; ++c)
    out.extend(t * b.corner(static_cast<Eigen::AlignedBox3f::CornerType>(c)));
  return out;
}

void applyPose(Item& it) {
  it.mesh = prim::transform(it.model.mesh, it.pose);
  it.box = bounds(it.mesh);
  it.covers.clear();
  for (const auto& c : it.model.cover)
    it.covers.push_back(posedBox(c, it.pose).intersection(it.box));
  if (it.covers.empty())
    it.covers.push_back(it.box);
}

} // namespace

Item makeItem(const std::string& type, const std::string& role, Model model,
              const Eigen::Affine3f& pose, int support) {
  Item it;
  it.type = type;
  it.role = role;
  it.support = support;
  it.model = std::move(model);
  it.pose = pose;
  applyPose(it);
  return it;
}

void move(Item& item, const Eigen::Affine3f& t) {
  item.pose = t * item.pose;
  applyPose(item);
}

Eigen::Affine3f poseAt(const V3& at, float yaw) {
  return Eigen::Translation3f(at) * pair_generator::yaw(yaw);
}

bool overlaps(const Eigen::AlignedBox3f& a, const Eigen::AlignedBox3f& b, float margin) {
  for (int k = 0; k < 3; ++k)
    if (a.min()[k] > b.max()[k] + margin || b.min()[k] > a.max()[k] + margin)
      return false;
  return true;
}

bool overlaps(const Item& a, const Item& b, float margin) {
  for (const auto& ca : a.covers)
    for (const auto& cb : b.covers)
      if (overlaps(ca, cb, margin))
        return true;
  return false;
}

bool fitsInGroup(const Group& group, const Item& candidate, float margin) {
  std::set<int> allowed;
  for (int s = candidate.support; s >= 0; s = group.items[s].support)
    allowed.insert(s);
  if (candidate.tucked >= 0)
    allowed.insert(candidate.tucked);
  for (std::size_t i = 0; i < group.items.size(); ++i)
    if (!allowed.count(static_cast<int>(i)) && overlaps(group.items[i], candidate, margin))
      return false;
  return true;
}

int tryAdd(Group& group, Item item) {
  if (!fitsInGroup(group, item))
    return -1;
  group.items.push_back(std::move(item));
  return static_cast<int>(group.items.size()) - 1;
}

int placeOn(Group& group, const Surface& s, const std::string& type, const std::string& role,
            const Model& model, float yaw, float gap, Rng& r) {
  const Eigen::AlignedBox3f local = bounds(prim::transform(model.mesh, poseAt(V3::Zero(), yaw)));
  const Eigen::Vector2f lo = s.area.min() - local.min().head<2>();
  const Eigen::Vector2f hi = s.area.max() - local.max().head<2>();
  if ((hi.array() < lo.array()).any())
    return -1;
  for (int attempt = 0; attempt < 24; ++attempt) {
    const V3 at(r.uni(lo.x(), hi.x()), r.uni(lo.y(), hi.y()), s.z + gap);
    Item it = makeItem(type, role, model, poseAt(at, yaw), s.support);
    if (fitsInGroup(group, it, 0.01f)) {
      group.items.push_back(std::move(it));
      return static_cast<int>(group.items.size()) - 1;
    }
  }
  return -1;
}

} // namespace scene_generator
} // namespace ibs
} // namespace pcl
