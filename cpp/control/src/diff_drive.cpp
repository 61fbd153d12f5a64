#include "vofleet/diff_drive.hpp"

#include <algorithm>
#include <utility>
#include <cmath>

#include "vofleet/error.hpp"

namespace vofleet {

void DiffDriveParams::validate(const std::string& prefix) const { check_fields(*this, prefix); }

bool DiffDriveParams::has_acceleration_limits() const {
  return std::isfinite(accel_max_mps2) || std::isfinite(angular_accel_max_radps2);
}

Twist forward_kinematics(const WheelSpeeds& wheels, const DiffDriveParams& p) {
  // eq (1)
  return {p.wheel_radius_m / 2.0 * (wheels.right + wheels.left),
          p.wheel_radius_m / p.track_width_m * (wheels.right - wheels.left)};
}

WheelSpeeds inverse_kinematics(const Twist& t, const DiffDriveParams& p) {
  // eq (2), corrected: the printed "wL" inside the bracket is w * L.
  const double half_track = p.track_width_m / 2.0;
  return {(t.v - t.w * half_track) / p.wheel_radius_m, (t.v + t.w * half_track) / p.wheel_radius_m};
}

Twist clamp_to_limits(const Twist& command, const DiffDriveParams& p) {
  if (!is_finite(command)) return {};
  Twist t = command;
  if (t.v < p.v_min_mps && p.v_min_mps == 0.0) t.v = 0.0;  // cannot reverse: turn in place
  double scale = 1.0;
  if (t.v > p.v_max_mps) scale = std::min(scale, p.v_max_mps / t.v);
  if (t.v < p.v_min_mps) scale = std::min(scale, p.v_min_mps / t.v);
  if (std::abs(t.w) > p.w_max_radps) scale = std::min(scale, p.w_max_radps / std::abs(t.w));
  const WheelSpeeds wheels = inverse_kinematics(t, p);
  const double fastest = std::max(std::abs(wheels.left), std::abs(wheels.right));
  if (fastest > p.wheel_speed_max_radps) scale = std::min(scale, p.wheel_speed_max_radps / fastest);
  // One common factor keeps the curvature w / v.
  return {t.v * scale, t.w * scale};
}

VelocityWindow dynamic_window(const Twist& current, double dt_s, const DiffDriveParams& p) {
  VelocityWindow win{p.v_min_mps, p.v_max_mps, -p.w_max_radps, p.w_max_radps};
  if (!(dt_s > 0.0) || !is_finite(current)) return win;
  if (std::isfinite(p.accel_max_mps2)) {
    const double dv = p.accel_max_mps2 * dt_s;
    const double c = std::clamp(current.v, p.v_min_mps, p.v_max_mps);
    win.v_lo = std::max(win.v_lo, c - dv);
    win.v_hi = std::min(win.v_hi, c + dv);
  }
  if (std::isfinite(p.angular_accel_max_radps2)) {
    const double dw = p.angular_accel_max_radps2 * dt_s;
    const double c = std::clamp(current.w, -p.w_max_radps, p.w_max_radps);
    win.w_lo = std::max(win.w_lo, c - dw);
    win.w_hi = std::min(win.w_hi, c + dw);
  }
  return win;
}

Twist apply_limits(const Twist& command, const Twist& current, double dt_s,
                   const DiffDriveParams& p) {
  Twist t = clamp_to_limits(command, p);
  if (!p.has_acceleration_limits()) return t;
  const VelocityWindow win = dynamic_window(current, dt_s, p);
  t.v = std::clamp(t.v, win.v_lo, win.v_hi);
  t.w = std::clamp(t.w, win.w_lo, win.w_hi);
  if (!std::isfinite(p.wheel_speed_max_radps)) return t;
  // Clamping each axis to the window can push a wheel past its limit. Back off along the line
  // towards the current command, which is inside the window (convex) and, when it was itself
  // executable, inside the wheel limits: the largest step s in [0, 1] that keeps both wheels.
  const Twist from{std::clamp(current.v, win.v_lo, win.v_hi), std::clamp(current.w, win.w_lo, win.w_hi)};
  const WheelSpeeds a = inverse_kinematics(from, p), b = inverse_kinematics(t, p);
  const double limit = p.wheel_speed_max_radps;
  double s = 1.0;
  for (const auto& [w0, w1] : {std::pair<double, double>{a.left, b.left}, {a.right, b.right}}) {
    if (std::abs(w1) <= limit) continue;
    const double bound = w1 > 0.0 ? limit : -limit;
    const double step = w1 - w0;
    s = std::min(s, std::abs(step) > 0.0 ? std::max(0.0, (bound - w0) / step) : 0.0);
  }
  if (s >= 1.0) return t;
  return {from.v + s * (t.v - from.v), from.w + s * (t.w - from.w)};
}

void AccelerationStats::add(const Twist& previous, const Twist& next, double dt_s,
                            const DiffDriveParams& p) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) return;
  const double linear = std::abs(next.v - previous.v) / dt_s;
  const double angular = std::abs(next.w - previous.w) / dt_s;
  max_linear_mps2 = std::max(max_linear_mps2, linear);
  max_angular_radps2 = std::max(max_angular_radps2, angular);
  // A non-finite rate (a non-finite command) is over any limit; NaN compares false, hence !<=.
  const bool over = !(linear <= p.accel_max_mps2 + kAccelerationTolerance) ||
                    !(angular <= p.angular_accel_max_radps2 + kAccelerationTolerance);
  steps_over_limit += over ? 1 : 0;
  ++steps;
}

AccelerationStats acceleration_stats(const std::vector<double>& v, const std::vector<double>& w,
                                     double dt_s, const DiffDriveParams& p, const Twist& initial) {
  AccelerationStats stats;
  Twist previous = initial;
  for (std::size_t k = 0; k < std::min(v.size(), w.size()); ++k) {
    const Twist next{v[k], w[k]};
    stats.add(previous, next, dt_s, p);
    previous = next;
  }
  return stats;
}

Vec2 arc_displacement(const Twist& t, double time_s) {
  // (v/w sin(wt), v/w (1 - cos(wt))) written as s * (sin(a) / a, (1 - cos(a)) / a) with the
  // arc length s = v t and the turn a = w t, so that a small w neither divides by zero nor
  // cancels catastrophically; below |a| = 1e-3 the Taylor series is exact to 1e-16.
  const double s = t.v * time_s;
  const double a = t.w * time_s;
  if (std::abs(a) < 1e-3) {
    const double a2 = a * a;
    return {s * (1.0 - a2 / 6.0 + a2 * a2 / 120.0), s * a * (0.5 - a2 / 24.0 + a2 * a2 / 720.0)};
  }
  const double half = std::sin(0.5 * a);
  return {s * std::sin(a) / a, s * 2.0 * half * half / a};
}

Pose2 integrate(const Pose2& pose, const Twist& twist, double dt_s) {
  const Vec2 local = arc_displacement(twist, dt_s);
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  return {pose.x + c * local.x() - s * local.y(), pose.y + s * local.x() + c * local.y(),
          wrap_angle(pose.theta + twist.w * dt_s)};
}

}  // namespace vofleet
