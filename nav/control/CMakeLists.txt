# nav/control: PIDs, mixer, stabiliser, point-to-point autopilot, gain profiles.
# Links messages and Eigen only: the controllers see the estimate, never the truth.
boomerang_library(boomerang_nav_control
  SOURCES
    pid.cpp
    attitude.cpp
    mixer.cpp
    stabiliser.cpp
    ptp_autopilot.cpp
    gain_profile.cpp
    stick_shaping.cpp
    manual_control.cpp
    position_control.cpp
  LINKS boomerang_base Eigen3::Eigen)
