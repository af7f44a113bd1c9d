# Filters: mesh sampling, cloud thinning, scan segmentation, scene sampling.
pcl_ibs_module(pcl_ibs_filters DIR . DEPS pcl_ibs_core pcl_ibs_pcl_filters pcl_ibs_pcl_search
  pcl_ibs_pcl_kdtree pcl_ibs_pcl_sample_consensus pcl_ibs_pcl_segmentation pcl_ibs_pcl_surface
  pcl_ibs_pcl_features)
