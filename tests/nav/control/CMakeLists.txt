# nav/control tests
boomerang_test(nav_control_tests
  SOURCES
    pid_test.cpp
    attitude_test.cpp
    mixer_test.cpp
    stabiliser_test.cpp
    ptp_autopilot_test.cpp
    gain_profile_test.cpp
    stick_shaping_test.cpp
    manual_control_test.cpp
    position_control_test.cpp
  LINKS boomerang_nav_control
  LABELS nav)
