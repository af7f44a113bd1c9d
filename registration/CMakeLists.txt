# Registration: geometric hashing (similarity, partial, feature-gated) and distance-field ICP
# (thesis 6.4.1-6.4.2, appendix G), as pcl::Registration classes.
pcl_ibs_module(pcl_ibs_registration DIR . DEPS pcl_ibs_core pcl_ibs_pcl_registration
  pcl_ibs_pcl_kdtree pcl_ibs_pcl_search)
