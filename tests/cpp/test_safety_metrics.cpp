// Safety metrics of a run: at-fault and passive collisions, stalls, oscillation.
#include <gtest/gtest.h>

#include "vofleet/error.hpp"
#include "vofleet/simulation.hpp"

namespace {

using namespace vofleet;

RobotConfig robot(const std::string& name, Pose2 start, std::vector<Vec2> path) {
  RobotConfig r;
  r.name = name;
  r.start = start;
  r.path = std::move(path);
  return r;
}

TEST(SafetyMetrics, AHumanWalkingIntoAStandingRobotIsPassive) {
  WorldConfig w;
  w.time_limit_s = 10.0;
  w.linger_s = 10.0;
  // The robot is at its goal already and stands (no planner to flee with); a human walks
  // straight into it.
  RobotConfig r = robot("r", {0, 0, 0}, {{0, 0}});
  r.avoidance = false;
  w.robots.push_back(r);
  HumanConfig h;
  h.start = {4.0, 0.0};
  h.velocity = {-1.0, 0.0};
  w.humans.push_back(h);
  Simulation sim(w);
  const RunMetrics m = sim.run();
  ASSERT_EQ(m.collisions.robot_human, 1);
  EXPECT_EQ(m.robots[0].passive.robot_human, 1);
  EXPECT_EQ(m.robots[0].at_fault.total(), 0);
  EXPECT_EQ(m.passive.robot_human, 1);
  EXPECT_EQ(m.at_fault.total(), 0);
}

TEST(SafetyMetrics, DrivingIntoABoxIsAtFault) {
  WorldConfig w;
  w.time_limit_s = 20.0;
  RobotConfig r = robot("r", {0, 0, 0}, {{0, 0}, {6, 0}});
  r.avoidance = false;  // the preferred command straight to the wheels
  w.robots.push_back(r);
  w.statics.push_back(StaticObstacle::make_box({3.0, 0.0}, 0.5, 2.0));
  Simulation sim(w);
  const RunMetrics m = sim.run();
  ASSERT_GE(m.collisions.robot_static, 1);
  EXPECT_EQ(m.robots[0].at_fault.robot_static, m.collisions.robot_static);
  EXPECT_EQ(m.robots[0].passive.total(), 0);
}

TEST(SafetyMetrics, ARobotThatCanNotGetThroughStalls) {
  WorldConfig w;
  w.time_limit_s = 30.0;
  w.stall_window_s = 3.0;
  w.stall_distance_m = 0.1;
  // A wall across the path, far wider than the look-ahead, and no detour: the VO stops the
  // robot in front of it.
  RobotConfig r = robot("r", {0, 0, 0}, {{0, 0}, {8, 0}});
  r.detour.enabled = false;
  w.robots.push_back(r);
  w.statics.push_back(StaticObstacle::make_box({4.0, 0.0}, 0.4, 30.0));
  Simulation sim(w);
  const RunMetrics m = sim.run();
  EXPECT_EQ(sim.state(), RunState::time_limit);
  EXPECT_EQ(m.collisions.total(), 0);
  EXPECT_GE(m.robots[0].stalls, 1);
  EXPECT_GT(m.robots[0].stalled_s, 10.0);
  EXPECT_EQ(m.stalls, m.robots[0].stalls);
}

TEST(SafetyMetrics, AFreeRunHasNoStallAndNoOscillation) {
  WorldConfig w;
  w.robots.push_back(robot("r", {0, 0, 0}, {{0, 0}, {6, 0}}));
  Simulation sim(w);
  const RunMetrics m = sim.run();
  EXPECT_TRUE(m.completed);
  EXPECT_EQ(m.robots[0].stalls, 0);
  EXPECT_EQ(m.robots[0].stalled_s, 0.0);
  EXPECT_EQ(m.robots[0].w_sign_changes_per_min, 0.0);
}

TEST(SafetyMetrics, OscillationCountsSignChangesOfW) {
  // A slalom path turns left and right alternately: the sign of w changes at each bend.
  WorldConfig w;
  w.time_limit_s = 60.0;
  w.robots.push_back(robot("r", {0, 0, 0}, {{0, 0}, {2, 1}, {4, -1}, {6, 1}, {8, -1}, {10, 0}}));
  Simulation sim(w);
  const RunMetrics m = sim.run();
  ASSERT_TRUE(m.completed);
  const double changes = m.robots[0].w_sign_changes_per_min * m.duration_s / 60.0;
  EXPECT_GE(changes, 4.0 - 1e-9);
  EXPECT_LE(changes, 12.0);
}

TEST(SafetyMetrics, BadThresholdsAreRejected) {
  WorldConfig w;
  w.robots.push_back(robot("r", {0, 0, 0}, {{1, 0}}));
  w.stall_window_s = 0.0;
  EXPECT_THROW(w.validate(), ConfigError);
  w.stall_window_s = 5.0;
  w.moving_threshold_mps = -0.1;
  EXPECT_THROW(w.validate(), ConfigError);
}

}  // namespace
