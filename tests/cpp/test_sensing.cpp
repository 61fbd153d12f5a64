// Sensing uncertainty: without it a run is bit for bit the exact one; the noise is seeded,
// has the configured mean and spread; nothing beyond the sensing range is perceived; latency
// shows the world exactly as it was; the planner's inflation grows the cones by exactly
// k (sigma_p + sigma_v tau / 2).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "vofleet/error.hpp"
#include "vofleet/sim/sensing.hpp"
#include "vofleet/sim/simulation.hpp"
#include "vofleet/vo_planner.hpp"

namespace {

using vofleet::ConfigError;
using vofleet::HumanConfig;
using vofleet::MovingDisc;
using vofleet::PlannerRobot;
using vofleet::PlanStatus;
using vofleet::Pose2;
using vofleet::RobotConfig;
using vofleet::SensingParams;
using vofleet::Simulation;
using vofleet::Twist;
using vofleet::Vec2;
using vofleet::VoParams;
using vofleet::VoPlanner;
using vofleet::WorldConfig;

HumanConfig walker(const Vec2& start, const Vec2& velocity) {
  HumanConfig h;
  h.start = start;
  h.velocity = velocity;
  return h;
}

// Two robots crossing at right angles while two humans walk through: avoidance happens, so a
// change in what the robots perceive changes the run.
WorldConfig crossing() {
  WorldConfig w;
  w.time_limit_s = 20.0;
  RobotConfig a;
  a.name = "a";
  a.start = Pose2{0.0, 0.0, 0.0};
  a.path = {Vec2{0.0, 0.0}, Vec2{8.0, 0.0}};
  RobotConfig b;
  b.name = "b";
  b.start = Pose2{4.0, -4.0, 1.5707963267948966};
  b.path = {Vec2{4.0, -4.0}, Vec2{4.0, 4.0}};
  w.robots = {a, b};
  w.humans = {walker(Vec2{8.0, 0.3}, Vec2{-0.5, 0.0}), walker(Vec2{4.3, 6.0}, Vec2{0.0, -0.4})};
  return w;
}

// One robot standing at its goal at the origin (the run lingers) among humans standing still
// at known places.
WorldConfig standing(const std::vector<Vec2>& humans) {
  WorldConfig w;
  w.time_limit_s = 1000.0;
  w.linger_s = 1000.0;
  w.max_neighbours = static_cast<int>(humans.size()) + 1;
  RobotConfig r;
  r.name = "r";
  r.start = Pose2{0.0, 0.0, 0.0};
  r.path = {Vec2{0.0, 0.0}};
  w.robots = {r};
  for (const Vec2& p : humans) w.humans.push_back(walker(p, Vec2::Zero()));
  return w;
}

void expect_same_recording(const Simulation& a, const Simulation& b) {
  const auto& ra = a.recording();
  const auto& rb = b.recording();
  ASSERT_EQ(ra.t.size(), rb.t.size());
  for (std::size_t i = 0; i < ra.robots.size(); ++i) {
    // Exact equality: bit for bit the same run.
    EXPECT_EQ(ra.robots[i].x, rb.robots[i].x) << "robot " << i;
    EXPECT_EQ(ra.robots[i].y, rb.robots[i].y) << "robot " << i;
    EXPECT_EQ(ra.robots[i].theta, rb.robots[i].theta) << "robot " << i;
    EXPECT_EQ(ra.robots[i].v, rb.robots[i].v) << "robot " << i;
    EXPECT_EQ(ra.robots[i].w, rb.robots[i].w) << "robot " << i;
  }
}

bool same_recording(const Simulation& a, const Simulation& b) {
  const auto& ra = a.recording();
  const auto& rb = b.recording();
  if (ra.t.size() != rb.t.size()) return false;
  for (std::size_t i = 0; i < ra.robots.size(); ++i) {
    if (ra.robots[i].x != rb.robots[i].x || ra.robots[i].y != rb.robots[i].y) return false;
  }
  return true;
}

TEST(Sensing, ParametersAreValidatedByName) {
  WorldConfig w = crossing();
  w.sensing.position_sigma_m = -0.1;
  try {
    w.validate();
    FAIL() << "a negative sigma was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "sensing.position_sigma_m");
  }
  w = crossing();
  w.sensing.range_m = 0.0;
  EXPECT_THROW(w.validate(), ConfigError);
  w = crossing();
  w.sensing.latency_s = 1001.0 * w.dt_s;  // beyond 1000 control periods
  EXPECT_THROW(w.validate(), ConfigError);
  w = crossing();
  w.robots[0].vo.uncertainty_k = -1.0;
  try {
    w.validate();
    FAIL() << "a negative k was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "robots[0].vo.uncertainty_k");
  }
  EXPECT_EQ(SensingParams{}.latency_steps(0.1), 0u);
  SensingParams s;
  s.latency_s = 0.26;
  EXPECT_EQ(s.latency_steps(0.1), 3u);  // rounded to whole control periods
  s.latency_s = 0.3;
  EXPECT_EQ(s.latency_steps(0.1), 3u);
  s.latency_s = 0.04;
  EXPECT_EQ(s.latency_steps(0.1), 0u);
}

TEST(Sensing, WithoutNoiseRangeOrLatencyTheRunIsBitForBitTheExactOne) {
  Simulation exact(crossing());
  // Every sensing knob that perceives nothing differently: no noise (whatever the seed), a
  // range beyond every distance, no latency; and a planner told zero uncertainty with a k.
  WorldConfig w = crossing();
  w.sensing.seed = 12345;
  w.sensing.range_m = 1e9;
  w.sensing.latency_s = 0.04;  // rounds to 0 steps
  for (RobotConfig& r : w.robots) r.vo.uncertainty_k = 7.0;
  Simulation same(w);
  std::size_t avoided = 0;
  while (exact.state() == vofleet::RunState::running) {
    // What the robots see is the world as it is.
    std::vector<Vec2> before;
    for (const auto& r : same.robots()) before.push_back(r.pose.position());
    std::vector<Vec2> humans;
    for (const auto& h : same.humans()) humans.push_back(h.position());
    exact.step();
    same.step();
    for (std::size_t i = 0; i < 2; ++i) {
      for (const MovingDisc& d : same.perceived(i)) {
        const Vec2 truth = d.id < 2 ? before[static_cast<std::size_t>(d.id)]
                                    : humans[static_cast<std::size_t>(d.id - 2)];
        EXPECT_EQ(d.position, truth);
      }
      if (same.robots()[i].status == PlanStatus::avoiding) ++avoided;
    }
  }
  EXPECT_GT(avoided, 0u) << "the scene must make the robots avoid, or the test shows nothing";
  expect_same_recording(exact, same);
  EXPECT_EQ(exact.metrics().collisions.total(), same.metrics().collisions.total());
}

TEST(Sensing, TheSameSeedGivesTheSameRunAnotherSeedAnotherPerception) {
  WorldConfig w = crossing();
  w.sensing.position_sigma_m = 0.1;
  w.sensing.velocity_sigma_mps = 0.1;
  w.sensing.seed = 5;
  Simulation a(w), b(w);
  w.sensing.seed = 6;
  Simulation c(w);
  a.step();
  b.step();
  c.step();
  ASSERT_FALSE(a.perceived(0).empty());
  EXPECT_EQ(a.perceived(0)[0].position, b.perceived(0)[0].position);
  EXPECT_NE(a.perceived(0)[0].position, c.perceived(0)[0].position);
  // The robots draw from their own streams.
  EXPECT_NE(vofleet::stream_seed(5, 0), vofleet::stream_seed(5, 1));
  a.run();
  b.run();
  c.run();
  expect_same_recording(a, b);
  EXPECT_FALSE(same_recording(a, c)) << "another seed must change the run";
  Simulation exact(crossing());
  exact.run();
  EXPECT_FALSE(same_recording(a, exact)) << "the noise must change the run";
}

TEST(Sensing, TheNoiseHasTheConfiguredMeanAndStandardDeviation) {
  const std::vector<Vec2> truth{{1.5, 0.0}, {-2.0, 1.0}, {0.5, 2.5}, {-1.0, -2.0}, {3.0, 3.0}};
  WorldConfig w = standing(truth);
  const double sigma_p = 0.2, sigma_v = 0.05;
  w.sensing.position_sigma_m = sigma_p;
  w.sensing.velocity_sigma_mps = sigma_v;
  w.sensing.seed = 2024;
  Simulation sim(w);
  const int steps = 2000;
  double sum_p = 0.0, sq_p = 0.0, sum_v = 0.0, sq_v = 0.0;
  std::size_t count = 0;
  for (int s = 0; s < steps; ++s) {
    ASSERT_EQ(sim.step(), vofleet::RunState::running);
    ASSERT_EQ(sim.perceived(0).size(), truth.size());
    for (const MovingDisc& d : sim.perceived(0)) {
      const Vec2 error = d.position - truth[static_cast<std::size_t>(d.id - 1)];
      for (int axis = 0; axis < 2; ++axis) {
        sum_p += error[axis];
        sq_p += error[axis] * error[axis];
        sum_v += d.velocity[axis];  // the true velocity is zero
        sq_v += d.velocity[axis] * d.velocity[axis];
        ++count;
      }
    }
  }
  const double n = static_cast<double>(count);  // 20000 samples per quantity
  const double mean_p = sum_p / n, sd_p = std::sqrt(sq_p / n - mean_p * mean_p);
  const double mean_v = sum_v / n, sd_v = std::sqrt(sq_v / n - mean_v * mean_v);
  // Four standard errors: the mean's is sigma / sqrt(n), the standard deviation's about
  // sigma / sqrt(2 n) for a normal sample.
  EXPECT_LT(std::abs(mean_p), 4.0 * sigma_p / std::sqrt(n)) << "seed 2024";
  EXPECT_LT(std::abs(sd_p - sigma_p), 4.0 * sigma_p / std::sqrt(2.0 * n)) << "seed 2024";
  EXPECT_LT(std::abs(mean_v), 4.0 * sigma_v / std::sqrt(n)) << "seed 2024";
  EXPECT_LT(std::abs(sd_v - sigma_v), 4.0 * sigma_v / std::sqrt(2.0 * n)) << "seed 2024";
}

TEST(Sensing, NothingBeyondTheRangeIsPerceived) {
  std::vector<Vec2> truth;
  for (int k = 1; k <= 8; ++k) truth.push_back(Vec2{std::cos(k) * k, std::sin(k) * k});  // 1..8 m away
  for (const double sigma : {0.0, 0.3}) {
    SCOPED_TRACE("sigma " + std::to_string(sigma));
    WorldConfig w = standing(truth);
    w.sensing.range_m = 4.5;
    w.sensing.position_sigma_m = sigma;
    Simulation sim(w);
    const double radius = HumanConfig{}.radius_m;
    for (int s = 0; s < 20; ++s) {
      sim.step();
      std::set<int> seen, expected;
      for (const MovingDisc& d : sim.perceived(0)) seen.insert(d.id);
      for (std::size_t h = 0; h < truth.size(); ++h) {
        if (truth[h].norm() - radius <= 4.5) expected.insert(static_cast<int>(h) + 1);
      }
      EXPECT_EQ(seen, expected);
      EXPECT_EQ(expected.size(), 4u);  // the humans 1, 2, 3 and 4 m away
    }
  }
}

TEST(Sensing, LatencyShowsTheWorldExactlyAsItWasStepsAgo) {
  WorldConfig w = crossing();
  w.sensing.latency_s = 0.3;  // 3 steps of 0.1 s
  const std::size_t lag = 3;
  Simulation sim(w);
  std::vector<std::vector<Vec2>> positions, velocities;  // per step, robots then humans
  for (std::size_t s = 0; s < 60 && sim.state() == vofleet::RunState::running; ++s) {
    std::vector<Vec2> p, v;
    for (const auto& r : sim.robots()) {
      p.push_back(r.pose.position());
      v.push_back(vofleet::velocity_vector(r.pose, r.command));
    }
    for (const auto& h : sim.humans()) {
      p.push_back(h.position());
      v.push_back(h.velocity());
    }
    positions.push_back(p);
    velocities.push_back(v);
    sim.step();
    const std::size_t then = s >= lag ? s - lag : 0;  // at t = 0 before the latency has passed
    for (std::size_t i = 0; i < 2; ++i) {
      ASSERT_FALSE(sim.perceived(i).empty());
      for (const MovingDisc& d : sim.perceived(i)) {
        const auto k = static_cast<std::size_t>(d.id);
        EXPECT_EQ(d.position, positions[then][k]) << "step " << s << " robot " << i << " disc " << d.id;
        EXPECT_EQ(d.velocity, velocities[then][k]) << "step " << s << " robot " << i << " disc " << d.id;
        if (s > lag + 5) {
          EXPECT_NE(d.position, positions[s][k]);  // everything moves
        }
      }
    }
  }
}

// Each robot draws from its own stream and keeps its own perceived discs, so splitting the
// controllers across threads changes nothing: 130 robots (2 threads run from 128), noisy and late.
TEST(Sensing, ThreadsGiveTheSameNoisyRunBitForBit) {
  WorldConfig one;
  one.check_collisions = false;
  one.sensing.position_sigma_m = 0.1;
  one.sensing.velocity_sigma_mps = 0.05;
  one.sensing.latency_s = 0.2;
  one.sensing.seed = 77;
  for (int k = 0; k < 130; ++k) {
    RobotConfig r;
    r.name = "r" + std::to_string(k);
    const double x = 1.5 * (k % 13), y = 1.5 * (k / 13);
    r.start = Pose2{x, y, k % 2 == 0 ? 0.0 : 3.141592653589793};
    r.path = {Vec2{x, y}, Vec2{x + (k % 2 == 0 ? 6.0 : -6.0), y}};
    one.robots.push_back(r);
  }
  WorldConfig two = one;
  one.threads = 1;
  two.threads = 2;
  Simulation a(one), b(two);
  for (int s = 0; s < 25; ++s) {
    a.step();
    b.step();
    for (std::size_t i = 0; i < a.robots().size(); ++i) {
      ASSERT_EQ(a.robots()[i].pose.x, b.robots()[i].pose.x) << "robot " << i << " step " << s;
      ASSERT_EQ(a.robots()[i].pose.y, b.robots()[i].pose.y) << "robot " << i << " step " << s;
      ASSERT_EQ(a.perceived(i).size(), b.perceived(i).size());
      for (std::size_t k = 0; k < a.perceived(i).size(); ++k) {
        ASSERT_EQ(a.perceived(i)[k].position, b.perceived(i)[k].position) << "robot " << i << " step " << s;
      }
    }
  }
}

// A disc standing beside the robot's straight path at lateral distance y: the chord along +x
// over the horizon passes it at exactly |y|, so the preferred command is admissible exactly
// when |y| >= the sum of radii plus the margin plus the inflation.
PlanStatus plan_beside(const VoParams& vo, double y) {
  VoPlanner planner(vo, vofleet::DiffDriveParams{});
  PlannerRobot robot;  // at the origin, heading +x, radius 0.3
  robot.current = Twist{0.5, 0.0};
  const std::vector<MovingDisc> moving{{Vec2{1.0, y}, Vec2::Zero(), 0.3}};
  return planner.plan(robot, Twist{0.5, 0.0}, Vec2{10.0, 0.0}, moving, {}, 0.1).status;
}

TEST(Sensing, TheInflationGrowsTheConesByExactlyKTimesTheToldUncertainty) {
  VoParams vo;
  const double combined = 0.3 + 0.3 + vo.safety_margin_m;
  EXPECT_EQ(plan_beside(vo, combined + 1e-6), PlanStatus::free);
  EXPECT_NE(plan_beside(vo, combined - 1e-6), PlanStatus::free);
  vo.position_sigma_m = 0.1;
  vo.velocity_sigma_mps = 0.08;
  vo.uncertainty_k = 2.0;
  const double inflation = 2.0 * (0.1 + 0.08 * vo.horizon_s / 2.0);  // 0.44 m
  EXPECT_DOUBLE_EQ(vo.uncertainty_inflation_m(), inflation);
  // Just outside the uninflated cone: now inadmissible; just outside the inflated one: free.
  EXPECT_NE(plan_beside(vo, combined + 1e-6), PlanStatus::free);
  EXPECT_NE(plan_beside(vo, combined + inflation - 1e-6), PlanStatus::free);
  EXPECT_EQ(plan_beside(vo, combined + inflation + 1e-6), PlanStatus::free);
  // k = 0 turns it off whatever the sigmas.
  vo.uncertainty_k = 0.0;
  EXPECT_EQ(plan_beside(vo, combined + 1e-6), PlanStatus::free);
}

}  // namespace
