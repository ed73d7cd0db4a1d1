boomerang_test(rig_pilot_tests
  SOURCES stick_timeline_test.cpp manual_flight_test.cpp pilot_model_test.cpp gamepad_test.cpp
  LINKS boomerang_rig boomerang_scenario
  LABELS rig)
