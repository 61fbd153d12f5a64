// Tests of the world simulation: robots that must pass each other and a human without contact,
// a V formation, the configuration checks and the metrics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "vofleet/error.hpp"
#include "vofleet/formation.hpp"
#include "vofleet/sim/simulation.hpp"

// Readable gtest messages for the library's enums (found by argument-dependent lookup).
namespace vofleet {
inline void PrintTo(RunState value, std::ostream* os) { *os << to_string(value); }
}  // namespace vofleet

namespace {

using vofleet::FormationSide;
using vofleet::HumanConfig;
using vofleet::Pose2;
using vofleet::PurePursuitParams;
using vofleet::RobotConfig;
using vofleet::RobotRole;
using vofleet::RunMetrics;
using vofleet::RunState;
using vofleet::Simulation;
using vofleet::SlotOffset;
using vofleet::StaticObstacle;
using vofleet::Vec2;
using vofleet::WorldConfig;
using vofleet_test::kPi;

RobotConfig path_robot(const std::string& name, const Pose2& start, std::vector<Vec2> path) {
  RobotConfig r;
  r.name = name;
  r.start = start;
  r.path = std::move(path);
  return r;
}

RobotConfig follower(const std::string& name, const std::string& leader, const SlotOffset& slot,
                     const Pose2& start) {
  RobotConfig r;
  r.name = name;
  r.leader = leader;
  r.slot = slot;
  r.start = start;
  r.drive.v_max_mps = 0.65;  // NOTES.md: 6.5 m/s in Table I is read as 0.65 m/s
  return r;
}

// Two robots swapping places head on; `offset` shifts the second one sideways and
// `heading_error` turns it off the exact reverse heading.
WorldConfig head_on_swap(double offset, bool avoidance, double heading_error = 0.0) {
  WorldConfig w;
  w.time_limit_s = 60.0;
  w.robots.push_back(path_robot("a", Pose2{0, 0, 0}, {{0, 0}, {8, 0}}));
  w.robots.push_back(path_robot("b", Pose2{8, offset, kPi + heading_error}, {{8, offset}, {0, offset}}));
  for (auto& r : w.robots) r.avoidance = avoidance;
  return w;
}

// A robot driving along +x and a human walking across its path, timed to meet it: the robot
// reaches x = 5 after 10 s at 0.5 m/s, the human reaches y = 0 after 10 s at 0.4 m/s.
WorldConfig human_crossing(bool avoidance) {
  WorldConfig w;
  w.time_limit_s = 60.0;
  w.robots.push_back(path_robot("r", Pose2{0, 0, 0}, {{0, 0}, {10, 0}}));
  w.robots[0].avoidance = avoidance;
  HumanConfig h;
  h.name = "walker";
  h.radius_m = 0.3;
  h.start = Vec2{5.0, -4.0};
  h.velocity = Vec2{0.0, 0.4};
  w.humans.push_back(h);
  return w;
}

// Least centre-to-centre distance minus the sum of radii over a run, stepped here; also checks
// the per-step invariants.
struct Observed {
  double min_robot_robot_gap = std::numeric_limits<double>::infinity();
  double min_robot_human_gap = std::numeric_limits<double>::infinity();
  RunState final_state = RunState::running;
};

Observed step_to_end(Simulation& sim) {
  Observed o;
  const WorldConfig& cfg = sim.config();
  auto observe = [&]() {
    const auto& robots = sim.robots();
    for (std::size_t i = 0; i < robots.size(); ++i) {
      for (std::size_t j = i + 1; j < robots.size(); ++j) {
        const double gap = (robots[i].pose.position() - robots[j].pose.position()).norm() -
                           cfg.robots[i].radius_m - cfg.robots[j].radius_m;
        o.min_robot_robot_gap = std::min(o.min_robot_robot_gap, gap);
      }
      for (const auto& h : sim.humans()) {
        const double gap = (robots[i].pose.position() - h.position()).norm() - cfg.robots[i].radius_m - h.radius_m();
        o.min_robot_human_gap = std::min(o.min_robot_human_gap, gap);
      }
    }
  };
  observe();
  const std::size_t max_steps = static_cast<std::size_t>(std::ceil(cfg.time_limit_s / cfg.dt_s)) + 10;
  for (std::size_t k = 0; k < max_steps; ++k) {
    const RunState s = sim.step();
    observe();
    for (const auto& r : sim.robots()) {
      EXPECT_TRUE(vofleet::is_finite(r.pose)) << "step " << k;
    }
    if (s != RunState::running) {
      o.final_state = s;
      break;
    }
  }
  return o;
}

// ---------------------------------------------------------------- robots passing each other

struct SwapCase {
  double offset;         // m, sideways shift of the second robot
  double heading_error;  // rad, off the exact reverse heading
};

void PrintTo(const SwapCase& c, std::ostream* os) {
  *os << "offset_" << c.offset << "_m_heading_error_" << c.heading_error << "_rad";  // a ctest name
}

class HeadOnSwap : public ::testing::TestWithParam<SwapCase> {};

TEST_P(HeadOnSwap, BothArriveWithoutContact) {
  const double offset = GetParam().offset;
  Simulation sim(head_on_swap(offset, true, GetParam().heading_error));
  const Observed o = step_to_end(sim);
  EXPECT_EQ(o.final_state, RunState::completed) << vofleet::to_string(o.final_state) << " at t=" << sim.time_s();
  EXPECT_EQ(sim.state(), RunState::completed);
  const RunMetrics m = sim.metrics();
  EXPECT_TRUE(m.completed);
  EXPECT_EQ(m.collisions.total(), 0) << "robot-robot " << m.collisions.robot_robot;
  EXPECT_EQ(m.steps_in_contact, 0);
  EXPECT_GE(m.min_clearance_m, 0.0);
  EXPECT_GE(o.min_robot_robot_gap, 0.0) << "overlap seen in the robots' poses";
  ASSERT_NE(sim.collisions(), nullptr);
  ASSERT_EQ(m.robots.size(), 2u);
  const Vec2 goals[] = {{8, 0}, {0, offset}};
  for (std::size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE("robot " + std::to_string(i));
    EXPECT_TRUE(sim.robots()[i].reached);
    EXPECT_TRUE(m.robots[i].time_to_target_s.has_value());
    EXPECT_EQ(m.robots[i].collisions.total(), 0);
    EXPECT_GE(m.robots[i].min_clearance_m, 0.0);
    EXPECT_LE((sim.robots()[i].pose.position() - goals[i]).norm(), sim.config().robots[i].pursuit.goal_tolerance_m + 1e-9);
    EXPECT_GT(m.robots[i].avoiding_s, 0.0) << "they must have swerved to pass";
  }
}

// Exactly head on, with small offsets, and "none" up to rounding: an exactly symmetric
// start must not be the only one that works.
INSTANTIATE_TEST_SUITE_P(Offsets, HeadOnSwap,
                         ::testing::Values(SwapCase{0.0, 0.0}, SwapCase{0.1, 0.0}, SwapCase{-0.25, 0.0},
                                           SwapCase{0.0, 1e-9}, SwapCase{1e-6, 1e-6}, SwapCase{0.0, -1e-3}));

TEST(Simulation, HeadOnSwapWithoutAvoidanceCollides) {
  // The same scene with the VO filter off: proves the scene above is a real conflict.
  for (double offset : {0.0, 0.1}) {
    SCOPED_TRACE("offset " + std::to_string(offset));
    Simulation sim(head_on_swap(offset, false));
    const Observed o = step_to_end(sim);
    const RunMetrics m = sim.metrics();
    EXPECT_GE(m.collisions.robot_robot, 1);
    EXPECT_GE(m.collisions.total(), 1);
    EXPECT_GT(m.steps_in_contact, 0);
    EXPECT_LT(m.min_clearance_m, 0.0);
    EXPECT_LT(o.min_robot_robot_gap, 0.0);
    EXPECT_EQ(m.robots[0].avoiding_s, 0.0);
  }
}

// ---------------------------------------------------------------- a human crossing

TEST(Simulation, RobotAvoidsACrossingHumanAndArrives) {
  Simulation sim(human_crossing(true));
  const Observed o = step_to_end(sim);
  EXPECT_EQ(o.final_state, RunState::completed) << "t=" << sim.time_s();
  const RunMetrics m = sim.metrics();
  EXPECT_TRUE(m.completed);
  EXPECT_EQ(m.collisions.total(), 0) << "robot-human " << m.collisions.robot_human;
  EXPECT_EQ(m.collisions.robot_human, 0);
  EXPECT_GE(m.min_clearance_m, 0.0);
  EXPECT_GE(o.min_robot_human_gap, 0.0);
  EXPECT_TRUE(sim.robots()[0].reached);
  EXPECT_LE((sim.robots()[0].pose.position() - Vec2{10, 0}).norm(), 0.1 + 1e-9);
  EXPECT_GT(m.robots[0].avoiding_s, 0.0);
}

// A robot standing at its goal gets out of the way of a human walking straight at it, and then
// drives back (PurePursuitParams::station_keeping_m); without station keeping it stays where it
// stepped to. A second robot's long path keeps the run going.
TEST(Simulation, ARobotPushedOffItsGoalDrivesBack) {
  for (const double keeping : {PurePursuitParams{}.station_keeping_m, 0.0}) {
    SCOPED_TRACE("station_keeping_m " + std::to_string(keeping));
    WorldConfig w;
    w.time_limit_s = 40.0;
    const Vec2 home{4.0, 0.0};
    w.robots.push_back(path_robot("home", Pose2{home.x(), home.y(), 0.0}, {home}));
    w.robots.push_back(path_robot("far", Pose2{0, 20, 0}, {{0, 20}, {30, 20}}));
    for (auto& r : w.robots) r.pursuit.station_keeping_m = keeping;
    HumanConfig h;
    h.name = "walker";
    h.radius_m = 0.3;
    h.start = Vec2{-2.0, 0.0};
    h.velocity = Vec2{0.5, 0.0};
    w.humans.push_back(h);
    Simulation sim(w);
    double farthest = 0.0;
    for (int k = 0; k < 400 && sim.state() == RunState::running; ++k) {
      sim.step();
      farthest = std::max(farthest, (sim.robots()[0].pose.position() - home).norm());
    }
    ASSERT_TRUE(sim.robots()[0].reached);
    EXPECT_EQ(sim.metrics().collisions.total(), 0);
    EXPECT_GT(farthest, std::max(keeping, 0.3)) << "the human did not push the robot off its goal";
    const double end = (sim.robots()[0].pose.position() - home).norm();
    if (keeping > 0.0) {
      EXPECT_LE(end, w.robots[0].pursuit.goal_tolerance_m + 1e-9) << "farthest " << farthest;
    } else {
      EXPECT_GT(end, 0.3) << "farthest " << farthest;
    }
  }
}

TEST(Simulation, CrossingHumanWithoutAvoidanceCollides) {
  Simulation sim(human_crossing(false));
  const Observed o = step_to_end(sim);
  const RunMetrics m = sim.metrics();
  EXPECT_GE(m.collisions.robot_human, 1) << "the crossing is not timed to meet the robot";
  EXPECT_LT(o.min_robot_human_gap, 0.0);
}

// ---------------------------------------------------------------- formation

TEST(Simulation, VFormationKeepsBoundedErrorOnAStraightPath) {
  WorldConfig w;
  w.time_limit_s = 80.0;
  w.linger_s = 10.0;
  const Pose2 leader_start{0, 0, 0};
  w.robots.push_back(path_robot("leader", leader_start, {{0, 0}, {15, 0}}));
  const std::vector<SlotOffset> slots = vofleet::v_formation(2, 1.0, kPi / 6);
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const Vec2 p = vofleet::slot_position(leader_start, slots[i]);
    w.robots.push_back(follower("f" + std::to_string(i), "leader", slots[i], Pose2{p.x(), p.y(), 0.0}));
  }
  Simulation sim(w);
  const Observed o = step_to_end(sim);
  EXPECT_EQ(o.final_state, RunState::completed);
  const RunMetrics m = sim.metrics();
  EXPECT_TRUE(m.completed);
  EXPECT_EQ(m.collisions.total(), 0);
  EXPECT_GE(o.min_robot_robot_gap, 0.0);
  ASSERT_EQ(m.robots.size(), 3u);
  EXPECT_EQ(sim.roles()[0], RobotRole::leader);
  EXPECT_EQ(m.robots[0].role, RobotRole::leader);
  EXPECT_FALSE(m.robots[0].formation_error.has_value());
  EXPECT_TRUE(std::isnan(sim.robots()[0].formation_error_m));
  ASSERT_TRUE(m.robots[0].time_to_target_s.has_value());
  // The run lingers after the leader arrives.
  EXPECT_GE(m.duration_s, *m.robots[0].time_to_target_s + w.linger_s - w.dt_s - 1e-9);
  for (std::size_t i = 1; i < 3; ++i) {
    SCOPED_TRACE("follower " + std::to_string(i));
    EXPECT_EQ(sim.roles()[i], RobotRole::follower);
    EXPECT_EQ(m.robots[i].role, RobotRole::follower);
    EXPECT_FALSE(m.robots[i].time_to_target_s.has_value());
    ASSERT_TRUE(m.robots[i].formation_error.has_value());
    const auto& fe = *m.robots[i].formation_error;
    // A proportional tracker lags the leader by about v t = 0.5 m; nothing worse than that.
    EXPECT_LT(fe.max, 0.8);
    EXPECT_LT(fe.mean, 0.6);
    EXPECT_LE(fe.mean, fe.rms + 1e-12);
    EXPECT_LE(fe.rms, fe.max + 1e-12);
    EXPECT_LE(fe.final, fe.max + 1e-12);
    EXPECT_LT(fe.final, 0.15) << "after lingering the followers settle into their slots";
    // The state agrees with the slot computed here.
    const Vec2 slot = vofleet::slot_position(sim.robots()[0].pose, slots[i - 1]);
    EXPECT_NEAR(sim.robots()[i].formation_error_m, (sim.robots()[i].pose.position() - slot).norm(), 0.1);
    EXPECT_GT(m.robots[i].distance_m, 13.0);
  }
}

// ---------------------------------------------------------------- configuration checks

WorldConfig valid_world() {
  WorldConfig w;
  w.robots.push_back(path_robot("leader", Pose2{0, 0, 0}, {{0, 0}, {5, 0}}));
  w.robots.push_back(follower("f1", "leader", vofleet::v_slot(1.0, 0.5, FormationSide::right), Pose2{-1, -1, 0}));
  w.robots.push_back(follower("f2", "leader", vofleet::v_slot(1.0, 0.5, FormationSide::left), Pose2{-1, 1, 0}));
  return w;
}

void expect_invalid(const WorldConfig& w, const std::string& mention, const std::string& what) {
  try {
    w.validate();
    ADD_FAILURE() << what << ": accepted";
  } catch (const vofleet::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(mention), std::string::npos)
        << what << ": message '" << e.what() << "' does not mention '" << mention << "'";
  }
  EXPECT_THROW(Simulation{w}, vofleet::ConfigError) << what;
}

TEST(WorldConfigRoles, TheSimulationsRolesFromTheConfigAlone) {
  WorldConfig w = valid_world();
  w.robots[2].leader = "f1";  // f1 leads f2 and follows the leader: a follower
  w.robots.push_back(path_robot("loner", Pose2{0, -6, 0}, {{0, -6}, {5, -6}}));
  const std::vector<RobotRole> expected{RobotRole::leader, RobotRole::follower, RobotRole::follower,
                                        RobotRole::independent};
  EXPECT_EQ(vofleet::robot_roles(w), expected);
  EXPECT_EQ(Simulation(w).roles(), expected);
  EXPECT_TRUE(vofleet::robot_roles(WorldConfig{}).empty());
}

TEST(WorldConfigValidate, AcceptsAValidWorldAndAChain) {
  EXPECT_NO_THROW(valid_world().validate());
  WorldConfig chain = valid_world();
  chain.robots[2].leader = "f1";  // a follower of a follower: no cycle
  EXPECT_NO_THROW(chain.validate());
  EXPECT_NO_THROW(Simulation{chain});
}

TEST(WorldConfigValidate, RejectsUnknownLeader) {
  WorldConfig w = valid_world();
  w.robots[1].leader = "nobody";
  expect_invalid(w, "robots[1].leader", "unknown leader");
}

TEST(WorldConfigValidate, RejectsDuplicateNames) {
  WorldConfig w = valid_world();
  w.robots[2].name = "f1";
  expect_invalid(w, "name", "duplicate names");
}

TEST(WorldConfigValidate, RejectsOwnLeader) {
  WorldConfig w = valid_world();
  w.robots[1].leader = "f1";
  expect_invalid(w, "robots[1].leader", "own leader");
}

TEST(WorldConfigValidate, RejectsLeaderCycles) {
  WorldConfig w = valid_world();
  w.robots[1].leader = "f2";
  w.robots[2].leader = "f1";
  expect_invalid(w, "leader", "two-robot cycle");
  WorldConfig three = valid_world();
  three.robots.push_back(follower("f3", "f2", vofleet::v_slot(2.0, 0.5, FormationSide::right), Pose2{-2, -2, 0}));
  three.robots[1].leader = "f3";  // f1 -> f3 -> f2 -> f1
  three.robots[2].leader = "f1";
  expect_invalid(three, "leader", "three-robot cycle");
}

TEST(WorldConfigValidate, NamesTheBadField) {
  WorldConfig w = valid_world();
  w.robots[1].drive.v_max_mps = -1.0;
  expect_invalid(w, "robots[1].drive.v_max_mps", "negative v_max");
  w = valid_world();
  w.dt_s = 0.0;
  expect_invalid(w, "dt_s", "zero dt");
  w = valid_world();
  w.robots[0].radius_m = 0.0;
  expect_invalid(w, "robots[0].radius_m", "zero radius");
  w = valid_world();
  w.max_neighbours = 0;
  expect_invalid(w, "max_neighbours", "no neighbours");
}

// ---------------------------------------------------------------- metrics

double recorded_path_length(const vofleet::RobotSeries& s) {
  double length = 0.0;
  for (std::size_t k = 1; k < s.x.size(); ++k) length += std::hypot(s.x[k] - s.x[k - 1], s.y[k] - s.y[k - 1]);
  return length;
}

TEST(SimulationMetrics, ConsistentForAPathFollower) {
  WorldConfig w;
  w.time_limit_s = 60.0;
  w.robots.push_back(path_robot("solo", Pose2{0, 0, 0}, {{0, 0}, {8, 0}}));
  Simulation sim(w);
  const RunMetrics m = sim.run();
  EXPECT_EQ(sim.state(), RunState::completed);
  EXPECT_TRUE(m.completed);
  ASSERT_EQ(m.robots.size(), 1u);
  const auto& r = m.robots[0];
  EXPECT_EQ(r.name, "solo");
  EXPECT_EQ(r.role, RobotRole::independent);
  // Distance: a straight 8 m, less at most the goal tolerance.
  EXPECT_GE(r.distance_m, 8.0 - 0.1 - 1e-9);
  EXPECT_LE(r.distance_m, 8.0 + 1e-6);
  // Arrival: 7.5 m at 0.5 m/s, then slowing down over the last 0.5 m (v = d / t): 15 + ln 5 s.
  ASSERT_TRUE(r.time_to_target_s.has_value());
  EXPECT_NEAR(*r.time_to_target_s, 15.0 + std::log(5.0), 1.0);
  ASSERT_TRUE(sim.robots()[0].time_to_target_s.has_value());
  EXPECT_NEAR(*r.time_to_target_s, *sim.robots()[0].time_to_target_s, 1e-9);
  const double ticks = *r.time_to_target_s / w.dt_s;
  EXPECT_NEAR(ticks, std::round(ticks), 1e-6) << "a multiple of dt";
  EXPECT_FALSE(r.formation_error.has_value());
  EXPECT_TRUE(std::isnan(sim.robots()[0].formation_error_m));
  EXPECT_EQ(r.collisions.total(), 0);
  EXPECT_EQ(r.avoiding_s, 0.0) << "nothing to avoid: the preferred command is executed";
  // Steps, duration and the recording agree.
  EXPECT_EQ(m.steps, sim.step_count());
  EXPECT_NEAR(m.duration_s, static_cast<double>(m.steps) * w.dt_s, 1e-9);
  EXPECT_NEAR(m.duration_s, sim.time_s(), 1e-9);
  EXPECT_NEAR(m.dt_s, w.dt_s, 1e-15);
  const vofleet::Recording& rec = sim.recording();
  ASSERT_EQ(rec.t.size(), m.steps + 1);
  ASSERT_EQ(rec.robots.size(), 1u);
  const auto& s = rec.robots[0];
  ASSERT_EQ(s.x.size(), rec.t.size());
  ASSERT_EQ(s.v.size(), rec.t.size());
  ASSERT_EQ(s.formation_error.size(), rec.t.size());
  EXPECT_EQ(rec.t.front(), 0.0);
  EXPECT_EQ(s.v.front(), 0.0);
  for (double e : s.formation_error) ASSERT_TRUE(std::isnan(e));
  // mean v over every step times the duration is the distance (v >= 0 throughout).
  EXPECT_NEAR(r.mean_v * m.duration_s, r.distance_m, 1e-6);
  double sum_v = 0.0;
  for (std::size_t k = 1; k < s.v.size(); ++k) sum_v += s.v[k] * w.dt_s;
  EXPECT_NEAR(sum_v, r.distance_m, 1e-6);
  EXPECT_NEAR(recorded_path_length(s), r.distance_m, 1e-6);
  EXPECT_NEAR(r.mean_w, 0.0, 1e-12);
  EXPECT_GT(r.mean_samples_evaluated, 0.0);
  // A finished run does not step further.
  const std::size_t steps = sim.step_count();
  EXPECT_EQ(sim.step(), RunState::completed);
  EXPECT_EQ(sim.step_count(), steps);
}

TEST(SimulationMetrics, DistanceIsThePathLengthOnATurningPath) {
  WorldConfig w;
  w.time_limit_s = 80.0;
  w.robots.push_back(path_robot("turner", Pose2{0, 0, 0}, {{0, 0}, {5, 0}, {5, 5}}));
  Simulation sim(w);
  const RunMetrics m = sim.run();
  ASSERT_TRUE(m.completed);
  const auto& r = m.robots[0];
  const auto& s = sim.recording().robots[0];
  // The recorded chords underestimate the arcs very slightly; the path is about 10 m, less
  // what the corner cuts.
  EXPECT_NEAR(recorded_path_length(s), r.distance_m, 1e-3 * r.distance_m);
  EXPECT_LE(recorded_path_length(s), r.distance_m + 1e-9);
  EXPECT_GT(r.distance_m, 9.0);
  EXPECT_LT(r.distance_m, 10.1);
  // Sum of v dt is the length of the arcs driven; the distance may be that or the sum of the
  // chords per step, which is shorter by a few 1e-5 relative on this path.
  EXPECT_NEAR(r.mean_v * m.duration_s, r.distance_m, 1e-4 * r.distance_m);
  EXPECT_LE(r.distance_m, r.mean_v * m.duration_s + 1e-9);
  double sum_w = 0.0;
  double sum_abs_w = 0.0;
  for (std::size_t k = 1; k < s.w.size(); ++k) {
    sum_w += s.w[k];
    sum_abs_w += std::abs(s.w[k]);
  }
  const double n = static_cast<double>(s.w.size() - 1);
  EXPECT_NEAR(r.mean_w, sum_w / n, 1e-9);
  EXPECT_NEAR(r.mean_abs_w, sum_abs_w / n, 1e-9);
  // A quarter turn left overall: the mean w times the duration is pi/2.
  EXPECT_NEAR(r.mean_w * m.duration_s, kPi / 2, 0.05);
  ASSERT_TRUE(r.time_to_target_s.has_value());
  EXPECT_LE(*r.time_to_target_s, m.duration_s + 1e-9);
}

TEST(SimulationMetrics, FormationErrorOnlyForFollowers) {
  WorldConfig w = valid_world();
  w.time_limit_s = 40.0;
  w.linger_s = 2.0;
  w.robots.push_back(path_robot("loner", Pose2{0, -6, 0}, {{0, -6}, {5, -6}}));
  Simulation sim(w);
  const RunMetrics m = sim.run();
  ASSERT_EQ(m.robots.size(), 4u);
  EXPECT_EQ(m.robots[0].role, RobotRole::leader);
  EXPECT_EQ(m.robots[1].role, RobotRole::follower);
  EXPECT_EQ(m.robots[2].role, RobotRole::follower);
  EXPECT_EQ(m.robots[3].role, RobotRole::independent);
  EXPECT_EQ(sim.robot_index("loner"), 3);
  EXPECT_EQ(sim.robot_index("f2"), 2);
  EXPECT_EQ(sim.robot_index("ghost"), -1);
  for (std::size_t i = 0; i < 4; ++i) {
    const bool is_follower = (i == 1 || i == 2);
    EXPECT_EQ(m.robots[i].formation_error.has_value(), is_follower) << "robot " << i;
    EXPECT_EQ(m.robots[i].time_to_target_s.has_value(), !is_follower) << "robot " << i;
    const auto& series = sim.recording().robots[i].formation_error;
    ASSERT_FALSE(series.empty());
    EXPECT_EQ(std::isnan(series.back()), !is_follower) << "robot " << i;
  }
  // The stats agree with the recorded series (from the first step on).
  for (std::size_t i = 1; i <= 2; ++i) {
    const auto& series = sim.recording().robots[i].formation_error;
    double mx = 0.0;
    for (std::size_t k = 1; k < series.size(); ++k) mx = std::max(mx, series[k]);
    EXPECT_NEAR(m.robots[i].formation_error->final, series.back(), 1e-9);
    // Whether t = 0 counts is not specified: the max is that of the steps, or of all instants.
    EXPECT_GE(m.robots[i].formation_error->max, mx - 1e-9);
    EXPECT_LE(m.robots[i].formation_error->max, std::max(mx, series.front()) + 1e-9);
  }
}

// The formation world of the test above, with a human and a static obstacle near the path.
WorldConfig busy_formation_world() {
  WorldConfig w;
  w.time_limit_s = 60.0;
  w.linger_s = 3.0;
  const Pose2 leader_start{0, 0, 0};
  w.robots.push_back(path_robot("leader", leader_start, {{0, 0}, {12, 0}}));
  const std::vector<SlotOffset> slots = vofleet::v_formation(2, 1.0, kPi / 6);
  for (std::size_t i = 0; i < slots.size(); ++i) {
    const Vec2 p = vofleet::slot_position(leader_start, slots[i]);
    w.robots.push_back(follower("f" + std::to_string(i), "leader", slots[i], Pose2{p.x(), p.y(), 0.0}));
  }
  HumanConfig h;
  h.name = "walker";
  h.start = Vec2{12.0, 0.3};
  h.velocity = Vec2{-0.4, 0.0};
  w.humans.push_back(h);
  w.statics.push_back(StaticObstacle::make_box(Vec2{6.0, 2.0}, 1.0, 1.0, 0.0, "crate"));
  return w;
}

TEST(Simulation, RobotOrderDoesNotMatter) {
  // Synchronous stepping: every robot plans from the same state, so listing the robots in
  // another order changes nothing.
  const WorldConfig a = busy_formation_world();
  WorldConfig b = a;
  std::reverse(b.robots.begin(), b.robots.end());
  Simulation sa(a);
  Simulation sb(b);
  const RunMetrics ma = sa.run();
  const RunMetrics mb = sb.run();
  ASSERT_EQ(ma.steps, mb.steps);
  for (const auto& ra : ma.robots) {
    SCOPED_TRACE(ra.name);
    const int ib = sb.robot_index(ra.name);
    ASSERT_GE(ib, 0);
    const auto& rb = mb.robots[static_cast<std::size_t>(ib)];
    EXPECT_EQ(ra.role, rb.role);
    EXPECT_NEAR(ra.distance_m, rb.distance_m, 1e-9);
    EXPECT_NEAR(ra.mean_w, rb.mean_w, 1e-9);
    const auto& pa = sa.robots()[static_cast<std::size_t>(sa.robot_index(ra.name))].pose;
    const auto& pb = sb.robots()[static_cast<std::size_t>(ib)].pose;
    EXPECT_NEAR(pa.x, pb.x, 1e-9);
    EXPECT_NEAR(pa.y, pb.y, 1e-9);
  }
}

TEST(Simulation, MetricsDoNotDependOnRecordingOrCollisionChecks) {
  const WorldConfig full = busy_formation_world();
  WorldConfig lean = full;
  lean.record = false;
  lean.check_collisions = false;
  Simulation sf(full);
  Simulation sl(lean);
  const RunMetrics mf = sf.run();
  const RunMetrics ml = sl.run();
  EXPECT_NE(sf.collisions(), nullptr);
  EXPECT_EQ(sl.collisions(), nullptr);
  EXPECT_TRUE(sl.recording().t.empty());
  EXPECT_EQ(sf.recording().t.size(), mf.steps + 1);
  ASSERT_EQ(mf.steps, ml.steps);
  EXPECT_EQ(mf.completed, ml.completed);
  EXPECT_EQ(mf.collisions.total(), 0);
  for (std::size_t i = 0; i < mf.robots.size(); ++i) {
    SCOPED_TRACE(mf.robots[i].name);
    EXPECT_EQ(mf.robots[i].distance_m, ml.robots[i].distance_m);
    EXPECT_EQ(mf.robots[i].mean_v, ml.robots[i].mean_v);
    EXPECT_EQ(mf.robots[i].time_to_target_s, ml.robots[i].time_to_target_s);
    EXPECT_EQ(mf.robots[i].formation_error.has_value(), ml.robots[i].formation_error.has_value());
    if (mf.robots[i].formation_error && ml.robots[i].formation_error) {
      EXPECT_EQ(mf.robots[i].formation_error->mean, ml.robots[i].formation_error->mean);
      EXPECT_EQ(mf.robots[i].formation_error->max, ml.robots[i].formation_error->max);
    }
  }
}

TEST(Simulation, RunStateNamesAreDistinct) {
  const std::string a = vofleet::to_string(RunState::running);
  const std::string b = vofleet::to_string(RunState::completed);
  const std::string c = vofleet::to_string(RunState::time_limit);
  EXPECT_NE(a, b);
  EXPECT_NE(b, c);
  EXPECT_NE(a, c);
}

TEST(Simulation, StopsAtTheTimeLimit) {
  WorldConfig w;
  w.time_limit_s = 3.0;
  w.robots.push_back(path_robot("slow", Pose2{0, 0, 0}, {{0, 0}, {20, 0}}));
  Simulation sim(w);
  const RunMetrics m = sim.run();
  EXPECT_EQ(sim.state(), RunState::time_limit);
  EXPECT_FALSE(m.completed);
  EXPECT_FALSE(m.robots[0].time_to_target_s.has_value());
  EXPECT_NEAR(m.duration_s, 3.0, w.dt_s + 1e-9);
}

}  // namespace
