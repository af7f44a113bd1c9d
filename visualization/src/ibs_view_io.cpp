#include <pcl/ibs/visualization/ibs_view_io.h>

#include <pcl/ibs/analysis/paired_ibs.h>

#include <pcl/conversions.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/io/vtk_lib_io.h>

#include <algorithm>
#include <cctype>

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataWriter.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkUnsignedIntArray.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>

namespace pcl {
namespace ibs {

bool hasExtension(const std::string& path, const std::string& ext) {
  return path.size() >= ext.size() &&
         std::equal(ext.rbegin(), ext.rend(), path.rbegin(), [](char a, char b) {
           return a == std::tolower(static_cast<unsigned char>(b));
         });
}

std::uint32_t paletteColour(std::size_t k) {
  const double h = std::fmod(0.11 + 0.618033988749895 * static_cast<double>(k), 1.0) * 6.0;
  const double s = 0.75, v = 0.95, c = v * s, x = c * (1.0 - std::abs(std::fmod(h, 2.0) - 1.0));
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(h)) {
  case 0:
    r = c, g = x;
    break;
  case 1:
    r = x, g = c;
    break;
  case 2:
    g = c, b = x;
    break;
  case 3:
    g = x, b = c;
    break;
  case 4:
    r = x, b = c;
    break;
  default:
    r = c, b = x;
    break;
  }
  const auto q = [&](double u) {
    return static_cast<std::uint32_t>(std::lround((u + v - c) * 255.0));
  };
  return q(r) << 16 | q(g) << 8 | q(b);
}

namespace {

/** \a blob with x y z as doubles, \a origin added: its other fields keep their bytes, the
 * doubles go in front of each point (the old x y z bytes stay as padding). */
pcl::PCLPointCloud2 withDoubleXYZ(const pcl::PCLPointCloud2& blob, const Eigen::Vector3d& origin) {
  pcl::PCLPointCloud2 out;
  out.header = blob.header;
  out.width = blob.width;
  out.height = blob.height;
  out.is_bigendian = blob.is_bigendian;
  out.is_dense = blob.is_dense;
  constexpr std::uint32_t kXYZ = 3 * sizeof(double);
  out.point_step = kXYZ + blob.point_step;
  out.row_step = out.point_step * out.width;
  int axis_offset[3] = {-1, -1, -1};
  for (const char* name : {"x", "y", "z"}) {
    pcl::PCLPointField f;
    f.name = name;
    f.offset = static_cast<std::uint32_t>(out.fields.size() * sizeof(double));
    f.datatype = pcl::PCLPointField::FLOAT64;
    f.count = 1;
    out.fields.push_back(f);
  }
  for (const auto& field : blob.fields) {
    const int axis = field.name == "x" ? 0 : field.name == "y" ? 1 : field.name == "z" ? 2 : -1;
    if (axis >= 0) {
      axis_offset[axis] = static_cast<int>(field.offset);
      continue;
    }
    pcl::PCLPointField f = field;
    f.offset += kXYZ;
    out.fields.push_back(f);
  }
  const std::size_t n = static_cast<std::size_t>(blob.width) * blob.height;
  out.data.resize(n * out.point_step);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* from = &blob.data[i * blob.point_step];
    std::uint8_t* to = &out.data[i * out.point_step];
    for (int a = 0; a < 3; ++a) {
      float v = 0.f;
      std::memcpy(&v, from + axis_offset[a], sizeof(float));
      const double placed = static_cast<double>(v) + origin[a];
      std::memcpy(to + a * sizeof(double), &placed, sizeof(double));
    }
    std::memcpy(to + kXYZ, from, blob.point_step);
  }
  return out;
}

/** The IBS .ply of a scene far from 0: PCL's mesh PLY writer writes float x y z only, so this
 * one writes doubles (vertex + origin) with the colour and the faces, as ASCII (17 digits). */
bool savePlacedPLY(const pcl::PointCloud<pcl::PointXYZRGB>& vertices,
                   const std::vector<pcl::Vertices>& polygons, const Eigen::Vector3d& origin,
                   const std::string& path) {
  std::ofstream out(path);
  std::size_t widest = 0;
  for (const auto& p : polygons)
    widest = std::max(widest, p.vertices.size());
  out << "ply\nformat ascii 1.0\ncomment pcl_ibs: in the input's frame, scene origin "
      << std::setprecision(17) << origin.x() << ' ' << origin.y() << ' ' << origin.z()
      << "\nelement vertex " << vertices.size()
      << "\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\n"
         "property uchar green\nproperty uchar blue\nelement face "
      << polygons.size() << "\nproperty list " << (widest < 256 ? "uchar" : "uint")
      << " int vertex_indices\nend_header\n";
  for (const auto& v : vertices) {
    const Eigen::Vector3d at = v.getVector3fMap().cast<double>() + origin;
    out << at.x() << ' ' << at.y() << ' ' << at.z() << ' ' << int(v.r) << ' ' << int(v.g) << ' '
        << int(v.b) << '\n';
  }
  for (const auto& p : polygons) {
    out << p.vertices.size();
    for (const auto i : p.vertices)
      out << ' ' << i;
    out << '\n';
  }
  return static_cast<bool>(out);
}

/** Per polygon, the distance term of its importance weight relative to the IBS's largest. */
std::vector<double> relativeWeights(const pcl::ibs::IBSMesh& ibs, double half_diagonal) {
  float nearest = std::numeric_limits<float>::infinity();
  for (const auto& info : ibs.info)
    nearest = std::min(nearest, info.distance);
  const double top = pcl::ibs::distanceWeight(nearest, half_diagonal);
  std::vector<double> w(ibs.size(), 0.0);
  for (std::size_t k = 0; k < ibs.size(); ++k)
    w[k] = top > 0.0 ? pcl::ibs::distanceWeight(ibs.info[k].distance, half_diagonal) / top : 0.0;
  return w;
}

/** The .vtk: the kept polygons over their own vertices, colour as active scalars (what
 * pcl_viewer's vtkPolyDataReader + addModelFromPolyData show) and the fields beside it. */
bool saveViewVTK(const pcl::ibs::IBSMesh& ibs, const std::vector<std::uint32_t>& pair_of,
                 const std::string& path, const IBSViewParameters& view) {
  const std::vector<double> weight = relativeWeights(ibs, view.half_diagonal);
  constexpr vtkIdType kUnused = -1;
  std::vector<vtkIdType> id(ibs.vertices.size(), kUnused);
  auto points = vtkSmartPointer<vtkPoints>::New();
  const bool placed = !view.origin.isZero(); // far from 0: doubles, in the input's frame
  if (placed)
    points->SetDataTypeToDouble();
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  auto colour = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colour->SetName("rgb");
  colour->SetNumberOfComponents(3);
  auto pair = vtkSmartPointer<vtkUnsignedIntArray>::New(),
       label_a = vtkSmartPointer<vtkUnsignedIntArray>::New(),
       label_b = vtkSmartPointer<vtkUnsignedIntArray>::New();
  pair->SetName("pair");
  label_a->SetName("label_a");
  label_b->SetName("label_b");
  auto vertex_weight = vtkSmartPointer<vtkFloatArray>::New(),
       distance = vtkSmartPointer<vtkFloatArray>::New();
  vertex_weight->SetName("weight");
  distance->SetName("distance");
  for (std::size_t k = 0; k < ibs.size(); ++k) {
    if (weight[k] < view.min_weight || !std::isfinite(ibs.info[k].distance))
      continue;
    polys->InsertNextCell(static_cast<vtkIdType>(ibs.polygons[k].vertices.size()));
    for (const auto v : ibs.polygons[k].vertices) {
      if (id[v] == kUnused) { // first polygon of the vertex: its pair and colour
        const Eigen::Vector3d at = ibs.vertices[v].getVector3fMap().cast<double>() + view.origin;
        id[v] = points->InsertNextPoint(at.x(), at.y(), at.z());
        const std::uint32_t rgb = paletteColour(pair_of[k]);
        colour->InsertNextTuple3((rgb >> 16) & 0xff, (rgb >> 8) & 0xff, rgb & 0xff);
        pair->InsertNextValue(pair_of[k]);
        label_a->InsertNextValue(ibs.info[k].label_a);
        label_b->InsertNextValue(ibs.info[k].label_b);
        vertex_weight->InsertNextValue(static_cast<float>(weight[k]));
        distance->InsertNextValue(ibs.info[k].distance);
      } else {
        vertex_weight->SetValue(
            id[v], std::max(vertex_weight->GetValue(id[v]), static_cast<float>(weight[k])));
        distance->SetValue(id[v], std::min(distance->GetValue(id[v]), ibs.info[k].distance));
      }
      polys->InsertCellPoint(id[v]);
    }
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(polys);
  data->GetPointData()->SetScalars(colour);
  for (vtkDataArray* field :
       {static_cast<vtkDataArray*>(pair), static_cast<vtkDataArray*>(label_a),
        static_cast<vtkDataArray*>(label_b), static_cast<vtkDataArray*>(vertex_weight),
        static_cast<vtkDataArray*>(distance)})
    data->GetPointData()->AddArray(field);
  auto writer = vtkSmartPointer<vtkPolyDataWriter>::New();
  writer->SetFileName(path.c_str());
  writer->SetInputData(data);
  writer->SetFileTypeToBinary();
  return writer->Write() == 1;
}

} // namespace

bool saveColouredIBS(const pcl::ibs::IBSMesh& ibs, const std::string& path,
                     const IBSViewParameters& view) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> pair_index;
  for (const auto& p : ibs.pairs())
    pair_index.emplace(p, static_cast<std::uint32_t>(pair_index.size()));
  std::vector<std::uint32_t> pair_of(ibs.size());
  for (std::size_t k = 0; k < ibs.size(); ++k)
    pair_of[k] = pair_index[{ibs.info[k].label_a, ibs.info[k].label_b}];
  if (hasExtension(path, ".vtk"))
    return saveViewVTK(ibs, pair_of, path, view);

  pcl::PointCloud<pcl::PointXYZRGB> vertices;
  vertices.resize(ibs.vertices.size());
  std::vector<char> coloured(ibs.vertices.size(), 0);
  for (std::size_t k = 0; k < ibs.size(); ++k) {
    const auto rgb = paletteColour(pair_of[k]);
    for (const auto v : ibs.polygons[k].vertices)
      if (!coloured[v]) {
        coloured[v] = 1;
        vertices[v].rgba = rgb | 0xff000000u;
      }
  }
  for (std::size_t i = 0; i < vertices.size(); ++i)
    vertices[i].getVector3fMap() = ibs.vertices[i].getVector3fMap();
  if (!view.origin.isZero())
    return savePlacedPLY(vertices, ibs.polygons, view.origin, path);
  pcl::PolygonMesh mesh;
  pcl::toPCLPointCloud2(vertices, mesh.cloud);
  mesh.polygons = ibs.polygons;
  return pcl::io::savePLYFileBinary(path, mesh) == 0;
}

bool saveColouredSamples(const pcl::PointCloud<pcl::PointXYZL>& samples, const std::string& path,
                         const Eigen::Vector3d& origin) {
  pcl::PointCloud<pcl::PointXYZRGBL> out;
  out.resize(samples.size());
  std::map<std::uint32_t, std::size_t> label_index;
  for (const auto& p : samples)
    label_index.emplace(p.label, label_index.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    out[i].getVector3fMap() = samples[i].getVector3fMap();
    out[i].label = samples[i].label;
    // Offset the walk so objects and IBS pairs do not share the first colours.
    out[i].rgba = paletteColour(label_index[samples[i].label] + 7) | 0xff000000u;
  }
  if (origin.isZero())
    return pcl::io::savePCDFileBinaryCompressed(path, out) == 0;
  pcl::PCLPointCloud2 blob;
  pcl::toPCLPointCloud2(out, blob);
  return pcl::PCDWriter().writeBinaryCompressed(path, withDoubleXYZ(blob, origin)) == 0;
}

std::string loadColouredIBS(const std::string& path, const Eigen::Vector3d& origin,
                            pcl::PolygonMesh& mesh) {
  if (!origin.isZero()) {
    // VTK's readers give floats back, 3 cm apart at x = 4e5; the .ply keeps its doubles.
    if (hasExtension(path, ".vtk"))
      return "'" + path + "' is the IBS of a scene far from 0 (origin " +
             std::to_string(origin.x()) + ", " + std::to_string(origin.y()) + ", " +
             std::to_string(origin.z()) + "): VTK reads its points back as floats; give its .ply";
    try {
      mesh = *pcl::ibs::loadMesh(path, origin);
    } catch (const std::exception& e) {
      return e.what();
    }
    return "";
  }
  if (pcl::io::loadPolygonFile(path, mesh) == 0 || mesh.polygons.empty())
    return "cannot read '" + path + "' as a mesh";
  return "";
}

} // namespace ibs
} // namespace pcl
