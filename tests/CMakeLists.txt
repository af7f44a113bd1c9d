find_package(GTest REQUIRED)
set(PCL_IBS_DATA_DIR ${PROJECT_SOURCE_DIR}/../shared/data)

# Shared test support: procedural canonical scenes whose IBS topology is known by construction.
file(GLOB support_srcs CONFIGURE_DEPENDS support/*.cpp)
add_library(pcl_ibs_test_support STATIC ${support_srcs} ${PROJECT_SOURCE_DIR}/tests/support/test_paths.h)
target_include_directories(pcl_ibs_test_support PUBLIC support)
target_compile_options(pcl_ibs_test_support PRIVATE ${PCL_IBS_WARNING_FLAGS})
target_link_libraries(pcl_ibs_test_support PUBLIC pcl_ibs_synthesis pcl_ibs_analysis pcl_ibs_motion pcl_ibs_generators pcl_ibs_registration
  pcl_ibs_features pcl_ibs_filters pcl_ibs_core GTest::gtest)
# The build's paths go to test_paths.cpp alone (not to every compile line: ccache hashes the
# definitions, so absolute paths made every test miss the cache in a new clone or worktree).
set_source_files_properties(${PROJECT_SOURCE_DIR}/tests/support/test_paths.cpp PROPERTIES
  COMPILE_DEFINITIONS "PCL_IBS_DATA_DIR=\"${PCL_IBS_DATA_DIR}\";PCL_IBS_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";PCL_IBS_CLI=\"$<TARGET_FILE:pcl_ibs>\"")

# Every tests/test_*.cpp is one GoogleTest executable and one ctest entry.
file(GLOB test_srcs CONFIGURE_DEPENDS test_*.cpp)
foreach(src ${test_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE pcl_ibs_test_support GTest::gtest_main)
  target_compile_options(${name} PRIVATE ${PCL_IBS_WARNING_FLAGS})
  add_dependencies(${name} pcl_ibs) # tests that run the CLI must not see a stale binary
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES TIMEOUT 900)
  if(PCL_IBS_TEST_ENVIRONMENT)
    set_tests_properties(${name} PROPERTIES ENVIRONMENT "${PCL_IBS_TEST_ENVIRONMENT}")
  endif()
endforeach()
# The topology and geometry tests run a second time on Qhull (issue 20: both engines pass these
# suites; CGAL is the default, docs/speed.md). PCL_IBS_VORONOI_ENGINE sets the engine every
# default IBSParameters starts with (pcl/ibs/voronoi_bisector.h, defaultVoronoiEngine).
set(PCL_IBS_BOTH_ENGINE_TESTS test_topology test_ibs_geometry test_scene_topology test_contact
  test_contact_scale test_refinement test_pair_dataset_topology test_core_bad_input
  test_ibs_pcl_contract test_scene_inside test_paired_ibs)
set(qhull_environment PCL_IBS_VORONOI_ENGINE=qhull ${PCL_IBS_TEST_ENVIRONMENT})
foreach(name ${PCL_IBS_BOTH_ENGINE_TESTS})
  add_test(NAME ${name}_qhull COMMAND ${name})
  set_tests_properties(${name}_qhull PROPERTIES TIMEOUT 900 ENVIRONMENT "${qhull_environment}")
endforeach()
# Built with TBB, two threads must triangulate with CGAL's Parallel_tag (test_parallel_ibs).
if(PCL_IBS_HAVE_TBB)
  target_compile_definitions(test_parallel_ibs PRIVATE PCL_IBS_EXPECT_PARALLEL_TRIANGULATION)
endif()
# The CLI tests read the pictures the CLI draws.
target_link_libraries(test_cli PRIVATE opencv_core opencv_imgcodecs)
target_link_libraries(test_motion_cli PRIVATE opencv_core opencv_imgcodecs)
# The visualization module's own test (its VTK headers only where they are used).
target_link_libraries(test_visualization PRIVATE pcl_ibs_visualization)
# The far-coordinates test writes and reads back the IBS files of a scene far from 0.
target_link_libraries(test_far_coordinates PRIVATE pcl_ibs_visualization)

# The README's IBS snippet and the scene-relations snippet of docs/relations.md are compiled
# (and run) by test_readme_snippets.
target_sources(test_readme_snippets PRIVATE readme/scene_relations.cpp readme/ibs_usage.cpp)

# The installed package must be usable by a separate project: install into a scratch prefix,
# then configure, build and run tests/consumer against it.
add_test(NAME consumer_find_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_check
    -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
set_tests_properties(consumer_find_package PROPERTIES TIMEOUT 900)

if(PCL_IBS_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The API reference builds, with no Doxygen warning for the headers cmake/Doxygen.cmake lists.
if(TARGET doc)
  add_test(NAME doc_warnings
    COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
      "-DCHECKED=${PCL_IBS_DOC_CHECKED}" -P ${CMAKE_CURRENT_SOURCE_DIR}/doc_warnings.cmake)
  set_tests_properties(doc_warnings PROPERTIES TIMEOUT 900)
endif()
