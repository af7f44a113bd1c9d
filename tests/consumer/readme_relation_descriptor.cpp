// docs/relations.md's relation-descriptor snippet, verbatim between the snippet comments (the test
// Readme.RelationDescriptorSnippetIsTheCompiledConsumerFile checks that), then the consumer's check
// of what it returns on scenes whose answer is known from their construction.
// <snippet:relation-descriptor>
#include <pcl/ibs/features/relation_descriptor.h>
#include <pcl/ibs/filters/ibs_importance_sampling.h>
#include <pcl/ibs/interaction_bisector_surface.h>
#include <pcl/io/pcd_io.h>
#include <pcl/kdtree/kdtree_flann.h>

#include <stdexcept>
#include <string>
#include <vector>

using Signature = pcl::ibs::RelationSignature274; // shape, direction, distance, Betti, DIS

// The relation of object 1 with respect to object 2 of a labelled cloud, as one PCL point.
pcl::PointCloud<Signature> relationOf(const pcl::PointCloud<pcl::PointXYZL>::Ptr& objects) {
  pcl::ibs::InteractionBisectorSurface<pcl::PointXYZL> ibs;
  ibs.setInputCloud(objects);
  pcl::PolygonMesh mesh;
  ibs.reconstruct(mesh);
  auto surface = std::make_shared<const pcl::ibs::IBSMesh>(ibs.getIBS());

  pcl::ibs::IBSImportanceSampling sampling; // samples on IBS(1, 2), normals toward object 1
  sampling.setInputIBS(surface);
  sampling.setInputSamples(ibs.getSamples());
  sampling.setReferenceObject(1);
  sampling.setOtherObject(2);
  sampling.setTargetSamples(500);
  auto samples = std::make_shared<pcl::PointCloud<pcl::ibs::IBSSample>>();
  sampling.filter(*samples);

  auto a = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  auto b = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : *ibs.getSamples())
    (p.label == 1 ? a : b)->push_back(pcl::PointXYZ(p.x, p.y, p.z));

  pcl::ibs::RelationDescriptorEstimation relation; // a pcl::Feature, like pcl::VFHEstimation
  relation.setInputCloud(samples);
  relation.setIBS(surface);  // Betti numbers
  relation.setObjects(a, b); // DIS and the distance range
  relation.setLabels(1, 2);
  pcl::PointCloud<Signature> descriptor;
  relation.compute(descriptor); // one point
  if (!descriptor.is_dense)
    throw std::runtime_error(relation.getFailureReason());
  return descriptor;
}

// Saves each scene's descriptor as PCD, loads them back as a database and returns the index of
// the scene whose relation is nearest to the query's: from here on it is PCL only.
int nearestRelation(const std::vector<pcl::PointCloud<pcl::PointXYZL>::Ptr>& scenes,
                    const pcl::PointCloud<pcl::PointXYZL>::Ptr& query) {
  for (std::size_t i = 0; i < scenes.size(); ++i)
    pcl::io::savePCDFileBinary("relation_" + std::to_string(i) + ".pcd", relationOf(scenes[i]));

  auto database = std::make_shared<pcl::PointCloud<Signature>>();
  for (std::size_t i = 0; i < scenes.size(); ++i) {
    pcl::PointCloud<Signature> loaded;
    pcl::io::loadPCDFile("relation_" + std::to_string(i) + ".pcd", loaded);
    *database += loaded;
  }
  pcl::KdTreeFLANN<Signature> tree; // sees all 274 dimensions
  tree.setInputCloud(database);
  pcl::Indices nearest(1);
  std::vector<float> squared_distance(1);
  tree.nearestKSearch(relationOf(query)[0], 1, nearest, squared_distance);
  return nearest[0];
}
// </snippet:relation-descriptor>

#include <cstdio>

namespace {

/** Two n x n grids of side 1: object 1 spans z = 0 (or x = 0 when `side_by_side`) and object 2
 * is parallel to it at `gap`; `one_on_top` swaps which object is the upper grid. */
pcl::PointCloud<pcl::PointXYZL>::Ptr grids(float gap, bool side_by_side, bool one_on_top,
                                           float shift) {
  auto cloud = std::make_shared<pcl::PointCloud<pcl::PointXYZL>>();
  const int n = 12;
  for (const std::uint32_t label : {1u, 2u})
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        const float u = static_cast<float>(i) / (n - 1), v = static_cast<float>(j) / (n - 1);
        const bool upper = (label == 1u) == one_on_top;
        const float w = upper ? gap : 0.f;
        pcl::PointXYZL p;
        p.x = (side_by_side ? w : u) + shift;
        p.y = v + shift;
        p.z = side_by_side ? u : w;
        p.label = label;
        cloud->push_back(p);
      }
  return cloud;
}

} // namespace

/** The snippet on three scenes: object 1 below object 2, object 1 above object 2, the two side by
 * side. A query with object 1 below object 2 (a slightly smaller gap, moved) must find the first:
 * the direction histogram tells below from above, and DIS tells stacked from side by side. */
bool readmeRelationDescriptorWorks() {
  const std::vector<pcl::PointCloud<pcl::PointXYZL>::Ptr> scenes = {
      grids(0.5f, false, false, 0.f), grids(0.5f, false, true, 0.f), grids(0.5f, true, false, 0.f)};
  const int nearest = nearestRelation(scenes, grids(0.45f, false, false, 0.3f));
  std::printf("consumer: relation database of 3 scenes, the query's nearest is scene %d "
              "(expected 0: object 1 below object 2)\n",
              nearest);
  return nearest == 0;
}
