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
#include "nav/vision/frame_fingerprint.h"
#include "nav/vision/vision_frontend.h"
#include "nav/visual_navigation_params.h"
#include "rig/base/msgs/image.h"
#include "rig/base/msgs/nav_report.h"

namespace boomerang::nav {

class VisualNavigation {
 public:
  // Throws std::invalid_argument for params out of range.
  explicit VisualNavigation(const VisualNavigationParams& params);

  // One frame, after the IMU of its tick. `gps_fix`: the receiver reports a fix.
  // Process and Apply at once: a companion that thinks in zero time.
  void OnFrame(const msgs::Image& frame, Estimator& estimator, bool gps_fix);

  // The two halves of OnFrame, for a companion whose thinking takes time. Process does
  // the image work when the processing starts, on the estimate carried to the frame's
  // capture time (front end, map localisation, odometry tracking): last_frame() then
  // says what it did and so what it cost. Apply, when the processing ends, fuses what it
  // found, stamped with the capture time (the filter compares it with its state history),
  // and grows the map. No frame may be processed between the two.
  void Process(const msgs::Image& frame, const Estimator& estimator, bool gps_fix);
  void Apply(Estimator& estimator);

  // A map from an earlier flight (GridMap::Load); its points count as old.
  void SetMap(GridMap map);
  const GridMap& map() const { return map_; }
  bool spoofing_detected() const { return spoofing_; }
  // Map fixes that reached the filter's gate (without GPS), and the NIS of the last.
  std::int64_t fixes_gated() const { return fixes_gated_; }
  double last_fix_nis() const { return last_fix_nis_; }
  const msgs::VisionStats& stats() const { return stats_; }
  const PositionFix& last_fix() const { return last_fix_; }
  const msgs::VisionFrameReport& last_frame() const { return outcome_; }
  const VisualNavigationParams& params() const { return params_; }
  VisionFrontend& frontend() { return frontend_; }

 private:
  // What Process found, for Apply to fuse.
  struct PendingFrame {
    bool active = false;  // Process got as far as features on the ground
    msgs::TimeNs t = 0;
    bool gps_good = false;
    msgs::NavEstimate pred;  // the estimate the features were projected with
    bool fix = false;        // an accepted map fix (last_fix_)
    bool tracked = false;    // an odometry velocity (velocity)
    VelocityFix velocity;
    bool map_frame = false;
  };

  void Localise(const Estimator& estimator, const msgs::NavEstimate& pred);
  void FuseFix(Estimator& estimator, const msgs::NavEstimate& pred, bool gps_good, msgs::TimeNs t);
  void TrackOdometry(const msgs::NavEstimate& pred, msgs::TimeNs t);
  void FuseOdometry(Estimator& estimator, msgs::TimeNs t);
  void Map(const msgs::NavEstimate& est);
  // The estimate at the frame's time: carried forward from the filter (which runs at its
  // own rate) for a frame newer than it, from the filter's state history for an older one.
  // False when the frame is older than the history holds (max_measurement_age_s): its
  // pose is unknown, and so is where its features lie.
  static bool At(const Estimator& estimator, msgs::TimeNs t, msgs::NavEstimate* out);

  VisualNavigationParams params_;
  VisionFrontend frontend_;
  GridMap map_;
  MapLocalizer localizer_;
  VisualOdometry odometry_;
  std::vector<GroundFeature> features_;
  PositionFix last_fix_;
  msgs::VisionFrameReport outcome_;
  msgs::VisionStats stats_;
  PendingFrame pending_;
  FrameFingerprint fingerprint_;
  std::uint32_t frame_index_ = 0;
  std::uint32_t min_age_frames_ = 0;
  bool had_gps_ = false;
  bool spoofing_ = false;
  int spoof_count_ = 0;
  int refusals_in_a_row_ = 0;
  std::int64_t fixes_gated_ = 0;
  double last_fix_nis_ = 0.0;
};

}  // namespace boomerang::nav
