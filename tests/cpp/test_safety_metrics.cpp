// Safety metrics of a run: at-fault and passive collisions, stalls, oscillation.
#include <gtest/gtest.h>

#include "vofleet/error.hpp"
#include "vofleet/sim/simulation.hpp"

#include <limits>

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

// A human overtakes a driving robot from behind, faster than it can drive: with passive safety
// the robot brakes and is standing when contact comes (passive); without it, it flees at full
// speed, is caught all the same, and the contact is at fault.
TEST(SafetyMetrics, PassiveSafetyMeetsAFasterHumanAtRest) {
  for (bool passive_safety : {true, false}) {
    SCOPED_TRACE(passive_safety ? "passive safety on" : "passive safety off");
    WorldConfig w;
    w.time_limit_s = 20.0;
    RobotConfig r = robot("r", {0, 0, 0}, {{0, 0}, {20, 0}});
    r.vo.passive_safety = passive_safety;
    w.robots.push_back(r);
    HumanConfig h;
    h.start = {-1.2, 0.0};
    h.velocity = {1.5, 0.0};  // v_max is 0.5 m/s: no time to get out of the way
    w.humans.push_back(h);
    Simulation sim(w);
    const RunMetrics m = sim.run();
    ASSERT_GE(m.collisions.robot_human, 1);
    if (passive_safety) {
      EXPECT_EQ(m.robots[0].at_fault.total(), 0);
      EXPECT_EQ(m.robots[0].passive.robot_human, m.collisions.robot_human);
    } else {
      EXPECT_GE(m.robots[0].at_fault.robot_human, 1);
    }
  }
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

namespace {

// The same scene stepped by the simulation's own controllers and by controllers outside it
// that hand their commands in with step_external: the same motion and the same metrics.
TEST(SimulationExternal, ExternalCommandsGiveTheSameRunAsTheSimulationsOwn) {
  WorldConfig w;
  w.time_limit_s = 40.0;
  w.linger_s = 1.0;
  RobotConfig lead = robot("lead", {0, 0, 0}, {{0, 0}, {10, 0}});
  RobotConfig wing;
  wing.name = "wing";
  wing.leader = "lead";
  wing.slot = v_slot(1.5, 0.5, FormationSide::left);
  const Vec2 s = slot_position(lead.start, wing.slot);
  wing.start = {s.x(), s.y(), 0};
  wing.drive.v_max_mps = 0.65;
  w.robots = {lead, wing};
  HumanConfig h;
  h.start = {6.0, -3.0};
  h.velocity = {0.0, 0.5};
  w.humans = {h};
  w.statics.push_back(StaticObstacle::make_circle({4.0, 1.0}, 0.3));
  Simulation own(w), external(w);
  while (own.state() == RunState::running) {
    own.step();
    std::vector<ExternalCommand> commands;
    for (const RobotState& r : own.robots()) {
      commands.push_back({r.command, r.preferred, r.status, r.samples_evaluated});
    }
    external.step_external(commands);
    for (std::size_t i = 0; i < 2; ++i) {
      ASSERT_EQ(own.robots()[i].pose.x, external.robots()[i].pose.x);
      ASSERT_EQ(own.robots()[i].pose.y, external.robots()[i].pose.y);
    }
  }
  EXPECT_EQ(external.state(), own.state());
  const RunMetrics a = own.metrics(), b = external.metrics();
  EXPECT_EQ(a.steps, b.steps);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(a.robots[i].distance_m, b.robots[i].distance_m);
    EXPECT_EQ(a.robots[i].time_to_target_s, b.robots[i].time_to_target_s);
    EXPECT_EQ(a.robots[i].avoiding_s, b.robots[i].avoiding_s);
    EXPECT_EQ(a.robots[i].min_clearance_m, b.robots[i].min_clearance_m);
  }
}

TEST(SimulationExternal, MissingOrNonFiniteCommandsAreStops) {
  WorldConfig w;
  w.robots = {robot("a", {0, 0, 0}, {{0, 0}, {5, 0}}), robot("b", {0, 3, 0}, {{0, 3}, {5, 3}})};
  Simulation sim(w);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  sim.step_external({{Twist{nan, 0.0}, {}, PlanStatus::free, 0}});  // b has none
  EXPECT_EQ(sim.robots()[0].command.v, 0.0);
  EXPECT_EQ(sim.robots()[1].command.v, 0.0);
  EXPECT_EQ(sim.robots()[0].pose.x, 0.0);
  sim.step_external({{Twist{0.3, 0.0}, {}, PlanStatus::free, 0}, {Twist{9.0, 0.0}, {}, PlanStatus::free, 0}});
  EXPECT_DOUBLE_EQ(sim.robots()[0].command.v, 0.3);
  EXPECT_DOUBLE_EQ(sim.robots()[1].command.v, w.robots[1].drive.v_max_mps);  // the drive's limits
}

}  // namespace
