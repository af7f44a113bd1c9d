#include <pcl/ibs/features/relation_descriptor.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>

namespace pcl {
namespace ibs {

const char* toString(FeatureSet set) {
  switch (set) {
  case FeatureSet::P:
    return "P";
  case FeatureSet::PDI:
    return "PDI";
  case FeatureSet::PDD:
    return "PDD";
  case FeatureSet::PDDB:
    return "PDDB";
  case FeatureSet::DIS:
    return "DIS";
  }
  return "?";
}

bool parseFeatureSet(const std::string& name, FeatureSet& set) {
  std::string upper(name);
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  for (FeatureSet s :
       {FeatureSet::P, FeatureSet::PDI, FeatureSet::PDD, FeatureSet::PDDB, FeatureSet::DIS})
    if (upper == toString(s)) {
      set = s;
      return true;
    }
  return false;
}

std::size_t featureSetSize(FeatureSet set) {
  const std::size_t shape = 2 * kShapeSubdivisions * kShapeSubdivisions * kShapeSubdivisions;
  switch (set) {
  case FeatureSet::P:
    return shape;
  case FeatureSet::PDI:
    return shape + kDirectionBins;
  case FeatureSet::PDD:
    return shape + kDirectionBins + kDistanceBins;
  case FeatureSet::PDDB:
    return shape + kDirectionBins + kDistanceBins + 2;
  case FeatureSet::DIS:
    return 2;
  }
  return 0;
}

namespace {

bool append(std::vector<float>& out, const std::vector<float>& part, const char* name,
            FeatureSet set) {
  if (part.empty() ||
      std::any_of(part.begin(), part.end(), [](float v) { return !std::isfinite(v); })) {
    PCL_ERROR("[pcl::ibs::concatenate] Feature set %s needs the %s part, which is %s.\n",
              toString(set), name, part.empty() ? "missing" : "not finite");
    return false;
  }
  out.insert(out.end(), part.begin(), part.end());
  return true;
}

} // namespace

std::vector<FeaturePart> featureParts(const RelationDescriptor& d, FeatureSet set) {
  if (set == FeatureSet::DIS)
    return {{"DIS", &d.dis}};
  std::vector<FeaturePart> parts = {{"shape", &d.shape}};
  if (set == FeatureSet::PDI || set == FeatureSet::PDD || set == FeatureSet::PDDB)
    parts.push_back({"direction", &d.direction});
  if (set == FeatureSet::PDD || set == FeatureSet::PDDB)
    parts.push_back({"distance", &d.distance});
  if (set == FeatureSet::PDDB)
    parts.push_back({"Betti", &d.betti});
  return parts;
}

std::vector<float> concatenate(const RelationDescriptor& d, FeatureSet set) {
  std::vector<float> out;
  for (const auto& part : featureParts(d, set))
    if (!append(out, *part.values, part.name, set))
      return {};
  return out;
}

std::size_t orientToReference(const pcl::PointCloud<IBSSample>& in, std::uint32_t reference,
                              std::uint32_t other, pcl::PointCloud<IBSSample>& out) {
  pcl::PointCloud<IBSSample> result;
  result.reserve(in.size());
  for (const auto& s : in) {
    if (s.label_a == reference && s.label_b == other) {
      result.push_back(s);
    } else if (s.label_a == other && s.label_b == reference) {
      IBSSample f = s;
      f.normal_x = -s.normal_x;
      f.normal_y = -s.normal_y;
      f.normal_z = -s.normal_z;
      f.label_a = reference;
      f.label_b = other;
      result.push_back(f);
    }
  }
  result.width = static_cast<std::uint32_t>(result.size());
  result.height = 1;
  result.is_dense = in.is_dense;
  result.header = in.header;
  out.swap(result);
  return out.size();
}

bool bettiFeature(const IBSMesh& ibs, std::uint32_t a, std::uint32_t b, std::vector<float>& out) {
  const auto polys = ibs.polygonsOfPair(a, b);
  if (polys.empty()) {
    out.assign(2, std::numeric_limits<float>::quiet_NaN());
    PCL_ERROR("[pcl::ibs::bettiFeature] Objects %u and %u share no IBS polygon.\n", a, b);
    return false;
  }
  const BettiNumbers betti = computeBettiNumbers(ibs, polys);
  out = {static_cast<float>(betti.b1), static_cast<float>(betti.b2)};
  return true;
}

bool RelationDescriptorEstimation::compute(RelationDescriptor& out) {
  out = RelationDescriptor();
  out.reference = reference_;
  out.other = other_;
  if (!samples_) {
    PCL_ERROR("[pcl::ibs::RelationDescriptorEstimation::compute] No IBS samples given.\n");
    return false;
  }
  auto oriented = std::make_shared<SampleCloud>();
  orientToReference(*samples_, reference_, other_, *oriented);
  oriented_ = oriented;
  bool ok = true;
  if (oriented->empty()) {
    PCL_ERROR("[pcl::ibs::RelationDescriptorEstimation::compute] No IBS sample of the pair (%u, "
              "%u).\n",
              reference_, other_);
    ok = false;
  }

  shape_.setInputCloud(oriented_);
  ok = shape_.compute(out.shape) && ok;
  direction_.setInputCloud(oriented_);
  direction_.setUpAxis(up_);
  ok = direction_.compute(out.direction) && ok;

  float diagonal = diagonal_;
  if (!(diagonal > 0.f) && reference_cloud_ && other_cloud_)
    diagonal = boundingBoxDiagonal(*reference_cloud_, *other_cloud_);
  distance_.setInputCloud(oriented_);
  distance_.setDiagonal(diagonal);
  ok = distance_.compute(out.distance) && ok;

  if (ibs_)
    ok = bettiFeature(*ibs_, reference_, other_, out.betti) && ok;
  if (reference_cloud_ && other_cloud_) {
    dis_.setInputObjects(reference_cloud_, other_cloud_);
    dis_.setUpAxis(up_);
    ok = dis_.compute(out.dis) && ok;
  }
  return ok;
}

} // namespace ibs
} // namespace pcl
