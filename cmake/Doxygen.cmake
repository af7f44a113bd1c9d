# The API reference: `cmake --build build --target doc` runs Doxygen (Debian packages doxygen and
# graphviz) over the public headers of every module and writes build/doc/html/index.html. The
# Doxyfile is doc/Doxyfile.in; its warnings go to build/doc/warnings.log, which the ctest
# `doc_warnings` (tests/CMakeLists.txt) requires to hold none for the headers it checks.
find_package(Doxygen COMPONENTS dot)
if(NOT DOXYGEN_FOUND)
  message(STATUS "Doxygen not found: no 'doc' target (apt-get install doxygen graphviz)")
  return()
endif()
set(PCL_IBS_DOC_DIR ${PROJECT_BINARY_DIR}/doc)
set(PCL_IBS_DOC_INPUT "")
foreach(module pcl_ibs filters features registration generators analysis motion synthesis
    visualization)
  string(APPEND PCL_IBS_DOC_INPUT " \"${PROJECT_SOURCE_DIR}/${module}/include\"")
endforeach()
configure_file(${PROJECT_SOURCE_DIR}/doc/Doxyfile.in ${PCL_IBS_DOC_DIR}/Doxyfile @ONLY)
add_custom_target(doc
  COMMAND ${CMAKE_COMMAND} -E remove -f ${PCL_IBS_DOC_DIR}/warnings.log
  COMMAND ${DOXYGEN_EXECUTABLE} ${PCL_IBS_DOC_DIR}/Doxyfile
  WORKING_DIRECTORY ${PCL_IBS_DOC_DIR}
  COMMENT "API reference (Doxygen) in ${PCL_IBS_DOC_DIR}/html"
  VERBATIM)

# The public headers whose reference is complete (every class, function and member documented):
# the ctest doc_warnings fails on any Doxygen warning about them. The rest are listed in
# docs/library.md ("API reference") as not yet covered.
# Not yet: the IBS computation (interaction_bisector_surface.h, ibs_computation.h,
# voronoi_bisector.h), analysis/, registration/, motion/.
set(PCL_IBS_DOC_CHECKED
  pcl_ibs/include/pcl/ibs/betti_numbers.h pcl_ibs/include/pcl/ibs/cloud_blob.h
  pcl_ibs/include/pcl/ibs/ibs_mesh.h pcl_ibs/include/pcl/ibs/json_matrix.h
  pcl_ibs/include/pcl/ibs/object_surface.h pcl_ibs/include/pcl/ibs/parallel_for.h
  pcl_ibs/include/pcl/ibs/point_types.h pcl_ibs/include/pcl/ibs/primitives.h
  pcl_ibs/include/pcl/ibs/progress.h pcl_ibs/include/pcl/ibs/ray_caster.h
  pcl_ibs/include/pcl/ibs/scene.h pcl_ibs/include/pcl/ibs/scene_io.h
  pcl_ibs/include/pcl/ibs/union_find.h pcl_ibs/include/pcl/ibs/canonical_path.h
  filters/include/ features/include/ generators/include/ synthesis/include/
  visualization/include/ analysis/include/pcl/ibs/analysis/scene_preparation.h
  analysis/include/pcl/ibs/analysis/scf_inputs.h analysis/include/pcl/ibs/analysis/relation_json.h
  analysis/include/pcl/ibs/analysis/scene_scf.h
  analysis/include/pcl/ibs/analysis/scene_ibs_json.h
  analysis/include/pcl/ibs/analysis/benchmark_report.h
  analysis/include/pcl/ibs/analysis/experiment_report.h
  analysis/include/pcl/ibs/analysis/scan_evaluation_report.h
  analysis/include/pcl/ibs/analysis/scene_hierarchy_json.h
  analysis/include/pcl/ibs/analysis/retrieval_query.h
  analysis/include/pcl/ibs/analysis/retrieval_report.h
  analysis/include/pcl/ibs/analysis/distributed_index.h
  analysis/include/pcl/ibs/analysis/scf_summary_json.h
  analysis/include/pcl/ibs/analysis/index_run_report.h
  analysis/include/pcl/ibs/analysis/scene_ibs_report.h
  analysis/include/pcl/ibs/analysis/scan_run.h analysis/include/pcl/ibs/analysis/relation_report.h
  motion/include/pcl/ibs/motion/clip_description_json.h
  motion/include/pcl/ibs/motion/clip_retrieval_json.h
  motion/include/pcl/ibs/motion/clip_retrieval_report.h
  motion/include/pcl/ibs/motion/contact_scene_report.h
  motion/include/pcl/ibs/motion/clip_file_description.h
  CACHE INTERNAL "headers the doc_warnings test holds to zero Doxygen warnings")
