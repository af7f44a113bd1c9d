// The README's IBS snippet, verbatim between the snippet comments (the test
// Readme.IBSSnippetIsTheCompiledFile checks that); test_readme_snippets runs it.
// <snippet:ibs>
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/filters/mesh_sampling.h>
#include <pcl/ibs/interaction_bisector_surface.h>

#include <stdexcept>

// The IBS between an object (label 2) and the table it stands on (label 1), as a mesh for
// pcl::io::savePLYFile or saveVTKFile (pcl_viewer opens .vtk); `pair` gets the Betti numbers
// of IBS(2, 1).
pcl::PolygonMesh restingIBS(const pcl::PolygonMesh::ConstPtr& table,
                            const pcl::PolygonMesh::ConstPtr& object,
                            pcl::ibs::BettiNumbers& pair) {
  auto samples = pcl::make_shared<pcl::PointCloud<pcl::PointXYZL>>();
  std::uint32_t label = 1;
  for (const auto& mesh : {table, object}) {
    pcl::ibs::MeshSampling sampling; // even samples on the surface (thesis fig. 3.2)
    sampling.setInputMesh(mesh);
    sampling.setTargetSamples(2000);
    pcl::PointCloud<pcl::PointXYZ> points;
    if (!sampling.filter(points))
      throw std::runtime_error("a mesh without area");
    for (const auto& p : points) {
      pcl::PointXYZL q;
      q.x = p.x, q.y = p.y, q.z = p.z, q.label = label; // one label per object
      samples->push_back(q);
    }
    ++label;
  }
  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs; // any point type with a label
  ibs.setInputCloud(samples);
  pcl::ibs::ObjectSurfaces surfaces; // the true surfaces: refined until no vertex is inside
  surfaces[1] = pcl::ibs::ObjectSurface::fromMesh(*table);
  surfaces[2] = pcl::ibs::ObjectSurface::fromMesh(*object);
  ibs.setObjectSurfaces(surfaces);
  pcl::PolygonMesh mesh;
  ibs.reconstruct(mesh);
  if (mesh.polygons.empty())
    throw std::runtime_error(ibs.getLastError());
  const pcl::ibs::IBSMesh& detail = ibs.getIBS(); // per polygon: object pair, sample pair
  pair = pcl::ibs::computeBettiNumbers(detail, detail.polygonsOfPair(2, 1)); // no recomputation
  return mesh;
}
// </snippet:ibs>
