# nav/localization tests: gated matching, the RANSAC similarity and its quality test,
# map fixes and keyframe odometry on synthetic features with known answers.
boomerang_test(nav_localization_tests
  SOURCES feature_matcher_test.cpp ground_alignment_test.cpp map_localizer_test.cpp visual_odometry_test.cpp
  LINKS boomerang_nav_localization
  LABELS nav)
