# nav: what runs on the drone. It links boomerang_base only, never physics, render or the
# rig: boomerang_check_layer fails the configure step otherwise, and the nav_sees_no_truth
# test checks the includes.
add_subdirectory(control)
add_subdirectory(estimation)
add_subdirectory(flight_controller)
add_subdirectory(integrity)
add_subdirectory(localization)
add_subdirectory(mapping)
add_subdirectory(mission)
add_subdirectory(vision)

boomerang_library(boomerang_nav
  SOURCES flight_stack.cpp visual_navigation.cpp
  LINKS boomerang_nav_control boomerang_nav_estimation boomerang_nav_integrity boomerang_nav_mission boomerang_nav_vision
        boomerang_nav_localization boomerang_nav_mapping boomerang_base)
