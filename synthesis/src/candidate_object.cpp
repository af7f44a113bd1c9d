#include <pcl/common/common.h>
#include <pcl/conversions.h>
#include <pcl/ibs/filters/mesh_sampling.h>
#include <pcl/ibs/filters/open_space_sampling.h>
#include <pcl/ibs/progress.h>
#include <pcl/ibs/synthesis/candidate_object.h>
#include <pcl/ibs/synthesis/mesh_heights.h>
#include <pcl/ibs/synthesis/point_signatures.h>

#include <chrono>
#include <stdexcept>

namespace pcl {
namespace ibs {

CandidateObject::CandidateObject(std::string id, pcl::PolygonMesh::ConstPtr mesh,
                                 const Eigen::Vector3f& up)
    : id_(std::move(id)), mesh_(std::move(mesh)) {
  if (!mesh_ || mesh_->polygons.empty())
    throw std::runtime_error("'" + id_ + "': the mesh has no polygon");
  if (!(up.norm() > 0.f) || !up.allFinite())
    throw std::runtime_error("'" + id_ + "': the up axis must be a non-zero vector");
  up_ = up.normalized();
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh_->cloud, vertices);
  pcl::PointXYZ lo, hi;
  pcl::getMinMax3D(vertices, lo, hi);
  diagonal_ = (hi.getVector3fMap() - lo.getVector3fMap()).norm();
  if (!(diagonal_ > 0.f) || !std::isfinite(diagonal_))
    throw std::runtime_error("'" + id_ + "': the mesh has no extent");
  height_ = heightAlong(*mesh_, up_);
  icp_.setInputTargetMesh(*mesh_);
}

const CandidateOpenSpace& CandidateObject::openSpace(float margin_factor,
                                                     const SynthesisParameters& params) {
  if (hasOpenSpace(margin_factor))
    return *open_space_;
  auto out = std::make_unique<CandidateOpenSpace>();
  const auto start = std::chrono::steady_clock::now();
  OpenSpaceSampling sampler;
  sampler.setInputMesh(mesh_);
  sampler.setTargetSamples(params.open_space_samples);
  sampler.setMarginFactor(margin_factor);
  sampler.setClearanceFactor(params.open_space_clearance);
  sampler.setSeed(params.seed);
  // A seeded lattice: candidates need coverage, not blue noise, and the lattice is several
  // times faster than weighted sample elimination.
  sampler.setLayout(OpenSpaceSampling::Layout::Grid);
  sampler.setNumberOfThreads(params.threads);
  sampler.setOpenMeshesByWindingNumber(params.open_space_outside_open_meshes);
  pcl::PointCloud<pcl::PointXYZ> samples;
  if (!sampler.filter(samples))
    throw std::runtime_error("'" + id_ + "': open-space sampling: " + sampler.getLastError());
  unseen_samples_ = 0;
  if (free_space_) { // a scan's object: only where its scan saw free space
    pcl::PointCloud<pcl::PointXYZ> seen;
    for (const auto& p : samples)
      if (free_space_->isSeenFree(p.getVector3fMap(), free_space_tolerance_))
        seen.push_back(p);
    unseen_samples_ = samples.size() - seen.size();
    samples = std::move(seen);
  }
  out->sampling_ms = millisecondsSince(start);
  out->relative_spacing = sampler.getEffectiveSpacing() / diagonal_;

  auto caster = std::make_shared<RayCaster>();
  if (!caster->setMesh(*mesh_))
    throw std::runtime_error("'" + id_ + "': " + caster->getLastError());
  const PointSignatures scf = signaturesAround(caster, samples, up_, params.scf);
  out->scf_ms = scf.ms;
  for (std::size_t i = 0; i < samples.size(); ++i)
    if (scf.valid[i]) {
      out->points->push_back(samples[i]);
      out->signatures->push_back((*scf.signatures)[i]);
    }
  if (out->points->size() < 3)
    throw std::runtime_error("'" + id_ + "': fewer than 3 open-space samples see the object");
  out->signature_tree.setInputCloud(out->signatures);
  open_space_ = std::move(out);
  open_space_margin_ = margin_factor;
  return *open_space_;
}

std::unique_ptr<CandidateSolid> CandidateObject::makeSolid(const SynthesisParameters& params,
                                                           std::size_t samples) const {
  auto out = std::make_unique<CandidateSolid>();
  out->inside.setAcceptNonManifold(true);
  out->inside.setOpenMeshesByWindingNumber(params.penetrate_open_meshes);
  if (!out->inside.setMesh(*mesh_))
    throw std::runtime_error("'" + id_ + "': " + out->inside.getLastError());
  out->surface = ObjectSurface::fromMesh(*mesh_);
  MeshSampling sampling;
  sampling.setInputMesh(mesh_);
  sampling.setTargetSamples(samples);
  sampling.setSeed(params.seed);
  if (!out->surface || !sampling.filter(out->samples))
    throw std::runtime_error("'" + id_ + "': no usable triangle for the penetration check");
  out->normals.reserve(out->samples.size());
  for (const auto& s : out->samples) // on the surface: its nearest point's triangle
    out->normals.push_back(out->surface->nearest(s.getVector3fMap()).normal);
  out->outside.build(out->inside, *out->surface, out->samples);
  return out;
}

const CandidateSolid& CandidateObject::solid(const SynthesisParameters& params) {
  if (!solid_)
    solid_ = makeSolid(params, params.penetration_samples);
  return *solid_;
}

const CandidateSolid& CandidateObject::denseSolid(const SynthesisParameters& params) {
  if (!dense_solid_)
    dense_solid_ = makeSolid(params, params.final_penetration_samples);
  return *dense_solid_;
}

} // namespace ibs
} // namespace pcl
