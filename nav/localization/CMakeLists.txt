# nav/localization: matching a frame's ground features to the map (or to a keyframe),
# the RANSAC similarity between them and the quality test that makes it a fix. Links the
# map and the vision types; never physics or render.
boomerang_library(boomerang_nav_localization
  SOURCES feature_matcher.cpp ground_alignment.cpp map_localizer.cpp visual_odometry.cpp
  LINKS boomerang_nav_mapping boomerang_base Eigen3::Eigen opencv_core opencv_calib3d)
