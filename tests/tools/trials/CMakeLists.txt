# tools/trials: the Monte Carlo trials.

# --- The report picture: decoded back and checked pixel by pixel.
boomerang_test(tools_trials_report_tests
  SOURCES trials_report_test.cpp
  LINKS boomerang_trials_report opencv_imgcodecs opencv_imgproc
  LABELS tools)
# --- end of the report picture.

# --- The runner's pure parts: seeds, sampling, overrides, the trials section, results, summary.
boomerang_test(tools_trials_tests
  SOURCES trials_runner_test.cpp
  LINKS boomerang_trials
  LABELS tools)
