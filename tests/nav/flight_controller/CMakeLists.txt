# nav/flight_controller tests: synthetic sensors, no physics.
boomerang_test(nav_flight_controller_tests
  SOURCES ahrs_test.cpp height_filter_test.cpp command_failsafe_test.cpp flight_controller_test.cpp
  LINKS boomerang_nav_flight_controller
  LABELS nav)
