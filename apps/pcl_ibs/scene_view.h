#pragma once
// Drawing a scene so a person can read it: objects as shaded meshes or as their own scan points
// shaded by their normals, each in a colour of its own; translucent surfaces; a legend of
// colour swatches and names drawn into the image.
#include <pcl/PolygonMesh.h>
#include <pcl/ibs/scene.h>
#include <pcl/visualization/pcl_visualizer.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl_ibs_cli {

/** An RGB colour, components in [0, 1]. */
struct Colour {
  double r = 0, g = 0, b = 0;
};

/** Colour k of the objects' palette: muted, light enough for shading to show. */
Colour objectColour(std::size_t k);
/** Colour k of the pairs' palette: saturated, unlike the objects', for the IBS. */
Colour pairColour(std::size_t k);

/** Where the light comes from: a key light from \a key (a unit direction from the scene, e.g.
 * above the camera, so tops read brighter than sides) and a weaker one from the camera. */
struct Lighting {
  Eigen::Vector3f key = Eigen::Vector3f::UnitZ();
  Eigen::Vector3f camera = Eigen::Vector3f::UnitZ();
};

/** Replaces the viewer's lights by \a lighting's, for the meshes. */
void setLighting(pcl::visualization::PCLVisualizer& viewer, const Lighting& lighting);

/** Adds the object with id \a id: a mesh shaded by the viewer's lights, or every point of a cloud
 * shaded by its estimated normal as the same lights would (points have no lighting of their
 * own), so meshes and scans read alike; points are drawn large enough to close the gaps between
 * them when a pixel measures \a pixel_size. */
void addObject(pcl::visualization::PCLVisualizer& viewer, const pcl::ibs::SceneObject& object,
               const Colour& colour, const Lighting& lighting, double pixel_size,
               const std::string& id);

/** Adds a mesh in one colour, seen through with the given opacity. */
void addTranslucentMesh(pcl::visualization::PCLVisualizer& viewer, const pcl::PolygonMesh& mesh,
                        const Colour& colour, double opacity, const std::string& id);

/** Turns on depth peeling, so translucent surfaces blend in depth order whatever their order of
 * drawing. */
void enableTranslucency(pcl::visualization::PCLVisualizer& viewer);

struct LegendEntry {
  std::string text;
  Colour colour;
};

/** Draws the entries top left, one line each: a colour swatch and its text, on a pale panel.
 * Returns the panel's width in pixels. */
int addLegend(pcl::visualization::PCLVisualizer& viewer, const std::vector<LegendEntry>& entries,
              int image_height);

} // namespace pcl_ibs_cli
