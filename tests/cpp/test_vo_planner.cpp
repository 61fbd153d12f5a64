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
#include "vo_scenes.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/error.hpp"
#include "vofleet/geometry.hpp"
#include "vofleet/vo_planner.hpp"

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
using vofleet_test::max_samples;
using vofleet_test::property_cases;
using vofleet_test::random_params;
using vofleet_test::random_robot;
using vofleet_test::same_result;
using vofleet_test::Scene;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kTolerance = 1e-6;  // m, on the brute-force clearance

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
  // Closing at 1 m/s from a gap (beyond the radii, 0.6 m, and the margin, 0.1 m) of 0.75 tau:
  // contact with the margin at 0.75 tau.
  const double gap_m = 0.75 * vo.horizon_s;
  const std::vector<MovingDisc> moving{{Vec2{0.7 + gap_m, 0.0}, Vec2{-0.5, 0.0}, 0.3}};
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

}  // namespace
