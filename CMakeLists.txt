cmake_minimum_required(VERSION 3.16)
# C is declared on purpose: Debian's VTK 9.1 config (pulled in by PCL) needs MPI::MPI_C.
project(pcl_ibs VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PCL_IBS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(PCL_IBS_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(PCL_IBS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# The project's own code builds warning-free at these flags: every library, the tool, the tests
# and the benchmarks take them (PCL's, VTK's and Eigen's headers come in as system headers, so
# their warnings are not ours). Unused parameters are allowed: PCL's virtual interfaces
# (computeFeature, applyFilter, ...) hand every override arguments some of them do not need.
# scripts/common.sh fails the build on any warning from the project's files when
# PCL_IBS_WARNINGS_FATAL=1, as CI (.ci/run) sets it.
set(PCL_IBS_WARNING_FLAGS -Wall -Wextra -Wno-unused-parameter)

find_program(PCL_IBS_CCACHE ccache)
if(PCL_IBS_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${PCL_IBS_CCACHE})
endif()

if(PCL_IBS_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen stops trusting glibc's 16-byte malloc alignment under AddressSanitizer and switches to
  # its offset allocator, while Debian's (unsanitized) PCL keeps plain malloc: clouds allocated on
  # one side and freed on the other would then be reported as bad frees. Keep Eigen's allocation
  # the same as the PCL we link.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  # Debian's PCL frees VTK's malloc'ed buffers with operator delete inside pcl::io::vtk2mesh;
  # harmless with glibc, and not ours to fix.
  set(PCL_IBS_TEST_ENVIRONMENT "ASAN_OPTIONS=alloc_dealloc_mismatch=0:detect_leaks=1")
endif()

# Never -march=native: Eigen's alignment would then differ from Debian's PCL build.
# The libraries use these PCL components; visualization only the visualization module (renders).
set(PCL_IBS_PCL_COMPONENTS common io search kdtree filters features segmentation surface sample_consensus
  registration)
find_package(PCL 1.13 REQUIRED COMPONENTS ${PCL_IBS_PCL_COMPONENTS} visualization)
find_package(Qhull REQUIRED)
# CGAL (header-only): the Delaunay engine of the IBS that the motion stream uses (core, private).
find_package(CGAL 5 REQUIRED)
# TBB (optional; Debian libtbb-dev): CGAL's Parallel_tag triangulation for an IBS on more than one
# thread. Without it the build still works and every triangulation is CGAL's Sequential_tag one.
option(PCL_IBS_WITH_TBB "Use TBB, when found, for CGAL's parallel Delaunay triangulation" ON)
set(PCL_IBS_HAVE_TBB OFF)
if(PCL_IBS_WITH_TBB)
  find_package(TBB CONFIG QUIET COMPONENTS tbb tbbmalloc)
  if(TARGET TBB::tbb AND TARGET TBB::tbbmalloc)
    set(PCL_IBS_HAVE_TBB ON)
  endif()
endif()
message(STATUS "pcl_ibs: CGAL's parallel triangulation (TBB): ${PCL_IBS_HAVE_TBB}")
find_package(nlohmann_json 3 REQUIRED)
# Ray casting (RayCaster in core: the shape coverage feature, open-space sampling, synthesis).
find_package(embree 3 REQUIRED)
# The relationship classifier (cv::ml::SVM) and its confusion-matrix pictures: analysis only.
find_package(OpenCV REQUIRED COMPONENTS core ml imgproc imgcodecs)

include(GNUInstallDirs)
set(PCL_IBS_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/pcl_ibs)

# pcl_ibs_module(<target> DIR <dir> DEPS <libs...>): one library per module, headers under
# <dir>/include, sources under <dir>/src, installed and exported as pcl_ibs::<target>.
function(pcl_ibs_module target)
  cmake_parse_arguments(M "" "DIR" "DEPS" ${ARGN})
  file(GLOB_RECURSE srcs CONFIGURE_DEPENDS ${M_DIR}/src/*.cpp)
  add_library(${target} ${srcs})
  add_library(pcl_ibs::${target} ALIAS ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${M_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${M_DEPS})
  target_compile_options(${target} PRIVATE ${PCL_IBS_WARNING_FLAGS})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${target})
  install(TARGETS ${target} EXPORT pcl_ibsTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
    RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(DIRECTORY ${M_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()

# PCL 1.13's config makes imported targets pcl_<c> (not namespaced, and leaving out FLANN, which
# the kd-tree templates call and Debian's libpcl_segmentation/_features use without linking its LZ4): one interface target per component,
# pcl_ibs_pcl_<c>, wraps them so each module links only the components it uses, and consumers of
# the exported package get the same (the package config refreshes them from the local PCL).
foreach(component ${PCL_IBS_PCL_COMPONENTS} visualization)
  string(TOUPPER ${component} upper)
  add_library(pcl_ibs_pcl_${component} INTERFACE)
  target_include_directories(pcl_ibs_pcl_${component} SYSTEM INTERFACE ${PCL_INCLUDE_DIRS})
  target_link_libraries(pcl_ibs_pcl_${component} INTERFACE ${PCL_${upper}_LIBRARIES})
  if(NOT component MATCHES "^(common|io)$")
    target_link_libraries(pcl_ibs_pcl_${component} INTERFACE FLANN::FLANN)
  endif()
  target_compile_definitions(pcl_ibs_pcl_${component} INTERFACE ${PCL_DEFINITIONS})
  if(PCL_IBS_SANITIZE)
    # Static libraries built with the sanitizers need their runtimes wherever they are linked:
    # carry the flag to consumers of the installed package too.
    target_link_options(pcl_ibs_pcl_${component} INTERFACE -fsanitize=address,undefined)
  endif()
endforeach()
# visualization serves the visualization module only; the package finds it for that component.
foreach(component ${PCL_IBS_PCL_COMPONENTS} visualization)
  install(TARGETS pcl_ibs_pcl_${component} EXPORT pcl_ibsTargets)
endforeach()

# Bottom to top: core <- filters, features, registration <- generators <- analysis, motion <-
# synthesis, visualization <- apps.
add_subdirectory(pcl_ibs)
add_subdirectory(filters)
add_subdirectory(features)
add_subdirectory(registration)
add_subdirectory(generators)
add_subdirectory(analysis)
add_subdirectory(motion)
add_subdirectory(synthesis)
add_subdirectory(visualization)
add_subdirectory(apps)

include(cmake/Doxygen.cmake)

if(PCL_IBS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(CMakePackageConfigHelpers)
string(REPLACE ";" " " PCL_IBS_PCL_COMPONENTS "${PCL_IBS_PCL_COMPONENTS}")
configure_package_config_file(cmake/pcl_ibsConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/pcl_ibsConfig.cmake INSTALL_DESTINATION ${PCL_IBS_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pcl_ibsConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(EXPORT pcl_ibsTargets NAMESPACE pcl_ibs:: DESTINATION ${PCL_IBS_CMAKE_DIR})
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pcl_ibsConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/pcl_ibsConfigVersion.cmake DESTINATION ${PCL_IBS_CMAKE_DIR})
