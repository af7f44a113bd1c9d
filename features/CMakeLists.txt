# Features: the relationship descriptors of an IBS (shape, direction, distance, Betti) and DIS.
pcl_ibs_module(pcl_ibs_features DIR . DEPS pcl_ibs_core pcl_ibs_pcl_features pcl_ibs_pcl_search
  pcl_ibs_pcl_kdtree)
