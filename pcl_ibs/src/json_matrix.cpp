#include <pcl/ibs/json_matrix.h>

#include <algorithm>

namespace pcl {
namespace ibs {

bool isNumberArray(const nlohmann::json& value, std::size_t size) {
  return value.is_array() && value.size() == size &&
         std::all_of(value.begin(), value.end(),
                     [](const nlohmann::json& v) { return v.is_number(); });
}

namespace {
template <typename Scalar>
std::string readAffine(const nlohmann::json& value, Eigen::Matrix<Scalar, 4, 4>& m) {
  if (!isNumberArray(value, 16))
    return "must have 16 numbers (a row-major 4x4 matrix)";
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      m(r, c) = value[4 * r + c].get<Scalar>();
  if (!m.allFinite())
    return "has non-finite numbers";
  if ((m.row(3) - Eigen::Matrix<Scalar, 1, 4>(0, 0, 0, 1)).cwiseAbs().maxCoeff() > Scalar(1e-6))
    return "must have last row 0 0 0 1 (row-major order)";
  return "";
}
} // namespace

std::string readRowMajorAffine(const nlohmann::json& value, Eigen::Matrix4f& m) {
  return readAffine(value, m);
}

std::string readRowMajorAffine(const nlohmann::json& value, Eigen::Matrix4d& m) {
  return readAffine(value, m);
}

nlohmann::json rowMajorJson(const Eigen::Matrix4f& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      rows.push_back(m(r, c));
  return rows;
}

std::string readUpAxis(const nlohmann::json& value, Eigen::Vector3f& up) {
  if (!isNumberArray(value, 3))
    return "must be an array of 3 numbers";
  const Eigen::Vector3f v(value[0].get<float>(), value[1].get<float>(), value[2].get<float>());
  if (!v.allFinite() || v.norm() < 1e-12f)
    return "must be a non-zero vector";
  up = v.normalized();
  return "";
}

} // namespace ibs
} // namespace pcl
