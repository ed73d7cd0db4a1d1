# rig/base: the bottom layer (random streams, parameter lists and their checks).
boomerang_test(rig_base_tests
  SOURCES rng_test.cpp params_test.cpp
  LINKS boomerang_base
  LABELS rig)

# The layering, at the level of includes: rig/base includes nothing of the project;
# physics/, render/ and nav/ include nothing of rig/ but rig/base/ (CMake's link checks
# cannot see a header-only include: the include paths are shared).
add_test(NAME bottom_layer_includes COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bottom_layer_includes_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(bottom_layer_includes PROPERTIES LABELS rig)
