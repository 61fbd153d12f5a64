// Shared helpers of the C++ tests. Everything here is written from the equations and the
// header contracts alone, never by calling the library's own implementation, so that the
// tests check the library independently (a brute-force rollout instead of the planner's
// cones, the closed-form arc instead of `integrate`, distances computed here).
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "vofleet/diff_drive.hpp"
#include "vofleet/geometry.hpp"
#include "vofleet/types.hpp"
#include "vofleet/vo_planner.hpp"

namespace vofleet_test {

using vofleet::DiffDriveParams;
using vofleet::Pose2;
using vofleet::StaticObstacle;
using vofleet::Twist;
using vofleet::Vec2;

constexpr double kPi = 3.14159265358979323846;

/// Angle difference wrapped to (-pi, pi], written here so that tests do not depend on
/// vofleet::wrap_angle when they check headings.
inline double angle_diff(double a, double b) {
  double d = std::fmod(a - b, 2.0 * kPi);
  if (d > kPi) d -= 2.0 * kPi;
  if (d <= -kPi) d += 2.0 * kPi;
  return d;
}

/// Position (world frame) of a unicycle that starts at `pose` and holds `twist` for `t_s`,
/// from the closed-form circle (a straight line when w t is about zero).
inline Vec2 arc_position(const Pose2& pose, const Twist& twist, double t_s) {
  const double wt = twist.w * t_s;
  double forward = 0.0;
  double left = 0.0;
  if (std::abs(wt) < 1e-7) {
    // Series of sin(w t) / w and (1 - cos(w t)) / w: exact to double precision here.
    forward = twist.v * t_s * (1.0 - wt * wt / 6.0);
    left = twist.v * t_s * (wt / 2.0);
  } else {
    // 1 - cos(x) = 2 sin^2(x / 2), without the cancellation of the subtraction.
    const double half = std::sin(wt / 2.0);
    forward = twist.v / twist.w * std::sin(wt);
    left = twist.v / twist.w * 2.0 * half * half;
  }
  const double c = std::cos(pose.theta);
  const double s = std::sin(pose.theta);
  return {pose.x + c * forward - s * left, pose.y + s * forward + c * left};
}

/// Wheel speeds from eq (2) (corrected), written here independently of the library.
inline void wheel_speeds(const Twist& t, const DiffDriveParams& p, double& left, double& right) {
  left = (t.v - t.w * p.track_width_m / 2.0) / p.wheel_radius_m;
  right = (t.v + t.w * p.track_width_m / 2.0) / p.wheel_radius_m;
}

/// Empty when `t` is within the speed, turn-rate and wheel-speed limits of `p`, else a
/// description of the violated limit.
inline std::string limit_violation(const Twist& t, const DiffDriveParams& p, double eps = 1e-9) {
  std::ostringstream out;
  if (!std::isfinite(t.v) || !std::isfinite(t.w)) {
    out << "non-finite command (" << t.v << ", " << t.w << ")";
    return out.str();
  }
  if (t.v > p.v_max_mps + eps) out << "v " << t.v << " > v_max " << p.v_max_mps << "; ";
  if (t.v < p.v_min_mps - eps) out << "v " << t.v << " < v_min " << p.v_min_mps << "; ";
  if (std::abs(t.w) > p.w_max_radps + eps)
    out << "|w| " << std::abs(t.w) << " > w_max " << p.w_max_radps << "; ";
  double wl = 0.0;
  double wr = 0.0;
  wheel_speeds(t, p, wl, wr);
  const double wheel_eps = eps * std::max(1.0, p.wheel_speed_max_radps);
  if (std::abs(wl) > p.wheel_speed_max_radps + wheel_eps || std::abs(wr) > p.wheel_speed_max_radps + wheel_eps)
    out << "wheel speeds (" << wl << ", " << wr << ") exceed " << p.wheel_speed_max_radps << "; ";
  return out.str();
}

/// Distance from p to the segment [a, b].
inline double seg_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double u = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  u = std::clamp(u, 0.0, 1.0);
  return (a + u * ab - p).norm();
}

/// Distance from p to a convex polygon given in either orientation (0 inside).
inline double convex_distance(const std::vector<Vec2>& vertices, const Vec2& p) {
  const std::size_t n = vertices.size();
  bool all_left = true;
  bool all_right = true;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = vertices[i];
    const Vec2& b = vertices[(i + 1) % n];
    const double cross = (b.x() - a.x()) * (p.y() - a.y()) - (b.y() - a.y()) * (p.x() - a.x());
    if (cross < 0.0) all_left = false;
    if (cross > 0.0) all_right = false;
    best = std::min(best, seg_distance(p, a, b));
  }
  return (all_left || all_right) ? 0.0 : best;
}

/// Distance from p to the rectangle of the given centre, size and yaw (0 inside).
inline double box_distance(const Vec2& center, double length, double width, double yaw,
                           const Vec2& p) {
  const Vec2 d = p - center;
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const double lx = c * d.x() + s * d.y();
  const double ly = -s * d.x() + c * d.y();
  const double ex = std::max(0.0, std::abs(lx) - length / 2.0);
  const double ey = std::max(0.0, std::abs(ly) - width / 2.0);
  return std::hypot(ex, ey);
}

/// Distance from p to a static obstacle, from the obstacle's own parameters.
inline double obstacle_distance(const StaticObstacle& o, const Vec2& p) {
  switch (o.kind) {
    case StaticObstacle::Kind::circle:
      return std::max(0.0, (p - o.circle.center).norm() - o.circle.radius_m);
    case StaticObstacle::Kind::box:
      return box_distance(o.box_center, o.box_length_m, o.box_width_m, o.box_yaw_rad, p);
    case StaticObstacle::Kind::polygon:
      return convex_distance(o.polygon.vertices, p);
  }
  return 0.0;
}

/// The corners of a static obstacle that is a box or a polygon, from its own parameters (a box's
/// from its centre, size and yaw).
inline std::vector<Vec2> obstacle_corners(const StaticObstacle& o) {
  if (o.kind != StaticObstacle::Kind::box) return o.polygon.vertices;
  const double c = std::cos(o.box_yaw_rad), s = std::sin(o.box_yaw_rad);
  const double hl = o.box_length_m / 2.0, hw = o.box_width_m / 2.0;
  std::vector<Vec2> corners;
  for (const auto& [x, y] : {std::pair<double, double>{hl, hw}, {-hl, hw}, {-hl, -hw}, {hl, -hw}}) {
    corners.push_back(o.box_center + Vec2{c * x - s * y, s * x + c * y});
  }
  return corners;
}

/// Distance from the segment [a, b] to a static obstacle (0 when it touches or enters it), written
/// apart from vofleet::segment_obstacle_distance so that the tests check against it: for a
/// convex polygon, 0 when an end lies inside or the segment crosses an edge, else the least of the
/// ends' distances to the polygon and the corners' distances to the segment.
inline double segment_obstacle_distance(const StaticObstacle& o, const Vec2& a, const Vec2& b) {
  if (o.kind == StaticObstacle::Kind::circle) {
    return std::max(0.0, seg_distance(o.circle.center, a, b) - o.circle.radius_m);
  }
  const std::vector<Vec2> corners = obstacle_corners(o);
  auto cross = [](const Vec2& p, const Vec2& q, const Vec2& r) {
    return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
  };
  double best = std::min(convex_distance(corners, a), convex_distance(corners, b));
  if (best <= 0.0) return 0.0;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Vec2& p = corners[i];
    const Vec2& q = corners[(i + 1) % corners.size()];
    const bool crosses = cross(a, b, p) * cross(a, b, q) < 0.0 && cross(p, q, a) * cross(p, q, b) < 0.0;
    if (crosses) return 0.0;
    best = std::min(best, seg_distance(p, a, b));
  }
  return best;
}

/// Result of the brute-force safety check of one command.
struct RolloutCheck {
  bool safe = true;
  std::string detail;  ///< what went wrong, when not safe
};

/// Rolls the robot's actual arc out with `command` held constant and checks every moving
/// disc (over `horizon_s`) and static obstacle (over `static_horizon_s`): the distance stays
/// at least the sum of radii plus `margin` minus `tolerance`. Obstacles that are already
/// within that distance at t = 0 are skipped (the planner may only move away from them).
inline RolloutCheck check_rollout(const Pose2& pose, double robot_radius, const Twist& command,
                                  const std::vector<vofleet::MovingDisc>& moving,
                                  const std::vector<StaticObstacle>& statics, double horizon_s,
                                  double static_horizon_s, double margin, double tolerance,
                                  int steps = 400) {
  RolloutCheck result;
  std::ostringstream out;
  for (std::size_t i = 0; i < moving.size(); ++i) {
    const auto& d = moving[i];
    // Inside the margin at t = 0 the command may stay there, but must not come into contact;
    // a disc in contact already is skipped.
    const double contact = robot_radius + d.radius_m;
    const double start = (pose.position() - d.position).norm();
    if (start < contact) continue;
    const double need = start < contact + margin ? contact : contact + margin;
    for (int k = 0; k <= steps; ++k) {
      const double t = horizon_s * k / steps;
      const Vec2 p = arc_position(pose, command, t);
      const Vec2 q = d.position + t * d.velocity;
      const double dist = (p - q).norm();
      if (dist < need - tolerance) {
        result.safe = false;
        out << "moving disc " << i << " at t=" << t << ": distance " << dist << " < " << need
            << " (short by " << need - dist << "); ";
        break;
      }
    }
  }
  for (std::size_t i = 0; i < statics.size(); ++i) {
    const auto& o = statics[i];
    const double start = obstacle_distance(o, pose.position());
    if (start < robot_radius) continue;  // in contact at t = 0
    const double need = start < robot_radius + margin ? robot_radius : robot_radius + margin;
    for (int k = 0; k <= steps; ++k) {
      const double t = static_horizon_s * k / steps;
      const Vec2 p = arc_position(pose, command, t);
      const double dist = obstacle_distance(o, p);
      if (dist < need - tolerance) {
        result.safe = false;
        out << "static obstacle " << i << " (kind " << static_cast<int>(o.kind) << ") at t=" << t
            << ": distance " << dist << " < " << need << " (short by " << need - dist << "); ";
        break;
      }
    }
  }
  result.detail = out.str();
  return result;
}

/// VoParams::neighbours_may_stop, checked on the exact arc: over one control period the command
/// keeps out of contact with every moving disc held where it is now (a disc in contact already is
/// skipped, as in check_rollout: only the chord is held to "no closer than now" there).
inline RolloutCheck check_against_stopped(const Pose2& pose, double robot_radius, const Twist& command,
                                          const std::vector<vofleet::MovingDisc>& moving, double dt_s,
                                          double tolerance) {
  std::vector<vofleet::MovingDisc> held = moving;
  for (auto& d : held) d.velocity = Vec2::Zero();
  return check_rollout(pose, robot_radius, command, held, {}, dt_s, dt_s, 0.0, tolerance, 100);
}

/// True when some moving disc lies within (reach_mps + its speed) dt_s of contact with the
/// robot: the only ones the planner's tests over one control period (neighbours_may_stop, and
/// passive safety's "within reach of a disc moving on") can flag, reach_mps being twice the
/// robot's fastest speed in the window.
inline bool disc_within_reach(const Pose2& pose, double robot_radius,
                              const std::vector<vofleet::MovingDisc>& moving, double reach_mps, double dt_s) {
  for (const auto& d : moving) {
    const double gap = (pose.position() - d.position).norm() - robot_radius - d.radius_m;
    if (gap <= (reach_mps + d.velocity.norm()) * dt_s) return true;
  }
  return false;
}

inline std::string describe(const Pose2& p) {
  std::ostringstream out;
  out << "pose(" << p.x << ", " << p.y << ", " << p.theta << ")";
  return out.str();
}

inline std::string describe(const Twist& t) {
  std::ostringstream out;
  out << "twist(" << t.v << ", " << t.w << ")";
  return out.str();
}

}  // namespace vofleet_test
