# Core: point types, scene model and I/O, the Interaction Bisector Surface, its topology.
pcl_ibs_module(pcl_ibs_core DIR core DEPS pcl_ibs_pcl Qhull::qhull_r nlohmann_json::nlohmann_json)
