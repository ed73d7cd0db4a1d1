# nav/vision: chessboard calibration of the camera and undistortion of its frames.
# Links msgs, OpenCV and Eigen only (never physics or render): it sees frames, not truth.
boomerang_library(boomerang_nav_vision
  SOURCES chessboard.cpp calibration.cpp camera_file.cpp undistorter.cpp keypoint_undistorter.cpp
          feature_detector.cpp ground_projection.cpp star_detector.cpp vision_frontend.cpp frame_fingerprint.cpp
  LINKS boomerang_base Eigen3::Eigen opencv_core opencv_imgproc opencv_calib3d opencv_features2d)
