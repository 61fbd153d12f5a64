// Acceleration limits: the check of executed accelerations (AccelerationStats) and the
// simulation's metrics of them, for its own controllers and for external commands.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "test_support.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/sim/simulation.hpp"

namespace {

using namespace vofleet;

using vofleet_test::kPi;

DiffDriveParams limited_drive() {
  DiffDriveParams p;
  p.accel_max_mps2 = 1.0;
  p.angular_accel_max_radps2 = 2.0;
  return p;
}

// A series that ramps within the limits, then jumps: the check counts exactly the jump.
TEST(AccelerationStats, CountsTheStepThatJumpsOnARecordedSeries) {
  const DiffDriveParams p = limited_drive();
  const double dt = 0.1;
  // v ramps by 0.1 per step (1 m/s^2, exactly the limit), w by 0.2 (2 rad/s^2); then v jumps
  // from 0.3 to 0.5 (2 m/s^2) and w from 0.6 to 0.2 (4 rad/s^2) in one step.
  const std::vector<double> v{0.1, 0.2, 0.3, 0.5, 0.5};
  const std::vector<double> w{0.2, 0.4, 0.6, 0.2, 0.2};
  const AccelerationStats s = acceleration_stats(v, w, dt, p);
  EXPECT_EQ(s.steps, 5);
  EXPECT_EQ(s.steps_over_limit, 1);
  EXPECT_NEAR(s.max_linear_mps2, 2.0, 1e-12);
  EXPECT_NEAR(s.max_angular_radps2, 4.0, 1e-12);

  // Only the angular limit broken is still a step over the limit.
  const AccelerationStats angular = acceleration_stats({0.1, 0.2}, {0.2, 0.7}, dt, p);
  EXPECT_EQ(angular.steps_over_limit, 1);
  EXPECT_NEAR(angular.max_angular_radps2, 5.0, 1e-12);
  EXPECT_NEAR(angular.max_linear_mps2, 1.0, 1e-12);

  // The same series on a drive without limits: the rates are measured, nothing is over.
  const AccelerationStats free_drive = acceleration_stats(v, w, dt, DiffDriveParams{});
  EXPECT_EQ(free_drive.steps_over_limit, 0);
  EXPECT_NEAR(free_drive.max_linear_mps2, 2.0, 1e-12);

  // A non-finite command is over any limit.
  EXPECT_EQ(acceleration_stats({std::nan("")}, {0.0}, dt, DiffDriveParams{}).steps_over_limit, 1);
  // The initial command counts: starting at full speed with no change is no acceleration.
  const AccelerationStats cruise = acceleration_stats({0.5, 0.5}, {0.0, 0.0}, dt, p, Twist{0.5, 0.0});
  EXPECT_EQ(cruise.max_linear_mps2, 0.0);
}

RobotConfig path_robot(const std::string& name, Pose2 start, std::vector<Vec2> path,
                       const DiffDriveParams& drive) {
  RobotConfig r;
  r.name = name;
  r.start = start;
  r.path = std::move(path);
  r.drive = drive;
  return r;
}

// Two limited robots swap places head on (they must brake and swerve): the executed
// accelerations stay within the limits, and the metrics agree with the recorded series.
TEST(AccelerationMetrics, SimulationRespectsTheLimitsAndReportsThem) {
  const DiffDriveParams p = limited_drive();
  WorldConfig w;
  w.time_limit_s = 60.0;
  w.robots.push_back(path_robot("a", {0, 0, 0}, {{0, 0}, {8, 0}}, p));
  w.robots.push_back(path_robot("b", {8, 0.05, kPi}, {{8, 0.05}, {0, 0.05}}, p));
  Simulation sim(w);
  const RunMetrics m = sim.run();
  ASSERT_TRUE(m.completed);
  EXPECT_EQ(m.collisions.total(), 0);
  EXPECT_EQ(m.accel_limit_violations, 0);
  for (std::size_t i = 0; i < m.robots.size(); ++i) {
    const RobotMetrics& r = m.robots[i];
    SCOPED_TRACE(r.name);
    EXPECT_EQ(r.accel_limit_violations, 0);
    EXPECT_LE(r.max_linear_accel_mps2, p.accel_max_mps2 + 1e-9);
    EXPECT_LE(r.max_angular_accel_radps2, p.angular_accel_max_radps2 + 1e-9);
    // Starting from rest towards 0.5 m/s the limit binds: the largest rate is the limit.
    EXPECT_NEAR(r.max_linear_accel_mps2, p.accel_max_mps2, 1e-9);
    // The recorded series (index 0 is t = 0, at rest) gives the same numbers.
    const RobotSeries& s = sim.recording().robots[i];
    const std::vector<double> v(s.v.begin() + 1, s.v.end()), wr(s.w.begin() + 1, s.w.end());
    const AccelerationStats rec = acceleration_stats(v, wr, w.dt_s, p);
    EXPECT_EQ(rec.steps, static_cast<int>(m.steps));
    EXPECT_EQ(rec.max_linear_mps2, r.max_linear_accel_mps2);
    EXPECT_EQ(rec.max_angular_radps2, r.max_angular_accel_radps2);
  }
}

// step_external: a command that jumps from 0 to full speed and back. The simulation applies
// the limits (the drive cannot do otherwise), so it is executed as a ramp and nothing is over;
// without limits the same commands are executed as sent and the metrics show the jump.
TEST(AccelerationMetrics, ExternalCommandsThatJumpAreRamped) {
  for (const bool limited : {true, false}) {
    SCOPED_TRACE(limited ? "limited" : "unlimited");
    const DiffDriveParams p = limited ? limited_drive() : DiffDriveParams{};
    WorldConfig w;
    w.time_limit_s = 10.0;
    w.robots.push_back(path_robot("a", {0, 0, 0}, {{0, 0}, {50, 0}}, p));
    Simulation sim(w);
    std::vector<double> executed_v;
    for (int k = 0; k < 20; ++k) {
      const Twist jump = k < 10 ? Twist{0.5, 1.0} : Twist{0.0, -1.0};
      sim.step_external({{jump, jump, PlanStatus::free, 0}});
      executed_v.push_back(sim.robots()[0].command.v);
    }
    const RunMetrics m = sim.metrics();
    const RobotMetrics& r = m.robots[0];
    EXPECT_EQ(r.accel_limit_violations, 0);
    if (limited) {
      // 0.1 m/s per step up to 0.5, then down again; w by 0.2 rad/s per step.
      EXPECT_NEAR(executed_v[0], 0.1, 1e-12);
      EXPECT_NEAR(executed_v[4], 0.5, 1e-12);
      EXPECT_NEAR(executed_v[10], 0.4, 1e-12);
      EXPECT_NEAR(r.max_linear_accel_mps2, 1.0, 1e-9);
      EXPECT_NEAR(r.max_angular_accel_radps2, 2.0, 1e-9);
    } else {
      EXPECT_NEAR(executed_v[0], 0.5, 1e-12);
      EXPECT_NEAR(r.max_linear_accel_mps2, 5.0, 1e-9);    // 0.5 m/s in one 0.1 s step
      EXPECT_NEAR(r.max_angular_accel_radps2, 20.0, 1e-9);  // +1 to -1 rad/s in one step
    }
  }
}

// The check is the simulation's own: a limit it did not apply is counted. Commands recorded
// from an unlimited drive, checked against the limited one, are over the limit.
TEST(AccelerationMetrics, UnlimitedRunBreaksTheLimitsOfALimitedDrive) {
  WorldConfig w;
  w.time_limit_s = 30.0;
  w.robots.push_back(path_robot("a", {0, 0, 0}, {{0, 0}, {5, 0}}, DiffDriveParams{}));
  Simulation sim(w);
  const RunMetrics m = sim.run();
  ASSERT_TRUE(m.completed);
  EXPECT_EQ(m.robots[0].accel_limit_violations, 0);  // no limits, nothing over
  EXPECT_GT(m.robots[0].max_linear_accel_mps2, 1.0);  // but it starts harder than 1 m/s^2
  const RobotSeries& s = sim.recording().robots[0];
  const AccelerationStats against_limits =
      acceleration_stats(std::vector<double>(s.v.begin() + 1, s.v.end()),
                         std::vector<double>(s.w.begin() + 1, s.w.end()), w.dt_s, limited_drive());
  EXPECT_GT(against_limits.steps_over_limit, 0);
}

}  // namespace
