add_subdirectory(base)
add_subdirectory(link)
add_subdirectory(companion)
add_subdirectory(faults)
add_subdirectory(pilot)

boomerang_test(rig_tests
  SOURCES config_node_test.cpp scheduler_test.cpp scenario_config_test.cpp scenario_keys_test.cpp trial_test.cpp
          two_computers_test.cpp ending_test.cpp
  LINKS boomerang_config boomerang_rig_core boomerang_rig
  LABELS rig)

# Replaces the global allocator to count allocations, so it gets a binary of its own.
boomerang_test(rig_trial_alloc_tests
  SOURCES trial_alloc_test.cpp
  LINKS boomerang_rig boomerang_bullet
  LABELS rig)

# Whole return-home missions with the camera (the navigation issue's acceptance runs).
if(BOOMERANG_WITH_EGL)
  boomerang_test(rig_mission_tests
    SOURCES return_home_test.cpp
    LINKS boomerang_rig boomerang_scenario
    LABELS mission)
endif()
