# Generators: seeded procedural data sets with ground truth by construction (the 16-class pair
# data set of thesis 4.1.1; later rooms and motions). Built from core's primitives only.
pcl_ibs_module(pcl_ibs_generators DIR . DEPS pcl_ibs_core pcl_ibs_pcl_common)
