#include "nav/estimation/eskf.h"

#include "nav/estimation/triad.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace boomerang::nav {

namespace {

constexpr double kPi = 3.14159265358979323846;

using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

Matrix3d Skew(const Vector3d& v) {
  Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

// Quaternion of a rotation vector (Solà eq. 101), with the small-angle series near zero.
Quaterniond ExpQ(const Vector3d& phi) {
  const double angle = phi.norm();
  if (angle < 1e-10) {
    return Quaterniond(1.0, 0.5 * phi.x(), 0.5 * phi.y(), 0.5 * phi.z()).normalized();
  }
  const double half = 0.5 * angle;
  const Vector3d axis = phi * (std::sin(half) / angle);
  return Quaterniond(std::cos(half), axis.x(), axis.y(), axis.z());
}

double WrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

// ZYX (yaw-pitch-roll) yaw: the azimuth of the body x axis, from east counter-clockwise.
double YawOf(const Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

double Square(double x) { return x * x; }

}  // namespace

const char* ToString(UpdateStatus s) {
  switch (s) {
    case UpdateStatus::kAccepted:
      return "accepted";
    case UpdateStatus::kRejected:
      return "rejected";
    case UpdateStatus::kReset:
      return "reset";
    case UpdateStatus::kSkipped:
      return "skipped";
  }
  return "?";
}

Eskf::Eskf(const EskfParams& params) : params_((ValidateParams("eskf", params), params)) {
  g_W_ = Vector3d(0.0, 0.0, -params_.gravity_mps2);
  const double d = params_.mag_declination_rad;
  mag_north_W_ = Vector3d(std::sin(d), std::cos(d), 0.0);
  history_period_ns_ = std::max<msgs::TimeNs>(1, msgs::FromSeconds(params_.history_period_s));
}

bool Eskf::Initialize(const msgs::ImuSample& averaged_at_rest, const msgs::MagSample& mag, msgs::TimeNs t) {
  const Vector3d sigma(params_.initial_position_sigma_m, params_.initial_position_sigma_m,
                       params_.initial_height_sigma_m);
  return Initialize(averaged_at_rest, mag, t, Vector3d::Zero(), sigma);
}

bool Eskf::Initialize(const msgs::ImuSample& averaged_at_rest, const msgs::MagSample& mag, msgs::TimeNs t,
                      const Vector3d& p_W, const Vector3d& position_sigma_m) {
  const Vector3d f = averaged_at_rest.specific_force_B;
  const double f_norm = f.norm();
  if (!(f_norm > 0.5 * params_.gravity_mps2 && f_norm < 1.5 * params_.gravity_mps2)) return false;

  // TRIAD with "up" as the primary vector: at rest the accelerometer reads +g along up.
  const Vector3d up_B = f / f_norm;
  const Vector3d& m_B = mag.field_B;
  const Vector3d m_horizontal_B = m_B - m_B.dot(up_B) * up_B;
  const bool has_heading = m_horizontal_B.norm() > 1e-3 * m_B.norm() && m_B.norm() > 0.0;
  q_ = TriadAttitude(up_B, m_horizontal_B, has_heading, mag_north_W_);
  p_ = p_W;
  v_.setZero();
  b_a_.setZero();
  b_g_ = params_.init_gyro_bias_from_rest ? averaged_at_rest.w_WB_B : Vector3d::Zero();
  b_baro_ = 0.0;
  b_gps_.setZero();  // the GPS's frame at initialisation is the filter's frame

  P_.setZero();
  P_.block<3, 3>(kP, kP) = position_sigma_m.cwiseAbs2().asDiagonal();
  P_.block<3, 3>(kV, kV) = Square(params_.initial_velocity_sigma_mps) * Matrix3d::Identity();
  // Tilt and yaw sigmas are world-frame angles; the error state is body-frame: R^T S R.
  const double yaw_sigma = has_heading ? params_.initial_yaw_sigma_rad : kPi;
  const Vector3d world_angle_var(Square(params_.initial_tilt_sigma_rad), Square(params_.initial_tilt_sigma_rad),
                                 Square(yaw_sigma));
  const Matrix3d R = q_.toRotationMatrix();
  P_.block<3, 3>(kTheta, kTheta) = R.transpose() * world_angle_var.asDiagonal() * R;
  P_.block<3, 3>(kBa, kBa) = Square(params_.initial_accel_bias_sigma_mps2) * Matrix3d::Identity();
  P_.block<3, 3>(kBg, kBg) = Square(params_.initial_gyro_bias_sigma_radps) * Matrix3d::Identity();
  P_(kBaro, kBaro) = Square(params_.initial_baro_bias_sigma_m);

  // The averaged specific force as a measurement of tilt and accel bias at rest:
  // f = Exp(-dtheta) u + b_a with u = R^T (0, 0, g), so y = f - u = [u]x dtheta + db_a.
  // Levelling zeroes y's horizontal part, so the tilt error and the horizontal bias error
  // become one quantity (GPS noise at rest cannot swing the tilt); the vertical part
  // gives the vertical accel bias.
  const Vector3d u = R.transpose() * Vector3d(0.0, 0.0, params_.gravity_mps2);
  Eigen::Matrix<double, 3, kN> H = Eigen::Matrix<double, 3, kN>::Zero();
  H.block<3, 3>(0, kTheta) = Skew(u);
  H.block<3, 3>(0, kBa).setIdentity();
  const Eigen::Matrix3d R_f = Square(params_.init_accel_sigma_mps2) * Matrix3d::Identity();
  Correct<3>(f - u, H, R_f, std::numeric_limits<double>::infinity());

  t_ = t;
  last_imu_ = averaged_at_rest;
  last_imu_.t_sample = t;
  history_.Clear();
  gps_rejections_in_a_row_ = 0;
  initialized_ = true;
  RecordHistory(true);
  return true;
}

void Eskf::Predict(const msgs::ImuSample& imu) {
  if (!initialized_) return;
  const msgs::TimeNs dt_ns = imu.t_sample - t_;
  if (dt_ns <= 0) {
    ++counters_.imu_dropped;
    return;
  }
  const double dt = msgs::ToSeconds(dt_ns);
  // Mean of the two samples that bound the interval (trapezoidal hold).
  const Vector3d a = 0.5 * (last_imu_.specific_force_B + imu.specific_force_B) - b_a_;
  const Vector3d w = 0.5 * (last_imu_.w_WB_B + imu.w_WB_B) - b_g_;
  const Matrix3d R = q_.toRotationMatrix();
  const Vector3d acc_W = R * a + g_W_;
  const Quaterniond dq = ExpQ(w * dt);

  // Nominal state (Solà eq. 260).
  p_ += v_ * dt + (0.5 * dt * dt) * acc_W;
  v_ += acc_W * dt;
  q_ = (q_ * dq).normalized();

  // Error-state transition (Solà eq. 269): F = I + the coupling blocks
  //   F_pv = dt I, F_vtheta = -dt R [a]x, F_vba = -dt R, F_thetatheta = dq^T, F_thetabg = -dt I.
  // P <- F P F^T by blocks, with X = (p, v, theta) and Y = (b_a, b_g, b_baro): F_YX = 0 and
  // F_YY = I, so P_YY keeps its value, P_XY <- (F P)_XY and P_XX <- (F P)_X: (F_X:)^T.
  // Coefficient-wise (lazy) products: at these sizes a general GEMM costs more than it saves.
  const Matrix3d F_vtheta = -dt * (R * Skew(a));
  const Matrix3d F_vba = -dt * R;
  const Matrix3d F_thetatheta = dq.toRotationMatrix().transpose();
  Eigen::Matrix<double, 9, kN> FP;  // rows X of F P
  FP.middleRows<3>(0) = P_.middleRows<3>(kP) + dt * P_.middleRows<3>(kV);
  FP.middleRows<3>(3) =
      P_.middleRows<3>(kV) + F_vtheta.lazyProduct(P_.middleRows<3>(kTheta)) + F_vba.lazyProduct(P_.middleRows<3>(kBa));
  FP.middleRows<3>(6) = F_thetatheta.lazyProduct(P_.middleRows<3>(kTheta)) - dt * P_.middleRows<3>(kBg);
  Eigen::Matrix<double, 9, 9> P_XX;
  P_XX.middleCols<3>(0) = FP.middleCols<3>(kP) + dt * FP.middleCols<3>(kV);
  P_XX.middleCols<3>(3) = FP.middleCols<3>(kV) + FP.middleCols<3>(kTheta).lazyProduct(F_vtheta.transpose()) +
                          FP.middleCols<3>(kBa).lazyProduct(F_vba.transpose());
  P_XX.middleCols<3>(6) = FP.middleCols<3>(kTheta).lazyProduct(F_thetatheta.transpose()) - dt * FP.middleCols<3>(kBg);
  // Symmetric by construction outside P_XX; average its two triangles.
  for (int j = 0; j < 9; ++j) {
    P_(j, j) = P_XX(j, j);
    for (int i = j + 1; i < 9; ++i) P_(i, j) = P_(j, i) = 0.5 * (P_XX(i, j) + P_XX(j, i));
  }
  P_.topRightCorner<9, kN - 9>() = FP.rightCols<kN - 9>();
  P_.bottomLeftCorner<kN - 9, 9>() = FP.rightCols<kN - 9>().transpose();

  // Process noise: white accel/gyro noise into v/theta, random walks into the biases.
  const double qv = Square(params_.accel_noise_density) * dt;
  const double qtheta = Square(params_.gyro_noise_density) * dt;
  const double qba = Square(params_.accel_bias_random_walk) * dt;
  const double qbg = Square(params_.gyro_bias_random_walk) * dt;
  for (int i = 0; i < 3; ++i) {
    P_(kV + i, kV + i) += qv;
    P_(kTheta + i, kTheta + i) += qtheta;
    P_(kBa + i, kBa + i) += qba;
    P_(kBg + i, kBg + i) += qbg;
  }
  P_(kBaro, kBaro) += Square(params_.baro_bias_random_walk) * dt;
  // The GPS wander as a random walk with the Gauss-Markov process's short-term rate,
  // 2 sigma^2 / tau: no pull back towards the GPS's frame of the take-off, which the
  // filter cannot observe and does not need.
  const double q_gps = 2.0 * Square(params_.gps_bias_sigma_m) / params_.gps_bias_time_constant_s * dt;
  P_(kGpsBias, kGpsBias) += q_gps;
  P_(kGpsBias + 1, kGpsBias + 1) += q_gps;
  if (imu.accel_clipped != 0) {
    // The specific force along a clipped axis was at least full scale: how much more, the
    // sample does not say. Its velocity change is that uncertain, along that axis in W.
    const double q_clip = Square(params_.accel_clip_velocity_sigma_mps);
    for (int i = 0; i < 3; ++i) {
      if ((imu.accel_clipped >> i & 1u) == 0) continue;
      const Vector3d axis_W = R.col(i);
      P_.block<3, 3>(kV, kV) += q_clip * axis_W * axis_W.transpose();
    }
    ++counters_.accel_clipped_steps;
  }

  last_imu_ = imu;
  t_ = imu.t_sample;
  ++counters_.imu_predicted;
  RecordHistory(false);
}

void Eskf::RecordHistory(bool force) {
  if (!force && history_.size() > 0 && t_ - history_.newest_t() < history_period_ns_) return;
  KinematicState s;
  s.t = t_;
  s.p_W = p_;
  s.v_W = v_;
  s.q_WB = q_;
  history_.Push(s);
}

bool Eskf::StateAt(msgs::TimeNs t, KinematicState* s) {
  if (t_ - t > msgs::FromSeconds(params_.max_measurement_age_s)) {
    ++counters_.too_old;
    return false;
  }
  LookUpState(t, s);
  return true;
}

bool Eskf::KinematicStateAt(msgs::TimeNs t, KinematicState* s) const {
  if (!initialized_ || t_ - t > msgs::FromSeconds(params_.max_measurement_age_s)) return false;
  LookUpState(t, s);
  return true;
}

void Eskf::LookUpState(msgs::TimeNs t, KinematicState* s) const {
  KinematicState now;
  now.t = t_;
  now.p_W = p_;
  now.v_W = v_;
  now.q_WB = q_;
  if (t >= t_ || history_.size() == 0) {
    *s = now;
    s->p_W += v_ * msgs::ToSeconds(t - t_);  // a measurement slightly ahead of the IMU
    s->t = t;
  } else if (t >= history_.newest_t()) {
    *s = history_.newest_t() == t_ ? now : StateHistory::Blend(history_.newest(), now, t);
  } else {
    *s = history_.Interpolate(t);
  }
}

template <int M>
UpdateStatus Eskf::Correct(const Eigen::Matrix<double, M, 1>& y, const Eigen::Matrix<double, M, kN>& H,
                           const Eigen::Matrix<double, M, M>& R, double gate_chi2, bool heading_only) {
  // H picks a few states (2 to 6 of the 18 columns are non-zero): every product with H
  // runs over those columns only.
  std::array<int, kN> sel{};
  int n_sel = 0;
  for (int c = 0; c < kN; ++c) {
    if ((H.col(c).array() != 0.0).any()) sel[static_cast<std::size_t>(n_sel++)] = c;
  }
  Eigen::Matrix<double, kN, M> PHt = Eigen::Matrix<double, kN, M>::Zero();
  for (int k = 0; k < n_sel; ++k) {
    const int c = sel[static_cast<std::size_t>(k)];
    PHt.noalias() += P_.col(c).lazyProduct(H.col(c).transpose());
  }
  Eigen::Matrix<double, M, M> S = R;
  for (int k = 0; k < n_sel; ++k) {
    const int c = sel[static_cast<std::size_t>(k)];
    S.noalias() += H.col(c).lazyProduct(PHt.row(c));
  }
  S = (0.5 * (S + S.transpose())).eval();
  const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(S);
  if (llt.info() != Eigen::Success) return UpdateStatus::kSkipped;
  const double d2 = y.dot(llt.solve(y));
  last_nis_ = d2;
  if (!(d2 <= gate_chi2)) return UpdateStatus::kRejected;  // also rejects NaN
  // K = P H^T S^-1, with S^-1 from M vector solves (a solve with a 18-column right-hand
  // side goes through Eigen's general blocked triangular solver).
  Eigen::Matrix<double, M, M> S_inv;
  for (int j = 0; j < M; ++j) S_inv.col(j) = llt.solve(Eigen::Matrix<double, M, 1>::Unit(j));
  Eigen::Matrix<double, kN, M> K = PHt.lazyProduct(S_inv);
  if (heading_only) {
    // Schmidt ("consider") gain: H models how tilt errors leak into the measurement, but
    // only the world-yaw part of the attitude and the gyro bias about world up may move;
    // position, velocity, tilt and the other biases keep their values (they follow later
    // through the covariance). The Joseph form below is exact for any gain, so the
    // covariance stays honest. (Letting p and v move too made the velocity overconfident
    // at rest in the NEES runs.)
    const Matrix3d R_WB = q_.toRotationMatrix();
    const Vector3d up_B = R_WB.row(2).transpose();
    for (int j = 0; j < M; ++j) {
      const Vector3d phi_W = R_WB * K.template block<3, 1>(kTheta, j);
      const Vector3d k_bg = K.template block<3, 1>(kBg, j);
      K.col(j).setZero();
      K.template block<3, 1>(kTheta, j) = R_WB.transpose() * Vector3d(0.0, 0.0, phi_W.z());
      K.template block<3, 1>(kBg, j) = up_B * up_B.dot(k_bg);
    }
  }
  const StateVector dx = K * y;
  // Joseph form, P <- (I - K H) P (I - K H)^T + K R K^T, right for any gain (the
  // heading-only one above). Multiplied out with PHt = P H^T and S = H P H^T + R it is
  // P - K PHt^T - PHt K^T + K S K^T = P + C K^T - K PHt^T with C = K S - PHt. C vanishes
  // for the optimal gain, so an error in K changes P only to second order, as the
  // factored form does. One pass over the lower triangle, mirrored: P stays exactly
  // symmetric, and no 18x18 product is formed.
  const Eigen::Matrix<double, kN, M> C = K.lazyProduct(S) - PHt;
  for (int j = 0; j < kN; ++j) {
    for (int i = j; i < kN; ++i) {
      double v = P_(i, j);
      for (int m = 0; m < M; ++m) v += C(i, m) * K(j, m) - K(i, m) * PHt(j, m);
      P_(i, j) = v;
      P_(j, i) = v;
    }
  }
  Inject(dx);
  return UpdateStatus::kAccepted;
}

void Eskf::Inject(const StateVector& dx) {
  const Vector3d dp = dx.segment<3>(kP);
  const Vector3d dv = dx.segment<3>(kV);
  const Vector3d dtheta = dx.segment<3>(kTheta);
  const Quaterniond q_old = q_;
  p_ += dp;
  v_ += dv;
  q_ = (q_ * ExpQ(dtheta)).normalized();
  b_a_ += dx.segment<3>(kBa);
  b_g_ += dx.segment<3>(kBg);
  b_baro_ += dx(kBaro);
  b_gps_ += dx.segment<2>(kGpsBias);
  // ESKF reset (Solà eq. 287): the error is now zero around the new nominal attitude.
  // G = I except G_thetatheta, so G P G^T only touches the theta rows and columns.
  const Matrix3d G = Matrix3d::Identity() - Skew(0.5 * dtheta);
  const Eigen::Matrix<double, 3, kN> rows = G.lazyProduct(P_.middleRows<3>(kTheta));
  P_.middleRows<3>(kTheta) = rows;
  const Eigen::Matrix<double, kN, 3> cols = P_.middleCols<3>(kTheta).lazyProduct(G.transpose());
  P_.middleCols<3>(kTheta) = cols;
  // Outside the theta block the two products are the same sums in the same order (P was
  // exactly symmetric), so only that block needs averaging.
  for (int j = 0; j < 3; ++j) {
    for (int i = j + 1; i < 3; ++i) {
      const double v = 0.5 * (P_(kTheta + i, kTheta + j) + P_(kTheta + j, kTheta + i));
      P_(kTheta + i, kTheta + j) = v;
      P_(kTheta + j, kTheta + i) = v;
    }
  }
  history_.Shift(dp, dv, (q_ * q_old.conjugate()).normalized());
}

GpsUpdateResult Eskf::UpdateGps(const msgs::GpsFix& fix) {
  GpsUpdateResult result;
  if (!initialized_ || !fix.has_fix) return result;
  KinematicState past;
  if (!StateAt(fix.t_sample, &past)) return result;
  const double var_h = GpsWhiteVariance(fix.horizontal_accuracy_m);
  const double sigma_v = fix.vertical_accuracy_m > 0.0 ? std::max(fix.vertical_accuracy_m, params_.gps_min_sigma_m)
                                                       : params_.gps_vertical_sigma_m;

  if (params_.gps_use_vertical) {
    Eigen::Matrix<double, 3, 1> y = fix.p_W - past.p_W;
    y.head<2>() -= b_gps_;
    Eigen::Matrix<double, 3, kN> H = Eigen::Matrix<double, 3, kN>::Zero();
    H.block<3, 3>(0, kP).setIdentity();
    H.block<2, 2>(0, kGpsBias).setIdentity();
    const Matrix3d R = Vector3d(var_h, var_h, sigma_v * sigma_v).asDiagonal();
    result.position = Correct<3>(y, H, R, params_.gps_position_gate_chi2);
  } else {
    const Eigen::Matrix<double, 2, 1> y = (fix.p_W - past.p_W).head<2>() - b_gps_;
    Eigen::Matrix<double, 2, kN> H = Eigen::Matrix<double, 2, kN>::Zero();
    H.block<2, 2>(0, kP).setIdentity();
    H.block<2, 2>(0, kGpsBias).setIdentity();
    const Eigen::Matrix2d R = var_h * Eigen::Matrix2d::Identity();
    result.position = Correct<2>(y, H, R, params_.gps_position_gate_chi2);
  }
  if (result.position == UpdateStatus::kAccepted) {
    ++counters_.gps_position_accepted;
    gps_rejections_in_a_row_ = 0;
  } else if (result.position == UpdateStatus::kRejected) {
    ++counters_.gps_position_rejected;
    ++gps_rejections_in_a_row_;
    if (params_.gps_reset_after_rejections > 0 && gps_rejections_in_a_row_ >= params_.gps_reset_after_rejections) {
      result.position = ResetToGps(fix, past, var_h, sigma_v);
      result.velocity = UpdateStatus::kReset;
      return result;
    }
  }

  StateAt(fix.t_sample, &past);  // the history now holds the position correction
  const Eigen::Matrix<double, 3, 1> y = fix.v_W - past.v_W;
  Eigen::Matrix<double, 3, kN> H = Eigen::Matrix<double, 3, kN>::Zero();
  H.block<3, 3>(0, kV).setIdentity();
  const Matrix3d R = Square(params_.gps_velocity_sigma_mps) * Matrix3d::Identity();
  result.velocity = Correct<3>(y, H, R, params_.gps_velocity_gate_chi2);
  if (result.velocity == UpdateStatus::kAccepted) ++counters_.gps_velocity_accepted;
  if (result.velocity == UpdateStatus::kRejected) ++counters_.gps_velocity_rejected;
  return result;
}

double Eskf::GpsWhiteVariance(double reported_accuracy_m) const {
  // A fix that reports no accuracy gives no total to split: the default is the white part.
  if (!(reported_accuracy_m > 0.0)) return Square(params_.gps_horizontal_sigma_m);
  const double w2 = Square(params_.gps_white_sigma_m);
  const double white_share = w2 / (w2 + Square(params_.gps_bias_sigma_m));
  return std::max(Square(reported_accuracy_m) * white_share, Square(params_.gps_min_sigma_m));
}

UpdateStatus Eskf::ResetToGps(const msgs::GpsFix& fix, const KinematicState& past, double var_h, double sigma_v) {
  // Carry the fix forward over its latency with the filter's own motion since then; the
  // wander estimate stays, so the position becomes fix - b_gps.
  Vector3d dp = fix.p_W - past.p_W;
  dp.head<2>() -= b_gps_;
  if (!params_.gps_use_vertical) dp.z() = 0.0;
  const Vector3d dv = fix.v_W - past.v_W;
  p_ += dp;
  v_ += dv;
  // Forget the old position/velocity and their correlations (z only if GPS gave it).
  for (int i = kP; i < kV + 3; ++i) {
    if (i == kP + 2 && !params_.gps_use_vertical) continue;
    P_.row(i).setZero();
    P_.col(i).setZero();
  }
  // p_h = z_h - b_gps: its correlations are b_gps's, negated, and its variance adds the
  // fix's white part to b_gps's (exact, so P stays positive semi-definite).
  for (int i = 0; i < 2; ++i) {
    P_.row(kP + i) = -P_.row(kGpsBias + i);
    P_.col(kP + i) = -P_.col(kGpsBias + i);
  }
  P_.block<2, 2>(kP, kP) = var_h * Eigen::Matrix2d::Identity() + P_.block<2, 2>(kGpsBias, kGpsBias);
  if (params_.gps_use_vertical) P_(kP + 2, kP + 2) = sigma_v * sigma_v;
  for (int i = 0; i < 3; ++i) P_(kV + i, kV + i) = Square(params_.gps_velocity_sigma_mps);
  history_.Shift(dp, dv, Quaterniond::Identity());
  gps_rejections_in_a_row_ = 0;
  ++counters_.gps_resets;
  return UpdateStatus::kReset;
}

UpdateStatus Eskf::UpdateBaroHeight(double height_m, double sigma_m, msgs::TimeNs t_sample) {
  if (!initialized_ || !(sigma_m > 0.0) || !std::isfinite(height_m)) return UpdateStatus::kSkipped;
  KinematicState past;
  if (!StateAt(t_sample, &past)) return UpdateStatus::kSkipped;
  Eigen::Matrix<double, 1, 1> y;
  y(0) = height_m - (past.p_W.z() + b_baro_);
  Eigen::Matrix<double, 1, kN> H = Eigen::Matrix<double, 1, kN>::Zero();
  H(0, kP + 2) = 1.0;
  H(0, kBaro) = 1.0;
  Eigen::Matrix<double, 1, 1> R;
  R(0) = sigma_m * sigma_m;
  const UpdateStatus st = Correct<1>(y, H, R, params_.baro_gate_chi2);
  if (st == UpdateStatus::kAccepted) {
    ++counters_.baro_accepted;
    baro_rejections_in_a_row_ = 0;
  }
  if (st == UpdateStatus::kRejected) {
    ++counters_.baro_rejected;
    // Refused over and over, the filter's height has left the barometer's for good (PX4's
    // height fusion timeout): the barometer is the height reference, so follow it.
    ++baro_rejections_in_a_row_;
    if (params_.baro_reset_after_rejections > 0 && baro_rejections_in_a_row_ >= params_.baro_reset_after_rejections) {
      return ResetHeightToBaro(y(0), sigma_m);
    }
  }
  return st;
}

UpdateStatus Eskf::ResetHeightToBaro(double innovation_m, double sigma_m) {
  // The innovation was taken against the state at the sample's time: carried forward.
  const Vector3d dp(0.0, 0.0, innovation_m);
  p_ += dp;
  // Forget the height, the vertical velocity and their correlations; the baro bias keeps
  // its estimate (its drift is slow, the divergence was not).
  for (int i : {kP + 2, kV + 2}) {
    P_.row(i).setZero();
    P_.col(i).setZero();
  }
  P_(kP + 2, kP + 2) = sigma_m * sigma_m;
  P_(kV + 2, kV + 2) = Square(params_.baro_reset_velocity_sigma_mps);
  history_.Shift(dp, Vector3d::Zero(), Quaterniond::Identity());
  baro_rejections_in_a_row_ = 0;
  ++counters_.baro_resets;
  return UpdateStatus::kReset;
}

UpdateStatus Eskf::UpdateMag(const msgs::MagSample& mag) {
  if (!initialized_) return UpdateStatus::kSkipped;
  KinematicState past;
  if (!StateAt(mag.t_sample, &past)) return UpdateStatus::kSkipped;
  const Vector3d m_W = past.q_WB * mag.field_B;
  const double horizontal = std::hypot(m_W.x(), m_W.y());
  if (!(horizontal > 1e-3 * m_W.norm())) return UpdateStatus::kSkipped;  // no usable horizontal field
  if (params_.mag_inclination_tolerance_rad > 0.0) {
    const double dip = std::atan2(-m_W.z(), horizontal);
    if (std::abs(dip - params_.mag_inclination_rad) > params_.mag_inclination_tolerance_rad) {
      ++counters_.mag_rejected;
      return UpdateStatus::kRejected;
    }
  }
  // Innovation: reference azimuth minus the azimuth of the field rotated into W. For a
  // world-frame attitude error phi (truth = Exp(phi) * estimate) it is
  //   y = phi_z - m_z (m_x phi_x + m_y phi_y) / h^2,   h = horizontal field,
  // so a tilt error leaks in as tan(inclination) times itself; H carries that, and the
  // heading-only gain (see Correct) keeps the magnetometer from touching the tilt.
  Eigen::Matrix<double, 1, 1> y;
  y(0) = WrapAngle(std::atan2(mag_north_W_.y(), mag_north_W_.x()) - std::atan2(m_W.y(), m_W.x()));
  const double h2 = horizontal * horizontal;
  const Eigen::RowVector3d h_W(-m_W.z() * m_W.x() / h2, -m_W.z() * m_W.y() / h2, 1.0);
  Eigen::Matrix<double, 1, kN> H = Eigen::Matrix<double, 1, kN>::Zero();
  H.block<1, 3>(0, kTheta) = h_W * q_.toRotationMatrix();  // phi_W = R dtheta_B
  Eigen::Matrix<double, 1, 1> R;
  R(0) = Square(params_.mag_heading_sigma_rad);
  const UpdateStatus st = Correct<1>(y, H, R, params_.mag_gate_chi2, true);
  if (st == UpdateStatus::kAccepted) ++counters_.mag_accepted;
  if (st == UpdateStatus::kRejected) ++counters_.mag_rejected;
  return st;
}

UpdateStatus Eskf::UpdatePosition2d(const Eigen::Vector2d& p_W, const Eigen::Matrix2d& cov, msgs::TimeNs t_sample) {
  if (!initialized_ || !p_W.allFinite() || !cov.allFinite()) return UpdateStatus::kSkipped;
  KinematicState past;
  if (!StateAt(t_sample, &past)) return UpdateStatus::kSkipped;
  const Eigen::Matrix<double, 2, 1> y = p_W - past.p_W.head<2>();
  Eigen::Matrix<double, 2, kN> H = Eigen::Matrix<double, 2, kN>::Zero();
  H.block<2, 2>(0, kP).setIdentity();
  const Eigen::Matrix2d R = 0.5 * (cov + cov.transpose());
  const UpdateStatus st = Correct<2>(y, H, R, params_.position2d_gate_chi2);
  if (st == UpdateStatus::kAccepted) ++counters_.position2d_accepted;
  if (st == UpdateStatus::kRejected) ++counters_.position2d_rejected;
  return st;
}

UpdateStatus Eskf::ResetPosition2d(const Eigen::Vector2d& p_W, const Eigen::Matrix2d& cov, msgs::TimeNs t_sample) {
  if (!initialized_ || !p_W.allFinite() || !cov.allFinite()) return UpdateStatus::kSkipped;
  KinematicState past;
  if (!StateAt(t_sample, &past)) return UpdateStatus::kSkipped;
  const Vector3d dp(p_W.x() - past.p_W.x(), p_W.y() - past.p_W.y(), 0.0);
  p_ += dp;
  for (int i = kP; i < kP + 2; ++i) {
    P_.row(i).setZero();
    P_.col(i).setZero();
  }
  P_.block<2, 2>(kP, kP) = 0.5 * (cov + cov.transpose());
  history_.Shift(dp, Vector3d::Zero(), Quaterniond::Identity());
  ++counters_.position2d_resets;
  return UpdateStatus::kReset;
}

UpdateStatus Eskf::UpdateVelocity2d(const Eigen::Vector2d& v_W, const Eigen::Matrix2d& cov, msgs::TimeNs t_sample) {
  if (!initialized_ || !v_W.allFinite() || !cov.allFinite()) return UpdateStatus::kSkipped;
  KinematicState past;
  if (!StateAt(t_sample, &past)) return UpdateStatus::kSkipped;
  const Eigen::Matrix<double, 2, 1> y = v_W - past.v_W.head<2>();
  Eigen::Matrix<double, 2, kN> H = Eigen::Matrix<double, 2, kN>::Zero();
  H.block<2, 2>(0, kV).setIdentity();
  const Eigen::Matrix2d R = 0.5 * (cov + cov.transpose());
  const UpdateStatus st = Correct<2>(y, H, R, params_.velocity2d_gate_chi2);
  if (st == UpdateStatus::kAccepted) ++counters_.velocity2d_accepted;
  if (st == UpdateStatus::kRejected) ++counters_.velocity2d_rejected;
  return st;
}

UpdateStatus Eskf::UpdateYaw(double yaw_rad, double sigma_rad) { return UpdateYaw(yaw_rad, sigma_rad, t_); }

UpdateStatus Eskf::UpdateYaw(double yaw_rad, double sigma_rad, msgs::TimeNs t_sample) {
  if (!initialized_ || !(sigma_rad > 0.0) || !std::isfinite(yaw_rad)) return UpdateStatus::kSkipped;
  KinematicState past;
  if (!StateAt(t_sample, &past)) return UpdateStatus::kSkipped;
  // A world-z turn by e adds exactly e to the ZYX yaw.
  Eigen::Matrix<double, 1, 1> y;
  y(0) = WrapAngle(yaw_rad - YawOf(past.q_WB.toRotationMatrix()));
  Eigen::Matrix<double, 1, kN> H = Eigen::Matrix<double, 1, kN>::Zero();
  H.block<1, 3>(0, kTheta) = q_.toRotationMatrix().row(2);
  Eigen::Matrix<double, 1, 1> R;
  R(0) = sigma_rad * sigma_rad;
  const UpdateStatus st = Correct<1>(y, H, R, params_.yaw_gate_chi2);
  if (st == UpdateStatus::kAccepted) ++counters_.yaw_accepted;
  if (st == UpdateStatus::kRejected) ++counters_.yaw_rejected;
  return st;
}

UpdateStatus Eskf::UpdateZeroVelocity(double sigma_mps) {
  if (!initialized_ || !(sigma_mps > 0.0)) return UpdateStatus::kSkipped;
  const Eigen::Matrix<double, 3, 1> y = -v_;
  Eigen::Matrix<double, 3, kN> H = Eigen::Matrix<double, 3, kN>::Zero();
  H.block<3, 3>(0, kV).setIdentity();
  const Matrix3d R = sigma_mps * sigma_mps * Matrix3d::Identity();
  const UpdateStatus st = Correct<3>(y, H, R, std::numeric_limits<double>::infinity());
  if (st == UpdateStatus::kAccepted) ++counters_.zero_velocity_updates;
  return st;
}

double Eskf::HorizontalSigma() const {
  const double a = P_(kP, kP);
  const double d = P_(kP + 1, kP + 1);
  const double b = P_(kP, kP + 1);
  const double half_diff = 0.5 * (a - d);
  return std::sqrt(0.5 * (a + d) + std::sqrt(half_diff * half_diff + b * b));
}

msgs::NavEstimate Eskf::Estimate() const {
  msgs::NavEstimate e;
  e.t_sample = t_;
  if (!initialized_) return e;
  e.p_WB = p_;
  e.v_WB = v_;
  e.q_WB = q_;
  e.a_WB = q_ * (last_imu_.specific_force_B - b_a_) + g_W_;
  e.w_WB_B = last_imu_.w_WB_B - b_g_;
  e.position_valid = HorizontalSigma() <= params_.position_valid_sigma_m;
  return e;
}

}  // namespace boomerang::nav
