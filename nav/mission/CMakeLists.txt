boomerang_library(boomerang_nav_mission
  SOURCES mission.cpp breadcrumbs.cpp land_detector.cpp headway_guard.cpp lost_position_guard.cpp
  LINKS boomerang_base Eigen3::Eigen)
