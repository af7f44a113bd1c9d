# Visualization: what a person looks at. Off-screen renders through PCL's visualizer (VTK) of
# scenes, their IBS, SCF sections, hierarchies, retrieval strips, motion frames and data set
# sheets; planar cuts and line plots (OpenCV); the IBS and sample files for pcl_viewer. The top
# library layer (above analysis and motion, below apps), so a user's C++ renders what the
# commands render.
pcl_ibs_module(pcl_ibs_visualization DIR . DEPS pcl_ibs_motion pcl_ibs_analysis pcl_ibs_generators
  pcl_ibs_features pcl_ibs_filters pcl_ibs_core pcl_ibs_pcl_io pcl_ibs_pcl_visualization
  opencv_core opencv_imgproc opencv_imgcodecs)
