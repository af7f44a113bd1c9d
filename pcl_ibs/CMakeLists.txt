# Core: point types, scene model and I/O, the Interaction Bisector Surface, its topology.
pcl_ibs_module(pcl_ibs_core DIR core DEPS pcl_ibs_pcl Qhull::qhull_r nlohmann_json::nlohmann_json)
# Analysis: data sets and, later, classification, scene hierarchy, retrieval (thesis ch. 4-6).
# Above core, filters and features; pcl_ibs/CMakeLists.txt only declares it (CMake resolves the
# dependencies by name, whatever the order of add_subdirectory).
pcl_ibs_module(pcl_ibs_analysis DIR analysis DEPS pcl_ibs_features pcl_ibs_filters pcl_ibs_core
  opencv_core opencv_ml opencv_imgproc opencv_imgcodecs)
