# Analysis, the highest library layer: data set descriptors, classification, and later scene
# hierarchy, retrieval and synthesis (thesis ch. 4-6). Above core, filters and features.
# The retrieval index (scene_index.h) is one SQLite file (Debian libsqlite3-dev).
find_package(SQLite3 REQUIRED)
pcl_ibs_module(pcl_ibs_analysis DIR . DEPS pcl_ibs_generators pcl_ibs_features pcl_ibs_filters pcl_ibs_core
  opencv_core opencv_ml opencv_imgproc opencv_imgcodecs SQLite::SQLite3)
