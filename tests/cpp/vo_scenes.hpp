// Seeded random scenes for the planner's tests (test_vo_planner.cpp, test_vo_planner_search.cpp):
// a robot, its preferred command and target, moving discs and static obstacles round it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <ostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/geometry.hpp"
#include "vofleet/vo_planner.hpp"

// Readable gtest messages for the library's enums (found by argument-dependent lookup).
namespace vofleet {
inline void PrintTo(PlanStatus value, std::ostream* os) { *os << to_string(value); }
}  // namespace vofleet

namespace vofleet_test {

using vofleet::DiffDriveParams;
using vofleet::MovingDisc;
using vofleet::PlannerRobot;
using vofleet::PlanResult;
using vofleet::Pose2;
using vofleet::StaticObstacle;
using vofleet::Twist;
using vofleet::Vec2;
using vofleet::VoParams;

inline int property_cases(int fallback) {
  if (const char* env = std::getenv("VOFLEET_PROPERTY_CASES")) {
    const int n = std::atoi(env);
    if (n > 0) return n;
  }
  return fallback;
}

// The grid plus the samples always evaluated (vo_planner.hpp: the preferred command, the stop
// command and a turn on the spot towards the target).
inline int max_samples(const VoParams& vo) { return vo.grid_samples() + 3; }

struct Scene {
  VoParams vo;
  DiffDriveParams drive;
  PlannerRobot robot;
  Twist preferred;
  Vec2 target = Vec2::Zero();
  std::vector<MovingDisc> moving;
  std::vector<StaticObstacle> statics;
  double dt = 0.1;
};

inline std::string describe(const Scene& s) {
  std::ostringstream out;
  out.precision(17);
  out << "robot " << describe(s.robot.pose) << " r=" << s.robot.radius_m << " preferred "
      << describe(s.preferred) << " target (" << s.target.x() << ", " << s.target.y() << ")"
      << " drive{v " << s.drive.v_min_mps << ".." << s.drive.v_max_mps << ", w_max " << s.drive.w_max_radps
      << ", wheel_max " << s.drive.wheel_speed_max_radps << "}"
      << " vo{tau " << s.vo.horizon_s << ", static tau " << s.vo.static_horizon_s << ", margin "
      << s.vo.safety_margin_m << ", arc_segments " << s.vo.arc_segments << ", grid " << s.vo.linear_samples << "x" << s.vo.angular_samples << "}";
  for (std::size_t i = 0; i < s.moving.size(); ++i)
    out << " disc" << i << "{p (" << s.moving[i].position.x() << ", " << s.moving[i].position.y() << ") v ("
        << s.moving[i].velocity.x() << ", " << s.moving[i].velocity.y() << ") r " << s.moving[i].radius_m << "}";
  for (std::size_t i = 0; i < s.statics.size(); ++i) {
    const auto& o = s.statics[i];
    out << " static" << i << "{kind " << static_cast<int>(o.kind);
    if (o.kind == StaticObstacle::Kind::circle)
      out << " c (" << o.circle.center.x() << ", " << o.circle.center.y() << ") r " << o.circle.radius_m;
    else if (o.kind == StaticObstacle::Kind::box)
      out << " c (" << o.box_center.x() << ", " << o.box_center.y() << ") " << o.box_length_m << "x"
          << o.box_width_m << " yaw " << o.box_yaw_rad;
    else
      for (const Vec2& v : o.polygon.vertices) out << " (" << v.x() << ", " << v.y() << ")";
    out << "}";
  }
  return out.str();
}

// Parameters shared by a block of consecutive cases (so that one planner serves several calls).
inline void random_params(std::mt19937& rng, Scene& s) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double horizons[] = {2.0, 3.0, 4.0};
  s.vo.horizon_s = horizons[rng() % 3];
  s.vo.static_horizon_s = (rng() % 2 == 0) ? 2.0 : 1.5;
  const double margins[] = {0.0, 0.1, 0.2};
  s.vo.safety_margin_m = margins[rng() % 3];
  s.vo.linear_samples = 4 + static_cast<int>(rng() % 10);
  s.vo.angular_samples = 5 + static_cast<int>(rng() % 20);
  s.vo.weight_command = 0.5 + unit(rng);
  s.vo.weight_heading = unit(rng);
  const int segments[] = {1, 2, 3, 5, 8, 16};
  s.vo.arc_segments = segments[rng() % 6];
  s.vo.arc_inflation = true;
  s.drive = DiffDriveParams{};
  s.drive.v_max_mps = 0.3 + 0.7 * unit(rng);
  s.drive.v_min_mps = (rng() % 3 == 0) ? -(0.1 + 0.2 * unit(rng)) : 0.0;
  s.drive.w_max_radps = 0.5 + 1.5 * unit(rng);
  if (rng() % 3 == 0)  // a wheel limit that binds on fast turns
    s.drive.wheel_speed_max_radps = s.drive.v_max_mps / s.drive.wheel_radius_m * (0.8 + 0.5 * unit(rng));
}

inline Twist random_command(std::mt19937& rng, const DiffDriveParams& d) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Twist t;
  const auto kind = rng() % 5;
  if (kind == 0) {
    t = Twist{0.0, 0.0};
  } else if (kind == 1) {
    t = Twist{d.v_max_mps, 0.0};
  } else {
    t = Twist{d.v_min_mps + (d.v_max_mps - d.v_min_mps) * unit(rng), d.w_max_radps * (2.0 * unit(rng) - 1.0)};
  }
  // Within the wheel limit too (scaled here, not by the library).
  double wl = 0.0;
  double wr = 0.0;
  vofleet_test::wheel_speeds(t, d, wl, wr);
  const double worst = std::max(std::abs(wl), std::abs(wr));
  if (worst > d.wheel_speed_max_radps) {
    const double k = d.wheel_speed_max_radps / worst * (1.0 - 1e-12);
    t.v *= k;
    t.w *= k;
  }
  return t;
}

inline void random_obstacles(std::mt19937& rng, Scene& s) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Pose2& pose = s.robot.pose;
  const double margin = s.vo.safety_margin_m;
  const int discs = static_cast<int>(rng() % 9);
  for (int i = 0; i < discs; ++i) {
    MovingDisc d;
    d.radius_m = 0.2 + 0.3 * unit(rng);
    const double need = s.robot.radius_m + d.radius_m + margin;
    // Mostly ahead of the robot, where it matters; sometimes already overlapping.
    const double bearing = pose.theta + ((rng() % 3 != 0) ? (unit(rng) - 0.5) * kPi : 2.0 * kPi * unit(rng));
    const double range = (rng() % 20 == 0) ? need * (0.5 + 0.5 * unit(rng)) : need + 0.02 + (6.0 - need) * unit(rng);
    d.position = pose.position() + range * Vec2{std::cos(bearing), std::sin(bearing)};
    const double speed = 1.5 * unit(rng);
    double heading = 2.0 * kPi * unit(rng);
    if (rng() % 2 == 0) {  // towards the robot, roughly: a conflict
      const Vec2 to_robot = pose.position() - d.position;
      heading = std::atan2(to_robot.y(), to_robot.x()) + (unit(rng) - 0.5) * 0.8;
    }
    d.velocity = speed * Vec2{std::cos(heading), std::sin(heading)};
    s.moving.push_back(d);
  }
  const int statics = static_cast<int>(rng() % 4);
  for (int i = 0; i < statics; ++i) {
    for (int attempt = 0; attempt < 20; ++attempt) {
      const double bearing = pose.theta + ((rng() % 3 != 0) ? (unit(rng) - 0.5) * kPi : 2.0 * kPi * unit(rng));
      const double range = 0.6 + 4.4 * unit(rng);
      const Vec2 c = pose.position() + range * Vec2{std::cos(bearing), std::sin(bearing)};
      StaticObstacle o;
      const auto kind = rng() % 3;
      if (kind == 0) {
        o = StaticObstacle::make_circle(c, 0.2 + 0.8 * unit(rng));
      } else if (kind == 1) {
        o = StaticObstacle::make_box(c, 0.3 + 1.7 * unit(rng), 0.3 + 1.7 * unit(rng), 2.0 * kPi * unit(rng));
      } else {
        const int n = 3 + static_cast<int>(rng() % 5);
        const double sx = 0.2 + 0.8 * unit(rng);
        const double sy = 0.2 + 0.8 * unit(rng);
        const double yaw = 2.0 * kPi * unit(rng);
        std::vector<Vec2> v;
        for (int k = 0; k < n; ++k) {
          const double a = 2.0 * kPi * k / n;
          const double x = sx * std::cos(a);
          const double y = sy * std::sin(a);
          v.emplace_back(c.x() + std::cos(yaw) * x - std::sin(yaw) * y, c.y() + std::sin(yaw) * x + std::cos(yaw) * y);
        }
        o = StaticObstacle::make_polygon(v);
      }
      // Mostly clear of the robot at t = 0 (the check skips those that are not).
      const bool clear = vofleet_test::obstacle_distance(o, pose.position()) >= s.robot.radius_m + margin + 0.02;
      if (clear || attempt == 19 || rng() % 20 == 0) {
        s.statics.push_back(o);
        break;
      }
    }
  }
}

inline void random_robot(std::mt19937& rng, Scene& s) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  s.robot.pose = Pose2{100.0 * unit(rng) - 50.0, 100.0 * unit(rng) - 50.0, 2.0 * kPi * unit(rng) - kPi};
  s.robot.radius_m = 0.2 + 0.2 * unit(rng);
  s.robot.current = random_command(rng, s.drive);
  s.preferred = random_command(rng, s.drive);
  const double off = (unit(rng) - 0.5) * 2.0 * kPi / 3.0;
  s.target = s.robot.pose.position() + 5.0 * Vec2{std::cos(s.robot.pose.theta + off), std::sin(s.robot.pose.theta + off)};
  s.moving.clear();
  s.statics.clear();
  random_obstacles(rng, s);
}

// Adds 3 to 12 discs close round the robot, from loose to pressed (just outside the margin to
// 1.5 m beyond it), at random speeds up to 1 m/s: no admissible sample in some calls, a long
// search in others.
inline void add_crowd(std::mt19937& rng, Scene& s) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int discs = 3 + static_cast<int>(rng() % 10);
  for (int i = 0; i < discs; ++i) {
    MovingDisc d;
    d.radius_m = 0.2 + 0.2 * unit(rng);
    const double need = s.robot.radius_m + d.radius_m + s.vo.safety_margin_m;
    const double bearing = 2.0 * kPi * unit(rng);
    d.position = s.robot.pose.position() + (need + 0.02 + 1.5 * unit(rng)) * Vec2{std::cos(bearing), std::sin(bearing)};
    const double heading = 2.0 * kPi * unit(rng);
    d.velocity = unit(rng) * Vec2{std::cos(heading), std::sin(heading)};
    s.moving.push_back(d);
  }
}

inline bool same_result(const PlanResult& a, const PlanResult& b) {
  return a.status == b.status && a.command.v == b.command.v && a.command.w == b.command.w &&
         a.samples_evaluated == b.samples_evaluated && a.obstacles_considered == b.obstacles_considered;
}

}  // namespace vofleet_test
