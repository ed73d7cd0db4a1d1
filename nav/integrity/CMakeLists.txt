# nav/integrity: the nav's watch on its own health (docs/failsafes.md). Links msgs and Eigen only.
boomerang_library(boomerang_nav_integrity
  SOURCES nav_health.cpp motor_monitor.cpp
  LINKS boomerang_base Eigen3::Eigen)
