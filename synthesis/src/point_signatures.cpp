#include <pcl/ibs/progress.h>
#include <pcl/ibs/synthesis/point_signatures.h>

#include <chrono>
#include <limits>
#include <stdexcept>

namespace pcl {
namespace ibs {

PointSignatures signaturesAround(const RayCaster::ConstPtr& object,
                                 const pcl::PointCloud<pcl::PointXYZ>& points,
                                 const Eigen::Vector3f& pole, SCFParameters params) {
  const auto start = std::chrono::steady_clock::now();
  params.pole = pole;
  ShapeCoverage scf;
  if (!scf.setParameters(params))
    throw std::runtime_error("SCF parameters: " + scf.getLastError());
  if (scf.signatureSize() != SCFSignature::descriptorSize())
    throw std::runtime_error("synthesis needs SCF signatures of " +
                             std::to_string(SCFSignature::descriptorSize()) + " values, not " +
                             std::to_string(scf.signatureSize()));
  scf.setObjects({object});
  ShapeCoverage::Points query;
  query.reserve(points.size());
  for (const auto& p : points)
    query.push_back(p.getVector3fMap());
  Eigen::MatrixXf values;
  std::vector<SCFPointStatus> status;
  if (!scf.compute(query, values, &status))
    throw std::runtime_error("SCF: " + scf.getLastError());

  PointSignatures out;
  out.signatures->resize(points.size());
  out.valid.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    // A point that sees nothing has an all-zero signature: it says nothing about the object.
    out.valid[i] = status[i] == SCFPointStatus::Valid;
    for (int k = 0; k < SCFSignature::descriptorSize(); ++k)
      (*out.signatures)[i].histogram[k] =
          out.valid[i] ? values(k, i) : std::numeric_limits<float>::quiet_NaN();
  }
  out.ms = millisecondsSince(start);
  return out;
}

} // namespace ibs
} // namespace pcl
