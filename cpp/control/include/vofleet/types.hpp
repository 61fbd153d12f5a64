// Plain value types shared by every part of the core.
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace vofleet {

/// A point or a velocity in the world plane (m or m/s).
using Vec2 = Eigen::Vector2d;

/// Pose of a robot in the world frame: position in m, heading in rad
/// (counter-clockwise from +x, REP 103).
struct Pose2 {
  double x = 0.0;      ///< m
  double y = 0.0;      ///< m
  double theta = 0.0;  ///< rad

  Vec2 position() const { return {x, y}; }
  Vec2 heading() const { return {std::cos(theta), std::sin(theta)}; }
};

/// A unicycle command: linear velocity v along the heading and angular velocity w.
struct Twist {
  double v = 0.0;  ///< m/s, positive forwards
  double w = 0.0;  ///< rad/s, positive counter-clockwise
};

/// Wraps an angle to (-pi, pi].
double wrap_angle(double angle_rad);

inline bool is_finite(double value) { return std::isfinite(value); }
inline bool is_finite(const Vec2& v) { return std::isfinite(v.x()) && std::isfinite(v.y()); }
inline bool is_finite(const Pose2& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.theta);
}
inline bool is_finite(const Twist& t) { return std::isfinite(t.v) && std::isfinite(t.w); }

/// The velocity vector (m/s) of a unicycle at pose `pose` driving with `twist`.
inline Vec2 velocity_vector(const Pose2& pose, const Twist& twist) {
  return twist.v * pose.heading();
}

}  // namespace vofleet
