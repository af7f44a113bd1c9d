#include <pcl/ibs/features/betti_holes.h>
#include <pcl/ibs/features/ibs_layout.h>
#include <pcl/ibs/features/relation_descriptor.h>

#include <pcl/ibs/features/impl/whole_set_feature.hpp>

#include <pcl/common/io.h>
#include <pcl/features/impl/feature.hpp>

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
  case FeatureSet::BOX:
    return "BOX";
  case FeatureSet::DISN:
    return "DISN";
  case FeatureSet::PDDBN:
    return "PDDBN";
  case FeatureSet::PDIL:
    return "PDIL";
  case FeatureSet::PDDBL:
    return "PDDBL";
  case FeatureSet::PDDBBOX:
    return "PDDBBOX";
  case FeatureSet::PDDBLBOX:
    return "PDDBLBOX";
  }
  return "?";
}

const std::vector<FeatureSet>& allFeatureSets() {
  static const std::vector<FeatureSet> sets = {
      FeatureSet::P,    FeatureSet::PDI,   FeatureSet::PDD,     FeatureSet::PDDB,
      FeatureSet::DIS,  FeatureSet::BOX,   FeatureSet::DISN,    FeatureSet::PDDBN,
      FeatureSet::PDIL, FeatureSet::PDDBL, FeatureSet::PDDBBOX, FeatureSet::PDDBLBOX};
  return sets;
}

bool parseFeatureSet(const std::string& name, FeatureSet& set) {
  std::string upper(name);
  std::transform(upper.begin(), upper.end(), upper.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  for (FeatureSet s : allFeatureSets())
    if (upper == toString(s)) {
      set = s;
      return true;
    }
  return false;
}

FeatureSetSlice featureSetSlice(FeatureSet set) {
  using S = RelationSignature274;
  switch (set) {
  case FeatureSet::P:
    return {S::kShapeOffset, S::kShapeSize};
  case FeatureSet::PDI:
    return {S::kShapeOffset, S::kDistanceOffset};
  case FeatureSet::PDD:
    return {S::kShapeOffset, S::kBettiOffset};
  case FeatureSet::PDDB:
    return {S::kShapeOffset, S::kDISOffset};
  case FeatureSet::DIS:
    return {S::kDISOffset, S::kDISSize};
  case FeatureSet::BOX:
    return {-1, 16};
  case FeatureSet::DISN:
    return {-1, 2};
  case FeatureSet::PDDBN:
    return {-1, S::kDISOffset - S::kShapeOffset + 2};
  case FeatureSet::PDIL:
    return {-1, S::kDistanceOffset - S::kShapeOffset + kLayoutSize};
  case FeatureSet::PDDBL:
    return {-1, S::kDISOffset - S::kShapeOffset + kLayoutSize};
  case FeatureSet::PDDBBOX:
    return {-1, S::kDISOffset - S::kShapeOffset + 16};
  case FeatureSet::PDDBLBOX:
    return {-1, S::kDISOffset - S::kShapeOffset + kLayoutSize + 16};
  }
  return {0, 0};
}

std::size_t featureSetSize(FeatureSet set) {
  return static_cast<std::size_t>(featureSetSlice(set).size);
}

namespace {

/** The parts of a RelationDescriptor with their place in the signature. */
struct PartSlot {
  std::vector<float> RelationDescriptor::*part;
  int offset;
  int size;
  const char* name;
};

constexpr PartSlot kPartSlots[] = {
    {&RelationDescriptor::shape, RelationSignature274::kShapeOffset,
     RelationSignature274::kShapeSize, "shape"},
    {&RelationDescriptor::direction, RelationSignature274::kDirectionOffset,
     RelationSignature274::kDirectionSize, "direction"},
    {&RelationDescriptor::distance, RelationSignature274::kDistanceOffset,
     RelationSignature274::kDistanceSize, "distance"},
    {&RelationDescriptor::betti, RelationSignature274::kBettiOffset,
     RelationSignature274::kBettiSize, "Betti"},
    {&RelationDescriptor::dis, RelationSignature274::kDISOffset, RelationSignature274::kDISSize,
     "DIS"}};

} // namespace

RelationDescriptor toRelationDescriptor(const RelationSignature274& signature,
                                        std::uint32_t reference, std::uint32_t other) {
  RelationDescriptor d;
  d.reference = reference;
  d.other = other;
  for (const auto& slot : kPartSlots)
    (d.*slot.part)
        .assign(signature.histogram + slot.offset, signature.histogram + slot.offset + slot.size);
  return d;
}

bool toSignature(const RelationDescriptor& d, RelationSignature274& signature) {
  bool ok = true;
  for (const auto& slot : kPartSlots) {
    const std::vector<float>& part = d.*slot.part;
    float* out = signature.histogram + slot.offset;
    if (part.size() == static_cast<std::size_t>(slot.size)) {
      std::copy(part.begin(), part.end(), out);
      continue;
    }
    std::fill(out, out + slot.size, std::numeric_limits<float>::quiet_NaN());
    if (!part.empty()) {
      PCL_ERROR("[pcl::ibs::toSignature] The %s part has %zu values, the layout %d.\n", slot.name,
                part.size(), slot.size);
      ok = false;
    }
  }
  return ok;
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
  if (set == FeatureSet::BOX)
    return {{"box", &d.box}};
  if (set == FeatureSet::DISN)
    return {{"DISN", &d.dis_signed}};
  const bool pddb = set == FeatureSet::PDDB || set == FeatureSet::PDDBN ||
                    set == FeatureSet::PDDBL || set == FeatureSet::PDDBBOX ||
                    set == FeatureSet::PDDBLBOX;
  const bool pdi = set == FeatureSet::PDI || set == FeatureSet::PDIL;
  std::vector<FeaturePart> parts = {{"shape", &d.shape}};
  if (pdi || set == FeatureSet::PDD || pddb)
    parts.push_back({"direction", &d.direction});
  if (set == FeatureSet::PDD || pddb)
    parts.push_back({"distance", &d.distance});
  if (pddb)
    parts.push_back({"Betti", &d.betti});
  if (set == FeatureSet::PDDBN)
    parts.push_back({"DISN", &d.dis_signed});
  if (set == FeatureSet::PDIL || set == FeatureSet::PDDBL || set == FeatureSet::PDDBLBOX)
    parts.push_back({"layout", &d.layout});
  if (set == FeatureSet::PDDBBOX || set == FeatureSet::PDDBLBOX)
    parts.push_back({"box", &d.box});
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

bool bettiFeature(const IBSMesh& ibs, std::uint32_t a, std::uint32_t b, std::vector<float>& out,
                  double hole_rim_ratio) {
  const auto polys = ibs.polygonsOfPair(a, b);
  if (polys.empty()) {
    out.assign(2, std::numeric_limits<float>::quiet_NaN());
    PCL_ERROR("[pcl::ibs::bettiFeature] Objects %u and %u share no IBS polygon.\n", a, b);
    return false;
  }
  const BettiNumbers betti = bettiNumbersWithoutSmallHoles(ibs, polys, hole_rim_ratio);
  out = {static_cast<float>(betti.b1), static_cast<float>(betti.b2)};
  return true;
}

template <typename Estimator>
void RelationDescriptorEstimation::computePart(Estimator& estimator, const char* part,
                                               RelationSignature274& signature, int offset) {
  estimator.setInputCloud(oriented_);
  typename Estimator::PointCloudOut out;
  estimator.compute(out);
  if (out.size() == 1)
    std::copy(out[0].histogram, out[0].histogram + out[0].descriptorSize(),
              signature.histogram + offset);
  if (!estimator.getFailureReason().empty()) // the estimator has printed it
    addFailureReason(std::string(part) + ": " + estimator.getFailureReason());
}

void RelationDescriptorEstimation::computeSignature(RelationSignature274& signature) {
  SampleCloud subset;
  pcl::copyPointCloud(*input_, *indices_, subset);
  auto oriented = std::make_shared<SampleCloud>();
  orientToReference(subset, reference_, other_, *oriented);
  oriented_ = oriented;
  if (oriented->empty())
    reject("No IBS sample of the pair (" + std::to_string(reference_) + ", " +
           std::to_string(other_) + ").");

  computePart(shape_, "shape", signature, RelationSignature274::kShapeOffset);
  direction_.setUpAxis(up_);
  computePart(direction_, "direction", signature, RelationSignature274::kDirectionOffset);
  float diagonal = diagonal_;
  if (!(diagonal > 0.f) && reference_cloud_ && other_cloud_)
    diagonal = boundingBoxDiagonal(*reference_cloud_, *other_cloud_);
  distance_.setDiagonal(diagonal);
  computePart(distance_, "distance", signature, RelationSignature274::kDistanceOffset);

  if (ibs_) {
    std::vector<float> betti;
    if (bettiFeature(*ibs_, reference_, other_, betti, hole_rim_ratio_))
      std::copy(betti.begin(), betti.end(),
                signature.histogram + RelationSignature274::kBettiOffset);
    else
      addFailureReason("Betti: the objects share no IBS polygon.");
  }
  if (reference_cloud_ && other_cloud_) {
    dis_.setInputObjects(reference_cloud_, other_cloud_);
    dis_.setUpAxis(up_);
    pcl::PointCloud<DISSignature2> dis;
    dis_.compute(dis);
    if (dis.size() == 1)
      std::copy(dis[0].histogram, dis[0].histogram + DISSignature2::descriptorSize(),
                signature.histogram + RelationSignature274::kDISOffset);
    if (!dis_.getFailureReason().empty()) // DISEstimation has printed it
      addFailureReason("DIS: " + dis_.getFailureReason());
  }
}

bool RelationDescriptorEstimation::compute(RelationDescriptor& out) {
  PointCloudOut cloud;
  compute(cloud);
  out = RelationDescriptor();
  out.reference = reference_;
  out.other = other_;
  if (cloud.size() != 1)
    return false;
  out = toRelationDescriptor(cloud[0], reference_, other_);
  if (!ibs_)
    out.betti.clear();
  if (!(reference_cloud_ && other_cloud_))
    out.dis.clear();
  return getFailureReason().empty();
}

} // namespace ibs
} // namespace pcl

template class pcl::Feature<pcl::ibs::IBSSample, pcl::ibs::RelationSignature274>;
template class pcl::ibs::WholeSetFeature<pcl::ibs::IBSSample, pcl::ibs::RelationSignature274>;
