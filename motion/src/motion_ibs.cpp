#include <pcl/ibs/features/ibs_shape.h>
#include <pcl/ibs/filters/ibs_importance_sampling.h>
#include <pcl/ibs/filters/mesh_sampling.h>
#include <pcl/ibs/interaction_bisector_surface.h>
#include <pcl/ibs/motion/motion_ibs.h>
#include <pcl/ibs/object_surface.h>

#include "culled_ibs.h"

#include <pcl/common/io.h>
#include <pcl/common/transforms.h>
#include <pcl/conversions.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace pcl {
namespace ibs {

namespace {

void appendPosed(const pcl::PointCloud<pcl::PointXYZ>& points, const Eigen::Isometry3f& pose,
                 std::uint32_t label, pcl::PointCloud<pcl::PointXYZL>& out) {
  for (const auto& p : points) {
    pcl::PointXYZL q;
    q.getVector3fMap() = pose * p.getVector3fMap();
    q.label = label;
    out.push_back(q);
  }
}

/** The object's true surface at a pose: its mesh moved there, or its whole cloud. */
ObjectSurface::ConstPtr posedSurface(const ClipObject& object, const Eigen::Isometry3f& pose) {
  if (object.mesh) {
    pcl::PointCloud<pcl::PointXYZ> vertices;
    pcl::fromPCLPointCloud2(object.mesh->cloud, vertices);
    pcl::transformPointCloud(vertices, vertices, pose.matrix());
    pcl::PolygonMesh posed;
    posed.polygons = object.mesh->polygons;
    pcl::toPCLPointCloud2(vertices, posed.cloud);
    return ObjectSurface::fromMesh(posed);
  }
  pcl::PointCloud<pcl::PointXYZ> points;
  pcl::transformPointCloud(*object.cloud, points, pose.matrix());
  return ObjectSurface::fromPoints(points);
}

/** Per body sample, its nearest samples on the same bone (joint coordinates, so they stay its
 * neighbours in every frame). */
std::vector<std::vector<std::uint32_t>> boneNeighbours(const BodyModel& body) {
  constexpr int kNeighbours = 6;
  const std::vector<BodySample>& all = body.samples();
  std::map<int, std::vector<std::uint32_t>> by_joint;
  for (std::size_t i = 0; i < all.size(); ++i)
    by_joint[all[i].joint].push_back(static_cast<std::uint32_t>(i));
  std::vector<std::vector<std::uint32_t>> out(all.size());
  for (const auto& [joint, members] : by_joint) {
    pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
    for (const std::uint32_t i : members) {
      pcl::PointXYZ p;
      p.getVector3fMap() = all[i].position;
      cloud->push_back(p);
    }
    const int k = std::min<int>(kNeighbours + 1, static_cast<int>(members.size()));
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(cloud);
    pcl::Indices nn;
    std::vector<float> d2;
    for (std::size_t m = 0; m < members.size(); ++m) {
      tree.nearestKSearch((*cloud)[m], k, nn, d2);
      for (const auto n : nn)
        if (members[n] != members[m])
          out[members[m]].push_back(members[n]);
    }
  }
  return out;
}

} // namespace

MotionIBS::MotionIBS(std::shared_ptr<const Clip> clip, BodyModel::ConstPtr body,
                     const MotionIBSParameters& params)
    : clip_(std::move(clip)), body_(std::move(body)), params_(params) {
  if (!clip_ || !body_)
    throw std::invalid_argument("motion IBS: no clip or no body model");
  if (clip_->objects.empty())
    throw std::invalid_argument("motion IBS: the clip '" + clip_->source +
                                "' has no objects to interact with");
  if (params.object_samples == 0 || params.object_samples > MeshSampling::kMaxSamples)
    throw std::invalid_argument("motion IBS: the object sample count must be in 1..5*10^7");
  if (!(std::isfinite(params.body_reference_oversampling) &&
        params.body_reference_oversampling >= 0.f))
    throw std::invalid_argument("motion IBS: the body reference oversampling must be >= 0");
  if (!(std::isfinite(params.exponent) && params.exponent >= 0.f) ||
      !(std::isfinite(params.max_angle) && params.max_angle > 0.f && params.max_angle <= 90.f))
    throw std::invalid_argument("motion IBS: the exponent must be >= 0 and the maximum angle in "
                                "(0, 90] degrees");
  if (params.ibs.max_refinement_rounds > 0 && params.body_reference_oversampling > 0.f) {
    BodyModelParameters dense = body_->parameters();
    dense.samples = static_cast<std::size_t>(
        std::ceil(params.body_reference_oversampling * static_cast<double>(dense.samples)));
    reference_ = std::make_unique<BodyModel>(clip_->motion.skeleton, clip_->pose, dense);
  }
  for (std::size_t i = 0; i < clip_->objects.size(); ++i) {
    const ClipObject& object = clip_->objects[i];
    pcl::PointCloud<pcl::PointXYZ>::Ptr samples(new pcl::PointCloud<pcl::PointXYZ>);
    if (object.mesh) {
      MeshSampling sampling;
      sampling.setInputMesh(object.mesh);
      sampling.setTargetSamples(params.object_samples);
      sampling.setSeed(params.seed + static_cast<unsigned>(i));
      sampling.filter(*samples);
    } else if (object.cloud) {
      // A cloud is thinned to the sample count by a seeded draw without replacement.
      std::vector<std::size_t> order(object.cloud->size());
      std::iota(order.begin(), order.end(), std::size_t(0));
      std::mt19937 rng(params.seed + static_cast<unsigned>(i));
      std::shuffle(order.begin(), order.end(), rng);
      order.resize(std::min(order.size(), params.object_samples));
      std::sort(order.begin(), order.end());
      for (std::size_t k : order)
        samples->push_back((*object.cloud)[k]);
    }
    if (samples->empty())
      throw std::invalid_argument("motion IBS: object '" + object.name + "' of '" + clip_->source +
                                  "' gives no sample (an empty or flat mesh?)");
    object_samples_.push_back(samples);
  }
  body_neighbours_ = boneNeighbours(*body_);
}

FrameIBS MotionIBS::compute(std::size_t frame) const {
  JointFrames frames;
  jointFrames(clip_->motion, frame, clip_->pose, frames);
  return compute(frames, frame);
}

FrameIBS MotionIBS::compute(const JointFrames& frames, std::size_t object_frame) const {
  return compute(frames, object_frame, {});
}

FrameIBS MotionIBS::compute(const JointFrames& frames, std::size_t object_frame,
                            const std::vector<std::uint32_t>& guess) const {
  FrameIBS out;
  out.frame = object_frame;
  const std::size_t body_count = body_->samples().size();
  pcl::PointCloud<pcl::PointNormal> body;
  body_->pose(frames, body);
  pcl::PointCloud<pcl::PointXYZL>::Ptr samples(new pcl::PointCloud<pcl::PointXYZL>);
  samples->reserve(body_count + object_samples_.size() * params_.object_samples);
  for (const auto& p : body) {
    pcl::PointXYZL q;
    q.getVector3fMap() = p.getVector3fMap();
    q.label = kBodyLabel;
    samples->push_back(q);
  }
  std::vector<Eigen::Isometry3f> poses;
  for (std::size_t i = 0; i < object_samples_.size(); ++i) {
    poses.push_back(clip_->objectPose(i, object_frame, frames));
    appendPosed(*object_samples_[i], poses.back(), kBodyLabel + 1 + static_cast<std::uint32_t>(i),
                *samples);
  }

  std::shared_ptr<const IBSMesh> ibs;
  pcl::Indices input; // per IBS sample, its index in samples (-1: refinement placed it)
  pcl::PointCloud<pcl::PointNormal> reference;
  out.body_sites = body_count;
  if (!guess.empty() && params_.ibs.max_refinement_rounds == 0) {
    detail::CulledIBS culled =
        detail::culledIBS(*samples, body_count, kBodyLabel, body_neighbours_, guess, params_.ibs);
    if (!culled.result.ok())
      throw std::runtime_error("motion IBS: no IBS at frame " + std::to_string(object_frame) +
                               " of '" + clip_->source + "': " + culled.result.error);
    ibs = std::make_shared<const IBSMesh>(std::move(culled.result.mesh));
    out.samples = samples;
    input.resize(samples->size());
    std::iota(input.begin(), input.end(), 0);
    out.body_sites = culled.body_sites;
    out.diagrams = culled.rounds;
  } else {
    InteractionBisectorSurface<pcl::PointXYZL> surface;
    surface.setParameters(params_.ibs);
    surface.setInputCloud(samples);
    if (params_.ibs.max_refinement_rounds > 0) {
      ObjectSurfaces surfaces;
      if (reference_) {
        reference_->pose(frames, reference);
        pcl::PointCloud<pcl::PointXYZ> points;
        pcl::copyPointCloud(reference, points);
        surfaces[kBodyLabel] = ObjectSurface::fromPoints(points);
      }
      for (std::size_t i = 0; i < poses.size(); ++i)
        surfaces[kBodyLabel + 1 + static_cast<std::uint32_t>(i)] =
            posedSurface(clip_->objects[i], poses[i]);
      surface.setObjectSurfaces(surfaces);
    }
    pcl::PointCloud<pcl::PointXYZL> vertices;
    std::vector<pcl::Vertices> polygons;
    surface.reconstruct(vertices, polygons);
    if (surface.getIBS().empty())
      throw std::runtime_error("motion IBS: no IBS at frame " + std::to_string(object_frame) +
                               " of '" + clip_->source + "': " + surface.getLastError());
    ibs = std::make_shared<const IBSMesh>(surface.getIBS());
    out.samples = surface.getSamples();
    input = surface.getSampleInputIndices();
  }
  out.ibs = ibs;

  // Each IBS sample's body sample: itself if it is an input body sample; a point refinement
  // added on the body is a reference point (or moved off one), so it takes the regions of the
  // nearest reference point (of the nearest body sample without a reference).
  const pcl::PointCloud<pcl::PointNormal>& dense = reference_ ? reference : body;
  const std::vector<BodySample>& dense_samples =
      reference_ ? reference_->samples() : body_->samples();
  pcl::KdTreeFLANN<pcl::PointNormal> tree;
  bool tree_built = false;
  const auto regionsOf = [&](std::uint32_t sample) -> std::array<std::uint16_t, kBodyLevels> {
    const int k = sample < input.size() ? input[sample] : -1;
    if (k >= 0 && static_cast<std::size_t>(k) < body_count)
      return body_->samples()[k].region;
    if (!tree_built) {
      tree.setInputCloud(dense.makeShared());
      tree_built = true;
    }
    pcl::PointNormal q;
    q.getVector3fMap() = (*out.samples)[sample].getVector3fMap();
    std::vector<int> index(1);
    std::vector<float> squared(1);
    tree.nearestKSearch(q, 1, index, squared);
    return dense_samples[index[0]].region;
  };

  for (int level = 0; level < kBodyLevels; ++level)
    out.V.level[level] = Eigen::VectorXd::Zero(body_->regionCount(level));
  out.polygon_regions.assign(ibs->size(), {-1, -1, -1, -1, -1});
  IBSImportanceSampling weigher;
  weigher.setInputIBS(ibs);
  weigher.setInputSamples(out.samples);
  weigher.setReferenceObject(kBodyLabel);
  weigher.setExponent(params_.exponent);
  weigher.setMaxAngle(params_.max_angle);
  std::vector<std::array<std::uint16_t, kBodyLevels>> polygon_region(ibs->size());
  std::vector<bool> known(ibs->size(), false);
  if (weigher.weigh()) {
    for (const auto& t : weigher.getTriangles()) {
      if (!known[t.polygon]) {
        polygon_region[t.polygon] = regionsOf(t.reference_sample);
        known[t.polygon] = true;
        for (int level = 0; level < kBodyLevels; ++level)
          out.polygon_regions[t.polygon][level] = polygon_region[t.polygon][level];
      }
      out.raw_weight += t.raw_weight;
      for (int level = 0; level < kBodyLevels; ++level)
        out.V.level[level][polygon_region[t.polygon][level]] += t.weight;
    }
  }
  for (const IBSPolygon& p : ibs->info) {
    const int k = p.label_a == kBodyLabel && p.sample_a < input.size() ? input[p.sample_a] : -1;
    if (k >= 0 && static_cast<std::size_t>(k) < body_count)
      out.body_sources.push_back(static_cast<std::uint32_t>(k));
  }
  std::sort(out.body_sources.begin(), out.body_sources.end());
  out.body_sources.erase(std::unique(out.body_sources.begin(), out.body_sources.end()),
                         out.body_sources.end());
  if (params_.shape_samples > 0) {
    out.shape = Eigen::VectorXf::Constant(IBSShapeSignature250::descriptorSize(),
                                          std::numeric_limits<float>::quiet_NaN());
    pcl::PointCloud<IBSSample>::Ptr points(new pcl::PointCloud<IBSSample>);
    weigher.setTargetSamples(params_.shape_samples);
    weigher.setSeed(params_.seed);
    if (weigher.filter(*points)) {
      IBSShapeEstimation<IBSSample> estimation;
      estimation.setInputCloud(points);
      estimation.setNumberOfThreads(1); // frames are what runs in parallel
      pcl::PointCloud<IBSShapeSignature250> signature;
      estimation.compute(signature);
      if (signature.size() == 1 && signature.is_dense)
        out.shape = Eigen::Map<const Eigen::VectorXf>(signature[0].histogram,
                                                      IBSShapeSignature250::descriptorSize());
    }
  }
  return out;
}

Eigen::VectorXf MotionIBS::posObj(std::size_t frame) const {
  JointFrames frames;
  jointFrames(clip_->motion, frame, clip_->pose, frames);
  return posObj(frames, frame);
}

Eigen::VectorXf MotionIBS::posObj(const JointFrames& frames, std::size_t object_frame) const {
  // One object centre whatever the scene holds: the thesis's clips track one object (two
  // sensors on it, 5.5.1), the one the interaction is with; a table it is taken from is scene.
  // So every clip's vector has the same length and clips with a support compare with those
  // without.
  const std::size_t joints = frames.size();
  Eigen::VectorXf out(3 * (joints + 1));
  const Eigen::Isometry3f root_from_world = frames.at(0).inverse();
  for (std::size_t j = 0; j < joints; ++j)
    out.segment<3>(3 * j) = root_from_world * frames[j].translation();
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  for (const auto& p : *object_samples_.at(0))
    centre += p.getVector3fMap();
  centre /= static_cast<float>(object_samples_[0]->size());
  out.segment<3>(3 * joints) =
      root_from_world * (clip_->objectPose(0, object_frame, frames) * centre);
  return out;
}

double multiresolutionDistance(const CorrespondenceVectors& a, const CorrespondenceVectors& b,
                               const MultiDistanceParameters& params) {
  double d = 0.0;
  for (int level = 0; level < kBodyLevels; ++level) {
    const Eigen::VectorXd& x = a.level[level];
    const Eigen::VectorXd& y = b.level[level];
    if (x.size() != y.size() || x.size() == 0)
      throw std::invalid_argument("d_multi: correspondence vectors of level " +
                                  std::to_string(level + 1) + " differ in size (" +
                                  std::to_string(x.size()) + " and " + std::to_string(y.size()) +
                                  ")");
    d += params.weights[level] / static_cast<double>(x.size()) * (x - y).norm();
  }
  return d;
}

double shapeDistance(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  const int n = IBSShapeSignature250::descriptorSize();
  if (a.size() != n || b.size() != n)
    throw std::invalid_argument("d_PFH: shape descriptors must have " + std::to_string(n) +
                                " values (got " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()) + ")");
  // The means are distributions (each sums to 1); the stds are not, and are left out.
  return 0.5 * (a.head(n / 2) - b.head(n / 2)).cast<double>().lpNorm<1>();
}

double relationDistance(const CorrespondenceVectors& va, const Eigen::VectorXf& shape_a,
                        const CorrespondenceVectors& vb, const Eigen::VectorXf& shape_b,
                        const RelationDistanceParameters& params) {
  return params.w_multi * multiresolutionDistance(va, vb, params.multi) +
         params.w_shape * shapeDistance(shape_a, shape_b);
}

double relationDistance(const FrameIBS& a, const FrameIBS& b,
                        const RelationDistanceParameters& params) {
  return relationDistance(a.V, a.shape, b.V, b.shape, params);
}

double posObjDistance(const Eigen::VectorXf& a, const Eigen::VectorXf& b) {
  if (a.size() != b.size())
    throw std::invalid_argument("POS+OBJ: vectors of " + std::to_string(a.size()) + " and " +
                                std::to_string(b.size()) + " values");
  return (a - b).cast<double>().lpNorm<1>();
}

} // namespace ibs
} // namespace pcl
