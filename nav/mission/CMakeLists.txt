boomerang_library(boomerang_nav_mission
  SOURCES mission.cpp
  LINKS boomerang_base Eigen3::Eigen)
