// Differential-drive kinematics, command limits and exact unicycle integration.
#pragma once

#include <limits>
#include <string>
#include <tuple>
#include <vector>

#include "vofleet/fields.hpp"
#include "vofleet/types.hpp"

namespace vofleet {

/// Angular speeds of the two wheels (rad/s), positive driving forwards.
struct WheelSpeeds {
  double left = 0.0;   ///< rad/s
  double right = 0.0;  ///< rad/s
};

/// Geometry and limits of a differential-drive robot. Defaults are the paper's Table I
/// (track width 0.5 m, v_max 0.5 m/s, w_max 1 rad/s) where it gives one.
struct DiffDriveParams {
  double wheel_radius_m = 0.1;
  double track_width_m = 0.5;
  double v_max_mps = 0.5;
  double v_min_mps = 0.0;
  double w_max_radps = 1.0;
  double wheel_speed_max_radps = std::numeric_limits<double>::infinity();
  double accel_max_mps2 = std::numeric_limits<double>::infinity();
  double angular_accel_max_radps2 = std::numeric_limits<double>::infinity();

  static constexpr auto fields() {
    using P = DiffDriveParams;
    return std::make_tuple(
        field("wheel_radius_m", &P::wheel_radius_m, "m", Check::positive, "wheel radius R of eq (1), (2)")
            .with_file_limit(radius_file_limit_m),
        field("track_width_m", &P::track_width_m, "m", Check::positive,
              "track width L of eq (1), (2), the paper's 'wheelbase'")
            .with_file_limit(radius_file_limit_m),
        field("v_max_mps", &P::v_max_mps, "m/s", Check::positive, "largest forward speed"),
        field("v_min_mps", &P::v_min_mps, "m/s", Check::non_positive,
              "most negative speed (reverse); 0 = never reverses"),
        field("w_max_radps", &P::w_max_radps, "rad/s", Check::positive, "largest |w|"),
        field("wheel_speed_max_radps", &P::wheel_speed_max_radps, "rad/s", Check::positive_or_inf,
              "largest |wheel speed|, a limit beyond those of v and w")
            .with_file_limit(1e4),
        // The planner samples the dynamic window, every executed command goes through
        // apply_limits, and the simulation checks the executed changes (AccelerationStats).
        field("accel_max_mps2", &P::accel_max_mps2, "m/s^2", Check::positive_or_inf, "largest |dv/dt|"),
        field("angular_accel_max_radps2", &P::angular_accel_max_radps2, "rad/s^2", Check::positive_or_inf,
              "largest |dw/dt|"));
  }

  /// Throws ConfigError naming `prefix.field` when a value is out of range.
  void validate(const std::string& prefix = "drive") const;
  bool has_acceleration_limits() const;
};

/// eq (1): v = R/2 (wR + wL), w = R/L (wR - wL).
Twist forward_kinematics(const WheelSpeeds& wheels, const DiffDriveParams& params);

/// eq (2), corrected: wL = (v - w L/2) / R, wR = (v + w L/2) / R.
WheelSpeeds inverse_kinematics(const Twist& twist, const DiffDriveParams& params);

/// Scales (v, w) down by one common factor until v, w and both wheel speeds are within
/// their limits, so that the curvature w / v is kept. A reverse command on a robot that
/// cannot reverse (v_min = 0) keeps its w and loses its v (it turns in place).
/// Non-finite input gives a stop.
Twist clamp_to_limits(const Twist& command, const DiffDriveParams& params);

/// The window of commands reachable from `current` within `dt_s` under the acceleration
/// limits, intersected with the speed limits.
struct VelocityWindow {
  double v_lo = 0.0, v_hi = 0.0;  ///< m/s
  double w_lo = 0.0, w_hi = 0.0;  ///< rad/s
  bool contains(const Twist& t, double eps = 1e-9) const {
    return t.v >= v_lo - eps && t.v <= v_hi + eps && t.w >= w_lo - eps && t.w <= w_hi + eps;
  }
};
VelocityWindow dynamic_window(const Twist& current, double dt_s, const DiffDriveParams& params);

/// Clamps to the speed and wheel limits (clamp_to_limits), then to the acceleration
/// window around `current`: what the robot can actually execute over the next step.
Twist apply_limits(const Twist& command, const Twist& current, double dt_s,
                   const DiffDriveParams& params);

/// The accelerations a robot actually executed, one command change at a time: the check that
/// the acceleration limits were respected. A step's rates are |v1 - v0| / dt (m/s^2) and
/// |w1 - w0| / dt (rad/s^2); a step is over the limit when either rate exceeds its limit by
/// more than kAccelerationTolerance (rounding of the window's bounds). Without limits (+inf)
/// no step is over.
struct AccelerationStats {
  static constexpr double kAccelerationTolerance = 1e-9;  ///< m/s^2 and rad/s^2
  double max_linear_mps2 = 0.0;    ///< largest |dv/dt| seen
  double max_angular_radps2 = 0.0; ///< largest |dw/dt| seen
  int steps_over_limit = 0;        ///< steps whose change exceeded a limit
  int steps = 0;                   ///< steps seen

  /// Adds the step from `previous` to `next` over `dt_s` (> 0; other dt are ignored).
  void add(const Twist& previous, const Twist& next, double dt_s, const DiffDriveParams& params);
};

/// AccelerationStats of a recorded command series (v[k], w[k] executed during step k, every
/// step dt_s long), starting from `initial` (the command before v[0], w[0]). v and w must
/// have the same length (the shorter one decides).
AccelerationStats acceleration_stats(const std::vector<double>& v, const std::vector<double>& w,
                                     double dt_s, const DiffDriveParams& params,
                                     const Twist& initial = {});

/// Exact integration of the unicycle over `dt_s` with a constant command: the robot moves
/// along a circular arc of radius v / w (a straight line when w is about zero).
Pose2 integrate(const Pose2& pose, const Twist& twist, double dt_s);

/// Displacement (m) in the robot's own frame (x forwards, y left) after driving `twist`
/// for `t_s` from the origin: (v/w sin(w t), v/w (1 - cos(w t))), or (v t, 0) when w = 0.
Vec2 arc_displacement(const Twist& twist, double t_s);

}  // namespace vofleet
