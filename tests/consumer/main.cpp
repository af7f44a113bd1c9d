// Uses the installed pcl_ibs like user code: two parallel grids 0.5 apart, labels 1 and 2; their
// IBS is one disk between them, so it must have polygons and Betti numbers (1, 0, 0).
#include <pcl/ibs/betti_numbers.h>
#include <pcl/ibs/interaction_bisector_surface.h>
#include <pcl/point_types.h>

#include <cmath>
#include <cstdio>

bool readmeRelationDescriptorWorks(); // readme_relation_descriptor.cpp
bool readmeScfWorks();                // readme_scf.cpp
bool readmeRegistrationWorks();       // ../readme/registration_usage.cpp

int main() {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZL>>();
  const int n = 12;
  for (const std::uint32_t label : {1u, 2u})
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        pcl::PointXYZL p;
        p.x = static_cast<float>(i) / (n - 1);
        p.y = static_cast<float>(j) / (n - 1);
        p.z = label == 1u ? 0.f : 0.5f;
        p.label = label;
        cloud->push_back(p);
      }

  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
  ibs.setInputCloud(cloud);
  pcl::PolygonMesh mesh;
  ibs.reconstruct(mesh);
  const pcl::ibs::BettiNumbers betti = pcl::ibs::computeBettiNumbers(ibs.getIBS());

  // Between the grids the IBS is the plane z = 0.25.
  std::size_t central = 0, off_plane = 0;
  for (const auto& v : ibs.getIBS().vertices)
    if (v.x > 0.2f && v.x < 0.8f && v.y > 0.2f && v.y < 0.8f && v.z > 0.f && v.z < 0.5f) {
      ++central;
      if (std::abs(v.z - 0.25f) > 1e-3f)
        ++off_plane;
    }

  std::printf("consumer: %zu input points, %zu polygons (PolygonMesh), %zu IBS polygons, "
              "betti = (%d, %d, %d), %zu central vertices, %zu off the plane z = 0.25\n",
              cloud->size(), mesh.polygons.size(), ibs.getIBS().size(), betti.b0, betti.b1,
              betti.b2, central, off_plane);
  const bool ok = !mesh.polygons.empty() && betti == pcl::ibs::BettiNumbers{1, 0, 0} &&
                  central > 0 && off_plane == 0 && readmeRelationDescriptorWorks() &&
                  readmeScfWorks() && readmeRegistrationWorks();
  std::printf("consumer: %s\n", ok ? "OK" : "FAILED");
  return ok ? 0 : 1;
}
