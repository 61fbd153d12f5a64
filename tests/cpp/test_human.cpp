// Tests of the humans' motion models: the kinematic walkers and the social force of Helbing
// and Molnar (a lone walker, two walkers head on, robots noticed or not, static obstacles,
// the force against a hand computation, synchronous and deterministic steps, validation).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "vofleet/error.hpp"
#include "vofleet/geometry.hpp"
#include "vofleet/sim/human.hpp"
#include "vofleet/sim/simulation.hpp"

namespace {

using vofleet::ConfigError;
using vofleet::Human;
using vofleet::HumanConfig;
using vofleet::HumanModel;
using vofleet::HumanSurroundings;
using vofleet::MovingDisc;
using vofleet::Pose2;
using vofleet::RobotConfig;
using vofleet::Simulation;
using vofleet::StaticObstacle;
using vofleet::Vec2;
using vofleet::WorldConfig;

constexpr double kDt = 0.1;

HumanConfig social_walker(const std::string& name, const Vec2& start, const Vec2& goal, double speed) {
  HumanConfig h;
  h.name = name;
  h.model = HumanModel::social_force;
  h.start = start;
  h.waypoints = {goal};
  h.speed_mps = speed;
  return h;
}

/// Steps one human alone among fixed discs and obstacles; returns the least surface gap to
/// each robot disc over the walk (m), and leaves the human where it ended.
double walk_among(Human& h, const std::vector<MovingDisc>& robots, const std::vector<StaticObstacle>& statics,
                  double duration_s) {
  HumanSurroundings around;
  around.robots = robots.data();
  around.robot_count = robots.size();
  around.statics = statics.data();
  around.static_count = statics.size();
  double least = std::numeric_limits<double>::infinity();
  for (int k = 0; k < static_cast<int>(std::round(duration_s / kDt)); ++k) {
    h.step(kDt, around);
    EXPECT_LE(h.velocity().norm(), h.config().social.max_speed_mps + 1e-12);
    for (const MovingDisc& r : robots) {
      least = std::min(least, (h.position() - r.position).norm() - h.radius_m() - r.radius_m);
    }
  }
  return least;
}

/// A world of `humans` and one robot parked far away (it has arrived at t = 0), run for
/// `duration_s`: the simulation steps the humans.
WorldConfig humans_only(std::vector<HumanConfig> humans, double duration_s) {
  WorldConfig w;
  w.dt_s = kDt;
  w.time_limit_s = duration_s;
  w.linger_s = duration_s;
  RobotConfig parked;
  parked.name = "parked";
  parked.start = Pose2{0.0, -100.0, 0.0};
  parked.path = {{0.0, -100.0}};
  w.robots.push_back(parked);
  w.humans = std::move(humans);
  return w;
}

// ------------------------------------------------------------------ a lone walker

TEST(SocialForce, LoneWalkerReachesItsGoalAtItsDesiredSpeed) {
  Human h(social_walker("alone", {0.0, 0.0}, {12.0, 0.0}, 1.2));
  std::vector<double> speeds;
  for (int k = 0; k < 200; ++k) {
    h.step(kDt);
    speeds.push_back(h.velocity().norm());
    EXPECT_NEAR(h.position().y(), 0.0, 1e-12) << "nothing pushes it sideways";
  }
  // After the start (5 relaxation times, 2.5 s) and before it slows down for its goal.
  for (int k = 25; k < 80; ++k) EXPECT_NEAR(speeds[k], 1.2, 0.01) << "at t = " << (k + 1) * kDt;
  EXPECT_LE(*std::max_element(speeds.begin(), speeds.end()), 1.2 + 1e-9) << "no overshoot of v0";
  // After 20 s it stands on its goal.
  EXPECT_NEAR((h.position() - Vec2(12.0, 0.0)).norm(), 0.0, 0.02);
  EXPECT_LT(h.velocity().norm(), 0.02);
}

TEST(SocialForce, WithoutWaypointsWalksAtItsDesiredVelocity) {
  HumanConfig c;
  c.model = HumanModel::social_force;
  c.velocity = {0.0, -0.8};
  Human h(c);
  for (int k = 0; k < 60; ++k) h.step(kDt);
  EXPECT_NEAR(h.velocity().x(), 0.0, 1e-12);
  EXPECT_NEAR(h.velocity().y(), -0.8, 1e-3);
}

// ------------------------------------------------------------------ two humans head on

struct PairRun {
  double least_gap_m = std::numeric_limits<double>::infinity();  // surface to surface
  double largest_detour_m = 0.0;  // largest distance from the straight line walked
  Vec2 end_a, end_b;
};

PairRun head_on(HumanModel model, double offset_m) {
  HumanConfig a = social_walker("a", {0.0, 0.0}, {10.0, 0.0}, 1.2);
  HumanConfig b = social_walker("b", {10.0, offset_m}, {0.0, offset_m}, 1.2);
  a.model = b.model = model;
  Simulation sim(humans_only({a, b}, 20.0));
  PairRun out;
  while (sim.step() == vofleet::RunState::running) {
    const auto& h = sim.humans();
    out.least_gap_m = std::min(out.least_gap_m, (h[0].position() - h[1].position()).norm() - 0.6);
    out.largest_detour_m = std::max({out.largest_detour_m, std::abs(h[0].position().y()),
                                     std::abs(h[1].position().y() - offset_m)});
  }
  out.end_a = sim.humans()[0].position();
  out.end_b = sim.humans()[1].position();
  return out;
}

TEST(SocialForce, TwoHumansHeadOnAvoidEachOtherWithoutContact) {
  // Walking straight they would overlap by 0.5 m: the test is not empty.
  const PairRun blind = head_on(HumanModel::waypoints, 0.1);
  ASSERT_LT(blind.least_gap_m, -0.4);
  const PairRun social = head_on(HumanModel::social_force, 0.1);
  EXPECT_GT(social.least_gap_m, 0.0) << "the two walkers touched";
  EXPECT_GT(social.largest_detour_m, 0.2) << "they passed by stepping aside";
  EXPECT_LT((social.end_a - Vec2(10.0, 0.0)).norm(), 0.05);
  EXPECT_LT((social.end_b - Vec2(0.0, 0.1)).norm(), 0.05);
}

TEST(SocialForce, ExactlyHeadOnTheyStopShortOfEachOther) {
  // With nothing to break the symmetry the repulsion is along the line of walking: the
  // model's known deadlock. They must still not touch.
  const PairRun social = head_on(HumanModel::social_force, 0.0);
  EXPECT_GT(social.least_gap_m, 0.0);
  EXPECT_NEAR(social.largest_detour_m, 0.0, 1e-12);
}

// ------------------------------------------------------------------ robots

TEST(SocialForce, AHumanThatNoticesRobotsKeepsClearOfAStandingOne) {
  const std::vector<MovingDisc> robot{{Vec2(5.0, 0.0), Vec2::Zero(), 0.3, 0}};
  HumanConfig c = social_walker("careful", {0.0, 0.1}, {10.0, 0.1}, 1.2);
  Human noticing(c);
  EXPECT_GT(walk_among(noticing, robot, {}, 20.0), 0.0) << "it walked into the robot";
  EXPECT_LT((noticing.position() - Vec2(10.0, 0.1)).norm(), 0.05) << "and still arrived";

  c.notices_robots = false;
  Human blind(c);
  const double gap = walk_among(blind, robot, {}, 20.0);
  EXPECT_LT(gap, -0.45) << "it walks straight through the robot's position (0.1 m off its centre)";
  EXPECT_LT((blind.position() - Vec2(10.0, 0.1)).norm(), 0.05);
}

// ------------------------------------------------------------------ static obstacles

TEST(SocialForce, StaticObstaclesPushHumansAside) {
  // A circle, a box and a triangle each reaching 0.1 m to 0.2 m into the corridor the human
  // would sweep walking straight (|y| < 0.3): walking blind it touches each of them.
  const std::vector<StaticObstacle> shapes = {
      StaticObstacle::make_circle({5.0, 0.7}, 0.5),
      StaticObstacle::make_box({5.0, -0.6}, 1.0, 0.8, 0.0),
      StaticObstacle::make_polygon({{4.0, 1.5}, {5.0, 0.1}, {6.0, 1.5}}),
  };
  for (const StaticObstacle& shape : shapes) {
    HumanConfig c = social_walker("h", {0.0, 0.0}, {10.0, 0.0}, 1.0);
    auto least_gap = [&shape](HumanConfig config) {
      Human h(config);
      HumanSurroundings around;
      around.statics = &shape;
      around.static_count = 1;
      double least = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 250; ++k) {
        h.step(kDt, around);
        least = std::min(least, vofleet::point_obstacle_distance(shape, h.position()) - h.radius_m());
      }
      EXPECT_LT((h.position() - Vec2(10.0, 0.0)).norm(), 0.05) << "it still arrives";
      return least;
    };
    EXPECT_GT(least_gap(c), 0.0) << "the human touched the obstacle";
    c.social.obstacle_strength_mps2 = 0.0;
    EXPECT_LT(least_gap(c), -0.05) << "without the repulsion it would have touched";
  }
}

// ------------------------------------------------------------------ the force itself

TEST(SocialForce, ForceMatchesAHandComputation) {
  // Standing at the origin, goal along +x at 1 m/s: a human 1 m ahead, a robot 2 m to the
  // left, a circle whose surface is 1 m to the right, a box beyond the interaction range.
  HumanConfig c = social_walker("me", {0.0, 0.0}, {10.0, 0.0}, 1.0);
  Human me(c);
  const std::vector<MovingDisc> humans{{Vec2(0.0, 0.0), Vec2::Zero(), 0.3, 0},
                                       {Vec2(1.0, 0.0), Vec2(-1.0, 0.0), 0.3, 1}};
  const std::vector<MovingDisc> robots{{Vec2(0.0, 2.0), Vec2(0.5, 0.0), 0.4, 0}};
  const std::vector<StaticObstacle> statics{StaticObstacle::make_circle({0.0, -1.5}, 0.5),
                                            StaticObstacle::make_box({0.0, 7.0}, 1.0, 1.0)};
  HumanSurroundings around;
  around.humans = humans.data();
  around.human_count = humans.size();
  around.self = 0;
  around.robots = robots.data();
  around.robot_count = robots.size();
  around.statics = statics.data();
  around.static_count = statics.size();

  const vofleet::SocialForceParams& p = c.social;
  // Driving: (v0 e - v) / tau = ((1, 0) - 0) / tau.
  const double drive_x = 1.0 / p.relaxation_time_s;
  // The human ahead (phi = 0, w = 1): A exp((0.6 - 1) / B), pushing along -x.
  const double human_x = -p.human_strength_mps2 * std::exp((0.6 - 1.0) / p.human_range_m);
  // The robot to the left (phi = 90 deg, w = lambda + (1 - lambda) / 2): along -y.
  const double robot_y = -p.robot_strength_mps2 * std::exp((0.7 - 2.0) / p.robot_range_m) *
                         (p.anisotropy + (1.0 - p.anisotropy) / 2.0);
  // The circle: surface 1 m away, pushing along +y.
  const double circle_y = p.obstacle_strength_mps2 * std::exp((0.3 - 1.0) / p.obstacle_range_m);
  const Vec2 f = me.social_force(around);
  EXPECT_NEAR(f.x(), drive_x + human_x, 1e-12);
  EXPECT_NEAR(f.y(), robot_y + circle_y, 1e-12);

  // From behind the human ahead weighs lambda only.
  HumanConfig back = social_walker("me", {0.0, 0.0}, {-10.0, 0.0}, 1.0);
  back.notices_robots = false;
  Human turned(back);
  const Vec2 g = turned.social_force(around);
  EXPECT_NEAR(g.x(), -drive_x + human_x * p.anisotropy, 1e-12);
  EXPECT_NEAR(g.y(), circle_y, 1e-12) << "robots ignored";

  // The kinematic models feel nothing.
  HumanConfig k = c;
  k.model = HumanModel::waypoints;
  EXPECT_EQ(Human(k).social_force(around), Vec2::Zero());
}

TEST(SocialForce, SpeedIsClampedInADeepOverlap) {
  // Started inside another human's disc the exponential push is large: the clamp holds.
  HumanConfig c = social_walker("h", {0.0, 0.0}, {10.0, 0.0}, 1.0);
  c.social.human_strength_mps2 = 1000.0;
  Human h(c);
  const std::vector<MovingDisc> other{{Vec2(0.05, 0.0), Vec2::Zero(), 0.3, 7}};
  HumanSurroundings around;
  around.humans = other.data();
  around.human_count = 1;
  h.step(kDt, around);
  EXPECT_NEAR(h.velocity().norm(), c.social.max_speed_mps, 1e-12);
  EXPECT_NEAR(h.position().x(), -c.social.max_speed_mps * kDt, 1e-12);
}

// ------------------------------------------------------------------ synchronous, deterministic

TEST(SocialForce, HumansStepSynchronouslyAndDeterministically) {
  // Two walkers crossing at right angles near a robot that drives through, and a box.
  HumanConfig a = social_walker("a", {-4.0, 0.2}, {6.0, 0.2}, 1.1);
  HumanConfig b = social_walker("b", {1.0, -5.0}, {1.0, 5.0}, 1.0);
  b.notices_robots = false;
  auto world = [](std::vector<HumanConfig> humans) {
    WorldConfig w;
    w.dt_s = kDt;
    w.time_limit_s = 15.0;
    RobotConfig r;
    r.name = "r";
    r.start = Pose2{-3.0, -1.0, 0.0};
    r.path = {{-3.0, -1.0}, {8.0, -1.0}};
    w.robots.push_back(r);
    w.humans = std::move(humans);
    w.statics.push_back(StaticObstacle::make_box({3.0, 1.5}, 0.8, 0.8));
    return w;
  };
  Simulation first(world({a, b}));
  Simulation again(world({a, b}));
  Simulation swapped(world({b, a}));
  first.run();
  again.run();
  swapped.run();
  const auto& r1 = first.recording();
  const auto& r2 = again.recording();
  const auto& r3 = swapped.recording();
  ASSERT_EQ(r1.t.size(), r3.t.size());
  bool reacted = false;
  for (std::size_t k = 0; k < r1.t.size(); ++k) {
    for (int h = 0; h < 2; ++h) {
      // Same input, same output, bit for bit; and the order of the humans does not matter.
      ASSERT_EQ(r1.humans[h].x[k], r2.humans[h].x[k]);
      ASSERT_EQ(r1.humans[h].y[k], r2.humans[h].y[k]);
      ASSERT_EQ(r1.humans[h].x[k], r3.humans[1 - h].x[k]) << "step " << k;
      ASSERT_EQ(r1.humans[h].y[k], r3.humans[1 - h].y[k]) << "step " << k;
    }
    reacted = reacted || std::abs(r1.humans[0].y[k] - 0.2) > 0.05;
  }
  EXPECT_TRUE(reacted) << "the scene is meant to make human a step aside";
}

// ------------------------------------------------------------------ the kinematic models

TEST(Human, KinematicModelsWalkAsBefore) {
  HumanConfig c;
  c.velocity = {0.3, -0.4};
  Human constant(c);
  for (int k = 0; k < 10; ++k) constant.step(kDt);
  EXPECT_NEAR(constant.position().x(), 0.3, 1e-12);
  EXPECT_NEAR(constant.position().y(), -0.4, 1e-12);

  HumanConfig w;
  w.model = HumanModel::waypoints;
  w.waypoints = {{1.0, 0.0}, {1.0, 1.0}};
  w.speed_mps = 0.5;
  Human walker(w);
  // A repulsive neighbour changes nothing for a kinematic walker.
  const std::vector<MovingDisc> other{{Vec2(0.5, 0.1), Vec2::Zero(), 0.3, 0}};
  HumanSurroundings around;
  around.humans = other.data();
  around.human_count = 1;
  for (int k = 0; k < 30; ++k) walker.step(kDt, around);
  EXPECT_NEAR(walker.position().x(), 1.0, 1e-12);
  EXPECT_NEAR(walker.position().y(), 0.5, 1e-12);
  EXPECT_EQ(vofleet::to_string(HumanModel::social_force), std::string("social_force"));
}

// ------------------------------------------------------------------ validation

std::string field_of_human(const HumanConfig& c) {
  try {
    c.validate("humans[3]");
  } catch (const ConfigError& e) {
    return e.field();
  }
  return "(no ConfigError)";
}

TEST(Human, RejectsBadConfiguration) {
  const HumanConfig ok = social_walker("h", {0.0, 0.0}, {1.0, 0.0}, 1.0);
  EXPECT_EQ(field_of_human(ok), "(no ConfigError)");
  auto with = [&ok](auto change) {
    HumanConfig c = ok;
    change(c);
    return field_of_human(c);
  };
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(with([](HumanConfig& c) { c.social.relaxation_time_s = 0.0; }), "humans[3].social.relaxation_time_s");
  EXPECT_EQ(with([](HumanConfig& c) { c.social.max_speed_mps = 0.9; }), "humans[3].social.max_speed_mps");
  EXPECT_EQ(with([](HumanConfig& c) { c.social.human_strength_mps2 = -1.0; }), "humans[3].social.human_strength_mps2");
  EXPECT_EQ(with([](HumanConfig& c) { c.social.human_range_m = 0.0; }), "humans[3].social.human_range_m");
  EXPECT_EQ(with([](HumanConfig& c) { c.social.robot_strength_mps2 = nan; }), "humans[3].social.robot_strength_mps2");
  EXPECT_EQ(with([](HumanConfig& c) { c.social.robot_range_m = -0.1; }), "humans[3].social.robot_range_m");
  EXPECT_EQ(with([](HumanConfig& c) { c.social.obstacle_strength_mps2 = -2.0; }),
            "humans[3].social.obstacle_strength_mps2");
  EXPECT_EQ(with([](HumanConfig& c) { c.social.obstacle_range_m = 0.0; }), "humans[3].social.obstacle_range_m");
  EXPECT_EQ(with([](HumanConfig& c) { c.social.anisotropy = 1.5; }), "humans[3].social.anisotropy");
  EXPECT_EQ(with([](HumanConfig& c) { c.social.anisotropy = -0.1; }), "humans[3].social.anisotropy");
  EXPECT_EQ(with([](HumanConfig& c) { c.social.interaction_range_m = 0.0; }), "humans[3].social.interaction_range_m");
  EXPECT_EQ(with([](HumanConfig& c) { c.social.waypoint_tolerance_m = 0.0; }),
            "humans[3].social.waypoint_tolerance_m");
  // Without waypoints the desired speed is |velocity|.
  EXPECT_EQ(with([](HumanConfig& c) {
              c.waypoints.clear();
              c.velocity = {2.0, 0.0};
            }),
            "humans[3].social.max_speed_mps");
  EXPECT_EQ(with([](HumanConfig& c) { c.model = HumanModel::constant; }), "humans[3].model");
  EXPECT_EQ(with([](HumanConfig& c) {
              c.model = HumanModel::waypoints;
              c.waypoints.clear();
            }),
            "humans[3].waypoints");
  // The world checks the relaxation time against its step.
  HumanConfig slow = ok;
  slow.social.relaxation_time_s = 0.05;
  WorldConfig w = humans_only({slow}, 1.0);
  try {
    w.validate();
    FAIL() << "a relaxation time below dt_s was accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "humans[0].social.relaxation_time_s");
  }
}

// ------------------------------------------------------------------ nearest boundary point

TEST(Geometry, NearestBoundaryPointOfCirclesAndPolygons) {
  const StaticObstacle circle = StaticObstacle::make_circle({1.0, 1.0}, 0.5);
  auto b = vofleet::nearest_boundary_point(circle, {1.0, 3.0});
  EXPECT_NEAR(b.signed_distance_m, 1.5, 1e-12);
  EXPECT_NEAR((b.point - Vec2(1.0, 1.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((b.normal - Vec2(0.0, 1.0)).norm(), 0.0, 1e-12);
  b = vofleet::nearest_boundary_point(circle, {1.2, 1.0});
  EXPECT_NEAR(b.signed_distance_m, -0.3, 1e-12);
  EXPECT_NEAR((b.normal - Vec2(1.0, 0.0)).norm(), 0.0, 1e-12);

  const StaticObstacle box = StaticObstacle::make_box({0.0, 0.0}, 2.0, 1.0);  // x in [-1, 1], y in [-0.5, 0.5]
  b = vofleet::nearest_boundary_point(box, {0.2, 2.0});  // above an edge
  EXPECT_NEAR(b.signed_distance_m, 1.5, 1e-12);
  EXPECT_NEAR((b.normal - Vec2(0.0, 1.0)).norm(), 0.0, 1e-12);
  b = vofleet::nearest_boundary_point(box, {4.0, 4.5});  // beyond a corner: 3-4-5
  EXPECT_NEAR(b.signed_distance_m, 5.0, 1e-12);
  EXPECT_NEAR((b.point - Vec2(1.0, 0.5)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((b.normal - Vec2(0.6, 0.8)).norm(), 0.0, 1e-12);
  b = vofleet::nearest_boundary_point(box, {0.9, 0.1});  // inside, nearest the right edge
  EXPECT_NEAR(b.signed_distance_m, -0.1, 1e-12);
  EXPECT_NEAR((b.normal - Vec2(1.0, 0.0)).norm(), 0.0, 1e-12);
  b = vofleet::nearest_boundary_point(box, {-0.3, -0.5});  // on the bottom edge
  EXPECT_NEAR(b.signed_distance_m, 0.0, 1e-12);
  EXPECT_NEAR((b.normal - Vec2(0.0, -1.0)).norm(), 0.0, 1e-12);
}

}  // namespace
