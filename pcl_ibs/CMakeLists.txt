# Core, the lowest layer: point types, scene model and I/O, the Interaction Bisector Surface, its
# topology, parallelFor, ray casting (Embree). Nothing here includes filters, features or analysis.
pcl_ibs_module(pcl_ibs_core DIR . DEPS pcl_ibs_pcl_common pcl_ibs_pcl_io pcl_ibs_pcl_kdtree pcl_ibs_pcl_surface
  Qhull::qhull_r nlohmann_json::nlohmann_json embree)
# CGAL's Delaunay_triangulation_3 behind VoronoiEngine::CGAL (delaunay_bisector.cpp only).
target_link_libraries(pcl_ibs_core PRIVATE CGAL::CGAL)
# With TBB, CGAL's Parallel_tag triangulation (CGAL_LINKED_WITH_TBB turns it on in CGAL's headers;
# its concurrent containers allocate through tbbmalloc).
if(PCL_IBS_HAVE_TBB)
  target_link_libraries(pcl_ibs_core PRIVATE TBB::tbb TBB::tbbmalloc)
  target_compile_definitions(pcl_ibs_core PRIVATE CGAL_LINKED_WITH_TBB)
endif()
