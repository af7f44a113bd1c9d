# Features: descriptors computed on an IBS (per-pair summaries, later PFH/direction/distance).
pcl_ibs_module(pcl_ibs_features DIR . DEPS pcl_ibs_core)
