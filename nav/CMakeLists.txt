# nav: what runs on the drone. It links boomerang_base only — never physics or render —
# so a nav source that includes truth fails to build (tests/nav/link_check verifies it).
add_subdirectory(control)
add_subdirectory(estimation)
add_subdirectory(localization)
add_subdirectory(mapping)
add_subdirectory(mission)
add_subdirectory(vision)

boomerang_library(boomerang_nav
  SOURCES flight_stack.cpp visual_navigation.cpp
  LINKS boomerang_nav_control boomerang_nav_estimation boomerang_nav_mission boomerang_nav_vision
        boomerang_nav_localization boomerang_nav_mapping boomerang_base)
