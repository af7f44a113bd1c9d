# Filters: mesh sampling, cloud thinning, scan segmentation, scene sampling.
pcl_ibs_module(pcl_ibs_filters DIR . DEPS pcl_ibs_core)
