find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(boomerang_catch_main STATIC catch_main.cpp)
target_link_libraries(boomerang_catch_main PUBLIC Catch2::Catch2)

add_subdirectory(rig)
add_subdirectory(physics)
add_subdirectory(nav)
add_subdirectory(render)
add_subdirectory(tools)

# cmake/: the configure-time layering check refuses a bottom layer that links upwards.
add_test(NAME layer_check COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake/layer_check_test.sh)
set_tests_properties(layer_check PROPERTIES LABELS rig)
