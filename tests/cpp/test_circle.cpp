// The dense differential-drive Circle of the benchmark (python/vofleet/bench/scenes.py, circle_scene):
// N robots of radius 0.3 m on a circle of radius max(4, 1.2 N 2r / pi) swap to their antipodes at
// 1 m/s with dt = 0.1 s. Every robot must arrive within 6 times its free-flight steps, with no
// contact between footprints (FCL), and the same run twice gives the same result, in perfect
// symmetry and with it broken (RobotConfig::speed_spread).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iostream>
#include <string>
#include <vector>

#include "vofleet/error.hpp"
#include "vofleet/sim/simulation.hpp"

namespace {

using vofleet::RobotConfig;
using vofleet::Simulation;
using vofleet::Vec2;
using vofleet::WorldConfig;

constexpr double kPi = 3.14159265358979323846;

WorldConfig dense_circle(int n, bool avoidance) {
  WorldConfig config;
  config.dt_s = 0.1;
  config.record = false;
  const double r = 0.3;
  const double radius = std::max(4.0, 1.2 * n * 2.0 * r / kPi);
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * kPi * i / n;
    RobotConfig robot;
    robot.name = "r" + std::to_string(i);
    robot.radius_m = r;
    robot.start = {radius * std::cos(a), radius * std::sin(a), a + kPi};
    robot.path = {robot.start.position(), -robot.start.position()};
    robot.drive.v_max_mps = 1.0;
    robot.drive.w_max_radps = 2.0;
    robot.vo.linear_samples = 16;  // S = 400, as in the benchmark
    robot.vo.angular_samples = 25;
    robot.avoidance = avoidance;
    config.robots.push_back(robot);
  }
  return config;
}

class DenseCircleSwap : public ::testing::TestWithParam<int> {};

// Robots in perfect symmetry meet in a ring where each one's margin touches its neighbours', all
// at the same instant, and the ring turns (every robot keeps right) with each robot nose to tail
// behind the next. None may close in on the one ahead, so the ring turns at the speed it formed
// at, for ever, and its robots leave it where their goals lie outward. It used to form creeping at
// the lowest speed of the samples (1/15 m/s), and from 16 robots on took longer than 6x the free
// flight to turn far enough; below detour.standing_speed_mps (0.1 m/s) its robots count as
// standing and the detour round them speeds the ring up to the next speed of the samples.
TEST_P(DenseCircleSwap, EveryRobotArrivesWithinSixTimesFreeFlightWithoutContact) {
  const int n = GetParam();
  // Free flight: the same robots with nothing to avoid (avoidance off, collisions not counted).
  WorldConfig alone = dense_circle(n, false);
  alone.check_collisions = false;
  const vofleet::RunMetrics free_flight = Simulation(alone).run();
  ASSERT_TRUE(free_flight.completed);
  const double free_s = static_cast<double>(free_flight.steps) * alone.dt_s;

  WorldConfig config = dense_circle(n, true);
  config.time_limit_s = 6.0 * free_s;
  Simulation sim(config);
  const vofleet::RunMetrics m = sim.run();
  std::cout << "[ circle ] n " << n << ": " << m.steps << " steps (free flight " << free_flight.steps
            << "), contacts " << m.collisions.total() << ", least clearance " << m.min_clearance_m << " m\n";
  EXPECT_TRUE(m.completed) << "not every robot arrived within " << 6.0 * free_s << " s";
  for (std::size_t i = 0; i < m.robots.size(); ++i) {
    ASSERT_TRUE(m.robots[i].time_to_target_s.has_value()) << m.robots[i].name << " never arrived";
    EXPECT_LE(*m.robots[i].time_to_target_s, 6.0 * *free_flight.robots[i].time_to_target_s + 1e-9)
        << m.robots[i].name;
  }
  EXPECT_EQ(m.collisions.total(), 0);
  EXPECT_GT(m.min_clearance_m, 0.0);

  // Deterministic: the same world again, step for step.
  const vofleet::RunMetrics again = Simulation(config).run();
  EXPECT_EQ(again.steps, m.steps);
  EXPECT_EQ(again.min_clearance_m, m.min_clearance_m);
}

INSTANTIATE_TEST_SUITE_P(Sizes, DenseCircleSwap, ::testing::Values(10, 16, 24, 30, 40));

int arrived(const vofleet::RunMetrics& m) {
  return static_cast<int>(std::count_if(m.robots.begin(), m.robots.end(),
                                        [](const auto& r) { return r.time_to_target_s.has_value(); }));
}

// Seeded symmetry breaking (speed_spread) makes forty robots meet at different times: the ring
// does not form, all arrive sooner than from the perfect ring (above), and in every run nobody
// touches anybody.
TEST(DenseCircle, SymmetryBreakingArrivesSoonerThanThePerfectRing) {
  const int n = 40;
  WorldConfig config = dense_circle(n, true);
  config.time_limit_s = 120.0;  // about 6 times the free flight (20 s)
  const vofleet::RunMetrics ring = Simulation(config).run();
  std::cout << "[ circle ] n " << n << " without symmetry breaking: arrived " << arrived(ring) << " in " << ring.steps
            << " steps, contacts " << ring.collisions.total() << "\n";
  ASSERT_EQ(arrived(ring), n);
  EXPECT_EQ(ring.collisions.total(), 0);
  for (std::uint64_t seed : {0u, 1u}) {
    WorldConfig spread = config;
    spread.symmetry_seed = seed;
    for (RobotConfig& r : spread.robots) r.speed_spread = 0.05;
    const vofleet::RunMetrics m = Simulation(spread).run();
    std::cout << "[ circle ] n " << n << ", speed_spread 0.05, seed " << seed << ": arrived " << arrived(m) << " in "
              << m.steps << " steps, contacts " << m.collisions.total() << "\n";
    EXPECT_EQ(arrived(m), n) << "seed " << seed;
    EXPECT_LT(m.steps, ring.steps) << "seed " << seed;
    EXPECT_EQ(m.collisions.total(), 0) << "seed " << seed;
  }
}

// Threads split the robots' controllers, never the results: 200 robots (so that 2 and 3
// threads do run) give the same poses and commands, bit for bit, after every step.
TEST(DenseCircle, ThreadsGiveTheSameRunBitForBit) {
  WorldConfig one = dense_circle(200, true);
  one.time_limit_s = 8.0;
  one.check_collisions = false;
  for (int threads : {0, 2, 3}) {
    SCOPED_TRACE("threads " + std::to_string(threads));
    WorldConfig many = one;
    many.threads = threads;
    Simulation a(one), b(many);
    while (a.state() == vofleet::RunState::running) {
      a.step();
      b.step();
      ASSERT_EQ(a.state(), b.state());
      for (std::size_t i = 0; i < a.robots().size(); ++i) {
        const auto& ra = a.robots()[i];
        const auto& rb = b.robots()[i];
        ASSERT_EQ(ra.pose.x, rb.pose.x) << "robot " << i << " step " << a.step_count();
        ASSERT_EQ(ra.pose.y, rb.pose.y);
        ASSERT_EQ(ra.pose.theta, rb.pose.theta);
        ASSERT_EQ(ra.command.v, rb.command.v);
        ASSERT_EQ(ra.command.w, rb.command.w);
        ASSERT_EQ(ra.samples_evaluated, rb.samples_evaluated);
      }
    }
    EXPECT_GT(a.step_count(), 70u);
  }
}

TEST(WorldConfigThreads, NegativeIsRejected) {
  WorldConfig config = dense_circle(2, true);
  config.threads = -1;
  try {
    config.validate();
    FAIL() << "threads -1 accepted";
  } catch (const vofleet::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("threads"), std::string::npos) << e.what();
  }
}

}  // namespace
