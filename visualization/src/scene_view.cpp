#include <pcl/ibs/visualization/scene_view.h>

#include <pcl/features/normal_3d_omp.h>
#include <pcl/search/kdtree.h>

#include <vtkActor2D.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkLight.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace pcl {
namespace ibs {
namespace {

// Shares of the light, for meshes and points alike.
const double kAmbient = 0.45, kKey = 0.35, kFill = 0.3;

Colour hex(unsigned rgb) {
  return {((rgb >> 16) & 0xff) / 255.0, ((rgb >> 8) & 0xff) / 255.0, (rgb & 0xff) / 255.0};
}

/** Points of a cloud object lit like a mesh: ambient plus diffuse from the normal (either side,
 * a scan's normals have no outward sense). */
pcl::PointCloud<pcl::PointXYZRGB>::Ptr shadedPoints(const pcl::PointCloud<pcl::PointXYZ>& points,
                                                    const Colour& colour,
                                                    const Lighting& lighting) {
  auto input = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(points);
  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> estimate;
  estimate.setInputCloud(input);
  estimate.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  estimate.setKSearch(std::min<int>(16, static_cast<int>(points.size())));
  pcl::PointCloud<pcl::Normal> normals;
  if (points.size() >= 3)
    estimate.compute(normals);
  auto out = std::make_shared<pcl::PointCloud<pcl::PointXYZRGB>>();
  out->resize(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    double shade = 0.85;
    if (i < normals.size() && std::isfinite(normals[i].normal_x))
      shade = std::min(
          1.0, kAmbient + kKey * std::abs(normals[i].getNormalVector3fMap().dot(lighting.key)) +
                   kFill * std::abs(normals[i].getNormalVector3fMap().dot(lighting.camera)));
    const auto q = [&](double c) {
      return static_cast<std::uint8_t>(std::lround(255 * c * shade));
    };
    (*out)[i].getVector3fMap() = points[i].getVector3fMap();
    (*out)[i].r = q(colour.r), (*out)[i].g = q(colour.g), (*out)[i].b = q(colour.b);
  }
  return out;
}

/** The median distance from a point to its nearest neighbour, over up to 1000 points. */
double pointSpacing(const pcl::PointCloud<pcl::PointXYZ>& points) {
  if (points.size() < 2)
    return 0.0;
  pcl::search::KdTree<pcl::PointXYZ> tree;
  tree.setInputCloud(std::make_shared<pcl::PointCloud<pcl::PointXYZ>>(points));
  const std::size_t step = std::max<std::size_t>(1, points.size() / 1000);
  std::vector<double> nearest;
  pcl::Indices k(2);
  std::vector<float> d2(2);
  for (std::size_t i = 0; i < points.size(); i += step)
    if (tree.nearestKSearch(points[i], 2, k, d2) == 2)
      nearest.push_back(std::sqrt(d2[1]));
  if (nearest.empty())
    return 0.0;
  std::nth_element(nearest.begin(), nearest.begin() + nearest.size() / 2, nearest.end());
  return nearest[nearest.size() / 2];
}

/** Filled rectangles {x0, y0, x1, y1} in pixels (origin bottom left), one colour each. */
vtkSmartPointer<vtkActor2D> rectangles(const std::vector<std::array<double, 4>>& boxes,
                                       const std::vector<Colour>& colours, double opacity) {
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto quads = vtkSmartPointer<vtkCellArray>::New();
  auto rgb = vtkSmartPointer<vtkUnsignedCharArray>::New();
  rgb->SetNumberOfComponents(3);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const auto& [x0, y0, x1, y1] = boxes[i];
    const vtkIdType first = points->GetNumberOfPoints();
    points->InsertNextPoint(x0, y0, 0);
    points->InsertNextPoint(x1, y0, 0);
    points->InsertNextPoint(x1, y1, 0);
    points->InsertNextPoint(x0, y1, 0);
    const vtkIdType quad[4] = {first, first + 1, first + 2, first + 3};
    quads->InsertNextCell(4, quad);
    const auto q = [](double c) { return static_cast<unsigned char>(std::lround(255 * c)); };
    const unsigned char c[3] = {q(colours[i].r), q(colours[i].g), q(colours[i].b)};
    rgb->InsertNextTypedTuple(c);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(quads);
  data->GetCellData()->SetScalars(rgb);
  auto mapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
  mapper->SetInputData(data);
  mapper->SetScalarModeToUseCellData();
  auto actor = vtkSmartPointer<vtkActor2D>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetOpacity(opacity);
  return actor;
}

} // namespace

Colour objectColour(std::size_t k) {
  // ColorBrewer Set2 and Pastel1, light enough for the shading to show form.
  static const unsigned palette[] = {0xc9a77c, 0x8da0cb, 0x66c2a5, 0xfc8d62, 0xe78ac3,
                                     0xa6d854, 0xffd92f, 0xb3b3b3, 0x80b1d3, 0xbc80bd};
  return hex(palette[k % (sizeof(palette) / sizeof(palette[0]))]);
}

Colour pairColour(std::size_t k) {
  // ColorBrewer Set1 and Dark2: saturated, so the translucent IBS reads over the objects.
  static const unsigned palette[] = {0xe41a1c, 0x377eb8, 0x4daf4a, 0x984ea3, 0xff7f00,
                                     0xa65628, 0xf781bf, 0x1b9e77, 0x7570b3, 0x666666};
  return hex(palette[k % (sizeof(palette) / sizeof(palette[0]))]);
}

void setLighting(pcl::visualization::PCLVisualizer& viewer, const Lighting& lighting) {
  vtkRenderer* renderer = viewer.getRendererCollection()->GetFirstRenderer();
  renderer->RemoveAllLights();
  renderer->SetTwoSidedLighting(true);
  for (const auto& [direction, intensity] :
       {std::make_pair(lighting.key, kKey), std::make_pair(lighting.camera, kFill)}) {
    auto light = vtkSmartPointer<vtkLight>::New();
    light->SetLightTypeToSceneLight();
    light->SetPositional(false);
    light->SetFocalPoint(0, 0, 0);
    light->SetPosition(direction.x(), direction.y(), direction.z());
    light->SetIntensity(intensity / (kKey + kFill));
    renderer->AddLight(light);
  }
}

void addObject(pcl::visualization::PCLVisualizer& viewer, const pcl::ibs::SceneObject& object,
               const Colour& colour, const Lighting& lighting, double pixel_size,
               const std::string& id) {
  if (object.mesh) {
    viewer.addPolygonMesh(*object.mesh, id);
    viewer.setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_COLOR, colour.r,
                                            colour.g, colour.b, id);
    vtkProperty* property = (*viewer.getCloudActorMap())[id].actor->GetProperty();
    property->SetAmbient(kAmbient);
    property->SetDiffuse(kKey + kFill);
    property->SetSpecular(0.0);
    return;
  }
  if (!object.cloud || object.cloud->empty())
    return;
  const auto points = shadedPoints(*object.cloud, colour, lighting);
  pcl::visualization::PointCloudColorHandlerRGBField<pcl::PointXYZRGB> rgb(points);
  viewer.addPointCloud<pcl::PointXYZRGB>(points, rgb, id);
  const double size = std::clamp(std::ceil(pointSpacing(*object.cloud) / pixel_size), 2.0, 8.0);
  viewer.setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_POINT_SIZE, size, id);
}

void addTranslucentMesh(pcl::visualization::PCLVisualizer& viewer, const pcl::PolygonMesh& mesh,
                        const Colour& colour, double opacity, const std::string& id) {
  // PCLVisualizer refuses an empty mesh (it returns false and keeps no actor); the property
  // lookup below would then dereference a null actor: an empty mesh draws nothing instead.
  if (mesh.polygons.empty() || !viewer.addPolygonMesh(mesh, id))
    return;
  viewer.setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_COLOR, colour.r,
                                          colour.g, colour.b, id);
  viewer.setPointCloudRenderingProperties(pcl::visualization::PCL_VISUALIZER_OPACITY, opacity, id);
  // Mostly ambient: a sheet seen at a slant keeps its colour, so its pair can be read.
  vtkProperty* property = (*viewer.getCloudActorMap())[id].actor->GetProperty();
  property->SetAmbient(0.6);
  property->SetDiffuse(0.4);
  property->SetSpecular(0.0);
}

void enableTranslucency(pcl::visualization::PCLVisualizer& viewer) {
  viewer.getRenderWindow()->SetAlphaBitPlanes(1);
  viewer.getRenderWindow()->SetMultiSamples(0);
  vtkRenderer* renderer = viewer.getRendererCollection()->GetFirstRenderer();
  renderer->SetUseDepthPeeling(1);
  renderer->SetMaximumNumberOfPeels(12);
  renderer->SetOcclusionRatio(0.0);
}

int addLegend(pcl::visualization::PCLVisualizer& viewer, const std::vector<LegendEntry>& entries,
              int image_height) {
  const int font = 16, line = 24, swatch = 16, x0 = 12, top = image_height - 14;
  std::size_t longest = 0;
  for (const auto& e : entries)
    longest = std::max(longest, e.text.size());
  // A pale panel under the entries, so they read over whatever the scene puts behind them.
  const double panel_x1 = x0 + swatch + 14 + 0.62 * font * static_cast<double>(longest),
               panel_y0 = top - static_cast<double>(entries.size()) * line - 2;
  vtkRenderer* renderer = viewer.getRendererCollection()->GetFirstRenderer();
  renderer->AddActor2D(
      rectangles({{x0 - 6.0, panel_y0, panel_x1, top + 6.0}}, {{1.0, 1.0, 1.0}}, 0.8));
  std::vector<std::array<double, 4>> boxes;
  std::vector<Colour> colours;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const int y1 = top - static_cast<int>(i) * line, y0 = y1 - swatch;
    boxes.push_back({double(x0), double(y0), double(x0 + swatch), double(y1)});
    colours.push_back(entries[i].colour);
    viewer.addText(entries[i].text, x0 + swatch + 8, y0 + 1, font, 0.1, 0.1, 0.1,
                   "legend" + std::to_string(i));
  }
  renderer->AddActor2D(rectangles(boxes, colours, 1.0));
  return static_cast<int>(std::ceil(panel_x1));
}

} // namespace ibs
} // namespace pcl
