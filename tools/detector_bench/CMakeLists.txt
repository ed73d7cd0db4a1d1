# tools/detector_bench: the feature-detector benchmark (`boomerang bench-detectors`):
# rendered image pairs with exact homographies, the detectors, the metrics and the report.
# It renders, so it is built only with BOOMERANG_WITH_EGL.
if(NOT BOOMERANG_WITH_EGL)
  return()
endif()

# SURF lives in OpenCV's contrib module xfeatures2d (Debian 12's OpenCV has none): found
# here, at configure time; without it the benchmark reports SURF as unavailable.
find_package(OpenCV QUIET COMPONENTS xfeatures2d)
if(TARGET opencv_xfeatures2d)
  set(BOOMERANG_HAVE_XFEATURES2D 1)
  set(BOOMERANG_XFEATURES2D_LIB opencv_xfeatures2d)
  message(STATUS "boomerang: OpenCV xfeatures2d found: SURF is benchmarked")
else()
  set(BOOMERANG_HAVE_XFEATURES2D 0)
  set(BOOMERANG_XFEATURES2D_LIB "")
  message(STATUS "boomerang: OpenCV has no xfeatures2d: SURF reads 'unavailable in this OpenCV build'")
endif()

boomerang_library(boomerang_detector_bench
  SOURCES
    bench_runner.cpp
    detector_registry.cpp
    homography.cpp
    matching.cpp
    orb_centring.cpp
    overlap.cpp
    pair_set.cpp
    paper_table4.cpp
    point_grid.cpp
    report_files.cpp
    report_plots.cpp
    table_rows.cpp
    tracking.cpp
  LINKS boomerang_render boomerang_render_config boomerang_nav_vision boomerang_base boomerang_rig
        nlohmann_json::nlohmann_json
        Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs opencv_features2d opencv_calib3d
        ${BOOMERANG_XFEATURES2D_LIB})
target_compile_definitions(boomerang_detector_bench PRIVATE BOOMERANG_HAVE_XFEATURES2D=${BOOMERANG_HAVE_XFEATURES2D})
