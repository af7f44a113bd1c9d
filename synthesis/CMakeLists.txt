# Scene synthesis from an example (thesis 6.4-6.5): the example's IBS feature points, open-space
# SCF of new objects, geometric hashing, distance-field ICP, upright and penetration checks. The
# top library layer: it composes analysis (the example's IBS), features, filters and registration.
pcl_ibs_module(pcl_ibs_synthesis DIR . DEPS pcl_ibs_analysis pcl_ibs_registration pcl_ibs_features
  pcl_ibs_filters pcl_ibs_core pcl_ibs_pcl_kdtree)
