#include "rig/faults/fault_injector.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "rig/faults/fault_severity.h"

namespace boomerang::rig {

namespace {
std::size_t DelayDepth(double delay_s, double rate_hz) {
  return static_cast<std::size_t>(std::max(0.0, std::round(delay_s * rate_hz)));
}

double RateOf(FaultComponent c, const FaultRates& r) {
  switch (c) {
    case FaultComponent::kGyro:
    case FaultComponent::kAccel:
      return r.imu_hz;
    case FaultComponent::kMag:
      return r.mag_hz;
    case FaultComponent::kBaro:
      return r.baro_hz;
    case FaultComponent::kGps:
      return r.gps_hz;
    case FaultComponent::kRc:
      return r.rc_hz;
    case FaultComponent::kCamera:
      return r.camera_hz;
    case FaultComponent::kMotor:
    case FaultComponent::kLink:
      break;
  }
  return 0.0;
}

bool IsImu(FaultComponent c) { return c == FaultComponent::kGyro || c == FaultComponent::kAccel; }
}  // namespace

FaultInjector::FaultInjector(const std::vector<FaultParams>& faults, std::uint64_t seed, const FaultRates& rates) {
  faults_.reserve(faults.size());
  records_.reserve(faults.size());
  events_.reserve(2 * faults.size());
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const FaultParams& p = faults[i];
    Active a;
    a.p = p;
    if (a.p.name.empty()) a.p.name = DefaultFaultName(p.component, p.type, p.motor);
    a.index = i;
    a.size = FaultSize(p);
    a.noticeable = Noticeable(p.component);
    a.start = msgs::FromSeconds(p.start_s);
    a.end = std::isfinite(p.duration_s) ? a.start + msgs::FromSeconds(p.duration_s)
                                        : std::numeric_limits<msgs::TimeNs>::max();
    a.rng = Rng::Stream(seed, "fault." + std::to_string(i));
    if (p.type == FaultType::kDelay) {
      const std::size_t depth = DelayDepth(a.size, RateOf(p.component, rates));
      switch (p.component) {
        case FaultComponent::kGyro:
        case FaultComponent::kAccel:
          a.imu_delay = DelayRing<msgs::ImuSample>(depth);
          break;
        case FaultComponent::kMag:
          a.mag_delay = DelayRing<msgs::MagSample>(depth);
          break;
        case FaultComponent::kBaro:
          a.baro_delay = DelayRing<msgs::BaroSample>(depth);
          break;
        case FaultComponent::kGps:
          a.gps_delay = DelayRing<msgs::GpsFix>(depth);
          break;
        case FaultComponent::kRc:
          a.rc_delay = DelayRing<msgs::RcFrame>(depth);
          break;
        case FaultComponent::kCamera:
          a.frames.resize(depth + 1);
          break;
        case FaultComponent::kMotor:
        case FaultComponent::kLink:
          break;
      }
    }
    FaultRecord r;
    r.name = a.p.name;
    r.component = p.component;
    r.type = p.type;
    r.motor = p.motor;
    r.severity = p.severity;
    r.size = a.size;
    r.start_s = p.start_s;
    records_.push_back(r);
    faults_.push_back(std::move(a));
  }
  baseline_checks_.assign(faults_.size(), 0u);
  baseline_taken_.assign(faults_.size(), false);
}

void FaultInjector::Update(msgs::TimeNs t) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    Active& a = faults_[i];
    if (!a.on && !a.ended && t >= a.start) {
      a.on = true;
      records_[i].started = true;
      events_.push_back({t, a.p.name, "start"});
      // A motor or the link acts from its first instant.
      if (a.p.component == FaultComponent::kMotor || a.p.component == FaultComponent::kLink) Acted(a, t);
    }
    if (a.on && t >= a.end) {
      a.on = false;
      a.ended = true;
      records_[i].end_s = msgs::ToSeconds(t);
      events_.push_back({t, a.p.name, "end"});
    }
  }
}

Eigen::Vector3d FaultInjector::AxisMask(FaultAxis axis) {
  switch (axis) {
    case FaultAxis::kX:
      return Eigen::Vector3d::UnitX();
    case FaultAxis::kY:
      return Eigen::Vector3d::UnitY();
    case FaultAxis::kZ:
      return Eigen::Vector3d::UnitZ();
    case FaultAxis::kAll:
      break;
  }
  return Eigen::Vector3d::Ones();
}

void FaultInjector::Apply3(Active& a, Eigen::Vector3d* v, msgs::TimeNs t) {
  const Eigen::Vector3d mask = AxisMask(a.p.axis);
  switch (a.p.type) {
    case FaultType::kNoise:
      for (int k = 0; k < 3; ++k) {
        const double n = a.rng.Normal();  // drawn for every axis: the stream does not depend on the mask
        (*v)[k] += mask[k] * a.size * n;
      }
      return;
    case FaultType::kBias:
      *v += a.size * mask;
      return;
    case FaultType::kDrift:
      *v += a.size * msgs::ToSeconds(t - a.start) * mask;
      return;
    case FaultType::kScale:
      *v = v->cwiseProduct(Eigen::Vector3d::Ones() + a.size * mask);
      return;
    default:
      return;
  }
}

double FaultInjector::Additive(Active& a, double v, msgs::TimeNs t) {
  switch (a.p.type) {
    case FaultType::kNoise:
      return v + a.size * a.rng.Normal();
    case FaultType::kBias:
      return v + a.size;
    case FaultType::kDrift:
      return v + a.size * msgs::ToSeconds(t - a.start);
    case FaultType::kScale:
      return v * (1.0 + a.size);
    default:
      return v;
  }
}

bool FaultInjector::Drops(Active& a) { return a.rng.Uniform01() < a.size; }

bool FaultInjector::Withholds(Active& a, msgs::TimeNs t, bool counts) {
  const bool withheld =
      a.p.type == FaultType::kOff || (a.p.type == FaultType::kIntermittent && Drops(a));  // a draw only if intermittent
  if (withheld && counts) Acted(a, t);
  return withheld;
}

template <class Msg>
const Msg* FaultInjector::Delayed(Active& a, DelayRing<Msg>& ring, const Msg& m, bool counts) {
  const Msg* old = ring.Push(m);
  if (!old && counts) Acted(a, m.t_sample);
  return old;
}

void FaultInjector::Acted(const Active& a, msgs::TimeNs t) {
  FaultRecord& r = records_[a.index];
  if (r.effective_at_s < 0.0) r.effective_at_s = msgs::ToSeconds(t);
}

void FaultInjector::ActedIf(const Active& a, const Eigen::Vector3d& before, const Eigen::Vector3d& after,
                            msgs::TimeNs t) {
  if ((after - before).cwiseAbs().maxCoeff() > a.noticeable) Acted(a, t);
}

namespace {
// Replaces the masked axes of v with those of held.
void Hold(const Eigen::Vector3d& held, const Eigen::Vector3d& mask, Eigen::Vector3d* v) {
  for (int k = 0; k < 3; ++k) {
    if (mask[k] != 0.0) (*v)[k] = held[k];
  }
}
}  // namespace

bool FaultInjector::Imu(msgs::ImuSample* m) {
  for (Active& a : faults_) {
    if (!a.on || !IsImu(a.p.component)) continue;
    if (Withholds(a, m->t_sample)) return false;  // one chip, one message: the IMU stops
    const bool gyro = a.p.component == FaultComponent::kGyro;
    Eigen::Vector3d& v = gyro ? m->w_WB_B : m->specific_force_B;
    const Eigen::Vector3d before = v;
    switch (a.p.type) {
      case FaultType::kOff:
      case FaultType::kIntermittent:
        break;
      case FaultType::kStuck:
        if (!a.held) {
          a.imu_held = *m;
          a.held = true;
        }
        Hold(gyro ? a.imu_held.w_WB_B : a.imu_held.specific_force_B, AxisMask(a.p.axis), &v);
        Acted(a, m->t_sample);  // readings that repeat bit for bit: no working sensor's
        break;
      case FaultType::kDelay: {
        const msgs::ImuSample* old = Delayed(a, a.imu_delay, *m);
        if (!old) return false;
        v = gyro ? old->w_WB_B : old->specific_force_B;  // old data, stamped as it arrives
        break;
      }
      default:
        Apply3(a, &v, m->t_sample);
    }
    ActedIf(a, before, v, m->t_sample);
  }
  return true;
}

bool FaultInjector::Mag(msgs::MagSample* m) {
  for (Active& a : faults_) {
    if (!a.on || a.p.component != FaultComponent::kMag) continue;
    if (Withholds(a, m->t_sample)) return false;
    const Eigen::Vector3d before = m->field_B;
    switch (a.p.type) {
      case FaultType::kOff:
      case FaultType::kIntermittent:
        break;
      case FaultType::kStuck:
        if (!a.held) {
          a.mag_held = *m;
          a.held = true;
        }
        Hold(a.mag_held.field_B, AxisMask(a.p.axis), &m->field_B);
        Acted(a, m->t_sample);
        break;
      case FaultType::kDelay: {
        const msgs::MagSample* old = Delayed(a, a.mag_delay, *m);
        if (!old) return false;
        m->field_B = old->field_B;
        break;
      }
      default:
        Apply3(a, &m->field_B, m->t_sample);
    }
    ActedIf(a, before, m->field_B, m->t_sample);
  }
  return true;
}

bool FaultInjector::Baro(msgs::BaroSample* m) {
  for (Active& a : faults_) {
    if (!a.on || a.p.component != FaultComponent::kBaro) continue;
    if (Withholds(a, m->t_sample)) return false;
    const double before = static_cast<double>(m->pressure_pa);
    switch (a.p.type) {
      case FaultType::kOff:
      case FaultType::kIntermittent:
        break;
      case FaultType::kStuck:
        if (!a.held) {
          a.baro_held = *m;
          a.held = true;
        }
        m->pressure_pa = a.baro_held.pressure_pa;
        Acted(a, m->t_sample);
        break;
      case FaultType::kDelay: {
        const msgs::BaroSample* old = Delayed(a, a.baro_delay, *m);
        if (!old) return false;
        m->pressure_pa = old->pressure_pa;
        break;
      }
      default: {
        const double p = Additive(a, static_cast<double>(m->pressure_pa), m->t_sample);
        // The message's unsigned Pa (Table 3), clamped to what it can hold.
        m->pressure_pa = static_cast<std::uint32_t>(std::clamp(std::round(p), 0.0, 4294967295.0));
      }
    }
    if (std::abs(static_cast<double>(m->pressure_pa) - before) > a.noticeable) Acted(a, m->t_sample);
  }
  return true;
}

bool FaultInjector::Gps(msgs::GpsFix* m) {
  for (Active& a : faults_) {
    if (!a.on || a.p.component != FaultComponent::kGps) continue;
    // Withholding a message without a fix (a jammed receiver's) changes nothing.
    if (Withholds(a, m->t_sample, m->has_fix)) return false;
    const msgs::GpsFix before = *m;
    switch (a.p.type) {
      case FaultType::kOff:
      case FaultType::kIntermittent:
        break;
      case FaultType::kStuck:
        if (!a.held && m->has_fix) {
          a.gps_held = *m;
          a.held = true;
        }
        if (a.held) {
          const msgs::TimeNs t = m->t_sample;
          const Eigen::Vector3d mask = AxisMask(a.p.axis);
          Hold(a.gps_held.p_W, mask, &m->p_W);
          Hold(a.gps_held.v_W, mask, &m->v_W);
          m->has_fix = true;
          m->t_sample = t;
          Acted(a, t);
        }
        break;
      case FaultType::kDelay: {
        const msgs::GpsFix* old = Delayed(a, a.gps_delay, *m, m->has_fix);
        if (!old) return false;
        const msgs::TimeNs t = m->t_sample;
        *m = *old;
        m->t_sample = t;
        break;
      }
      default:
        if (m->has_fix) Apply3(a, &m->p_W, m->t_sample);
    }
    if (m->has_fix != before.has_fix) {
      Acted(a, m->t_sample);
    } else if (m->has_fix) {
      ActedIf(a, before.p_W, m->p_W, m->t_sample);
    }
  }
  return true;
}

bool FaultInjector::Rc(msgs::RcFrame* m) {
  for (Active& a : faults_) {
    if (!a.on || a.p.component != FaultComponent::kRc) continue;
    const msgs::RcFrame before = *m;
    switch (a.p.type) {
      case FaultType::kOff:
        // The receiver's own failsafe output: it says the link is gone.
        m->link_ok = false;
        m->return_home_switch = false;
        break;
      case FaultType::kIntermittent:
        if (Withholds(a, m->t_sample)) return false;
        break;
      case FaultType::kDelay: {
        const msgs::RcFrame* old = Delayed(a, a.rc_delay, *m);
        if (!old) return false;
        const msgs::TimeNs t = m->t_sample;
        *m = *old;
        m->t_sample = t;
        break;
      }
      default:
        break;
    }
    if (m->link_ok != before.link_ok || m->return_home_switch != before.return_home_switch) Acted(a, m->t_sample);
  }
  return true;
}

bool FaultInjector::CameraTakes(msgs::TimeNs t) {
  bool takes = true;
  for (Active& a : faults_) {
    if (!a.on || a.p.component != FaultComponent::kCamera) continue;
    bool skips = a.p.type == FaultType::kOff;
    if (a.p.type == FaultType::kIntermittent && Drops(a)) skips = true;
    if (skips) {
      Acted(a, t);
      takes = false;
    }
  }
  return takes;
}

bool FaultInjector::Frame(Active& a, const cv::Mat& in, cv::Mat* out) {
  cv::Mat& dst = scratch_[scratch_next_];
  scratch_next_ ^= 1;
  switch (a.p.type) {
    case FaultType::kDark:
    case FaultType::kOverexposed:
      in.convertTo(dst, -1, a.size, 0.0);  // saturating: overexposed clips white
      break;
    case FaultType::kFog:
      if (a.size <= 0.0) {
        in.copyTo(dst);
      } else {
        cv::GaussianBlur(in, dst, cv::Size(0, 0), a.size);
      }
      break;
    case FaultType::kNoise: {
      cv::Mat noise(in.size(), CV_16SC(in.channels()));
      cv::RNG r(a.rng.NextU64());
      r.fill(noise, cv::RNG::NORMAL, 0.0, a.size);
      cv::Mat wide;
      in.convertTo(wide, CV_16S);
      wide += noise;
      wide.convertTo(dst, CV_8U);
      break;
    }
    case FaultType::kFrozen:
      if (a.frames.empty()) a.frames.push_back(in.clone());
      *out = a.frames.front();
      return true;
    case FaultType::kDelay: {
      in.copyTo(a.frames[a.frame_next]);
      a.frame_next = (a.frame_next + 1) % a.frames.size();
      if (a.frame_count < a.frames.size()) ++a.frame_count;
      if (a.frame_count < a.frames.size()) return false;
      *out = a.frames[a.frame_next];
      return true;
    }
    default:
      *out = in;
      return true;
  }
  *out = dst;
  return true;
}

bool FaultInjector::Image(const msgs::Image& in, msgs::Image* out) {
  *out = in;
  for (Active& a : faults_) {
    if (!a.on || a.p.component != FaultComponent::kCamera) continue;
    if (a.p.type == FaultType::kOff || a.p.type == FaultType::kIntermittent) continue;  // CameraTakes
    cv::Mat next;
    Acted(a, in.t_sample);  // every other type alters or withholds the frame
    if (!Frame(a, out->pixels, &next)) return false;
    out->pixels = next;
  }
  return true;
}

double FaultInjector::MotorFactor(int motor) const {
  double k = 1.0;
  for (const Active& a : faults_) {
    if (!a.on || a.p.component != FaultComponent::kMotor || a.p.motor != motor) continue;
    k *= a.p.type == FaultType::kOff ? 0.0 : 1.0 - a.size;
  }
  return k;
}

bool FaultInjector::LinkDown() const {
  for (const Active& a : faults_) {
    if (a.on && a.p.component == FaultComponent::kLink && a.p.type == FaultType::kOff) return true;
  }
  return false;
}

bool FaultInjector::LinkDrops() {
  bool drops = false;
  for (Active& a : faults_) {
    if (a.on && a.p.component == FaultComponent::kLink && a.p.type == FaultType::kIntermittent && Drops(a)) {
      drops = true;
    }
  }
  return drops;
}

double FaultInjector::LinkDelay_s() const {
  double d = 0.0;
  for (const Active& a : faults_) {
    if (a.on && a.p.component == FaultComponent::kLink && a.p.type == FaultType::kDelay) d += a.size;
  }
  return d;
}

void FaultInjector::ObserveNav(msgs::TimeNs t, std::uint32_t checks, const char* failsafe) {
  for (std::size_t i = 0; i < faults_.size(); ++i) {
    FaultRecord& r = records_[i];
    if (!r.started || r.effective_at_s < 0.0 || r.detected_at_s >= 0.0) continue;
    if (!baseline_taken_[i]) {
      // What the nav already flagged when the fault took effect is not a sign of it.
      baseline_taken_[i] = true;
      baseline_checks_[i] = checks;
    }
    const std::uint32_t fresh = checks & ~baseline_checks_[i];
    if (fresh != 0) {
      r.detected_at_s = msgs::ToSeconds(t);
      r.detected_by = "nav health: " + msgs::NavCheckNames(fresh);
    } else if (failsafe && *failsafe) {
      r.detected_at_s = msgs::ToSeconds(t);
      r.detected_by = std::string("failsafe: ") + failsafe;
    }
    baseline_checks_[i] &= checks;  // a check that cleared and comes back is fresh
  }
}

}  // namespace boomerang::rig
