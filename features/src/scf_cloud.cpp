#include <pcl/ibs/features/scf_cloud.h>

#include <algorithm>
#include <cstring>

namespace pcl {
namespace ibs {

pcl::PCLPointCloud2 scfSignatureCloud(const ShapeCoverage::Points& points,
                                      const Eigen::MatrixXf& signatures,
                                      const std::vector<SCFPointStatus>& status,
                                      const std::vector<std::uint8_t>& inside) {
  pcl::PCLPointCloud2 out;
  const auto addField = [&](const std::string& name, std::uint8_t type, std::uint32_t size) {
    pcl::PCLPointField f;
    f.name = name;
    f.offset = out.point_step;
    f.datatype = type;
    f.count = 1;
    out.fields.push_back(f);
    out.point_step += size;
  };
  for (const char* axis : {"x", "y", "z"})
    addField(axis, pcl::PCLPointField::FLOAT32, 4);
  for (Eigen::Index k = 0; k < signatures.rows(); ++k)
    addField("scf_" + std::to_string(k), pcl::PCLPointField::FLOAT32, 4);
  addField("status", pcl::PCLPointField::UINT8, 1);
  addField("inside", pcl::PCLPointField::UINT8, 1);
  out.width = static_cast<std::uint32_t>(points.size());
  out.height = 1;
  out.row_step = out.point_step * out.width;
  out.is_dense = std::none_of(status.begin(), status.end(), [](SCFPointStatus s) {
    return s == SCFPointStatus::OnSurface || s == SCFPointStatus::NotFinite;
  });
  out.data.resize(out.row_step);
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::uint8_t* p = out.data.data() + i * out.point_step;
    std::memcpy(p, points[i].data(), 3 * sizeof(float));
    std::memcpy(p + 12, signatures.col(static_cast<Eigen::Index>(i)).data(),
                signatures.rows() * sizeof(float));
    p[out.point_step - 2] = static_cast<std::uint8_t>(status[i]);
    p[out.point_step - 1] = inside[i];
  }
  return out;
}

std::string scfDimensionName(SCFVariant variant, int k) {
  if (variant == SCFVariant::DegreeEnergies)
    return "scf_" + std::to_string(k) + ": energy of degree " + std::to_string(k);
  int l = 0;
  while ((l + 1) * (l + 2) / 2 <= k)
    ++l;
  return "scf_" + std::to_string(k) + ": |a(" + std::to_string(l) + "," +
         std::to_string(k - l * (l + 1) / 2) + ")|";
}

} // namespace ibs
} // namespace pcl
