# rig/base: the bottom layer, the vocabulary physics, render and nav share: the message
# structs, the named random streams, the parameter lists and their range checks, and the
# bad-input error every module throws. It links no target of the project (checked at
# configure time by boomerang_check_layer in the top-level CMakeLists.txt).
boomerang_library(boomerang_base
  SOURCES msgs/status.cpp rng.cpp
  LINKS Eigen3::Eigen opencv_core)
