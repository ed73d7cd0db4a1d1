boomerang_test(mission_tests
  SOURCES mission_test.cpp mission_pilot_test.cpp breadcrumbs_test.cpp land_detector_test.cpp headway_guard_test.cpp lost_position_guard_test.cpp
  LINKS boomerang_nav_mission
  LABELS nav)
