#include "header_check.h"

#include <pcl/common/point_tests.h>
#include <pcl/console/print.h>
#include <pcl/conversions.h>
#include <pcl/ibs/json_matrix.h>
#include <pcl/ibs/scene_io.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/io/vtk_lib_io.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <unordered_map>

namespace pcl {
namespace ibs {

namespace {

namespace fs = std::filesystem;
using Cloud = pcl::PointCloud<pcl::PointXYZ>;

std::string quoted(const std::string& path) {
  return "'" + path + "'";
}

/** Messages must stay one line: the CLI prints what() verbatim. */
std::string oneLine(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  std::replace(text.begin(), text.end(), '\r', ' ');
  return text;
}

[[noreturn]] void fail(const std::string& file, const std::string& what) {
  throw SceneError(oneLine(quoted(file) + ": " + what));
}

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/** \a context prefixes the message when the file was referenced from another (a JSON scene). */
void requireReadableFile(const std::string& path, const std::string& context) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  std::string problem;
  if (!fs::exists(status))
    problem = "no such file";
  else if (fs::is_directory(status))
    problem = "is a directory";
  else if (!std::ifstream(path).good())
    problem = "permission denied";
  if (!problem.empty())
    throw SceneError(oneLine(context + "cannot read " + quoted(path) + ": " + problem));
}

/** PCL's PLY reader accepts meshes as clouds (it drops the faces), so look at the header: a PLY
 * with a non-empty face element is a mesh. */
bool plyHasFaces(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string keyword, element;
    long long count = 0;
    words >> keyword;
    if (keyword == "end_header")
      break;
    if (keyword == "element" && (words >> element >> count) && element == "face" && count > 0)
      return true;
  }
  return false;
}

struct CloudFile {
  pcl::PCLPointCloud2 blob;
  Eigen::Vector4f origin = Eigen::Vector4f::Zero();
  Eigen::Quaternionf orientation = Eigen::Quaternionf::Identity();
};

/** Read a .pcd/.ply cloud file; \a display is the name used in messages. */
/** Refuses a file whose header claims more than the file can hold, before a reader allocates it. */
void checkHeader(const std::string& path, const std::string& ext, const std::string& display) {
  const std::string problem = ext == ".pcd"   ? detail::pcdHeaderProblem(path)
                              : ext == ".ply" ? detail::plyHeaderProblem(path)
                              : ext == ".stl" ? detail::stlHeaderProblem(path)
                                              : std::string();
  if (!problem.empty())
    fail(display, problem);
}

CloudFile readCloudFileUnguarded(const std::string& path, const std::string& display) {
  const std::string ext = lowerExtension(path);
  checkHeader(path, ext, display);
  CloudFile file;
  int rc = -1;
  if (ext == ".pcd") {
    // PCL 1.13's PCDReader::read crashes on a file whose header has no FIELDS (any text file),
    // so check the header first.
    pcl::PCDReader reader;
    int version = 0, data_type = 0;
    unsigned int data_start = 0;
    if (reader.readHeader(path, file.blob, file.origin, file.orientation, version, data_type,
                          data_start) < 0 ||
        file.blob.fields.empty())
      fail(display, "not a valid PCD file (no FIELDS in its header)");
    rc = reader.read(path, file.blob, file.origin, file.orientation, version);
  } else if (ext == ".ply") {
    if (plyHasFaces(path))
      fail(display,
           "is a mesh (it has faces), not a point cloud; reference it as a \"mesh\" from a "
           ".json scene");
    rc = pcl::io::loadPLYFile(path, file.blob, file.origin, file.orientation);
  } else
    fail(display, "unknown point cloud type '" + ext + "' (expected .pcd or .ply)");
  if (rc < 0)
    fail(display, ext == ".pcd" ? "not a valid PCD file (corrupt or truncated)"
                                : "not a valid PLY point cloud (corrupt or truncated)");
  return file;
}

/** Read a .pcd/.ply cloud file; \a display is the name used in messages. PCL's and VTK's
 * readers throw standard exceptions on some corrupt files (found by test_reader_fuzz): they
 * become SceneErrors like every other refusal. */
template <typename Read>
auto guarded(const std::string& display, Read&& read) -> decltype(read()) {
  try {
    return read();
  } catch (const SceneError&) {
    throw;
  } catch (const std::exception& e) {
    fail(display, std::string("corrupt file (the reader gave up: ") + e.what() + ")");
  }
}

CloudFile readCloudFile(const std::string& path, const std::string& display) {
  return guarded(display, [&] { return readCloudFileUnguarded(path, display); });
}

const pcl::PCLPointField* findField(const pcl::PCLPointCloud2& blob, const std::string& name) {
  for (const auto& field : blob.fields)
    if (field.name == name)
      return &field;
  return nullptr;
}

template <typename T>
double readAs(const std::uint8_t* data) {
  T value;
  std::memcpy(&value, data, sizeof(T));
  return static_cast<double>(value);
}

/** Points in double: a file's coordinates until the scene's origin is subtracted. */
using Points = std::vector<Eigen::Vector3d>;

/** Reads coordinate \a field of point \a i (FLOAT32 or FLOAT64, checked by blobPoints). */
double readCoordinate(const pcl::PCLPointCloud2& blob, const pcl::PCLPointField& field,
                      std::size_t i) {
  const std::size_t row = i / blob.width, col = i % blob.width;
  const std::uint8_t* data = &blob.data[row * blob.row_step + col * blob.point_step + field.offset];
  return field.datatype == pcl::PCLPointField::FLOAT64 ? readAs<double>(data) : readAs<float>(data);
}

/** The finite points of \a blob in double (x y z may be floats or doubles: a survey's file
 * keeps its millimetres only in double), plus the index into the blob of each kept point;
 * every point, finite or not, for a mesh's vertices (\a finite_only false). */
Points blobPoints(const pcl::PCLPointCloud2& blob, const std::string& display,
                  std::vector<std::size_t>* kept, bool finite_only = true) {
  std::array<const pcl::PCLPointField*, 3> axes{};
  for (int a = 0; a < 3; ++a) {
    const char* name = a == 0 ? "x" : a == 1 ? "y" : "z";
    axes[a] = findField(blob, name);
    if (!axes[a])
      fail(display, std::string("point cloud has no '") + name + "' field");
    if (axes[a]->datatype != pcl::PCLPointField::FLOAT32 &&
        axes[a]->datatype != pcl::PCLPointField::FLOAT64)
      fail(display, std::string("field '") + name + "' must be a 32- or 64-bit float");
  }
  const std::size_t n = static_cast<std::size_t>(blob.width) * blob.height;
  if (n == 0)
    fail(display, "point cloud has no points");
  if (blob.data.size() < static_cast<std::size_t>(blob.row_step) * blob.height)
    fail(display, "point cloud data is shorter than its header says");
  // A header whose fields or rows overrun its own point or row size would make the reads below
  // leave the data: refused, whatever reader made the blob.
  if (static_cast<std::size_t>(blob.point_step) * blob.width > blob.row_step)
    fail(display, "point cloud rows are shorter than width x point size");
  for (const pcl::PCLPointField* axis : axes)
    if (axis->offset + (axis->datatype == pcl::PCLPointField::FLOAT64 ? 8u : 4u) > blob.point_step)
      fail(display, "a coordinate field lies past the end of its point");
  Points points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p(readCoordinate(blob, *axes[0], i), readCoordinate(blob, *axes[1], i),
                            readCoordinate(blob, *axes[2], i));
    if (!finite_only || p.allFinite()) {
      points.push_back(p);
      if (kept)
        kept->push_back(i);
    }
  }
  if (points.empty())
    fail(display, "all points are NaN");
  return points;
}

Eigen::AlignedBox3d boundsOf(const Points& points) {
  Eigen::AlignedBox3d box;
  for (const auto& p : points)
    box.extend(p);
  return box;
}

/** Coordinates times the unit, in double: the product of two floats is exact in double, so a
 * float file gives the same floats as multiplying in float did. */
void scalePoints(Points& points, float unit) {
  if (unit != 1.0f)
    for (auto& p : points)
      p *= static_cast<double>(unit);
}

/** The file's viewpoint in the loaded frame: in the unit's metres, less \a origin, as the points
 * are (the camera's up and the "seen from above" test of an unlabelled scan read rays from it). */
void setViewpoint(Cloud& cloud, const CloudFile& file, float unit, const Eigen::Vector3d& origin) {
  cloud.sensor_origin_ = file.origin;
  cloud.sensor_origin_.head<3>() =
      (file.origin.head<3>().cast<double>() * static_cast<double>(unit) - origin).cast<float>();
  cloud.sensor_orientation_ = file.orientation;
}

/** \a points less \a origin, as floats; the sensor's viewpoint moves with them. */
Cloud::Ptr floatCloud(const Points& points, const Eigen::Vector3d& origin, const CloudFile& file,
                      float unit) {
  auto cloud = std::make_shared<Cloud>();
  cloud->header = file.blob.header;
  cloud->resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    (*cloud)[i].getVector3fMap() = (points[i] - origin).cast<float>();
  setViewpoint(*cloud, file, unit, origin);
  return cloud;
}

/** Labels of the points at \a indices, whatever integer (or integral float) type the file
 * stores: fromPCLPointCloud2 only maps a uint32 'label', and scans come in every flavour. */
std::vector<std::uint32_t> readLabels(const pcl::PCLPointCloud2& blob,
                                      const pcl::PCLPointField& field,
                                      const std::vector<std::size_t>& indices,
                                      const std::string& display) {
  std::vector<std::uint32_t> labels;
  labels.reserve(indices.size());
  for (const std::size_t i : indices) {
    const std::size_t row = i / blob.width, col = i % blob.width;
    const std::uint8_t* data =
        &blob.data[row * blob.row_step + col * blob.point_step + field.offset];
    double value = 0;
    switch (field.datatype) {
    case pcl::PCLPointField::INT8:
      value = readAs<std::int8_t>(data);
      break;
    case pcl::PCLPointField::UINT8:
      value = readAs<std::uint8_t>(data);
      break;
    case pcl::PCLPointField::INT16:
      value = readAs<std::int16_t>(data);
      break;
    case pcl::PCLPointField::UINT16:
      value = readAs<std::uint16_t>(data);
      break;
    case pcl::PCLPointField::INT32:
      value = readAs<std::int32_t>(data);
      break;
    case pcl::PCLPointField::UINT32:
      value = readAs<std::uint32_t>(data);
      break;
    case pcl::PCLPointField::FLOAT32:
      value = readAs<float>(data);
      break;
    case pcl::PCLPointField::FLOAT64:
      value = readAs<double>(data);
      break;
    default:
      fail(display, "field 'label' has an unsupported type");
    }
    if (!(value >= 0) || value != std::floor(value) || value > 4294967295.0)
      fail(display,
           "field 'label' must hold non-negative integers (found " + std::to_string(value) + ")");
    labels.push_back(static_cast<std::uint32_t>(value));
  }
  return labels;
}

/** Maps a file label to an object label; returns false for points the scheme drops. */
bool applyScheme(LabelScheme scheme, std::uint32_t& label) {
  if (scheme == LabelScheme::AsIs)
    return true;
  // mOSD: 0 marks invalid points; 1..9 are table parts; 10k..10k+9 are parts of object k-1.
  if (label == 0)
    return false;
  label = label < 10 ? 1 : label / 10;
  return true;
}

Scene loadCloudScene(const std::string& path, const SceneLoadOptions& options) {
  if (!(options.cloud_unit > 0.f) || !std::isfinite(options.cloud_unit))
    fail(path, "the unit must be a positive number of metres");
  const CloudFile file = readCloudFile(path, path);
  Scene scene;
  scene.source = path;
  scene.unit = options.cloud_unit;
  const pcl::PCLPointField* label_field = findField(file.blob, "label");
  std::vector<std::size_t> kept;
  Points all = blobPoints(file.blob, path, &kept);
  scalePoints(all, options.cloud_unit);
  // Chosen from every finite point, labelled or not, so loadOrganizedScan agrees.
  scene.origin = sceneOriginFor(boundsOf(all), options.centre_beyond_diagonals);
  const Cloud::Ptr points = floatCloud(all, scene.origin, file, options.cloud_unit);
  if (!label_field) {
    scene.unlabelled = points;
    if (file.blob.height >= 2) {
      // An organized scan keeps its pixel grid (invalid pixels NaN): the camera's up is read
      // from it (camera_up.h) when its support is found.
      auto grid =
          std::make_shared<Cloud>(file.blob.width, file.blob.height, pcl::PointXYZ(NAN, NAN, NAN));
      for (std::size_t i = 0; i < kept.size(); ++i)
        (*grid)[kept[i]] = (*points)[i];
      grid->header = points->header;
      grid->sensor_origin_ = points->sensor_origin_;
      grid->sensor_orientation_ = points->sensor_orientation_;
      grid->is_dense = false;
      scene.unlabelled = grid;
    }
    return scene;
  }

  const std::vector<std::uint32_t> labels = readLabels(file.blob, *label_field, kept, path);
  std::map<std::uint32_t, Cloud::Ptr> groups; // ordered, so objects come out sorted by label
  for (std::size_t i = 0; i < points->size(); ++i) {
    std::uint32_t label = labels[i];
    if (!applyScheme(options.label_scheme, label))
      continue;
    Cloud::Ptr& group = groups[label];
    if (!group) {
      group = std::make_shared<Cloud>();
      group->header = points->header;
      group->sensor_origin_ = points->sensor_origin_;
      group->sensor_orientation_ = points->sensor_orientation_;
    }
    group->push_back((*points)[i]);
  }
  if (groups.empty())
    fail(path, "no labelled points (every finite point has label 0)");
  for (auto& [label, cloud] : groups) {
    SceneObject object;
    object.name = "label_" + std::to_string(label);
    object.label = label;
    object.cloud = cloud;
    scene.objects.push_back(std::move(object));
  }
  return scene;
}

} // namespace

OrganizedScan loadOrganizedScan(const std::string& path, const SceneLoadOptions& options) {
  requireReadableFile(path, "");
  const std::string ext = lowerExtension(path);
  if (ext != ".pcd" && ext != ".ply")
    fail(path, "an organized scan is a .pcd or .ply cloud, not '" + ext + "'");
  if (!(options.cloud_unit > 0.f) || !std::isfinite(options.cloud_unit))
    fail(path, "the unit must be a positive number of metres");
  const CloudFile file = readCloudFile(path, path);
  if (file.blob.height < 2)
    fail(path, "is not an organized scan (height " + std::to_string(file.blob.height) +
                   "): its pixel grid is needed");
  const pcl::PCLPointField* label_field = findField(file.blob, "label");
  if (!label_field)
    fail(path, "has no 'label' field: a scan's objects must be labelled");
  std::vector<std::size_t> kept;
  Points finite = blobPoints(file.blob, path, &kept); // also checks the x y z fields
  scalePoints(finite, options.cloud_unit);
  OrganizedScan scan;
  scan.origin = sceneOriginFor(boundsOf(finite), options.centre_beyond_diagonals);
  scan.source = path;
  scan.cloud->width = file.blob.width;
  scan.cloud->height = file.blob.height;
  scan.cloud->is_dense = false;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  scan.cloud->points.assign(static_cast<std::size_t>(file.blob.width) * file.blob.height,
                            pcl::PointXYZ(nan, nan, nan));
  setViewpoint(*scan.cloud, file, options.cloud_unit, scan.origin);
  scan.labels.assign(scan.cloud->size(), 0);
  const std::vector<std::uint32_t> labels = readLabels(file.blob, *label_field, kept, path);
  for (std::size_t i = 0; i < kept.size(); ++i) {
    std::uint32_t label = labels[i];
    (*scan.cloud)[kept[i]].getVector3fMap() = (finite[i] - scan.origin).cast<float>();
    if (applyScheme(options.label_scheme, label))
      scan.labels[kept[i]] = label;
  }
  return scan;
}

namespace {

/** A mesh as read, before it is placed: polygons over vertices in double (file units). */
struct MeshData {
  Points vertices;
  std::vector<pcl::Vertices> polygons;
};

/** VTK's OBJ reader splits a vertex wherever its texture or normal index differs between faces
 * (seams); weld bit-identical positions back so the mesh keeps the file's connectivity. (Float
 * vertices weld as before: a float's double is as unique as its bits.) */
MeshData weldedMesh(const Points& vertices, const std::vector<pcl::Vertices>& polygons,
                    const std::string& display) {
  struct Key {
    std::array<std::uint64_t, 3> bits;
    bool operator==(const Key& o) const { return bits == o.bits; }
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const {
      return (std::size_t(k.bits[0]) * 73856093u) ^ (std::size_t(k.bits[1]) * 19349663u) ^
             (std::size_t(k.bits[2]) * 83492791u);
    }
  };
  std::unordered_map<Key, std::uint32_t, KeyHash> index_of;
  std::vector<std::uint32_t> remap(vertices.size());
  MeshData mesh;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Eigen::Vector3d& p = vertices[i];
    if (!p.allFinite())
      fail(display, "mesh has non-finite vertex coordinates");
    Key key;
    std::memcpy(key.bits.data(), p.data(), sizeof(key.bits));
    const auto [it, inserted] =
        index_of.emplace(key, static_cast<std::uint32_t>(mesh.vertices.size()));
    if (inserted)
      mesh.vertices.push_back(p);
    remap[i] = it->second;
  }
  for (const auto& polygon : polygons) {
    pcl::Vertices out;
    for (const auto v : polygon.vertices) {
      if (v < 0 || static_cast<std::size_t>(v) >= remap.size())
        fail(display, "mesh has a face with an out-of-range vertex index");
      out.vertices.push_back(remap[v]);
    }
    if (out.vertices.size() >= 3)
      mesh.polygons.push_back(std::move(out));
  }
  if (mesh.vertices.empty())
    fail(display, "empty mesh (no vertices)");
  if (mesh.polygons.empty())
    fail(display, "empty mesh (no faces)");
  return mesh;
}

/** Whether a .ply's vertex x is a double: VTK's PLY reader would round it to a float. */
bool plyVertexIsDouble(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string line, element;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string keyword, type, name;
    words >> keyword;
    if (keyword == "end_header")
      break;
    if (keyword == "element")
      words >> element;
    else if (keyword == "property" && element == "vertex" && (words >> type >> name) && name == "x")
      return type == "double" || type == "float64";
  }
  return false;
}

MeshData readMeshFileUnguarded(const std::string& path, const std::string& display) {
  const std::string ext = lowerExtension(path);
  if (ext != ".obj" && ext != ".ply" && ext != ".stl")
    fail(display, "unknown mesh type '" + ext + "' (expected .obj, .ply or .stl)");
  checkHeader(path, ext, display);
  // VTK's readers, not pcl::io::loadOBJFile: PCL 1.13's OBJ reader writes past its buffer when a
  // file has more normals than vertices (e.g. meshes/hanging/backpack_0.obj) and fails on a
  // missing .mtl; VTK ignores materials and keeps polygons of any size. A PLY of double
  // vertices goes to PCL's PLY reader, which keeps them double (VTK's gives floats).
  pcl::PolygonMesh raw;
  if (ext == ".ply" && plyVertexIsDouble(path)) {
    if (pcl::io::loadPLYFile(path, raw) < 0)
      fail(display, "not a valid ply mesh file");
  } else if (pcl::io::loadPolygonFile(path, raw) < 0)
    fail(display, "not a valid " + ext.substr(1) + " mesh file");
  const bool no_vertices =
      raw.cloud.data.empty() || static_cast<std::size_t>(raw.cloud.width) * raw.cloud.height == 0;
  const Points vertices = no_vertices ? Points() : blobPoints(raw.cloud, display, nullptr, false);
  return weldedMesh(vertices, raw.polygons, display);
}

MeshData readMeshFile(const std::string& path, const std::string& display) {
  return guarded(display, [&] { return readMeshFileUnguarded(path, display); });
}

/** A mesh in PCL's form: its vertices, placed, as floats. */
pcl::PolygonMesh::Ptr toPolygonMesh(const Cloud& vertices, std::vector<pcl::Vertices> polygons) {
  auto mesh = std::make_shared<pcl::PolygonMesh>();
  pcl::toPCLPointCloud2(vertices, mesh->cloud);
  mesh->polygons = std::move(polygons);
  return mesh;
}

Cloud floatPoints(const Points& points) {
  Cloud cloud;
  cloud.resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    cloud[i].getVector3fMap() = points[i].cast<float>();
  return cloud;
}

/* ---- JSON scenes ---------------------------------------------------------------------------- */

using nlohmann::json;

void warnUnknownKeys(const json& object, std::initializer_list<const char*> known,
                     const std::string& file, const std::string& where) {
  for (const auto& item : object.items())
    if (std::none_of(known.begin(), known.end(), [&](const char* k) { return item.key() == k; }))
      PCL_WARN("[pcl::ibs::loadScene] '%s': %signoring unknown key '%s'\n", file.c_str(),
               where.c_str(), item.key().c_str());
}

/** A JSON object's transform, as the file gives it: in float (the frame every scene near 0
 * keeps bit for bit) and in double (a scene far from 0 is placed in double, then centred). */
struct Placement {
  Eigen::Affine3f in_float = Eigen::Affine3f::Identity();
  Eigen::Affine3d in_double = Eigen::Affine3d::Identity();
};

Placement parseTransform(const json& value, const std::string& file, const std::string& where) {
  Eigen::Matrix4d m;
  const std::string problem = readRowMajorAffine(value, m);
  if (!problem.empty())
    fail(file, where + ".transform " + problem);
  Eigen::Matrix4f mf;
  readRowMajorAffine(value, mf);
  if (std::abs(mf.topLeftCorner<3, 3>().determinant()) < 1e-12f)
    fail(file, where + ".transform is singular");
  Placement t;
  t.in_float.matrix() = mf;
  t.in_double.matrix() = m;
  return t;
}

void transformCloud(Cloud& cloud, const Eigen::Affine3f& t) {
  for (auto& p : cloud)
    p.getVector3fMap() = t * p.getVector3fMap();
  cloud.sensor_origin_.head<3>() = t * cloud.sensor_origin_.head<3>();
  cloud.sensor_orientation_ = Eigen::Quaternionf(t.rotation()) * cloud.sensor_orientation_;
}

/** One object of a JSON scene, read but not yet placed. */
struct PendingObject {
  SceneObject object;
  Points points;                       ///< mesh vertices or cloud points, file units
  std::vector<pcl::Vertices> polygons; ///< for a mesh
  CloudFile file;                      ///< a cloud's header and viewpoint (data dropped)
  Placement placement;
};

/** The object's points where the scene puts them, in double (before any origin). */
Points placedPoints(const PendingObject& pending) {
  Points placed(pending.points.size());
  for (std::size_t i = 0; i < placed.size(); ++i)
    placed[i] = pending.placement.in_double * pending.points[i];
  return placed;
}

/** Places a read object: near 0 in float as ever; far from 0 in double, less the origin. */
void placeObject(PendingObject& pending, const Eigen::Vector3d& origin) {
  const bool centred = !origin.isZero();
  Cloud points;
  if (centred) {
    const Points placed = placedPoints(pending);
    points.resize(placed.size());
    for (std::size_t i = 0; i < placed.size(); ++i)
      points[i].getVector3fMap() = (placed[i] - origin).cast<float>();
  } else
    points = floatPoints(pending.points);
  SceneObject& object = pending.object;
  if (!pending.polygons.empty()) {
    if (!centred)
      transformCloud(points, pending.placement.in_float);
    object.mesh = toPolygonMesh(points, std::move(pending.polygons));
    return;
  }
  object.cloud = std::make_shared<Cloud>(std::move(points));
  object.cloud->header = pending.file.blob.header;
  object.cloud->sensor_origin_ = pending.file.origin;
  object.cloud->sensor_orientation_ = pending.file.orientation;
  if (!centred) {
    transformCloud(*object.cloud, pending.placement.in_float);
    return;
  }
  const Eigen::Affine3d& t = pending.placement.in_double;
  object.cloud->sensor_origin_.head<3>() =
      (t * pending.file.origin.head<3>().cast<double>() - origin).cast<float>();
  object.cloud->sensor_orientation_ =
      Eigen::Quaternionf(pending.placement.in_float.rotation()) * pending.file.orientation;
}

Scene loadJsonScene(const std::string& path, double centre_beyond_diagonals) {
  json root;
  try {
    std::ifstream in(path);
    root = json::parse(in);
  } catch (const json::exception& e) {
    // Drop nlohmann's "[json.exception.parse_error.101] " tag; keep the position and reason.
    std::string message = e.what();
    const auto tag_end = message.find("] ");
    if (message.rfind("[json.exception", 0) == 0 && tag_end != std::string::npos)
      message = message.substr(tag_end + 2);
    fail(path, "malformed JSON: " + message);
  }
  if (!root.is_object())
    fail(path, "top level must be a JSON object with an \"objects\" array");
  warnUnknownKeys(root, {"up", "unit", "objects"}, path, "");

  Scene scene;
  scene.source = path;
  if (root.contains("up")) {
    const std::string problem = readUpAxis(root["up"], scene.up);
    if (!problem.empty())
      fail(path, "up " + problem);
  }
  double unit_metres = 1.0;
  if (root.contains("unit")) {
    const json& unit = root["unit"];
    if (!unit.is_number() || !(unit.get<double>() > 0) || !std::isfinite(unit.get<double>()))
      fail(path, "unit must be a positive number (metres per file unit)");
    scene.unit = unit.get<float>();
    unit_metres = unit.get<double>();
  }
  if (!root.contains("objects") || !root["objects"].is_array())
    fail(path, "objects must be an array");

  const fs::path folder = fs::path(path).parent_path();
  const Eigen::Affine3f to_metres(Eigen::Scaling(scene.unit));
  const Eigen::Affine3d to_metres_double(Eigen::Scaling(unit_metres));
  std::map<std::string, std::size_t> seen_names;
  const json& objects = root["objects"];
  std::vector<PendingObject> pending;
  Eigen::AlignedBox3d bounds;
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const std::string where = "objects[" + std::to_string(i) + "]";
    const json& entry = objects[i];
    if (!entry.is_object())
      fail(path, where + " must be a JSON object");
    warnUnknownKeys(entry, {"name", "mesh", "cloud", "transform"}, path, where + ": ");
    if (!entry.contains("name") || !entry["name"].is_string() ||
        entry["name"].get<std::string>().empty())
      fail(path, where + ".name must be a non-empty string");
    const std::string name = entry["name"].get<std::string>();
    if (const auto [it, inserted] = seen_names.emplace(name, i); !inserted)
      fail(path, "duplicate object name '" + name + "' (objects[" + std::to_string(it->second) +
                     "] and " + where + ")");
    const bool has_mesh = entry.contains("mesh"), has_cloud = entry.contains("cloud");
    if (has_mesh == has_cloud)
      fail(path, where + " must have exactly one of \"mesh\" or \"cloud\"");
    const char* kind = has_mesh ? "mesh" : "cloud";
    if (!entry[kind].is_string() || entry[kind].get<std::string>().empty())
      fail(path, where + "." + kind + " must be a file name (string)");
    PendingObject object;
    if (entry.contains("transform"))
      object.placement = parseTransform(entry["transform"], path, where);
    object.placement.in_float = to_metres * object.placement.in_float;
    object.placement.in_double = to_metres_double * object.placement.in_double;

    const std::string file = (folder / entry[kind].get<std::string>()).lexically_normal().string();
    const std::string context = quoted(path) + ": " + where + "." + kind + ": ";
    requireReadableFile(file, context);
    object.object.name = name;
    object.object.label = static_cast<std::uint32_t>(i + 1);
    // Messages about the referenced file name both it and the scene that references it.
    try {
      if (has_mesh) {
        MeshData mesh = readMeshFile(file, file);
        object.points = std::move(mesh.vertices);
        object.polygons = std::move(mesh.polygons);
      } else {
        object.file = readCloudFile(file, file);
        object.points = blobPoints(object.file.blob, file, nullptr);
        object.file.blob.data.clear();
      }
    } catch (const SceneError& e) {
      throw SceneError(oneLine(context + e.what()));
    }
    for (const auto& p : placedPoints(object))
      bounds.extend(p);
    pending.push_back(std::move(object));
  }
  scene.origin = sceneOriginFor(bounds, centre_beyond_diagonals);
  for (auto& object : pending) {
    placeObject(object, scene.origin);
    scene.objects.push_back(std::move(object.object));
  }
  return scene;
}

} // namespace

bool isMeshFile(const std::string& path) {
  const std::string ext = lowerExtension(path);
  return ext == ".obj" || ext == ".stl" || (ext == ".ply" && plyHasFaces(path));
}

pcl::PolygonMesh::Ptr loadMesh(const std::string& path) {
  return loadMesh(path, Eigen::Vector3d::Zero());
}

pcl::PolygonMesh::Ptr loadMesh(const std::string& path, const Eigen::Vector3d& origin) {
  requireReadableFile(path, "");
  MeshData mesh = readMeshFile(path, path);
  for (auto& v : mesh.vertices)
    v -= origin;
  return toPolygonMesh(floatPoints(mesh.vertices), std::move(mesh.polygons));
}

Scene loadScene(const std::string& path, const SceneLoadOptions& options) {
  requireReadableFile(path, "");
  const std::string ext = lowerExtension(path);
  if (ext == ".json") {
    if (options.cloud_unit != 1.0f)
      fail(path, "a JSON scene states its own \"unit\"; a unit option applies to .pcd/.ply "
                 "scenes only");
    return loadJsonScene(path, options.centre_beyond_diagonals);
  }
  if (ext == ".pcd" || ext == ".ply")
    return loadCloudScene(path, options);
  if (ext == ".obj" || ext == ".stl")
    fail(path, "a mesh is not a scene; reference it as a \"mesh\" from a .json scene file");
  fail(path, "unknown scene file type '" + ext + "' (expected .pcd, .ply or .json)");
}

void requireAtLeastTwoObjects(const Scene& scene) {
  if (scene.objects.size() < 2)
    fail(scene.source, scene.objects.size() == 1
                           ? "scene has only one object; the IBS needs at least two"
                           : "scene has no objects; the IBS needs at least two");
}

} // namespace ibs
} // namespace pcl
