#include "nav/visual_navigation.h"

#include <cmath>
#include <stdexcept>

namespace boomerang::nav {

namespace {
double YawOf(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d R = q.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

const VisualNavigationParams& Checked(const VisualNavigationParams& p) {
  ValidateParams("vision", p);
  return p;
}
}  // namespace

VisualNavigation::VisualNavigation(const VisualNavigationParams& params)
    : params_(Checked(params)),
      frontend_(params.camera, params.frontend),
      map_(params.map),
      localizer_(params.localizer),
      odometry_(params.odometry),
      min_age_frames_(static_cast<std::uint32_t>(std::lround(params.min_point_age_s * params.camera_rate_hz))) {
  features_.reserve(static_cast<std::size_t>(params.frontend.detector.max_features));
}

void VisualNavigation::SetMap(GridMap map) {
  map_ = std::move(map);
  // Points of an earlier flight are as old as can be: start counting after them.
  frame_index_ = std::max(frame_index_, min_age_frames_);
  for (const auto& [key, cell] : map_.cells()) {
    for (const MapPoint& p : cell) frame_index_ = std::max(frame_index_, p.first_frame + min_age_frames_ + 1);
  }
}

bool VisualNavigation::At(const Estimator& estimator, msgs::TimeNs t, msgs::NavEstimate* out) {
  msgs::NavEstimate& e = *out;
  e = estimator.Estimate();
  if (t >= e.t_sample) {
    const double dt = msgs::ToSeconds(t - e.t_sample);
    e.p_WB += e.v_WB * dt;
  } else {
    KinematicState past;
    if (!estimator.eskf().KinematicStateAt(t, &past)) return false;
    e.p_WB = past.p_W;
    e.v_WB = past.v_W;
    e.q_WB = past.q_WB;
  }
  e.t_sample = t;
  return true;
}

void VisualNavigation::OnFrame(const msgs::Image& frame, Estimator& estimator, bool gps_fix) {
  Process(frame, estimator, gps_fix);
  Apply(estimator);
}

void VisualNavigation::Process(const msgs::Image& frame, const Estimator& estimator, bool gps_fix) {
  pending_ = PendingFrame{};
  ++frame_index_;
  ++stats_.frames;
  const msgs::TimeNs t = frame.t_sample;
  const bool gps_good = gps_fix && estimator.gps_trusted();
  outcome_ = msgs::VisionFrameReport{};
  outcome_.t = t;
  outcome_.gps_good = gps_good;
  const FrameLook look = fingerprint_.Look(frame.pixels);
  outcome_.repeated = look.repeats;
  outcome_.mean_dn = look.mean_dn;
  outcome_.contrast_dn = look.contrast_dn;
  if (!estimator.initialized()) return;
  had_gps_ = had_gps_ || gps_good;

  msgs::NavEstimate pred;
  if (!At(estimator, t, &pred)) {
    odometry_.Reset();
    outcome_.reason = "older than the filter's state history";
    return;
  }
  // A frame bit for bit the last one (a frozen camera or driver) says nothing new, and
  // in the air a working camera never repeats itself: refused unlooked at.
  if (outcome_.repeated && pred.p_WB.z() >= params_.min_map_height_m) {
    odometry_.Reset();
    outcome_.reason = "frozen: the same pixels as the last frame";
    return;
  }
  // What this frame is for, known before any pixel is looked at. With the GPS good, a
  // frame that neither maps nor checks the GPS is used by nothing: the front end (most of
  // the nav's cost) skips it.
  const bool disputed = gps_good && estimator.eskf().gps_rejections_in_a_row() > 0;
  const bool check =
      gps_good && (disputed || frame_index_ % static_cast<std::uint32_t>(params_.check_every_n_frames) == 0);
  const bool mapping = gps_good || !had_gps_;
  const bool map_frame = mapping && frame_index_ % static_cast<std::uint32_t>(params_.map_every_n_frames) == 0 &&
                         pred.p_WB.z() >= params_.min_map_height_m;
  const bool odometry = params_.use_odometry && !gps_good;
  if (gps_good && !check && !map_frame) {
    odometry_.Reset();
    outcome_.reason = "unused: GPS good, neither a map nor a check frame";
    return;
  }

  frontend_.Prepare(frame);
  outcome_.processed = true;
  outcome_.keypoints = static_cast<int>(frontend_.Detect().keypoints.size());
  if (!frontend_.Project(pred.q_WB, pred.p_WB, pred.p_WB.z(), features_)) {
    odometry_.Reset();  // too low to see the ground: the next keyframe starts afresh
    return;
  }
  ++stats_.frames_flying;
  outcome_.flying = true;
  outcome_.features = static_cast<int>(features_.size());
  if (!gps_good) ++stats_.frames_without_gps;

  pending_.active = true;
  pending_.t = t;
  pending_.gps_good = gps_good;
  pending_.pred = pred;
  pending_.map_frame = map_frame;
  if ((!gps_good || check) && !map_.cells().empty()) Localise(estimator, pred);
  if (odometry) {
    TrackOdometry(pred, t);
  } else {
    odometry_.Reset();
  }
}

void VisualNavigation::Apply(Estimator& estimator) {
  if (!pending_.active) return;
  pending_.active = false;
  const msgs::TimeNs t = pending_.t;
  if (pending_.fix) FuseFix(estimator, pending_.pred, pending_.gps_good, t);
  if (pending_.tracked) FuseOdometry(estimator, t);
  // A result later than the filter's history can place: fused by nothing (the filter
  // skips it as too old), mapped nowhere.
  msgs::NavEstimate now;
  if (pending_.map_frame && At(estimator, t, &now)) Map(now);
}

void VisualNavigation::Localise(const Estimator& estimator, const msgs::NavEstimate& pred) {
  const Eskf& eskf = estimator.eskf();
  // A map built on GPS poses is absolute, however fresh; one grown from odometry is only
  // worth matching where it is old (a loop closed), see min_point_age_s.
  const std::uint32_t newest =
      had_gps_ ? frame_index_ + 1 : (frame_index_ > min_age_frames_ ? frame_index_ - min_age_frames_ : 0);
  last_fix_ =
      localizer_.Localize(features_, map_, pred.p_WB.head<2>(), YawOf(pred.q_WB), eskf.HorizontalSigma(), newest);
  outcome_.localised = true;
  outcome_.fix_accepted = last_fix_.accepted;
  outcome_.matches = last_fix_.alignment.matches;
  outcome_.inliers = last_fix_.alignment.inliers;
  outcome_.comparisons = last_fix_.comparisons;
  outcome_.reason = last_fix_.reason;
  if (last_fix_.alignment.found && last_fix_.alignment.supported) outcome_.fix_scale = last_fix_.alignment.scale;
  if (!last_fix_.accepted) {
    ++stats_.map_fixes_refused;
    return;
  }
  ++stats_.map_fixes;
  pending_.fix = true;
}

void VisualNavigation::FuseFix(Estimator& estimator, const msgs::NavEstimate& pred, bool gps_good, msgs::TimeNs t) {
  Eskf& eskf = estimator.eskf();
  if (gps_good) {
    // The estimate follows the GPS; a map that disagrees with it, fix after fix, means
    // the GPS is being spoofed. From then on it is not believed.
    const double d = (last_fix_.p_W - pred.p_WB.head<2>()).norm();
    spoof_count_ = d > params_.spoof_distance_m ? spoof_count_ + 1 : 0;
    const bool gps_jumped =
        d <= params_.spoof_distance_m && eskf.gps_rejections_in_a_row() >= params_.spoof_confirm_rejections;
    if ((spoof_count_ >= params_.spoof_confirm_fixes || gps_jumped) && !spoofing_) {
      spoofing_ = true;
      stats_.spoof_detected_at_s = msgs::ToSeconds(t);
      estimator.SetGpsTrusted(false);
      eskf.ResetPosition2d(last_fix_.p_W, last_fix_.cov, t);
      ++stats_.resets;
    }
    return;
  }
  const UpdateStatus st = eskf.UpdatePosition2d(last_fix_.p_W, last_fix_.cov, t);
  if (st == UpdateStatus::kAccepted || st == UpdateStatus::kRejected) {
    last_fix_nis_ = eskf.last_nis();
    ++fixes_gated_;
  }
  if (st == UpdateStatus::kAccepted) {
    refusals_in_a_row_ = 0;
    ++stats_.fixes_without_gps;
    outcome_.fix_fused = true;
    eskf.UpdateYaw(last_fix_.yaw_rad, last_fix_.yaw_sigma_rad, t);
  } else if (st == UpdateStatus::kRejected) {
    ++stats_.filter_refusals;
    outcome_.reason = "refused by the filter's gate";
    if (++refusals_in_a_row_ >= params_.reset_after_refusals) {
      eskf.ResetPosition2d(last_fix_.p_W, last_fix_.cov, t);
      ++stats_.resets;
      ++stats_.fixes_without_gps;
      outcome_.fix_fused = true;
      refusals_in_a_row_ = 0;
    }
  }
}

void VisualNavigation::TrackOdometry(const msgs::NavEstimate& pred, msgs::TimeNs t) {
  if (!odometry_.has_keyframe()) {
    odometry_.SetKeyframe(features_, pred.p_WB.head<2>(), t);
    return;
  }
  if (!odometry_.Due(t)) return;
  pending_.velocity = odometry_.Track(features_, pred.p_WB.head<2>(), t);
  pending_.tracked = true;
  outcome_.odometry_tracked = true;
}

void VisualNavigation::FuseOdometry(Estimator& estimator, msgs::TimeNs t) {
  const VelocityFix& v = pending_.velocity;
  if (v.accepted && estimator.eskf().UpdateVelocity2d(v.v_W, v.cov, v.t_mid) == UpdateStatus::kAccepted) {
    ++stats_.odometry_fixes;
    outcome_.odometry = true;
  }
  // The next keyframe on the estimate as it now stands.
  msgs::NavEstimate now;
  if (!At(estimator, t, &now)) {
    odometry_.Reset();
    return;
  }
  frontend_.Project(now.q_WB, now.p_WB, now.p_WB.z(), features_);
  odometry_.SetKeyframe(features_, now.p_WB.head<2>(), t);
}

void VisualNavigation::Map(const msgs::NavEstimate& est) {
  if (!frontend_.Project(est.q_WB, est.p_WB, est.p_WB.z(), features_)) return;
  for (const GroundFeature& f : features_) {
    MapPoint p;
    p.p_W = f.p_W;
    p.descriptor = f.descriptor;
    p.strength = f.strength;
    p.first_frame = frame_index_;
    map_.Insert(p);
    ++stats_.map_inserts;
  }
}

}  // namespace boomerang::nav
