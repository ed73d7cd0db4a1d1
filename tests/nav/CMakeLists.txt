add_subdirectory(control)
add_subdirectory(estimation)
add_subdirectory(localization)
add_subdirectory(mapping)
add_subdirectory(mission)
add_subdirectory(vision)

add_test(NAME nav_sees_no_truth COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/nav_sees_no_truth_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(nav_sees_no_truth PROPERTIES LABELS nav)
