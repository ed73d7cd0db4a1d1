# nav/vision tests: CPU-drawn chessboards (no renderer), so they run without EGL.
boomerang_test(nav_vision_tests
  SOURCES board_images.cpp chessboard_test.cpp calibration_test.cpp camera_file_test.cpp undistorter_test.cpp
  LINKS boomerang_nav_vision opencv_imgproc opencv_calib3d yaml-cpp
  LABELS nav)

# Feature detection, ground projection and the vision front end (synthetic images, no renderer).
boomerang_test(nav_vision_features_tests
  SOURCES feature_detector_test.cpp ground_projection_test.cpp vision_frontend_test.cpp keypoint_undistorter_test.cpp
  LINKS boomerang_nav_vision opencv_imgproc opencv_calib3d
  LABELS nav)

# The STAR (CenSurE) detector: filter sums, blob scale, line rejection, rotation invariance.
boomerang_test(nav_vision_star_tests
  SOURCES star_detector_test.cpp
  LINKS boomerang_nav_vision opencv_imgproc
  LABELS nav)
