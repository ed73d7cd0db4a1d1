# nav/flight_controller: the flight-controller node (the paper's Arduino): its own AHRS and
# height filter, the command-loss failsafe, the motor monitor and the stabiliser. Links
# msgs, Eigen and the nav's control, estimation and integrity parts only: it sees its
# sensors and the companion's commands, never the truth.
boomerang_library(boomerang_nav_flight_controller
  SOURCES ahrs.cpp height_filter.cpp command_failsafe.cpp flight_controller.cpp
  LINKS boomerang_nav_control boomerang_nav_estimation boomerang_nav_integrity boomerang_base Eigen3::Eigen)
