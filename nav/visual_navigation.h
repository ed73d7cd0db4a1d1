#pragma once
// The camera's part of the navigation: it maps the ground while the GPS is good, and
// localises on that map (plus frame-to-frame odometry) once the GPS is gone or caught
// lying. It feeds the estimator fixes; it never sees truth.
//
//   frame -> grey/CLAHE -> features -> undistorted -> ground projection (pose estimate)
//     GPS good:  insert into the grid map every map_every_n_frames
//                (and every check_every_n_frames: a map fix, to catch spoofing);
//                other frames are not processed at all
//     GPS gone:  map fix -> Eskf::UpdatePosition2d + UpdateYaw
//                keyframe odometry -> Eskf::UpdateVelocity2d
//     never any GPS: the map grows from the odometry-driven estimate; the first frame
//                defines the map frame (the paper's "first picture defines the global context")
#include <cstdint>
#include <string>
#include <vector>

#include "nav/estimation/estimator.h"
#include "nav/localization/map_localizer.h"
#include "nav/localization/visual_odometry.h"
#include "nav/mapping/grid_map.h"
#include "nav/vision/camera_intrinsics.h"
#include "nav/vision/vision_frontend.h"
#include "rig/msgs/image.h"

namespace boomerang::nav {

struct VisualNavigationParams {
  bool enabled = false;       // the rig turns it on with the camera
  CameraIntrinsics camera;    // the nav's camera model: its calibration, not the renderer's truth
  double camera_rate_hz = 10.0;  // frames per second the camera delivers, > 0
  VisionFrontendParams frontend;
  GridMapParams map;
  MapLocalizerParams localizer;
  VisualOdometryParams odometry;
  bool use_odometry = true;
  // [1, 1000]: mapping cadence while the GPS is good. At 10 Hz and 12-15 m/s, 5 frames
  // are 6-8 m of flight against a ~100 m footprint at 110 m: each ground point is still
  // inserted a dozen times or more, and sightings merge anyway (measured against every
  // 2nd frame: the same loc_rmse to 0.013 m, 30 % less map memory, docs/navigation.md).
  int map_every_n_frames = 5;
  double min_map_height_m = 8.0;    // > 0: no mapping below (the imagery is too soft there), m
  // Map fixes use only points first seen at least this long ago, s, >= 0: a point the
  // previous frame just put there would make odometry look like an absolute fix.
  double min_point_age_s = 5.0;
  int check_every_n_frames = 5;     // [1, 1000]: with GPS, a map fix this often against spoofing
  // Spoofing, two ways. A GPS that jumps: the filter's gate refuses it
  // spoof_confirm_rejections times in a row while a map fix agrees with the estimate
  // (within spoof_distance_m); while the gate refuses, every frame is checked. A GPS
  // that has dragged the estimate along: spoof_confirm_fixes map fixes in a row more
  // than spoof_distance_m from it. (A slow walk-off over ground never mapped before
  // moves the new map with it and is not seen until ground mapped earlier comes back
  // into view.)
  double spoof_distance_m = 15.0;   // > 0, m
  int spoof_confirm_fixes = 3;      // [1, 1000]
  int spoof_confirm_rejections = 3; // [1, 1000]; keep below EskfParams::gps_reset_after_rejections
  // After this many accepted map fixes in a row that the filter's gate refused (it
  // drifted too far on dead reckoning), the position is reset to the fix. [1, 1000].
  int reset_after_refusals = 5;
};

struct VisualNavigationStats {
  std::int64_t frames = 0;               // frames received
  std::int64_t frames_flying = 0;        // ... processed, above the front end's least height
  std::int64_t frames_without_gps = 0;   // ... of those, with no (trusted) GPS
  std::int64_t fixes_without_gps = 0;    // ... of those, with a map fix the filter took
  std::int64_t map_fixes = 0;            // accepted map fixes (with or without GPS)
  std::int64_t map_fixes_refused = 0;    // refused by the localiser's quality test
  std::int64_t filter_refusals = 0;      // accepted fixes the filter's gate refused
  std::int64_t resets = 0;
  std::int64_t odometry_fixes = 0;
  std::int64_t map_inserts = 0;          // points offered to the map
  double spoof_detected_at_s = -1.0;     // when the GPS was caught lying, -1 = never
};

// What happened to the last frame (for logs: the rig writes one row per frame).
struct FrameOutcome {
  msgs::TimeNs t = 0;
  bool flying = false;        // high enough to see the ground
  bool gps_good = false;
  int features = 0;
  bool localised = false;     // a map fix was attempted
  bool fix_accepted = false;  // ... passed the quality test
  bool fix_fused = false;     // ... and the filter took it (or was reset to it)
  int matches = 0;
  int inliers = 0;
  std::string reason;         // why the fix was refused
  bool odometry = false;      // an odometry velocity was fused
};

class VisualNavigation {
 public:
  // Throws std::invalid_argument for params out of range.
  explicit VisualNavigation(const VisualNavigationParams& params);

  // One frame, after the IMU of its tick. `gps_fix`: the receiver reports a fix.
  void OnFrame(const msgs::Image& frame, Estimator& estimator, bool gps_fix);

  // A map from an earlier flight (GridMap::Load); its points count as old.
  void SetMap(GridMap map);
  const GridMap& map() const { return map_; }
  bool spoofing_detected() const { return spoofing_; }
  const VisualNavigationStats& stats() const { return stats_; }
  const PositionFix& last_fix() const { return last_fix_; }
  const FrameOutcome& last_frame() const { return outcome_; }
  const VisualNavigationParams& params() const { return params_; }
  VisionFrontend& frontend() { return frontend_; }

 private:
  void Localise(Estimator& estimator, const msgs::NavEstimate& pred, bool gps_good, msgs::TimeNs t);
  void Odometry(Estimator& estimator, const msgs::NavEstimate& pred, msgs::TimeNs t);
  void Map(const msgs::NavEstimate& est);
  // The estimate carried to the frame's time (the filter runs at its own rate).
  static msgs::NavEstimate At(const msgs::NavEstimate& est, msgs::TimeNs t);

  VisualNavigationParams params_;
  VisionFrontend frontend_;
  GridMap map_;
  MapLocalizer localizer_;
  VisualOdometry odometry_;
  std::vector<GroundFeature> features_;
  PositionFix last_fix_;
  FrameOutcome outcome_;
  VisualNavigationStats stats_;
  std::uint32_t frame_index_ = 0;
  std::uint32_t min_age_frames_ = 0;
  bool had_gps_ = false;
  bool spoofing_ = false;
  int spoof_count_ = 0;
  int refusals_in_a_row_ = 0;
};

}  // namespace boomerang::nav
