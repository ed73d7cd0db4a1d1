boomerang_test(rig_pilot_tests
  SOURCES stick_timeline_test.cpp
  LINKS boomerang_rig
  LABELS rig)
