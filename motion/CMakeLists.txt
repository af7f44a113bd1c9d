# Motion (thesis ch. 5): BVH skeletons and forward kinematics, interaction clips (objects fixed,
# tracked or attached to a joint), the capsule body model and its multiresolution regions.
# Above core (scene meshes), filters (mesh sampling, eq. 3.1 weights), analysis (precision-recall
# scoring of clip retrieval) and features (the IBS shape
# descriptor of eq. 5.3); below apps.
pcl_ibs_module(pcl_ibs_motion DIR . DEPS pcl_ibs_analysis pcl_ibs_features pcl_ibs_filters pcl_ibs_core
  nlohmann_json::nlohmann_json)
