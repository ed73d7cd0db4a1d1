# The detector benchmark: geometry, metrics on synthetic cases with known answers, the
# known-answer pair (a rendered frame and its exact 90-degree rotation), rendered pairs
# checked against their homographies, and the report files. Renders, so EGL only.
if(NOT BOOMERANG_WITH_EGL)
  return()
endif()
boomerang_test(tools_detector_bench_tests
  SOURCES
    homography_test.cpp
    overlap_test.cpp
    tracking_test.cpp
    matching_test.cpp
    detector_registry_test.cpp
    pair_set_test.cpp
    bench_runner_test.cpp
    report_files_test.cpp
  LINKS boomerang_detector_bench opencv_imgproc opencv_imgcodecs opencv_calib3d
  LABELS tools)
