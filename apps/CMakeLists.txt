# The pcl_ibs command-line tool: thin, parses arguments and calls the libraries.
file(GLOB app_srcs CONFIGURE_DEPENDS pcl_ibs/*.cpp)
add_executable(pcl_ibs ${app_srcs})
target_link_libraries(pcl_ibs PRIVATE pcl_ibs_visualization pcl_ibs_synthesis pcl_ibs_analysis pcl_ibs_motion pcl_ibs_generators pcl_ibs_features pcl_ibs_filters
  pcl_ibs_core pcl_ibs_pcl_io pcl_ibs_pcl_visualization opencv_core opencv_imgproc opencv_imgcodecs)
# index add under mpirun (apps/pcl_ibs/mpi_world.h); MPI is initialised only when launched by it.
find_package(MPI REQUIRED COMPONENTS C)
target_link_libraries(pcl_ibs PRIVATE MPI::MPI_C)
target_compile_options(pcl_ibs PRIVATE ${PCL_IBS_WARNING_FLAGS})
install(TARGETS pcl_ibs RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# Default input paths in the source tree, set on the two files that use them only: an absolute
# path on every compile line made ccache miss on every command in a fresh clone or worktree.
# pcl_ibs dataset scenes reads the real meshes' axes from the source tree unless told otherwise
# (dataset scans: the mesh folder it names).
set_source_files_properties(pcl_ibs/dataset_scenes.cpp pcl_ibs/dataset_scans.cpp PROPERTIES COMPILE_DEFINITIONS
  "PCL_IBS_DEFAULT_MESH_AXES=\"${PROJECT_SOURCE_DIR}/data/mesh_axes.json\"")
# motion generate scales the CMU skeleton of the shared data unless told otherwise.
set_source_files_properties(pcl_ibs/motion_generate.cpp PROPERTIES COMPILE_DEFINITIONS
  "PCL_IBS_DEFAULT_SKELETON=\"${PROJECT_SOURCE_DIR}/../shared/data/motion/01_01.bvh\"")
