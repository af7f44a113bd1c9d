# A separate project that uses the installed pcl_ibs package the way a user's project would.
cmake_minimum_required(VERSION 3.16)
# C is needed: Debian's VTK 9.1 config (pulled in through PCL) wants MPI::MPI_C.
project(consumer LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Components below analysis: the package must not need OpenCV for them.
find_package(pcl_ibs REQUIRED COMPONENTS core filters features registration generators motion)
if(OpenCV_FOUND)
  message(FATAL_ERROR "find_package(pcl_ibs COMPONENTS core filters features registration "
    "generators motion) looked for OpenCV; only the analysis component needs it")
endif()
foreach(module core filters features registration generators motion)
  if(NOT TARGET pcl_ibs::pcl_ibs_${module})
    message(FATAL_ERROR "pcl_ibs package found, but it has no target pcl_ibs::pcl_ibs_${module}")
  endif()
endforeach()

# The relation-descriptor snippet (docs/relations.md) saves and loads PCD files: PCL's io,
# found as a user would.
find_package(PCL 1.13 REQUIRED COMPONENTS common io kdtree)

# The registration snippet (docs/registration.md) lives with the other snippets (tests/readme).
add_executable(consumer main.cpp readme_relation_descriptor.cpp readme_scf.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/../readme/registration_usage.cpp)
target_link_libraries(consumer PRIVATE pcl_ibs::pcl_ibs_core pcl_ibs::pcl_ibs_filters
  pcl_ibs::pcl_ibs_features pcl_ibs::pcl_ibs_registration ${PCL_IO_LIBRARIES})
