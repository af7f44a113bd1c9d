#pragma once
/**
 * \file scene_view.h
 * Drawing a scene so a person can read it: objects as shaded meshes or as their own scan points
 * shaded by their normals, each in a colour of its own; translucent surfaces; a legend of colour
 * swatches and names drawn into the image.
 */
#include <pcl/PolygonMesh.h>
#include <pcl/ibs/scene.h>
#include <pcl/visualization/pcl_visualizer.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <vector>

namespace pcl {
namespace ibs {

/** \brief An RGB colour, components in [0, 1]. */
struct Colour {
  double r = 0; ///< red
  double g = 0; ///< green
  double b = 0; ///< blue
};

/** \brief Colour k of the objects' palette: muted, light enough for shading to show.
 * \param[in] k any index (the palette repeats)
 * \return the colour. */
Colour objectColour(std::size_t k);
/** \brief Colour k of the pairs' palette: saturated, unlike the objects', for the IBS.
 * \param[in] k any index (the palette repeats)
 * \return the colour. */
Colour pairColour(std::size_t k);

/** \brief Where the light comes from: a key light (e.g. above the camera, so tops read brighter
 * than sides) and a weaker one from the camera. */
struct Lighting {
  Eigen::Vector3f key = Eigen::Vector3f::UnitZ();    ///< unit direction from the scene
  Eigen::Vector3f camera = Eigen::Vector3f::UnitZ(); ///< unit direction toward the camera
};

/** \brief Replaces the viewer's lights by these, for the meshes.
 * \param[in,out] viewer the visualizer
 * \param[in] lighting the lights */
void setLighting(pcl::visualization::PCLVisualizer& viewer, const Lighting& lighting);

/** \brief Adds an object: a mesh shaded by the viewer's lights, or every point of a cloud shaded
 * by its estimated normal as the same lights would (points have no lighting of their own), so
 * meshes and scans read alike.
 * \param[in,out] viewer the visualizer
 * \param[in] object the object (nothing is added for an empty cloud)
 * \param[in] colour its colour
 * \param[in] lighting the lights setLighting was given
 * \param[in] pixel_size the size of a pixel at the object, scene units: points are drawn large
 * enough to close the gaps between them
 * \param[in] id the viewer's id of the object */
void addObject(pcl::visualization::PCLVisualizer& viewer, const pcl::ibs::SceneObject& object,
               const Colour& colour, const Lighting& lighting, double pixel_size,
               const std::string& id);

/** \brief Adds a mesh in one colour, seen through.
 * \param[in,out] viewer the visualizer
 * \param[in] mesh the mesh
 * \param[in] colour its colour
 * \param[in] opacity in (0, 1]
 * \param[in] id the viewer's id of the mesh */
void addTranslucentMesh(pcl::visualization::PCLVisualizer& viewer, const pcl::PolygonMesh& mesh,
                        const Colour& colour, double opacity, const std::string& id);

/** \brief Turns on depth peeling, so translucent surfaces blend in depth order whatever their
 * order of drawing.
 * \param[in,out] viewer the visualizer */
void enableTranslucency(pcl::visualization::PCLVisualizer& viewer);

/** \brief One line of a legend. */
struct LegendEntry {
  std::string text; ///< what the colour stands for
  Colour colour;    ///< the swatch's colour
};

/** \brief Draws the entries top left, one line each: a colour swatch and its text, on a pale
 * panel.
 * \param[in,out] viewer the visualizer
 * \param[in] entries the lines
 * \param[in] image_height the image's height in pixels
 * \return the panel's width in pixels (for frameBox's left_reserved). */
int addLegend(pcl::visualization::PCLVisualizer& viewer, const std::vector<LegendEntry>& entries,
              int image_height);

} // namespace ibs
} // namespace pcl
