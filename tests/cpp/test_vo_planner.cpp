// Tests of the sampling Velocity Obstacle planner. The central one is a seeded property test:
// every command the planner calls safe is rolled out here, on the robot's actual arc, against
// every obstacle, by a brute-force check that shares no code with the planner.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <ostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/error.hpp"
#include "vofleet/geometry.hpp"
#include "vofleet/vo_planner.hpp"

// Readable gtest messages for the library's enums (found by argument-dependent lookup).
namespace vofleet {
inline void PrintTo(PlanStatus value, std::ostream* os) { *os << to_string(value); }
}  // namespace vofleet

namespace {

using vofleet::DiffDriveParams;
using vofleet::MovingDisc;
using vofleet::PlannerRobot;
using vofleet::PlanResult;
using vofleet::PlanStatus;
using vofleet::Pose2;
using vofleet::StaticObstacle;
using vofleet::Twist;
using vofleet::Vec2;
using vofleet::VoParams;
using vofleet::VoPlanner;
using vofleet_test::arc_position;
using vofleet_test::check_rollout;
using vofleet_test::check_against_stopped;
using vofleet_test::disc_within_reach;
using vofleet_test::describe;
using vofleet_test::kPi;
using vofleet_test::limit_violation;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTolerance = 1e-6;  // m, on the brute-force clearance

// Number of random cases: VOFLEET_PROPERTY_CASES overrides the default (more for a long run).
int property_cases(int fallback) {
  if (const char* env = std::getenv("VOFLEET_PROPERTY_CASES")) {
    const int n = std::atoi(env);
    if (n > 0) return n;
  }
  return fallback;
}

// The grid plus the samples always evaluated (vo_planner.hpp: the preferred command, the stop
// command and a turn on the spot towards the target).
int max_samples(const VoParams& vo) { return vo.grid_samples() + 3; }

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

std::string describe(const Scene& s) {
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
void random_params(std::mt19937& rng, Scene& s) {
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

Twist random_command(std::mt19937& rng, const DiffDriveParams& d) {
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

void random_obstacles(std::mt19937& rng, Scene& s) {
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

void random_robot(std::mt19937& rng, Scene& s) {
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

bool same_result(const PlanResult& a, const PlanResult& b) {
  return a.status == b.status && a.command.v == b.command.v && a.command.w == b.command.w &&
         a.samples_evaluated == b.samples_evaluated && a.obstacles_considered == b.obstacles_considered;
}

// ---------------------------------------------------------------- (a) the property test

TEST(VoPlannerProperty, AdmissibleCommandsAreSafeOnTheActualArc) {
  const int cases = property_cases(5000);
  const unsigned seed = 20250214u;
  std::mt19937 rng(seed);
  int counts[5] = {0, 0, 0, 0, 0};
  Scene scene;
  std::unique_ptr<VoPlanner> planner;
  for (int i = 0; i < cases; ++i) {
    if (i % 25 == 0) {  // new parameters; the planner is reused for the next 25 calls
      random_params(rng, scene);
      planner = std::make_unique<VoPlanner>(scene.vo, scene.drive);
    }
    random_robot(rng, scene);
    SCOPED_TRACE("seed " + std::to_string(seed) + " case " + std::to_string(i) + ": " + describe(scene));
    const PlanResult r =
        planner->plan(scene.robot, scene.preferred, scene.target, scene.moving, scene.statics, scene.dt);
    SCOPED_TRACE(std::string("status ") + vofleet::to_string(r.status) + " command " + describe(r.command));
    counts[static_cast<int>(r.status)]++;

    // Always within the robot's limits, whatever the status.
    ASSERT_EQ(limit_violation(r.command, scene.drive), "");
    ASSERT_NE(r.status, PlanStatus::invalid_input) << "the input is valid";
    // (f) the samples counted.
    ASSERT_GT(r.samples_evaluated, 0);
    ASSERT_LE(r.samples_evaluated, max_samples(scene.vo));
    ASSERT_GE(r.obstacles_considered, 0);
    ASSERT_LE(r.obstacles_considered, static_cast<int>(scene.moving.size() + scene.statics.size()));

    if (r.status == PlanStatus::free) {
      ASSERT_EQ(r.command.v, scene.preferred.v);
      ASSERT_EQ(r.command.w, scene.preferred.w);
    }
    if (r.status == PlanStatus::avoiding) {
      // The preferred command is in a cone, so the chosen one is another.
      ASSERT_FALSE(r.command.v == scene.preferred.v && r.command.w == scene.preferred.w);
    }
    if (r.status == PlanStatus::free || r.status == PlanStatus::avoiding) {
      const vofleet_test::RolloutCheck check =
          check_rollout(scene.robot.pose, scene.robot.radius_m, r.command, scene.moving, scene.statics,
                        scene.vo.horizon_s, scene.vo.static_horizon_s, scene.vo.safety_margin_m, kTolerance);
      ASSERT_TRUE(check.safe) << check.detail;
      const vofleet_test::RolloutCheck stopped = check_against_stopped(
          scene.robot.pose, scene.robot.radius_m, r.command, scene.moving, scene.dt, kTolerance);
      ASSERT_TRUE(stopped.safe) << stopped.detail;
    }
    if (r.status == PlanStatus::no_admissible) {
      ASSERT_GE(r.time_to_collision_s, 0.0);
      ASSERT_LE(r.time_to_collision_s, scene.vo.horizon_s + 1e-9);
    }
    if (r.status == PlanStatus::braking) {
      // Passive safety: contact sooner than one period whatever the robot does, or the
      // fallback would come within reach of a disc within the period (only one near enough
      // can be), so it stops.
      ASSERT_EQ(r.command.v, 0.0);
      ASSERT_EQ(r.command.w, 0.0);
      ASSERT_GE(r.time_to_collision_s, 0.0);
      const double reach = 2.0 * std::max(scene.drive.v_max_mps, -scene.drive.v_min_mps);
      ASSERT_TRUE(r.time_to_collision_s <= scene.dt ||
                  disc_within_reach(scene.robot.pose, scene.robot.radius_m, scene.moving, reach, scene.dt))
          << "time to collision " << r.time_to_collision_s;
    }
    // A fresh planner gives the same answer: nothing of an earlier call leaks into this one.
    if (i % 10 == 3) {
      VoPlanner fresh(scene.vo, scene.drive);
      const PlanResult again = fresh.plan(scene.robot, scene.preferred, scene.target, scene.moving, scene.statics, scene.dt);
      ASSERT_TRUE(same_result(r, again)) << "fresh planner: " << vofleet::to_string(again.status) << " "
                                         << describe(again.command);
    }
  }
  std::cout << "[ property ] " << cases << " cases: free " << counts[0] << ", avoiding " << counts[1]
            << ", no_admissible " << counts[2] << ", invalid " << counts[3] << ", braking " << counts[4]
            << "\n";
  // The scenes are hard enough to exercise every branch.
  EXPECT_GT(counts[0], cases / 20);
  EXPECT_GT(counts[1], cases / 20);
  EXPECT_GT(counts[2], 0);
}

// The same with acceleration limits: the planner samples the dynamic window around the
// current command, and what it returns must still be executable (speed, turn-rate and wheel
// limits) and reachable within one period (the window), as well as safe.
TEST(VoPlannerProperty, WithAccelerationLimitsCommandsStayExecutable) {
  const int cases = property_cases(5000);
  const unsigned seed = 777u;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int counts[5] = {0, 0, 0, 0, 0};
  Scene scene;
  std::unique_ptr<VoPlanner> planner;
  for (int i = 0; i < cases; ++i) {
    if (i % 25 == 0) {
      random_params(rng, scene);
      scene.drive.accel_max_mps2 = 0.3 + 1.7 * unit(rng);
      scene.drive.angular_accel_max_radps2 = 0.5 + 3.5 * unit(rng);
      if (rng() % 2 == 0)  // a binding wheel limit in half of the blocks
        scene.drive.wheel_speed_max_radps = scene.drive.v_max_mps / scene.drive.wheel_radius_m * (0.8 + 0.4 * unit(rng));
      planner = std::make_unique<VoPlanner>(scene.vo, scene.drive);
    }
    random_robot(rng, scene);
    const DiffDriveParams& d = scene.drive;
    // The window, computed here: within a * dt of the current command and within the limits.
    const double lo_v = std::max(d.v_min_mps, scene.robot.current.v - d.accel_max_mps2 * scene.dt);
    const double hi_v = std::min(d.v_max_mps, scene.robot.current.v + d.accel_max_mps2 * scene.dt);
    const double lo_w = std::max(-d.w_max_radps, scene.robot.current.w - d.angular_accel_max_radps2 * scene.dt);
    const double hi_w = std::min(d.w_max_radps, scene.robot.current.w + d.angular_accel_max_radps2 * scene.dt);
    // A preferred command inside the window and the wheel limit (the current one qualifies).
    scene.preferred = scene.robot.current;
    for (int attempt = 0; attempt < 50; ++attempt) {
      const Twist t{lo_v + (hi_v - lo_v) * unit(rng), lo_w + (hi_w - lo_w) * unit(rng)};
      if (limit_violation(t, d, 0.0).empty()) {
        scene.preferred = t;
        break;
      }
    }
    SCOPED_TRACE("seed " + std::to_string(seed) + " case " + std::to_string(i) + ": " + describe(scene) +
                 " current " + describe(scene.robot.current) + " accel " + std::to_string(d.accel_max_mps2) + ", " +
                 std::to_string(d.angular_accel_max_radps2));
    const PlanResult r =
        planner->plan(scene.robot, scene.preferred, scene.target, scene.moving, scene.statics, scene.dt);
    SCOPED_TRACE(std::string("status ") + vofleet::to_string(r.status) + " command " + describe(r.command));
    counts[static_cast<int>(r.status)]++;
    ASSERT_NE(r.status, PlanStatus::invalid_input);
    ASSERT_EQ(limit_violation(r.command, d), "");
    ASSERT_GE(r.command.v, lo_v - 1e-9);
    ASSERT_LE(r.command.v, hi_v + 1e-9);
    ASSERT_GE(r.command.w, lo_w - 1e-9);
    ASSERT_LE(r.command.w, hi_w + 1e-9);
    ASSERT_GT(r.samples_evaluated, 0);
    ASSERT_LE(r.samples_evaluated, max_samples(scene.vo));
    if (r.status == PlanStatus::free) {
      ASSERT_EQ(r.command.v, scene.preferred.v);
      ASSERT_EQ(r.command.w, scene.preferred.w);
    }
    if (r.status == PlanStatus::free || r.status == PlanStatus::avoiding) {
      const vofleet_test::RolloutCheck check =
          check_rollout(scene.robot.pose, scene.robot.radius_m, r.command, scene.moving, scene.statics,
                        scene.vo.horizon_s, scene.vo.static_horizon_s, scene.vo.safety_margin_m, kTolerance);
      ASSERT_TRUE(check.safe) << check.detail;
      const vofleet_test::RolloutCheck stopped = check_against_stopped(
          scene.robot.pose, scene.robot.radius_m, r.command, scene.moving, scene.dt, kTolerance);
      ASSERT_TRUE(stopped.safe) << stopped.detail;
    }
    if (r.status == PlanStatus::braking) {
      // The slowest command within reach, and contact sooner than stopping from here takes
      // (something is hit within the horizon: a slow drive, stopping longer than the horizon,
      // is no reason to brake when nothing comes), or the fallback would come within reach of
      // a disc within the period, which only one near enough can be.
      ASSERT_EQ(r.command.v, std::clamp(0.0, lo_v, hi_v));
      ASSERT_EQ(r.command.w, std::clamp(0.0, lo_w, hi_w));
      const bool touches = r.time_to_collision_s <= scene.dt + std::abs(scene.robot.current.v) / d.accel_max_mps2 + 1e-12 &&
                           r.time_to_collision_s < scene.vo.horizon_s;
      const double reach = 2.0 * std::max(std::abs(lo_v), std::abs(hi_v));
      ASSERT_TRUE(touches || disc_within_reach(scene.robot.pose, scene.robot.radius_m, scene.moving, reach, scene.dt))
          << "time to collision " << r.time_to_collision_s;
    }
  }
  std::cout << "[ property ] " << cases << " cases with acceleration limits: free " << counts[0] << ", avoiding "
            << counts[1] << ", no_admissible " << counts[2] << ", braking " << counts[4] << "\n";
  EXPECT_GT(counts[0], cases / 20);
  EXPECT_GT(counts[1], cases / 50);
}

// ---------------------------------------------------------------- (b) free

TEST(VoPlanner, FreeReturnsThePreferredCommandUnchanged) {
  const DiffDriveParams drive;
  VoPlanner planner(VoParams{}, drive);
  PlannerRobot robot;
  robot.pose = Pose2{1.0, 2.0, 0.4};
  const Vec2 target = robot.pose.position() + 5.0 * robot.pose.heading();
  const Twist preferreds[] = {{0.5, 0.0}, {0.3, 0.2}, {0.0, 0.0}, {0.123456789, -0.987654321}, {0.0, 1.0}};
  for (const Twist& pref : preferreds) {
    SCOPED_TRACE(describe(pref));
    // Nothing at all.
    PlanResult r = planner.plan(robot, pref, target, {}, {}, 0.1);
    EXPECT_EQ(r.status, PlanStatus::free);
    EXPECT_EQ(r.command.v, pref.v);
    EXPECT_EQ(r.command.w, pref.w);
    EXPECT_GT(r.samples_evaluated, 0);
    EXPECT_LE(r.samples_evaluated, max_samples(planner.params()));
    // Obstacles out of range (beyond neighbour_range_m = 10 m), and one behind moving away.
    const std::vector<MovingDisc> far{
        {robot.pose.position() + Vec2{30.0, 0.0}, Vec2{-1.0, 0.0}, 0.3},
        {robot.pose.position() - 2.0 * robot.pose.heading(), -0.8 * robot.pose.heading(), 0.3}};
    const std::vector<StaticObstacle> statics{StaticObstacle::make_circle(robot.pose.position() + Vec2{0.0, 25.0}, 1.0),
                                              StaticObstacle::make_box(robot.pose.position() - 3.0 * robot.pose.heading(),
                                                                       1.0, 1.0)};
    r = planner.plan(robot, pref, target, far, statics, 0.1);
    EXPECT_EQ(r.status, PlanStatus::free);
    EXPECT_EQ(r.command.v, pref.v);
    EXPECT_EQ(r.command.w, pref.w);
    EXPECT_GT(r.samples_evaluated, 0);
  }
}

// ---------------------------------------------------------------- (c) avoiding

TEST(VoPlanner, HeadOnDiscMakesItAvoid) {
  const DiffDriveParams drive;
  const VoParams vo;
  VoPlanner planner(vo, drive);
  PlannerRobot robot;  // at the origin, heading +x, r 0.3
  robot.current = Twist{0.5, 0.0};
  const Twist pref{0.5, 0.0};
  // Closing at 1 m/s from a gap of 3 - 0.6 - 0.1 = 2.3 m: contact at 2.3 s < tau = 3 s.
  const std::vector<MovingDisc> moving{{Vec2{3.0, 0.0}, Vec2{-0.5, 0.0}, 0.3}};
  const PlanResult r = planner.plan(robot, pref, Vec2{10.0, 0.0}, moving, {}, 0.1);
  EXPECT_EQ(r.status, PlanStatus::avoiding) << vofleet::to_string(r.status);
  EXPECT_FALSE(r.command.v == pref.v && r.command.w == pref.w) << describe(r.command);
  EXPECT_EQ(limit_violation(r.command, drive), "");
  EXPECT_EQ(r.obstacles_considered, 1);
  const auto check = check_rollout(robot.pose, robot.radius_m, r.command, moving, {}, vo.horizon_s,
                                   vo.static_horizon_s, vo.safety_margin_m, kTolerance);
  EXPECT_TRUE(check.safe) << check.detail << " command " << describe(r.command);
  // The preferred command itself really collides (the scene is what it claims).
  const auto pref_check = check_rollout(robot.pose, robot.radius_m, pref, moving, {}, vo.horizon_s,
                                        vo.static_horizon_s, vo.safety_margin_m, kTolerance);
  EXPECT_FALSE(pref_check.safe);
}

TEST(VoPlanner, StaticObstacleAheadMakesItAvoid) {
  const DiffDriveParams drive;
  const VoParams vo;  // static horizon 2 s: 1 m at 0.5 m/s
  VoPlanner planner(vo, drive);
  PlannerRobot robot;
  const Twist pref{0.5, 0.0};
  for (const StaticObstacle& o : {StaticObstacle::make_circle(Vec2{1.5, 0.0}, 0.3),
                                  StaticObstacle::make_box(Vec2{1.5, 0.1}, 0.4, 1.0, 0.3),
                                  StaticObstacle::make_polygon({{1.2, -0.5}, {2.0, 0.0}, {1.2, 0.5}})}) {
    SCOPED_TRACE("kind " + std::to_string(static_cast<int>(o.kind)));
    const std::vector<StaticObstacle> statics{o};
    const PlanResult r = planner.plan(robot, pref, Vec2{10.0, 0.0}, {}, statics, 0.1);
    EXPECT_EQ(r.status, PlanStatus::avoiding) << vofleet::to_string(r.status);
    EXPECT_FALSE(r.command.v == pref.v && r.command.w == pref.w);
    EXPECT_EQ(limit_violation(r.command, drive), "");
    const auto check = check_rollout(robot.pose, robot.radius_m, r.command, {}, statics, vo.horizon_s,
                                     vo.static_horizon_s, vo.safety_margin_m, kTolerance);
    EXPECT_TRUE(check.safe) << check.detail << " command " << describe(r.command);
    // The preferred command itself really comes too close within the static horizon.
    const auto pref_check = check_rollout(robot.pose, robot.radius_m, pref, {}, statics, vo.horizon_s,
                                          vo.static_horizon_s, vo.safety_margin_m, kTolerance);
    EXPECT_FALSE(pref_check.safe);
  }
}

// ---------------------------------------------------------------- (d) no admissible sample

// Time (s) to the first contact of the arc with a disc (sum of radii, no margin), by brute force.
double brute_time_to_contact(const Pose2& pose, double radius, const Twist& cmd, const std::vector<MovingDisc>& discs,
                             double horizon) {
  const int steps = 3000;
  for (int k = 0; k <= steps; ++k) {
    const double t = horizon * k / steps;
    const Vec2 p = arc_position(pose, cmd, t);
    for (const MovingDisc& d : discs)
      if ((p - (d.position + t * d.velocity)).norm() < radius + d.radius_m) return t;
  }
  return horizon;
}

TEST(VoPlanner, SurroundedGivesNoAdmissibleWithinLimits) {
  DiffDriveParams drive;
  drive.v_min_mps = -0.2;
  drive.wheel_speed_max_radps = 6.0;
  VoParams vo;
  vo.safety_margin_m = 0.0;  // so that "contact" means the sum of radii, here and in the planner
  VoPlanner planner(vo, drive);
  PlannerRobot robot;
  robot.pose = Pose2{2.0, -1.0, 0.3};
  // A ring of 8 discs at 1.4 m, closing in at 1 m/s: the gaps (about 0.47 m) are narrower than the
  // robot (0.6 m) and it cannot outrun them.
  std::vector<MovingDisc> ring;
  for (int k = 0; k < 8; ++k) {
    const double a = 2.0 * kPi * k / 8.0;
    const Vec2 dir{std::cos(a), std::sin(a)};
    ring.push_back(MovingDisc{robot.pose.position() + 1.4 * dir, -1.0 * dir, 0.3});
  }
  const Twist pref{0.5, 0.0};
  const PlanResult r = planner.plan(robot, pref, Vec2{10.0, 0.0}, ring, {}, 0.1);
  ASSERT_EQ(r.status, PlanStatus::no_admissible) << vofleet::to_string(r.status) << " " << describe(r.command);
  EXPECT_EQ(limit_violation(r.command, drive), "");
  EXPECT_GT(r.samples_evaluated, 0);
  EXPECT_LE(r.samples_evaluated, max_samples(vo));
  EXPECT_EQ(r.obstacles_considered, 8);
  EXPECT_GT(r.time_to_collision_s, 0.0);
  EXPECT_LE(r.time_to_collision_s, vo.horizon_s);
  // "The one with the longest time to collision": at least as late as the stop and the
  // straight preferred command (both always evaluated, and exact for the planner: no arc).
  const double chosen = brute_time_to_contact(robot.pose, robot.radius_m, r.command, ring, vo.horizon_s);
  const double stop = brute_time_to_contact(robot.pose, robot.radius_m, Twist{0, 0}, ring, vo.horizon_s);
  const double straight = brute_time_to_contact(robot.pose, robot.radius_m, pref, ring, vo.horizon_s);
  EXPECT_GE(chosen, stop - 2e-3) << describe(r.command);
  EXPECT_GE(chosen, straight - 2e-3) << describe(r.command);
  EXPECT_LE(r.time_to_collision_s, chosen + 2e-3) << "reported time to collision later than the real one";
}

// Passive safety: a disc closing from behind faster than the robot can drive touches it within
// one period whatever the robot does, so the planner stops (braking); with the option off it
// flees at full speed (no_admissible).
TEST(VoPlanner, ContactSoonerThanStoppingGivesBraking) {
  const DiffDriveParams drive;  // v_max 0.5 m/s, no reverse, no acceleration limits
  PlannerRobot robot;
  robot.pose = Pose2{0.0, 0.0, 0.0};
  robot.current = Twist{0.5, 0.0};
  const std::vector<MovingDisc> behind{MovingDisc{{-0.65, 0.0}, {1.2, 0.0}, 0.3}};
  VoParams vo;  // contact (0.6 m) comes in (0.65 - 0.6) / (1.2 - 0.5) = 0.07 s at best
  {
    VoPlanner planner(vo, drive);
    const PlanResult r = planner.plan(robot, Twist{0.5, 0.0}, Vec2{10.0, 0.0}, behind, {}, 0.1);
    ASSERT_EQ(r.status, PlanStatus::braking) << vofleet::to_string(r.status) << " " << describe(r.command);
    EXPECT_EQ(r.command.v, 0.0);
    EXPECT_EQ(r.command.w, 0.0);
    EXPECT_LE(r.time_to_collision_s, 0.1);
  }
  vo.passive_safety = false;
  {
    VoPlanner planner(vo, drive);
    const PlanResult r = planner.plan(robot, Twist{0.5, 0.0}, Vec2{10.0, 0.0}, behind, {}, 0.1);
    ASSERT_EQ(r.status, PlanStatus::no_admissible) << vofleet::to_string(r.status);
    EXPECT_GT(r.command.v, 0.0);
  }
  // Farther behind, contact comes later than a period (0.4 / 0.7 s fleeing straight): it flees.
  VoPlanner planner(VoParams{}, drive);
  const std::vector<MovingDisc> far{MovingDisc{{-1.0, 0.0}, {1.2, 0.0}, 0.3}};
  const PlanResult r = planner.plan(robot, Twist{0.5, 0.0}, Vec2{10.0, 0.0}, far, {}, 0.1);
  EXPECT_EQ(r.status, PlanStatus::no_admissible) << vofleet::to_string(r.status);
  EXPECT_GT(r.command.v, 0.0);
}

// Pressed between a person closing in from behind (2 cm from contact) and a robot standing 6 cm
// beyond contact ahead, every sample gets closer to one of them: the fallback flees forward, away
// from the person. The robot ahead may be pressed too and pick its own fallback towards it in the
// same period, so the fleeing robot keeps at least half of the gap to another robot: fleeing 5 cm
// would leave 1 cm, so it brakes. A person standing there does not run this planner: only the
// places it can reach at its speed (none) are kept out of, and the robot flees.
TEST(VoPlanner, AFallbackTakesAtMostHalfTheGapToAnotherRobot) {
  const DiffDriveParams drive;  // v_max 0.5 m/s, no reverse
  PlannerRobot robot;
  robot.pose = Pose2{0.0, 0.0, 0.0};
  robot.current = Twist{0.5, 0.0};
  const MovingDisc chaser{{-0.62, 0.0}, {0.3, 0.0}, 0.3};
  for (bool other_robot : {true, false}) {
    SCOPED_TRACE(other_robot ? "a robot ahead" : "a person ahead");
    MovingDisc ahead{{0.66, 0.0}, {0.0, 0.0}, 0.3};
    ahead.reciprocating = other_robot;
    VoPlanner planner(VoParams{}, drive);
    const PlanResult r = planner.plan(robot, Twist{0.5, 0.0}, Vec2{10.0, 0.0}, {chaser, ahead}, {}, 0.1);
    if (other_robot) {
      EXPECT_EQ(r.status, PlanStatus::braking) << vofleet::to_string(r.status) << " " << describe(r.command);
    } else {
      EXPECT_EQ(r.status, PlanStatus::no_admissible) << vofleet::to_string(r.status) << " " << describe(r.command);
      EXPECT_GT(r.command.v, 0.0);
      // It keeps out of contact with the person held still.
      EXPECT_TRUE(check_against_stopped(robot.pose, robot.radius_m, r.command, {ahead}, 0.1, 1e-9).safe);
    }
  }
}

// A slow drive (stopping from 1 m/s at 0.3 m/s^2 takes longer than the horizon) is no reason to
// brake when the best sample touches nothing: in front of a wall every sample enters the wide
// margin, but the tightest turns never reach the wall itself, so the planner turns (no_admissible);
// closer to the wall every sample touches it within the stopping time, and it brakes.
TEST(VoPlanner, SlowStoppingBrakesOnlyForAContactThatComes) {
  DiffDriveParams drive;
  drive.v_max_mps = 1.0;
  drive.accel_max_mps2 = 0.3;  // from 1 m/s: 3.33 s to stop, the window is v in [0.97, 1]
  VoParams vo;
  vo.safety_margin_m = 0.5;
  PlannerRobot robot;
  robot.pose = Pose2{0.0, 0.0, 0.0};
  robot.current = Twist{1.0, 0.0};
  // Turns of radius 1 m reach x = 1 (0.3 m short of touching a wall at x = 1.6, inside its 0.8 m
  // margin); going straight touches it at x = 1.3 after 1.3 s.
  const std::vector<StaticObstacle> far{StaticObstacle::make_box({2.1, 0.0}, 1.0, 40.0)};
  VoPlanner planner(vo, drive);
  const PlanResult turn = planner.plan(robot, Twist{1.0, 0.0}, Vec2{10.0, 0.0}, {}, far, 0.1);
  EXPECT_EQ(turn.status, PlanStatus::no_admissible) << vofleet::to_string(turn.status) << " " << describe(turn.command);
  EXPECT_GT(std::abs(turn.command.w), 0.5) << describe(turn.command);
  // With the wall at x = 0.9 every sample in the window touches it within about 0.6 s.
  const std::vector<StaticObstacle> near{StaticObstacle::make_box({1.4, 0.0}, 1.0, 40.0)};
  const PlanResult brake = planner.plan(robot, Twist{1.0, 0.0}, Vec2{10.0, 0.0}, {}, near, 0.1);
  EXPECT_EQ(brake.status, PlanStatus::braking) << vofleet::to_string(brake.status) << " " << describe(brake.command);
  EXPECT_NEAR(brake.command.v, 0.97, 1e-9);  // the slowest command within reach
}

// Following close behind someone at their own speed is safe for the cones (no relative motion),
// but if they stop dead the follower covers v dt before it sees it: 0.13 m here, more than the
// 0.11 m gap. With neighbours_may_stop the planner slows until a stop ahead is no contact;
// without it, it keeps the preferred speed.
TEST(VoPlanner, AFollowerKeepsAGapItCanStopIn) {
  DiffDriveParams drive;
  drive.v_max_mps = 1.5;
  drive.wheel_speed_max_radps = 40.0;
  PlannerRobot robot;
  robot.pose = Pose2{0.0, 0.0, 0.0};
  robot.current = Twist{1.3, 0.0};
  const std::vector<MovingDisc> ahead{MovingDisc{{0.71, 0.0}, {1.3, 0.0}, 0.3}};
  const Twist pref{1.3, 0.0};
  const double dt = 0.1;
  VoParams vo;
  {
    VoPlanner planner(vo, drive);
    const PlanResult r = planner.plan(robot, pref, Vec2{10.0, 0.0}, ahead, {}, dt);
    ASSERT_EQ(r.status, PlanStatus::avoiding) << vofleet::to_string(r.status) << " " << describe(r.command);
    const vofleet_test::RolloutCheck stopped =
        check_against_stopped(robot.pose, robot.radius_m, r.command, ahead, dt, 1e-9);
    EXPECT_TRUE(stopped.safe) << stopped.detail << describe(r.command);
    EXPECT_LE(r.command.v * dt, 0.71 - 0.6 + 1e-9) << describe(r.command);
    EXPECT_GT(r.command.v, 0.5) << "it follows, slower, rather than stopping: " << describe(r.command);
  }
  vo.neighbours_may_stop = false;
  VoPlanner planner(vo, drive);
  const PlanResult r = planner.plan(robot, pref, Vec2{10.0, 0.0}, ahead, {}, dt);
  EXPECT_EQ(r.status, PlanStatus::free) << vofleet::to_string(r.status);
  EXPECT_FALSE(check_against_stopped(robot.pose, robot.radius_m, r.command, ahead, dt, 1e-9).safe);
}

// The period tests follow the control period of each call: planners whose period changes from
// call to call (two of one grid, out of step) answer as fresh planners of those periods do.
TEST(VoPlanner, ThePeriodTestsFollowEachCallsControlPeriod) {
  // Followers of a disc that drives away: the cones let them follow, the period tests (the
  // disc may stop) decide how closely, and that depends on the period.
  DiffDriveParams drive;
  drive.v_max_mps = 1.5;
  drive.wheel_speed_max_radps = 40.0;
  const VoParams vo;
  const double short_dt = 0.1, long_dt = 0.4;
  const Twist pref{1.3, 0.0};
  const Vec2 target{10.0, 0.0};
  PlannerRobot robot;
  robot.current = Twist{1.3, 0.0};
  std::mt19937 rng(2718u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::vector<MovingDisc>> scenes;
  for (int scene = 0; scene < 200; ++scene) {
    const double bearing = 1.2 * (unit(rng) - 0.5), distance = 0.7 + 0.5 * unit(rng);
    scenes.push_back({MovingDisc{{distance * std::cos(bearing), distance * std::sin(bearing)},
                                 {0.5 + 0.8 * unit(rng), 0.0}, 0.3}});
  }
  auto same = [](const PlanResult& x, const PlanResult& y) {
    return x.status == y.status && x.command.v == y.command.v && x.command.w == y.command.w;
  };
  // Each fresh planner alone (none other of its grid alive): the answers to compare with.
  std::vector<PlanResult> fresh_short, fresh_long;
  int told_apart = 0;
  for (const std::vector<MovingDisc>& discs : scenes) {
    fresh_short.push_back(VoPlanner(vo, drive).plan(robot, pref, target, discs, {}, short_dt));
    fresh_long.push_back(VoPlanner(vo, drive).plan(robot, pref, target, discs, {}, long_dt));
    told_apart += same(fresh_short.back(), fresh_long.back()) ? 0 : 1;
  }
  // The scenes tell the periods apart: otherwise the checks below could not fail.
  EXPECT_GT(told_apart, 20);
  // Two planners of one grid, alternating the periods out of step with each other.
  VoPlanner a(vo, drive), b(vo, drive);
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    const bool flip = s % 2 == 0;
    const PlanResult from_a = a.plan(robot, pref, target, scenes[s], {}, flip ? short_dt : long_dt);
    const PlanResult from_b = b.plan(robot, pref, target, scenes[s], {}, flip ? long_dt : short_dt);
    EXPECT_TRUE(same(from_a, flip ? fresh_short[s] : fresh_long[s])) << "scene " << s << ": " << describe(from_a.command);
    EXPECT_TRUE(same(from_b, flip ? fresh_long[s] : fresh_short[s])) << "scene " << s << ": " << describe(from_b.command);
  }
}

// Inside the margin and a hair from contact, a sharp turn whose chord moves away can still
// swing its footprint into the disc: only arcs that stray from their chord less than the gap
// are admissible there, and none touches.
TEST(VoPlanner, InsideTheMarginNoArcReachesContact) {
  DiffDriveParams drive;
  drive.v_max_mps = 0.65;
  VoPlanner planner(VoParams{}, drive);
  PlannerRobot robot;
  robot.pose = Pose2{0.0, 0.0, 0.0};
  std::mt19937 rng(4242u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int i = 0; i < 2000; ++i) {
    const double gap = 0.002 + 0.05 * unit(rng);  // to contact (sum of radii 0.6 m)
    const double bearing = 2.0 * kPi * unit(rng);
    const Vec2 dir{std::cos(bearing), std::sin(bearing)};
    const double speed = 1.0 * unit(rng), heading = 2.0 * kPi * unit(rng);
    const std::vector<MovingDisc> near{
        MovingDisc{(0.6 + gap) * dir, speed * Vec2{std::cos(heading), std::sin(heading)}, 0.3}};
    const Twist pref{0.65 * unit(rng), 2.0 * unit(rng) - 1.0};
    const PlanResult r = planner.plan(robot, pref, 5.0 * dir, near, {}, 0.1);
    if (r.status != PlanStatus::free && r.status != PlanStatus::avoiding) continue;
    ++checked;
    const vofleet_test::RolloutCheck check = check_rollout(robot.pose, robot.radius_m, r.command, near, {},
                                                           VoParams{}.horizon_s, VoParams{}.static_horizon_s,
                                                           VoParams{}.safety_margin_m, kTolerance);
    ASSERT_TRUE(check.safe) << "case " << i << " gap " << gap << " " << describe(r.command) << ": " << check.detail;
  }
  EXPECT_GT(checked, 500);
}

// ---------------------------------------------------------------- (e) invalid input

TEST(VoPlanner, NonFiniteInputGivesInvalidInputAndStop) {
  const DiffDriveParams drive;
  VoPlanner planner(VoParams{}, drive);
  const PlannerRobot good_robot;
  const Twist good_pref{0.4, 0.1};
  const Vec2 good_target{5.0, 0.0};
  const std::vector<MovingDisc> good_moving{{Vec2{3.0, 1.0}, Vec2{-0.2, 0.0}, 0.3}};
  const std::vector<StaticObstacle> good_statics{StaticObstacle::make_circle(Vec2{2.0, -2.0}, 0.5)};

  struct Case {
    std::string name;
    PlannerRobot robot;
    Twist preferred;
    Vec2 target;
    std::vector<MovingDisc> moving;
    std::vector<StaticObstacle> statics;
    double dt;
  };
  std::vector<Case> cases;
  auto add = [&](const std::string& name) {
    cases.push_back(Case{name, good_robot, good_pref, good_target, good_moving, good_statics, 0.1});
    return &cases.back();
  };
  add("pose.x NaN")->robot.pose.x = kNaN;
  add("pose.y inf")->robot.pose.y = kInf;
  add("pose.theta NaN")->robot.pose.theta = kNaN;
  add("current.v NaN")->robot.current.v = kNaN;
  add("radius NaN")->robot.radius_m = kNaN;
  add("radius negative")->robot.radius_m = -0.3;
  add("preferred.v NaN")->preferred.v = kNaN;
  add("preferred.w inf")->preferred.w = -kInf;
  add("disc position NaN")->moving[0].position.x() = kNaN;
  add("disc velocity inf")->moving[0].velocity.y() = kInf;
  add("disc radius NaN")->moving[0].radius_m = kNaN;
  add("disc radius negative")->moving[0].radius_m = -0.1;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const PlanResult r = planner.plan(c.robot, c.preferred, c.target, c.moving, c.statics, c.dt);
    EXPECT_EQ(r.status, PlanStatus::invalid_input) << vofleet::to_string(r.status);
    EXPECT_EQ(r.command.v, 0.0);
    EXPECT_EQ(r.command.w, 0.0);
  }
  // The planner is not left in a bad state by invalid calls.
  const PlanResult ok = planner.plan(good_robot, good_pref, good_target, {}, {}, 0.1);
  EXPECT_EQ(ok.status, PlanStatus::free);
  EXPECT_EQ(ok.command.v, good_pref.v);
}

TEST(VoPlanner, NonFiniteTargetOrPeriodGivesInvalidInput) {
  // The target and dt are inputs too: "non-finite or negative input: the command is a stop".
  DiffDriveParams drive;
  drive.accel_max_mps2 = 1.0;  // so that dt matters (dynamic window)
  drive.angular_accel_max_radps2 = 2.0;
  VoPlanner planner(VoParams{}, drive);
  const PlannerRobot robot;
  const Twist pref{0.05, 0.1};
  struct Case {
    std::string name;
    Vec2 target;
    double dt;
  };
  const Case cases[] = {{"target NaN", Vec2{kNaN, 0.0}, 0.1},
                        {"target inf", Vec2{0.0, kInf}, 0.1},
                        {"dt NaN", Vec2{5.0, 0.0}, kNaN},
                        {"dt negative", Vec2{5.0, 0.0}, -0.1}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const PlanResult r = planner.plan(robot, pref, c.target, {}, {}, c.dt);
    EXPECT_EQ(r.status, PlanStatus::invalid_input) << vofleet::to_string(r.status);
    EXPECT_EQ(r.command.v, 0.0);
    EXPECT_EQ(r.command.w, 0.0);
  }
}

// ---------------------------------------------------------------- (g) the cone test itself

TEST(InTruncatedCone, HandWorkedCases) {
  using vofleet::in_truncated_cone;
  // Head on: the obstacle 5 m ahead, closing at 1 m/s, combined radius 1: contact at t = 4.
  EXPECT_TRUE(in_truncated_cone(Vec2{5, 0}, Vec2{1, 0}, 1.0, 10.0));
  EXPECT_TRUE(in_truncated_cone(Vec2{5, 0}, Vec2{1, 0}, 1.0, 4.5));
  // The same beyond the horizon: at t = 3 still 2 m apart.
  EXPECT_FALSE(in_truncated_cone(Vec2{5, 0}, Vec2{1, 0}, 1.0, 3.0));
  EXPECT_FALSE(in_truncated_cone(Vec2{5, 0}, Vec2{1, 0}, 1.0, 3.9));
  // Passing wide: closest approach 2 m > 1.
  EXPECT_FALSE(in_truncated_cone(Vec2{5, 2}, Vec2{1, 0}, 1.0, 10.0));
  // Passing narrow: closest approach 0.5 m < 1, at t = 5.
  EXPECT_TRUE(in_truncated_cone(Vec2{5, 0.5}, Vec2{1, 0}, 1.0, 10.0));
  // Just outside and just inside the cone's edge.
  EXPECT_FALSE(in_truncated_cone(Vec2{5, 1.001}, Vec2{1, 0}, 1.0, 10.0));
  EXPECT_TRUE(in_truncated_cone(Vec2{5, 0.999}, Vec2{1, 0}, 1.0, 10.0));
  // Moving away, and an obstacle behind.
  EXPECT_FALSE(in_truncated_cone(Vec2{5, 0}, Vec2{-1, 0}, 1.0, 10.0));
  EXPECT_FALSE(in_truncated_cone(Vec2{-5, 0}, Vec2{1, 0}, 1.0, 10.0));
  // No relative motion, apart.
  EXPECT_FALSE(in_truncated_cone(Vec2{5, 0}, Vec2{0, 0}, 1.0, 10.0));
  // The closest approach happens after the horizon but contact begins within it:
  // p(t) = (3, 0.5) - (1, 0) t enters the disc of radius 1 at t = 3 - sqrt(0.75) = 2.13.
  EXPECT_TRUE(in_truncated_cone(Vec2{3, 0.5}, Vec2{1, 0}, 1.0, 2.5));
  EXPECT_FALSE(in_truncated_cone(Vec2{3, 0.5}, Vec2{1, 0}, 1.0, 2.0));
  // A diagonal: obstacle at (3, 4) (5 m), velocity (0.6, 0.8) straight at it: contact at t = 4.
  EXPECT_TRUE(in_truncated_cone(Vec2{3, 4}, Vec2{0.6, 0.8}, 1.0, 4.2));
  EXPECT_FALSE(in_truncated_cone(Vec2{3, 4}, Vec2{0.6, 0.8}, 1.0, 3.8));
  // Already overlapping: inside only when the velocity brings them closer.
  EXPECT_FALSE(in_truncated_cone(Vec2{0.5, 0}, Vec2{-1, 0}, 1.0, 3.0));  // separating
  EXPECT_FALSE(in_truncated_cone(Vec2{0.5, 0}, Vec2{-1, 0.2}, 1.0, 3.0));  // separating at an angle
  EXPECT_TRUE(in_truncated_cone(Vec2{0.5, 0}, Vec2{1, 0}, 1.0, 3.0));    // closing
  EXPECT_TRUE(in_truncated_cone(Vec2{0.5, 0}, Vec2{0.5, 0.3}, 1.0, 3.0));  // closing at an angle
}

TEST(InTruncatedCone, AgreesWithSampledRelativeMotion) {
  // For pairs not overlapping at t = 0, the definition itself sampled finely.
  std::mt19937 rng(8u);
  std::uniform_real_distribution<double> pos(-6.0, 6.0);
  std::uniform_real_distribution<double> vel(-2.0, 2.0);
  std::uniform_real_distribution<double> rad(0.2, 1.5);
  std::uniform_real_distribution<double> hor(0.5, 5.0);
  int inside = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vec2 p{pos(rng), pos(rng)};
    const Vec2 v{vel(rng), vel(rng)};
    const double r = rad(rng);
    const double tau = hor(rng);
    if (p.norm() <= r) continue;
    // Closest approach of p - v t over [0, tau], in closed form.
    const double vv = v.squaredNorm();
    const double t_star = vv > 0.0 ? std::clamp(p.dot(v) / vv, 0.0, tau) : 0.0;
    const double closest = (p - v * t_star).norm();
    if (std::abs(closest - r) < 1e-6) continue;  // too close to the edge to call
    const bool expected = closest < r;
    inside += expected ? 1 : 0;
    ASSERT_EQ(vofleet::in_truncated_cone(p, v, r, tau), expected)
        << "case " << i << " p (" << p.x() << ", " << p.y() << ") v (" << v.x() << ", " << v.y() << ") r " << r
        << " tau " << tau << " closest " << closest;
  }
  EXPECT_GT(inside, 100);
}

TEST(TruncatedConeShape, ApexCapAndTangentLegs) {
  // Obstacle 5 m along +x, combined radius 1, horizon 2 s, moving at (0.3, -0.2): apex at its
  // velocity, cap centred at v_B + p / tau = (2.8, -0.2) with radius r / tau = 0.5, legs at
  // asin(r / |p|) = asin(0.2) either side of p, tangent to the cap.
  const Vec2 p{5.0, 0.0};
  const Vec2 vb{0.3, -0.2};
  const vofleet::VoCone cone = vofleet::truncated_cone(p, vb, 1.0, 2.0);
  EXPECT_FALSE(cone.overlapping);
  EXPECT_NEAR((cone.apex - vb).norm(), 0.0, 1e-12);
  EXPECT_NEAR((cone.cap_center - Vec2{2.8, -0.2}).norm(), 0.0, 1e-12);
  EXPECT_NEAR(cone.cap_radius, 0.5, 1e-12);
  const double half = std::asin(0.2);
  EXPECT_NEAR((cone.left - Vec2{std::cos(half), std::sin(half)}).norm(), 0.0, 1e-12);
  EXPECT_NEAR((cone.right - Vec2{std::cos(half), -std::sin(half)}).norm(), 0.0, 1e-12);
  // Tangent: the cap centre is cap_radius from each leg's line.
  for (const Vec2& leg : {cone.left, cone.right}) {
    const Vec2 d = cone.cap_center - cone.apex;
    EXPECT_NEAR(std::abs(leg.x() * d.y() - leg.y() * d.x()), cone.cap_radius, 1e-12);
  }
  // A rotated case agrees with in_truncated_cone: just inside either leg, beyond the cap, is in
  // the cone; just outside is not.
  std::mt19937 rng(12u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const double a = 2.0 * kPi * unit(rng);
    const double dist = 2.0 + 4.0 * unit(rng);
    const double r = 0.3 + 1.2 * unit(rng);
    const double tau = 1.0 + 3.0 * unit(rng);
    const Vec2 rel{dist * std::cos(a), dist * std::sin(a)};
    const Vec2 vel{unit(rng) - 0.5, unit(rng) - 0.5};
    const vofleet::VoCone c = vofleet::truncated_cone(rel, vel, r, tau);
    ASSERT_FALSE(c.overlapping) << "case " << i;
    const Vec2 axis = rel.normalized();
    for (const Vec2& leg : {c.left, c.right}) {
      ASSERT_NEAR(leg.norm(), 1.0, 1e-12) << "case " << i;
      ASSERT_NEAR(leg.dot(axis), std::sqrt(1.0 - (r / dist) * (r / dist)), 1e-9) << "case " << i;
      // Points on the leg, well beyond the cap (speed 2 |p| / tau), nudged in and out.
      const Vec2 on_leg = leg * (2.0 * dist / tau);
      const Vec2 inward = (axis - leg * leg.dot(axis)).normalized();
      ASSERT_TRUE(vofleet::in_truncated_cone(rel, on_leg + 1e-6 * inward, r, tau)) << "case " << i;
      ASSERT_FALSE(vofleet::in_truncated_cone(rel, on_leg - 1e-6 * inward, r, tau)) << "case " << i;
    }
  }
  // Overlapping pair: flagged.
  EXPECT_TRUE(vofleet::truncated_cone(Vec2{0.5, 0.0}, Vec2{0, 0}, 1.0, 2.0).overlapping);
}

// ---------------------------------------------------------------- configuration

TEST(VoParamsValidate, RejectsBadValues) {
  EXPECT_NO_THROW(VoParams{}.validate());
  EXPECT_EQ(VoParams{}.grid_samples(), 11 * 21);
  auto expect_bad = [](VoParams p, const std::string& field) {
    try {
      p.validate("robots[0].vo");
      ADD_FAILURE() << "no ConfigError for " << field;
    } catch (const vofleet::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("robots[0].vo." + field), std::string::npos) << e.what();
    }
    EXPECT_THROW(VoPlanner(p, DiffDriveParams{}), vofleet::ConfigError) << field;
  };
  VoParams p;
  p.horizon_s = 0.0;
  expect_bad(p, "horizon_s");
  p = VoParams{};
  p.static_horizon_s = kNaN;
  expect_bad(p, "static_horizon_s");
  p = VoParams{};
  p.safety_margin_m = -0.1;
  expect_bad(p, "safety_margin_m");
  p = VoParams{};
  p.linear_samples = 1;
  expect_bad(p, "linear_samples");
  p = VoParams{};
  p.angular_samples = 0;
  expect_bad(p, "angular_samples");
  p = VoParams{};
  p.weight_command = -1.0;
  expect_bad(p, "weight_command");
  p = VoParams{};
  p.weight_heading = kNaN;
  expect_bad(p, "weight_heading");
  p = VoParams{};
  p.neighbour_range_m = 0.0;
  expect_bad(p, "neighbour_range_m");
  p = VoParams{};
  p.arc_segments = 0;
  expect_bad(p, "arc_segments");
  p = VoParams{};
  p.arc_segments = 17;
  expect_bad(p, "arc_segments");
  p = VoParams{};
  p.weight_slot = -0.5;
  expect_bad(p, "weight_slot");
  p = VoParams{};
  p.slot_lookahead_s = 0.0;
  expect_bad(p, "slot_lookahead_s");
  p = VoParams{};
  p.slot_lookahead_s = p.horizon_s + 0.5;  // beyond what the pieces check
  expect_bad(p, "slot_lookahead_s");
  p = VoParams{};
  p.slot_lookahead_s = p.horizon_s;
  EXPECT_NO_THROW(p.validate());
  EXPECT_EQ(VoParams{}.weight_slot, 0.0);  // off by default: existing results do not change
  p = VoParams{};
  p.arc_segments = 16;
  EXPECT_NO_THROW(p.validate());
  // A bad drive is rejected by the planner too.
  DiffDriveParams bad_drive;
  bad_drive.w_max_radps = 0.0;
  EXPECT_THROW(VoPlanner(VoParams{}, bad_drive), vofleet::ConfigError);
}

// ---------------------------------------------------------------- formation-aware avoidance

// A random slot ahead, within a few metres of the robot (where a lagging follower's slot is).
Vec2 random_slot(std::mt19937& rng, const Pose2& pose) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double bearing = 2.0 * kPi * unit(rng), range = 4.0 * unit(rng);
  return pose.position() + range * Vec2{std::cos(bearing), std::sin(bearing)};
}

// The slot term only orders the samples: on random scenes the status is the same with and
// without it, the preferred command is returned unchanged when it is free, and the command
// chosen while avoiding is admissible for the planner without the slot term (the preferred
// command of a plan returns unchanged exactly when it is admissible).
TEST(VoPlannerSlotTerm, NeverChangesWhatIsAdmissible) {
  const int cases = property_cases(2000);
  const unsigned seed = 20261215u;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scene scene;
  std::unique_ptr<VoPlanner> plain, with_slot;
  int avoiding = 0, changed = 0;
  for (int i = 0; i < cases; ++i) {
    if (i % 50 == 0) {
      random_params(rng, scene);
      VoParams slot_params = scene.vo;
      slot_params.weight_slot = 0.5 + 4.0 * unit(rng);
      slot_params.slot_lookahead_s = scene.vo.horizon_s * (0.2 + 0.8 * unit(rng));
      scene.vo.slot_lookahead_s = slot_params.slot_lookahead_s;
      plain = std::make_unique<VoPlanner>(scene.vo, scene.drive);
      with_slot = std::make_unique<VoPlanner>(slot_params, scene.drive);
    }
    random_robot(rng, scene);
    const Vec2 slot = random_slot(rng, scene.robot.pose);
    SCOPED_TRACE("seed " + std::to_string(seed) + " case " + std::to_string(i) + ": " + describe(scene) +
                 " slot (" + std::to_string(slot.x()) + ", " + std::to_string(slot.y()) + ")");
    const PlanResult a = plain->plan(scene.robot, scene.preferred, scene.target, scene.moving, scene.statics,
                                     scene.dt);
    const PlanResult b = with_slot->plan(scene.robot, scene.preferred, scene.target, scene.moving,
                                         scene.statics, scene.dt, &slot);
    ASSERT_EQ(a.status, b.status);
    // Without a slot the term is off: the same result in every respect.
    const PlanResult no_slot = with_slot->plan(scene.robot, scene.preferred, scene.target, scene.moving,
                                               scene.statics, scene.dt);
    ASSERT_TRUE(same_result(a, no_slot));
    if (a.status == PlanStatus::free) {
      EXPECT_EQ(b.command.v, a.command.v);
      EXPECT_EQ(b.command.w, a.command.w);
    } else if (b.status == PlanStatus::avoiding) {
      ++avoiding;
      if (b.command.v != a.command.v || b.command.w != a.command.w) ++changed;
      const PlanResult check = plain->plan(scene.robot, b.command, scene.target, scene.moving, scene.statics,
                                           scene.dt);
      EXPECT_EQ(check.status, PlanStatus::free) << "chosen (" << b.command.v << ", " << b.command.w << ")";
    }
  }
  // The scenes exercise the term: many avoid, and the slot changes the choice in some of them.
  EXPECT_GT(avoiding, cases / 10);
  EXPECT_GT(changed, avoiding / 10);
}

// With the slot term alone, the command chosen while avoiding is, of every admissible grid
// sample, one whose position at slot_lookahead_s (the closed-form arc, computed here) is
// nearest the slot.
TEST(VoPlannerSlotTerm, ChoosesTheAdmissibleSampleNearestTheSlot) {
  const unsigned seed = 815u;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    Scene scene;
    random_params(rng, scene);
    scene.drive.wheel_speed_max_radps = kInf;  // the grid is then the plain (v, w) box
    scene.vo.linear_samples = 4 + static_cast<int>(rng() % 5);
    scene.vo.angular_samples = 5 + static_cast<int>(rng() % 7);
    scene.vo.weight_command = scene.vo.weight_heading = 0.0;
    scene.vo.weight_keep_right = scene.vo.weight_slowdown = 0.0;
    VoParams slot_params = scene.vo;
    slot_params.weight_slot = 1.0;
    slot_params.slot_lookahead_s = scene.vo.horizon_s * (0.2 + 0.8 * unit(rng));
    VoPlanner plain(scene.vo, scene.drive), with_slot(slot_params, scene.drive);
    random_robot(rng, scene);
    const Vec2 slot = random_slot(rng, scene.robot.pose);
    SCOPED_TRACE("seed " + std::to_string(seed) + " case " + std::to_string(i) + ": " + describe(scene));
    const PlanResult b = with_slot.plan(scene.robot, scene.preferred, scene.target, scene.moving, scene.statics,
                                        scene.dt, &slot);
    if (b.status != PlanStatus::avoiding) continue;
    const double T = slot_params.slot_lookahead_s;
    const double chosen = (arc_position(scene.robot.pose, b.command, T) - slot).norm();
    const int nv = scene.vo.linear_samples, nw = scene.vo.angular_samples;
    for (int iv = 0; iv < nv; ++iv) {
      for (int iw = 0; iw < nw; ++iw) {
        const Twist g{scene.drive.v_min_mps + (scene.drive.v_max_mps - scene.drive.v_min_mps) * iv / (nv - 1),
                      scene.drive.w_max_radps * (2.0 * iw / (nw - 1) - 1.0)};
        const PlanResult oracle = plain.plan(scene.robot, g, scene.target, scene.moving, scene.statics, scene.dt);
        if (oracle.status != PlanStatus::free) continue;  // not admissible
        EXPECT_LE(chosen, (arc_position(scene.robot.pose, g, T) - slot).norm() + 1e-9)
            << "chosen (" << b.command.v << ", " << b.command.w << "), nearer admissible (" << g.v << ", " << g.w
            << ")";
      }
    }
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(VoPlanner, StatusNamesAreDistinct) {
  const PlanStatus all[] = {PlanStatus::free, PlanStatus::avoiding, PlanStatus::no_admissible,
                            PlanStatus::invalid_input, PlanStatus::braking};
  for (PlanStatus a : all) {
    ASSERT_NE(vofleet::to_string(a), nullptr);
    EXPECT_GT(std::string(vofleet::to_string(a)).size(), 0u);
    for (PlanStatus b : all) {
      if (a != b) {
        EXPECT_NE(std::string(vofleet::to_string(a)), std::string(vofleet::to_string(b)));
      }
    }
  }
}

// ---------------------------------------------------------------- the shared grid

// Planners whose grid comes out the same share one (read only). Each variant below differs from
// the first in one thing the grid depends on (the wheel's size and track width matter only with
// a wheel-speed limit: those two differ from the limited variant instead); run together they
// must answer exactly as each does alone (created after the last one is gone, so that nothing
// is shared), call for call.
TEST(VoPlannerSharedGrid, PlannersAliveTogetherAnswerAsEachAlone) {
  VoParams base_vo;
  base_vo.weight_slot = 1.0;  // so that slot_lookahead_s shows in the answers
  const DiffDriveParams base_drive;
  std::vector<std::pair<VoParams, DiffDriveParams>> variants(14, {base_vo, base_drive});
  variants[1].first.linear_samples += 1;
  variants[2].first.angular_samples += 2;
  variants[3].first.arc_segments = 5;
  variants[4].first.horizon_s = 2.0;
  variants[5].first.static_horizon_s = 1.0;
  variants[6].first.slot_lookahead_s = 0.5;
  variants[7].first.arc_inflation = false;
  for (std::size_t v : {8, 9, 13}) variants[v].second.wheel_speed_max_radps = 4.0;
  variants[8].second.wheel_radius_m = 0.12;
  variants[9].second.track_width_m = 0.3;
  variants[10].second.v_max_mps = 0.8;
  variants[11].second.v_min_mps = -0.2;
  variants[12].second.w_max_radps = 1.5;
  std::mt19937 rng(20261215);
  std::vector<Scene> scenes(40);
  for (Scene& scene : scenes) {
    scene.vo = base_vo;
    scene.drive = base_drive;
    random_robot(rng, scene);
  }
  auto run = [&](VoPlanner& planner, const Scene& scene) {
    const Vec2 slot = scene.target + Vec2(0.5, -0.5);
    return planner.plan(scene.robot, scene.preferred, scene.target, scene.moving, scene.statics, scene.dt, &slot);
  };
  std::vector<std::vector<PlanResult>> alone(variants.size());
  for (std::size_t v = 0; v < variants.size(); ++v) {
    VoPlanner planner(variants[v].first, variants[v].second);
    for (const Scene& scene : scenes) alone[v].push_back(run(planner, scene));
  }
  std::vector<VoPlanner> together;
  for (const auto& [vo, drive] : variants) together.emplace_back(vo, drive);
  int differing = 0;  // answers that differ from the first variant's: the variants do matter
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const PlanResult result = run(together[v], scenes[k]);
      EXPECT_TRUE(same_result(result, alone[v][k])) << "variant " << v << ", " << describe(scenes[k]);
      if (!same_result(alone[v][k], alone[0][k])) ++differing;
    }
  }
  EXPECT_GT(differing, 0);
}

// A planner's answer depends on its inputs alone. What its last call saw only decides how it
// searches: after a call that tested many samples (100 or more) it first rules out the nearest
// disc's cone for the whole grid at once, and a search for the fallback starts where the last
// one ended. A planner that has planned a crowd before answers every call as a new one does.
TEST(VoPlannerHistory, TheAnswerDoesNotDependOnTheLastCall) {
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int after_long = 0, avoiding_after_long = 0, none_after_long = 0;
  for (int block = 0; block < 30; ++block) {
    Scene base;
    random_params(rng, base);
    VoPlanner primed(base.vo, base.drive);
    int last_evaluated = 0;
    for (int k = 0; k < 20; ++k) {
      Scene s = base;
      random_robot(rng, s);
      // A crowd round the robot, from loose to pressed: no admissible sample in some calls,
      // a long search in others.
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
      VoPlanner fresh(s.vo, s.drive);
      const PlanResult expected = fresh.plan(s.robot, s.preferred, s.target, s.moving, s.statics, s.dt);
      const PlanResult got = primed.plan(s.robot, s.preferred, s.target, s.moving, s.statics, s.dt);
      EXPECT_TRUE(same_result(got, expected)) << "block " << block << " call " << k << ": " << describe(s);
      EXPECT_EQ(got.time_to_collision_s, expected.time_to_collision_s) << describe(s);
      if (last_evaluated >= 100) {
        ++after_long;
        avoiding_after_long += got.status == PlanStatus::avoiding ? 1 : 0;
        none_after_long += got.status == PlanStatus::no_admissible || got.status == PlanStatus::braking ? 1 : 0;
      }
      last_evaluated = got.samples_evaluated;
    }
  }
  // The cases that matter occurred: calls after a long search that avoid and that find nothing.
  EXPECT_GT(avoiding_after_long, 10) << after_long;
  EXPECT_GT(none_after_long, 10) << after_long;
}

// With acceleration limits each planner keeps its own grid, rebuilt as its window moves: a copy
// that plans from another speed leaves the original's grid alone.
TEST(VoPlannerSharedGrid, ACopyWithAccelerationLimitsHasItsOwnGrid) {
  DiffDriveParams drive;
  drive.accel_max_mps2 = 0.5;
  drive.angular_accel_max_radps2 = 2.0;
  std::mt19937 rng(7);
  Scene scene;
  scene.drive = drive;
  random_robot(rng, scene);
  scene.robot.current = Twist{0.1, 0.0};
  VoPlanner original(scene.vo, drive);
  const PlanResult first = original.plan(scene.robot, scene.preferred, scene.target, scene.moving, scene.statics,
                                         scene.dt);
  VoPlanner copy = original;
  PlannerRobot fast = scene.robot;
  fast.current = Twist{0.45, 0.5};  // another window
  copy.plan(fast, scene.preferred, scene.target, scene.moving, scene.statics, scene.dt);
  const PlanResult again = original.plan(scene.robot, scene.preferred, scene.target, scene.moving, scene.statics,
                                         scene.dt);
  EXPECT_TRUE(same_result(first, again));
  VoPlanner fresh(scene.vo, drive);
  EXPECT_TRUE(same_result(first, fresh.plan(scene.robot, scene.preferred, scene.target, scene.moving,
                                            scene.statics, scene.dt)));
}

}  // namespace
