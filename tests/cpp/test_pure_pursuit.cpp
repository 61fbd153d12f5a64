// Tests of the Pure Pursuit path tracker (eq 3, 4) in closed loop with the exact integration.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/error.hpp"
#include "vofleet/pure_pursuit.hpp"

namespace {

using vofleet::DiffDriveParams;
using vofleet::Pose2;
using vofleet::PurePursuit;
using vofleet::PurePursuitParams;
using vofleet::PursuitCommand;
using vofleet::Twist;
using vofleet::Vec2;
using vofleet_test::describe;
using vofleet_test::kPi;
using vofleet_test::limit_violation;
using vofleet_test::seg_distance;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kDt = 0.1;

double polyline_distance(const std::vector<Vec2>& path, const Vec2& p) {
  double best = (p - path.front()).norm();
  for (std::size_t i = 0; i + 1 < path.size(); ++i) best = std::min(best, seg_distance(p, path[i], path[i + 1]));
  return best;
}

struct PursuitRun {
  std::vector<Pose2> poses;             // poses[k] is the pose at the k-th update
  std::vector<PursuitCommand> commands;  // commands[k] from poses[k]
  int reached_at = -1;                  // first update that reported reached
};

PursuitRun drive(PurePursuit& pp, Pose2 pose, const DiffDriveParams& drive_params, int max_steps) {
  PursuitRun run;
  for (int k = 0; k < max_steps; ++k) {
    const PursuitCommand cmd = pp.update(pose, drive_params);
    run.poses.push_back(pose);
    run.commands.push_back(cmd);
    if (cmd.reached && run.reached_at < 0) run.reached_at = k;
    pose = vofleet::integrate(pose, cmd.command, kDt);
  }
  return run;
}

TEST(PurePursuit, FollowsLShapedPathToItsEnd) {
  const std::vector<Vec2> path{{0, 0}, {5, 0}, {5, 5}};
  const Vec2 goal = path.back();
  const Vec2 corner = path[1];
  const DiffDriveParams drive_params;  // v_max 0.5, w_max 1
  PurePursuitParams params;            // Ld 1, t 1, tolerance 0.1
  PurePursuit pp(path, params);
  // 10 m at 0.5 m/s is 20 s; 60 s is ample.
  const PursuitRun run = drive(pp, Pose2{0, 0, 0}, drive_params, 600);

  ASSERT_GE(run.reached_at, 0) << "never reached the goal; final "
                               << describe(run.poses.back());
  EXPECT_LT(run.reached_at * kDt, 40.0);
  double corner_distance = std::numeric_limits<double>::infinity();
  double worst_deviation = 0.0;
  double max_v = 0.0;
  for (std::size_t k = 0; k < run.poses.size(); ++k) {
    const Twist& c = run.commands[k].command;
    SCOPED_TRACE("step " + std::to_string(k) + " " + describe(run.poses[k]) + " " + describe(c));
    ASSERT_EQ(limit_violation(c, drive_params), "");
    ASSERT_GE(c.v, 0.0);
    corner_distance = std::min(corner_distance, (run.poses[k].position() - corner).norm());
    worst_deviation = std::max(worst_deviation, polyline_distance(path, run.poses[k].position()));
    max_v = std::max(max_v, c.v);
    ASSERT_NEAR(run.commands[k].distance_to_goal_m, (run.poses[k].position() - goal).norm(), 1e-9);
    if (k >= static_cast<std::size_t>(run.reached_at)) {
      ASSERT_TRUE(run.commands[k].reached) << "reached is latched";
    }
  }
  // Passes near the corner and stays near the path (Ld = 1 cuts the corner a little).
  EXPECT_LT(corner_distance, 0.5);
  EXPECT_LT(worst_deviation, 0.5);
  // It does drive at full speed on the straights.
  EXPECT_NEAR(max_v, drive_params.v_max_mps, 1e-9);

  // Stops within the goal tolerance, with a zero command, and stays put.
  const Pose2 stop_pose = run.poses[static_cast<std::size_t>(run.reached_at)];
  EXPECT_LE((stop_pose.position() - goal).norm(), params.goal_tolerance_m + 1e-9);
  const Pose2 final_pose = run.poses.back();
  EXPECT_LE((final_pose.position() - goal).norm(), params.goal_tolerance_m + 1e-9);
  EXPECT_EQ(run.commands.back().command.v, 0.0);
  EXPECT_EQ(run.commands.back().command.w, 0.0);
  EXPECT_TRUE(pp.reached());
  Pose2 pose = final_pose;
  for (int k = 0; k < 50; ++k) {
    const PursuitCommand cmd = pp.update(pose, drive_params);
    ASSERT_TRUE(cmd.reached);
    ASSERT_EQ(cmd.command.v, 0.0);
    ASSERT_EQ(cmd.command.w, 0.0);
    pose = vofleet::integrate(pose, cmd.command, kDt);
  }
  EXPECT_EQ(pose.x, final_pose.x);
  EXPECT_EQ(pose.y, final_pose.y);
}

TEST(PurePursuit, SlowsDownApproachingTheLastWaypoint) {
  const std::vector<Vec2> path{{0, 0}, {5, 0}, {5, 5}};
  const Vec2 goal = path.back();
  const DiffDriveParams drive_params;
  PurePursuitParams params;
  PurePursuit pp(path, params);
  const PursuitRun run = drive(pp, Pose2{0, 0, 0}, drive_params, 600);
  ASSERT_GE(run.reached_at, 0);
  bool slowed = false;
  for (int k = 0; k < run.reached_at; ++k) {
    const PursuitCommand& cmd = run.commands[static_cast<std::size_t>(k)];
    const double to_goal = (run.poses[static_cast<std::size_t>(k)].position() - goal).norm();
    if ((cmd.target - goal).norm() < 1e-9) {
      // eq (4) with the goal as target: v = min(d / t, v_max), d the distance to the goal.
      ASSERT_LE(cmd.command.v, to_goal / params.time_constant_s + 1e-9)
          << "step " << k << " " << describe(cmd.command) << " distance " << to_goal;
    }
    if (to_goal < 0.3) {
      ASSERT_LT(cmd.command.v, 0.3 / params.time_constant_s + 1e-9) << "step " << k;
      slowed = true;
    }
  }
  EXPECT_TRUE(slowed) << "never came within 0.3 m of the goal before reaching it";
  // Over the last 2 m the speed does not increase any more.
  double previous = std::numeric_limits<double>::infinity();
  for (int k = 0; k < run.reached_at; ++k) {
    const double to_goal = (run.poses[static_cast<std::size_t>(k)].position() - goal).norm();
    if (to_goal > 0.8) continue;
    const double v = run.commands[static_cast<std::size_t>(k)].command.v;
    EXPECT_LE(v, previous + 1e-9) << "step " << k << " distance " << to_goal;
    previous = v;
  }
}

TEST(PurePursuit, LookaheadMovesMonotonicallyAlongADoublingBackPath) {
  // A hairpin: the goal is only 1 m from the start, but the path goes round (4, 0.5).
  const std::vector<Vec2> path{{0, 0}, {4, 0}, {4, 1.5}, {0, 1.5}};
  const DiffDriveParams drive_params;
  PurePursuit pp(path, PurePursuitParams{});
  Pose2 pose{0, 0, 0};
  double max_x = 0.0;
  std::size_t segment = 0;
  bool reached = false;
  for (int k = 0; k < 1000 && !reached; ++k) {
    const PursuitCommand cmd = pp.update(pose, drive_params);
    ASSERT_GE(pp.segment(), segment) << "step " << k << ": the segment index went back";
    segment = pp.segment();
    reached = cmd.reached;
    pose = vofleet::integrate(pose, cmd.command, kDt);
    max_x = std::max(max_x, pose.x);
  }
  EXPECT_TRUE(reached);
  EXPECT_GT(max_x, 3.5) << "took a short cut instead of following the path in order";
  EXPECT_LE((pose.position() - path.back()).norm(), 0.1 + 1e-9);
  EXPECT_EQ(pp.segment(), path.size() - 2);

  pp.reset();
  EXPECT_FALSE(pp.reached());
  EXPECT_EQ(pp.segment(), 0u);
}

TEST(PurePursuit, ConvergesOntoAStraightPathFromAnOffset) {
  const std::vector<Vec2> path{{0, 0}, {12, 0}};
  const DiffDriveParams drive_params;
  PurePursuit pp(path, PurePursuitParams{});
  Pose2 pose{0, 1.0, 0.3};
  for (int k = 0; k < 200; ++k) pose = vofleet::integrate(pose, pp.update(pose, drive_params).command, kDt);
  // After 20 s (about 10 m) the robot is on the line.
  EXPECT_LT(std::abs(pose.y), 0.05) << describe(pose);
  EXPECT_LT(std::abs(vofleet_test::angle_diff(pose.theta, 0.0)), 0.1) << describe(pose);
}

TEST(PurePursuit, SingleWaypoint) {
  const DiffDriveParams drive_params;
  PurePursuit pp({Vec2{2, 1}}, PurePursuitParams{});
  const PursuitRun run = drive(pp, Pose2{0, 0, 0}, drive_params, 300);
  ASSERT_GE(run.reached_at, 0);
  EXPECT_LE((run.poses.back().position() - Vec2{2, 1}).norm(), 0.1 + 1e-9);
}

// Once home, a robot pushed off its goal by more than station_keeping_m drives back to within
// goal_tolerance_m; a smaller push is left alone, and 0 leaves every push alone.
TEST(PurePursuit, StationKeepingBringsAPushedRobotBackToItsGoal) {
  const DiffDriveParams drive_params;
  const Vec2 goal{2, 1};
  PurePursuitParams params;
  ASSERT_GT(params.station_keeping_m, params.goal_tolerance_m);  // on by default
  PurePursuit pp({goal}, params);
  const PursuitRun run = drive(pp, Pose2{0, 0, 0}, drive_params, 300);
  ASSERT_GE(run.reached_at, 0);
  const Pose2 home = run.poses.back();

  const Pose2 nudged{goal.x() + 0.5 * params.station_keeping_m, goal.y(), home.theta};
  const PursuitCommand small = pp.update(nudged, drive_params);
  EXPECT_TRUE(small.reached);
  EXPECT_EQ(small.command.v, 0.0);
  EXPECT_EQ(small.command.w, 0.0);

  const PursuitRun back = drive(pp, Pose2{goal.x() - 0.4, goal.y() - 0.7, 1.0}, drive_params, 200);
  EXPECT_TRUE(std::all_of(back.commands.begin(), back.commands.end(), [](const PursuitCommand& c) { return c.reached; }));
  EXPECT_GT(std::abs(back.commands.front().command.v) + std::abs(back.commands.front().command.w), 0.0);
  EXPECT_LE((back.poses.back().position() - goal).norm(), params.goal_tolerance_m + 1e-9) << describe(back.poses.back());
  EXPECT_EQ(back.commands.back().command.v, 0.0);
  for (const PursuitCommand& c : back.commands) EXPECT_EQ(limit_violation(c.command, drive_params), "");

  params.station_keeping_m = 0.0;
  PurePursuit off({goal}, params);
  ASSERT_GE(drive(off, Pose2{0, 0, 0}, drive_params, 300).reached_at, 0);
  const PursuitCommand stays = off.update(Pose2{goal.x() - 0.4, goal.y() - 0.7, 1.0}, drive_params);
  EXPECT_TRUE(stays.reached);
  EXPECT_EQ(stays.command.v, 0.0);
  EXPECT_EQ(stays.command.w, 0.0);
}

TEST(PurePursuit, RejectsBadConfiguration) {
  EXPECT_THROW(PurePursuit(std::vector<Vec2>{}), vofleet::ConfigError);
  EXPECT_THROW(PurePursuit(std::vector<Vec2>{{0, 0}, {kNaN, 1}}), vofleet::ConfigError);
  PurePursuitParams p;
  p.lookahead_m = 0.0;
  EXPECT_THROW(p.validate(), vofleet::ConfigError);
  EXPECT_THROW(PurePursuit(std::vector<Vec2>{{0, 0}, {1, 0}}, p), vofleet::ConfigError);
  p = PurePursuitParams{};
  p.time_constant_s = -1.0;
  try {
    p.validate("robots[0].pursuit");
    ADD_FAILURE() << "no ConfigError";
  } catch (const vofleet::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("robots[0].pursuit.time_constant_s"), std::string::npos) << e.what();
  }
  p = PurePursuitParams{};
  p.goal_tolerance_m = 0.0;
  EXPECT_THROW(p.validate(), vofleet::ConfigError);
  p = PurePursuitParams{};
  p.station_keeping_m = -0.1;
  EXPECT_THROW(p.validate(), vofleet::ConfigError);
  EXPECT_NO_THROW(PurePursuitParams{}.validate());
}

// ---------------------------------------------------------------- steer_towards

TEST(SteerTowards, PurePursuitLaw) {
  const DiffDriveParams drive_params;  // v_max 0.5, w_max 1
  const Pose2 origin{0, 0, 0};
  // Straight ahead, near: v = d / t.
  Twist t = vofleet::steer_towards(origin, Vec2{0.3, 0}, 1.0, drive_params);
  EXPECT_NEAR(t.v, 0.3, 1e-12);
  EXPECT_NEAR(t.w, 0.0, 1e-12);
  // Straight ahead, far: v = v_max.
  t = vofleet::steer_towards(origin, Vec2{5, 0}, 1.0, drive_params);
  EXPECT_NEAR(t.v, 0.5, 1e-12);
  EXPECT_NEAR(t.w, 0.0, 1e-12);
  // At 45 degrees on the left: d = sqrt 2, v = 0.5, w = 2 * 0.5 * sin(pi/4) / sqrt 2 = 0.5.
  t = vofleet::steer_towards(origin, Vec2{1, 1}, 1.0, drive_params);
  EXPECT_NEAR(t.v, 0.5, 1e-12);
  EXPECT_NEAR(t.w, 0.5, 1e-12);
  // Same on the right, with the robot rotated: the law lives in the robot's frame.
  const Pose2 rotated{1, 2, kPi / 2};
  t = vofleet::steer_towards(rotated, Vec2{2, 3}, 1.0, drive_params);  // ahead-right at 45 degrees
  EXPECT_NEAR(t.v, 0.5, 1e-12);
  EXPECT_NEAR(t.w, -0.5, 1e-12);
  // A sharp turn is clamped with the curvature kept: target (0.2, 0.2): d = 0.283, v = 0.283,
  // w = 2 v sin(pi/4) / d = 1.414 > w_max -> factor 1 / 1.414.
  t = vofleet::steer_towards(origin, Vec2{0.2, 0.2}, 1.0, drive_params);
  EXPECT_NEAR(t.w, 1.0, 1e-12);
  EXPECT_NEAR(t.v, std::hypot(0.2, 0.2) / std::sqrt(2.0), 1e-12);
  // Behind: turn on the spot towards it.
  t = vofleet::steer_towards(origin, Vec2{-2, 0.5}, 1.0, drive_params);
  EXPECT_EQ(t.v, 0.0);
  EXPECT_NEAR(t.w, drive_params.w_max_radps, 1e-12);
  t = vofleet::steer_towards(origin, Vec2{-2, -0.5}, 1.0, drive_params);
  EXPECT_EQ(t.v, 0.0);
  EXPECT_NEAR(t.w, -drive_params.w_max_radps, 1e-12);
}

}  // namespace
