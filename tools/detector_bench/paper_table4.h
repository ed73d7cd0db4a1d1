#pragma once
// The paper's Table 4 (Antoshchuk, Maksymov, Wendl, 2017: "Comparison of feature
// detection algorithms provided by OpenCV"; 512 x 512 frames, "average computer
// quality"), copied from its text: the column printed beside ours in table.md.
#include <optional>
#include <string>

namespace boomerang::tools::detector_bench {

struct PaperFigures {
  double keypoints = 0.0;    // average number of detected keypoints
  double tracked_pct = 0.0;  // percent of tracked features
  double time_ms = 0.0;      // average detection time, ms
  double drift_px = 0.0;     // average feature point drift, px
};

// The paper's figures for FAST, GFTT, SIFT, SURF, MSER, STAR and ORB; nullopt otherwise.
std::optional<PaperFigures> PaperTable4(const std::string& detector);

}  // namespace boomerang::tools::detector_bench
