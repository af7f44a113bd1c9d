#include "blue_noise.h"

#include <pcl/console/print.h>
#include <pcl/ibs/filters/mesh_inside_test.h>
#include <pcl/ibs/filters/open_space_sampling.h>
#include <pcl/ibs/object_surface.h>
#include <pcl/ibs/parallel_for.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

namespace pcl {
namespace ibs {
namespace {

/** Pool of the sample elimination, per output point (Yuksel 2015 uses 5). */
constexpr std::size_t kPoolPerSample = 5;
/** Pool of the dart throwing, per h^3 of open space: a maximal Poisson-disk set keeps about
 * 0.7 per h^3, so it sees about 14 candidates per point it keeps. */
constexpr double kPoolPerSpacingCube = 10.0;
/** Candidates drawn before the first estimate of how much of the region is open space. */
constexpr std::size_t kFirstBatch = 20000;
/** Candidates tested before giving up: a region with almost no open space, not a job. */
constexpr std::size_t kMaxCandidates = 20000000;
/** Candidates per parallel job. */
constexpr std::size_t kBlock = 256;

/** A quantity for a message: three significant digits. */
std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", x);
  return text;
}

bool validFactor(float f) {
  return std::isfinite(f) && f >= 0.f;
}

} // namespace

/** The objects prepared for queries, and the test that defines the open space. */
struct OpenSpaceSampling::Objects {
  std::vector<ObjectSurface::ConstPtr> surfaces;
  std::vector<MeshInsideTest::Ptr> solids; ///< the meshes with an inside
  Eigen::AlignedBox3f bounds;
  float margin = 0.f, clearance = 0.f;
  unsigned threads = 0;

  /** The bounding box grown by the margin: every point within the margin of a surface. */
  Eigen::AlignedBox3f region() const {
    const Eigen::Vector3f m = Eigen::Vector3f::Constant(margin);
    return Eigen::AlignedBox3f(bounds.min() - m, bounds.max() + m);
  }

  bool isOpenSpace(const Eigen::Vector3f& q) const {
    bool near_one = false;
    for (const auto& surface : surfaces) {
      const SurfacePoint nearest = surface->nearest(q, margin);
      if (nearest.found && nearest.distance < clearance)
        return false;
      near_one = near_one || nearest.found;
    }
    if (!near_one)
      return false;
    for (const auto& solid : solids)
      if (solid->isInside(q))
        return false;
    return true;
  }

  /** The open-space points of `candidates`, in their order (so whatever the threads). */
  void keepOpenSpace(const Cloud& candidates, Cloud& kept) const {
    std::vector<unsigned char> open(candidates.size(), 0);
    const std::size_t blocks = (candidates.size() + kBlock - 1) / kBlock;
    parallelFor(blocks, threads, [&](std::size_t b) {
      const std::size_t end = std::min(candidates.size(), (b + 1) * kBlock);
      for (std::size_t i = b * kBlock; i < end; ++i)
        open[i] = isOpenSpace(candidates[i].getVector3fMap());
    });
    for (std::size_t i = 0; i < candidates.size(); ++i)
      if (open[i])
        kept.push_back(candidates[i]);
  }
};

OpenSpaceSampling::OpenSpaceSampling() = default;
OpenSpaceSampling::~OpenSpaceSampling() = default;

void OpenSpaceSampling::setInputMesh(const pcl::PolygonMesh::ConstPtr& mesh) {
  clearInputs();
  addInputMesh(mesh);
}
void OpenSpaceSampling::setInputCloud(const Cloud::ConstPtr& cloud) {
  clearInputs();
  addInputCloud(cloud);
}
void OpenSpaceSampling::addInputMesh(const pcl::PolygonMesh::ConstPtr& mesh) {
  inputs_.push_back({mesh, nullptr});
}
void OpenSpaceSampling::addInputCloud(const Cloud::ConstPtr& cloud) {
  inputs_.push_back({nullptr, cloud});
}
void OpenSpaceSampling::clearInputs() {
  inputs_.clear();
}

void OpenSpaceSampling::setTargetSamples(std::size_t n) {
  target_samples_ = n;
  use_spacing_ = false;
}
void OpenSpaceSampling::setSpacing(float h) {
  spacing_ = h;
  use_spacing_ = true;
}
void OpenSpaceSampling::setMarginFactor(float factor) {
  margin_factor_ = factor;
  absolute_margin_ = false;
}
void OpenSpaceSampling::setMargin(float margin) {
  margin_ = margin;
  absolute_margin_ = true;
}
void OpenSpaceSampling::setClearanceFactor(float factor) {
  clearance_factor_ = factor;
  absolute_clearance_ = false;
}
void OpenSpaceSampling::setClearance(float clearance) {
  clearance_ = clearance;
  absolute_clearance_ = true;
}

bool OpenSpaceSampling::fail(const std::string& why) {
  error_ = why;
  PCL_ERROR("[pcl::ibs::OpenSpaceSampling::filter] %s\n", why.c_str());
  return false;
}

bool OpenSpaceSampling::validSettings() {
  if (inputs_.empty())
    return fail("no input object (setInputMesh / setInputCloud)");
  if (use_spacing_ ? !(std::isfinite(spacing_) && spacing_ > 0.f) : target_samples_ == 0)
    return fail("the spacing must be positive and finite, or the target sample count non-zero");
  if (!use_spacing_ && target_samples_ > kMaxSamples)
    return fail("more than " + std::to_string(kMaxSamples) + " samples asked for");
  const float margin = absolute_margin_ ? margin_ : margin_factor_;
  if (!validFactor(margin) || margin == 0.f)
    return fail("the margin must be positive and finite");
  if (!validFactor(absolute_clearance_ ? clearance_ : clearance_factor_))
    return fail("the clearance must be finite and not negative");
  return true;
}

bool OpenSpaceSampling::prepareObjects(Objects& objects) {
  for (std::size_t k = 0; k < inputs_.size(); ++k) {
    const Input& input = inputs_[k];
    const std::string name = "object " + std::to_string(k) + ": ";
    ObjectSurface::ConstPtr surface;
    if (input.mesh) {
      auto solid = std::make_shared<MeshInsideTest>();
      solid->setOpenMeshesByWindingNumber(open_by_winding_);
      solid->setAcceptNonManifold(open_by_winding_);
      if (!solid->setMesh(*input.mesh))
        return fail(name + solid->getLastError());
      surface = ObjectSurface::fromMesh(*input.mesh);
      if (solid->isClosed() || (open_by_winding_ && solid->hasInside()))
        objects.solids.push_back(solid);
      else
        PCL_WARN("[pcl::ibs::OpenSpaceSampling::filter] %sthe mesh is not closed (%zu boundary, "
                 "%zu non-manifold edges): kept off by the clearance only.\n",
                 name.c_str(), solid->getClosure().boundary_edges,
                 solid->getClosure().nonmanifold_edges);
      closed_inputs_.push_back(solid->isClosed());
    } else if (input.cloud) {
      surface = ObjectSurface::fromPoints(*input.cloud);
      closed_inputs_.push_back(false);
    }
    if (!surface)
      return fail(name + (input.mesh    ? "the mesh has no usable triangle"
                          : input.cloud ? "the cloud has no finite point"
                                        : "null mesh or cloud"));
    objects.bounds.extend(surface->bounds());
    objects.surfaces.push_back(surface);
  }
  const float diagonal = objects.bounds.diagonal().norm();
  objects.margin = absolute_margin_ ? margin_ : margin_factor_ * diagonal;
  objects.clearance = absolute_clearance_ ? clearance_ : clearance_factor_ * diagonal;
  objects.threads = threads_;
  if (!(objects.margin > objects.clearance))
    return fail("the margin (" + number(objects.margin) + ") must exceed the clearance (" +
                number(objects.clearance) + "): there is no open space between them");
  diagonal_ = diagonal;
  effective_margin_ = objects.margin;
  effective_clearance_ = objects.clearance;
  return true;
}

bool OpenSpaceSampling::sampleBlueNoise(const Objects& objects, Cloud& out) {
  const Eigen::AlignedBox3f region = objects.region();
  const double box_volume = region.volume();
  std::mt19937 rng(seed_);
  std::uniform_real_distribution<float> x(region.min().x(), region.max().x()),
      y(region.min().y(), region.max().y()), z(region.min().z(), region.max().z());

  auto pool = std::make_shared<Cloud>();
  std::size_t drawn = 0, target = kPoolPerSample * target_samples_;
  double volume = 0.0;
  for (std::size_t batch = std::max(kFirstBatch, target);;) {
    Cloud candidates;
    candidates.reserve(batch);
    for (std::size_t i = 0; i < batch; ++i) {
      const float cx = x(rng), cy = y(rng), cz = z(rng);
      candidates.push_back(pcl::PointXYZ(cx, cy, cz));
    }
    objects.keepOpenSpace(candidates, *pool);
    drawn += batch;
    if (pool->empty())
      return fail("no open space: none of " + std::to_string(drawn) +
                  " random points around the objects is between the clearance and the margin "
                  "outside every closed mesh");
    volume = box_volume * static_cast<double>(pool->size()) / static_cast<double>(drawn);
    if (use_spacing_) {
      const double pool_size =
          kPoolPerSpacingCube * volume / std::pow(static_cast<double>(spacing_), 3);
      if (pool_size > static_cast<double>(kMaxCandidates))
        return fail("spacing " + number(spacing_) + " is too fine for about " + number(volume) +
                    " of open space: its pool would hold " + number(pool_size) + " points (limit " +
                    std::to_string(kMaxCandidates) + ")");
      target = static_cast<std::size_t>(std::ceil(pool_size));
    }
    if (pool->size() >= target)
      break;
    if (drawn >= kMaxCandidates)
      return fail("too little open space: " + std::to_string(pool->size()) + " of " +
                  std::to_string(drawn) + " random points, " + std::to_string(target) + " needed");
    const double rate = static_cast<double>(pool->size()) / static_cast<double>(drawn);
    const double needed = 1.05 * static_cast<double>(target - pool->size()) / rate + 1000.0;
    batch = static_cast<std::size_t>(std::min(needed, static_cast<double>(kMaxCandidates - drawn)));
  }
  pool->resize(target); // the same pool whatever the batches overshot

  const auto kept = use_spacing_
                        ? blue_noise::dartThrowing(pool, spacing_)
                        : blue_noise::eliminateToCount(pool, target_samples_, volume, threads_);
  effective_spacing_ = use_spacing_
                           ? spacing_
                           : static_cast<float>(blue_noise::packingRadius(volume, target_samples_));
  for (const auto i : kept)
    out.push_back((*pool)[i]);
  return true;
}

bool OpenSpaceSampling::sampleGrid(const Objects& objects, Cloud& out) {
  const Eigen::AlignedBox3f region = objects.region();
  std::mt19937 rng(seed_);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Eigen::Vector3d offset(unit(rng), unit(rng), unit(rng));

  // The valid lattice nodes of step h; false if the lattice has too many nodes.
  auto validNodes = [&](double h, Cloud& valid) {
    const Eigen::Vector3d first = region.min().cast<double>() + offset * h;
    Eigen::Array3d steps = ((region.max().cast<double>() - first) / h).array().floor() + 1.0;
    steps = steps.max(0.0);
    if (steps.prod() > static_cast<double>(kMaxCandidates))
      return false;
    Cloud nodes;
    for (int i = 0; i < steps.x(); ++i)
      for (int j = 0; j < steps.y(); ++j)
        for (int k = 0; k < steps.z(); ++k) {
          const Eigen::Vector3f p = (first + h * Eigen::Vector3d(i, j, k)).cast<float>();
          nodes.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
        }
    valid.clear();
    objects.keepOpenSpace(nodes, valid);
    return true;
  };

  auto valid = std::make_shared<Cloud>();
  if (use_spacing_) {
    if (!validNodes(spacing_, *valid))
      return fail("spacing " + number(spacing_) + " gives a lattice of more than " +
                  std::to_string(kMaxCandidates) + " nodes");
    if (valid->size() > kMaxSamples)
      return fail("spacing " + number(spacing_) + " gives more than " +
                  std::to_string(kMaxSamples) + " points");
    effective_spacing_ = spacing_;
    out = *valid;
    return !out.empty() ||
           fail("no lattice node of step " + number(spacing_) + " lies in the open space");
  }
  // Coarsest first: N nodes in the whole box is too coarse, as only part of it is open space.
  const auto n = static_cast<double>(target_samples_);
  double h = std::cbrt(region.volume() / n);
  while (true) {
    if (!validNodes(h, *valid))
      return fail("too little open space for " + std::to_string(target_samples_) +
                  " lattice nodes");
    if (valid->size() >= target_samples_)
      break;
    const auto c = static_cast<double>(valid->size());
    h *= c > 0.0 ? std::min(0.95, std::cbrt(c / (1.1 * n))) : 0.5;
  }
  const double volume = static_cast<double>(valid->size()) * h * h * h;
  effective_spacing_ = static_cast<float>(h);
  for (const auto i : blue_noise::eliminateToCount(valid, target_samples_, volume, threads_))
    out.push_back((*valid)[i]);
  return true;
}

bool OpenSpaceSampling::filter(Cloud& out) {
  out.clear();
  error_.clear();
  diagonal_ = effective_margin_ = effective_clearance_ = effective_spacing_ = 0.f;
  closed_inputs_.clear();
  Objects objects;
  const bool done =
      validSettings() && prepareObjects(objects) &&
      (layout_ == Layout::Grid ? sampleGrid(objects, out) : sampleBlueNoise(objects, out));
  if (!done) {
    out.clear();
    diagonal_ = effective_margin_ = effective_clearance_ = effective_spacing_ = 0.f;
    closed_inputs_.clear();
    return false;
  }
  out.width = static_cast<std::uint32_t>(out.size());
  out.height = 1;
  out.is_dense = true;
  return true;
}

} // namespace ibs
} // namespace pcl
