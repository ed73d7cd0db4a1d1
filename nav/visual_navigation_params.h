#pragma once
// The camera's navigation: its camera model, front end, map, localiser and odometry, and
// the cadences and thresholds that tie them together (nav/visual_navigation.h).
#include "nav/localization/map_localizer_params.h"
#include "nav/localization/visual_odometry_params.h"
#include "nav/mapping/grid_map_params.h"
#include "nav/vision/camera_intrinsics.h"
#include "nav/vision/vision_frontend_params.h"
#include "rig/base/params.h"

namespace boomerang::nav {

struct VisualNavigationParams {
  bool enabled = false;          // the rig turns it on with the camera
  CameraIntrinsics camera;       // the nav's camera model: its calibration, not the renderer's truth
  double camera_rate_hz = 10.0;  // frames per second the camera delivers
  VisionFrontendParams frontend;
  GridMapParams map;
  MapLocalizerParams localizer;
  VisualOdometryParams odometry;
  bool use_odometry = true;
  // Mapping cadence while the GPS is good. At 10 Hz and 12-15 m/s, 5 frames
  // are 6-8 m of flight against a ~100 m footprint at 110 m: each ground point is still
  // inserted a dozen times or more, and sightings merge anyway (measured against every
  // 2nd frame: the same loc_rmse to 0.013 m, 30 % less map memory, docs/navigation.md).
  int map_every_n_frames = 5;
  double min_map_height_m = 8.0;  // no mapping below (the imagery is too soft there), m
  // Map fixes use only points first seen at least this long ago, s: a point the
  // previous frame just put there would make odometry look like an absolute fix.
  double min_point_age_s = 5.0;
  int check_every_n_frames = 5;  // with GPS, a map fix this often against spoofing
  // Spoofing, two ways. A GPS that jumps: the filter's gate refuses it
  // spoof_confirm_rejections times in a row while a map fix agrees with the estimate
  // (within spoof_distance_m); while the gate refuses, every frame is checked. A GPS
  // that has dragged the estimate along: spoof_confirm_fixes map fixes in a row more
  // than spoof_distance_m from it. (A slow walk-off over ground never mapped before
  // moves the new map with it and is not seen until ground mapped earlier comes back
  // into view.)
  double spoof_distance_m = 15.0;  // m
  int spoof_confirm_fixes = 3;
  int spoof_confirm_rejections = 3;  // keep below EskfParams::gps_reset_after_rejections
  // After this many accepted map fixes in a row that the filter's gate refused (it
  // drifted too far on dead reckoning), the position is reset to the fix.
  int reset_after_refusals = 5;

  // The YAML's nav.vision mapping: the front end's, the map's and the localiser's keys
  // side by side (the localiser's matcher ones as match_*), the odometry's in its own.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Derived("enabled", enabled, "", Range::Any(), "camera.enabled");
    if (enabled) a->Inline(camera, "camera.");  // no camera model without a camera
    a->Derived("camera_rate_hz", camera_rate_hz, "Hz", Range::Positive(), "camera.rate_hz");
    a->Inline(frontend);
    a->Inline(map);
    a->Inline(localizer);
    a->Section("odometry", odometry);
    a->Visit("use_odometry", use_odometry);
    a->Visit("map_every_n_frames", map_every_n_frames, "", Range::Between(1, 1000));
    a->Visit("min_map_height_m", min_map_height_m, "m", Range::Positive());
    a->Visit("min_point_age_s", min_point_age_s, "s", Range::NonNegative());
    a->Visit("check_every_n_frames", check_every_n_frames, "", Range::Between(1, 1000));
    a->Visit("spoof_distance_m", spoof_distance_m, "m", Range::Positive());
    a->Visit("spoof_confirm_fixes", spoof_confirm_fixes, "", Range::Between(1, 1000));
    a->Visit("spoof_confirm_rejections", spoof_confirm_rejections, "", Range::Between(1, 1000));
    a->Visit("reset_after_refusals", reset_after_refusals, "", Range::Between(1, 1000));
  }
};

}  // namespace boomerang::nav
