// The per-robot controller: no allocation per cycle by any allocator, safe answers to bad
// input, configuration errors that name the field, the leader's slowdown, the seeded
// symmetry breaking and keeping right of oncoming traffic. It needs vofleet::control only, so that the same tests run on the robot's
// board (tests/cmake/cross_build_control.cmake); test_controller_simulation.cpp has the rest.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "allocation_counter.hpp"
#include "vofleet/controller.hpp"
#include "vofleet/error.hpp"
#include "vofleet/formation_shapes.hpp"
#include "vofleet/reshaping.hpp"

namespace {

using namespace vofleet;
using vofleet_test::CountAllocations;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

bool within_limits(const Twist& t, const DiffDriveParams& d) {
  const WheelSpeeds w = inverse_kinematics(t, d);
  return std::isfinite(t.v) && std::isfinite(t.w) && t.v <= d.v_max_mps + 1e-9 &&
         t.v >= d.v_min_mps - 1e-9 && std::abs(t.w) <= d.w_max_radps + 1e-9 &&
         std::abs(w.left) <= d.wheel_speed_max_radps * (1 + 1e-9) &&
         std::abs(w.right) <= d.wheel_speed_max_radps * (1 + 1e-9);
}

ControllerConfig small_config() {
  ControllerConfig c;
  c.max_neighbours = 6;
  c.max_statics = 4;
  c.max_polygon_vertices = 6;
  c.drive.wheel_speed_max_radps = 6.0;
  c.drive.accel_max_mps2 = 1.0;
  c.drive.angular_accel_max_radps2 = 2.0;
  return c;
}

std::vector<StaticObstacle> many_statics() {
  std::vector<StaticObstacle> s;
  for (int k = 0; k < 7; ++k) s.push_back(StaticObstacle::make_circle({3.0 + 2.0 * k, 1.2}, 0.3));
  s.push_back(StaticObstacle::make_box({6.0, -1.4}, 0.8, 0.5, 0.3));
  // An octagon: more vertices than max_polygon_vertices.
  std::vector<Vec2> octagon;
  for (int k = 0; k < 8; ++k) octagon.emplace_back(9.0 + 0.5 * std::cos(k * 0.785), -1.5 + 0.5 * std::sin(k * 0.785));
  s.push_back(StaticObstacle::make_polygon(octagon));
  return s;
}

// What a moving scene made the controllers do, besides allocating.
struct SceneRun {
  long calls = 0, allocations = 0;
  int plans[5] = {0, 0, 0, 0, 0};  // by PlanStatus
  std::uint32_t flags_seen = 0;
  double leader_x = 0.0;
};

// A leader and its follower, 5000 cycles each at 100 Hz, among nine moving discs (more than
// max_neighbours) and nine statics (more than max_statics, one polygon with more vertices than
// max_polygon_vertices); three of the discs come back every 4 s walking straight at the leader,
// so that the planner also finds nothing admissible and brakes. The leader's pose goes missing
// for the follower now and then. Only the calls to update() are counted.
SceneRun run_moving_scene(const ControllerConfig& cfg) {
  Controller leader = Controller::path_follower(cfg, {{0, 0}, {20, 0}});
  Controller follower = Controller::follower(cfg, v_slot(1.5, 0.5, FormationSide::left));
  const std::vector<StaticObstacle> statics = many_statics();
  std::vector<MovingDisc> discs(9);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.2, 0.2);
  Pose2 lp{0, 0, 0}, fp{-1.3, 0.7, 0};
  Twist lv, fv;
  SceneRun run;
  CountAllocations counter;  // (started and read around update() only, below)
  long allocations = 0;
  for (int cycle = 0; cycle < 5000; ++cycle) {
    const double t = cycle * 0.01;
    for (std::size_t k = 0; k < discs.size(); ++k) {
      const double phase = t * 0.3 + static_cast<double>(k);
      discs[k].position = Vec2(2.0 + 2.0 * static_cast<double>(k) + jitter(rng), 2.0 * std::sin(phase));
      discs[k].velocity = Vec2(-0.3, 0.6 * std::cos(phase));
      discs[k].radius_m = 0.3;
      discs[k].id = static_cast<int>(k);
    }
    // Walkers: for 1.2 s of every 4 s, from 1.6 m away at 1 m/s towards the leader.
    if (cycle % 400 < 120) {
      for (std::size_t k = 0; k < 3; ++k) {
        const double bearing = 2.1 * static_cast<double>(k) + 0.7, walked = 0.01 * (cycle % 400);
        const Vec2 towards(-std::cos(bearing), -std::sin(bearing));
        discs[k].position = lp.position() - 1.6 * towards + walked * towards;
        discs[k].velocity = towards;
      }
    }
    Perception in;
    in.pose = lp;
    in.velocity = lv;
    in.neighbours = discs.data();
    in.neighbour_count = discs.size();
    in.statics = statics.data();
    in.static_count = statics.size();
    in.dt_s = 0.01;
    in.followers_error_m = (fp.position() - slot_position(lp, follower.slot())).norm();
    const long before_leader = counter.count();
    const ControlOutput lo = leader.update(in);
    allocations += counter.count() - before_leader;
    in.pose = fp;
    in.velocity = fv;
    in.has_leader = cycle % 500 < 450;
    in.leader_pose = lp;
    in.leader_velocity = lv;
    in.followers_error_m = kNan;
    const long before_follower = counter.count();
    const ControlOutput fo = follower.update(in);
    allocations += counter.count() - before_follower;
    run.calls += 2;
    for (const ControlOutput* out : {&lo, &fo}) {
      run.flags_seen |= out->flags;
      ++run.plans[static_cast<int>(out->plan)];
    }
    lv = lo.command;
    fv = fo.command;
    lp = integrate(lp, lv, 0.01);
    fp = integrate(fp, fv, 0.01);
  }
  run.allocations = allocations;
  run.leader_x = lp.x;
  return run;
}

void expect_no_allocation(const char* what, const SceneRun& run) {
  std::cout << "[ real time ] " << what << ": " << run.calls << " calls to update(), " << run.allocations
            << " allocations; plans free " << run.plans[0] << ", avoiding " << run.plans[1] << ", no_admissible "
            << run.plans[2] << ", braking " << run.plans[4] << "\n";
  EXPECT_EQ(run.calls, 10000);
  EXPECT_EQ(run.allocations, 0) << "allocations (malloc, calloc, realloc, aligned, operator new) in update()";
  // The scene took every path that matters: avoiding, nothing admissible, braking, the
  // over-capacity paths and the missing leader.
  EXPECT_GT(run.plans[static_cast<int>(PlanStatus::avoiding)], 100);
  EXPECT_GT(run.plans[static_cast<int>(PlanStatus::no_admissible)], 100);
  EXPECT_GT(run.plans[static_cast<int>(PlanStatus::braking)], 100);
  EXPECT_NE(run.flags_seen & static_cast<std::uint32_t>(ControlFlag::neighbours_truncated), 0u);
  EXPECT_NE(run.flags_seen & static_cast<std::uint32_t>(ControlFlag::statics_truncated), 0u);
  EXPECT_NE(run.flags_seen & static_cast<std::uint32_t>(ControlFlag::polygon_simplified), 0u);
  EXPECT_NE(run.flags_seen & static_cast<std::uint32_t>(ControlFlag::no_leader), 0u);
  EXPECT_GT(run.leader_x, 1.0) << "the leader made progress";
}

TEST(ControllerRealTime, UpdateAllocatesNothingWithAccelerationLimits) {
  VOFLEET_REQUIRE_ALLOCATION_COUNTING();
  ControllerConfig cfg = small_config();  // 1 m/s^2, 2 rad/s^2: the planner's window moves on its lattice
  cfg.vo.weight_slot = 1.0;  // formation-aware avoidance on, so that its paths are counted too
  cfg.leader_slowdown.gain_per_m = 1.0;
  expect_no_allocation("with acceleration limits", run_moving_scene(cfg));
}

TEST(ControllerRealTime, UpdateAllocatesNothingWithoutAccelerationLimits) {
  VOFLEET_REQUIRE_ALLOCATION_COUNTING();
  ControllerConfig cfg = small_config();
  cfg.drive.accel_max_mps2 = kInf;  // the grid shared between planners, never rebuilt
  cfg.drive.angular_accel_max_radps2 = kInf;
  cfg.vo.weight_slot = 1.0;
  cfg.leader_slowdown.gain_per_m = 1.0;
  expect_no_allocation("without acceleration limits", run_moving_scene(cfg));
}

TEST(ControllerRealTime, ReshapingAndSetSlotAllocateNothing) {
  VOFLEET_REQUIRE_ALLOCATION_COUNTING();
  // The leader's firmware measures the corridor, reshapes and sends the slots every cycle.
  FormationShape v, column;
  column.kind = ShapeKind::column;
  column.spacing_m = 1.0;
  ReshapeParams params;
  params.hold_s = 0.5;
  ReshapingFormation formation({v, column}, 5, 0.3, params);
  Controller follower = Controller::follower(small_config(), formation.slot(0));
  const std::vector<StaticObstacle> walls{StaticObstacle::make_box({6.0, 2.1}, 0.3, 2.8),
                                          StaticObstacle::make_box({6.0, -2.1}, 0.3, 2.8),
                                          StaticObstacle::make_circle({3.0, 4.0}, 0.5)};
  std::vector<Vec2> positions(5, Vec2::Zero());
  int switches = 0;
  long allocations = 0;
  {
    CountAllocations counter;
    for (int cycle = 0; cycle < 2000; ++cycle) {
      const Pose2 leader{0.01 * cycle, 0.0, 0.0};
      for (std::size_t k = 0; k < positions.size(); ++k) {
        positions[k] = slot_position(leader, formation.slot(k));
      }
      switches += formation.update(leader, positions.data(), walls.data(), walls.size(), 0.01 * cycle) ? 1 : 0;
      follower.set_slot(formation.slot(0));
    }
    allocations = counter.count();
  }
  EXPECT_EQ(allocations, 0) << "heap allocations in 2000 reshaping cycles";
  EXPECT_EQ(switches, 2) << "to the column before the doorway and back after it";
  EXPECT_FALSE(follower.set_slot({kNan, 0.0}));
  EXPECT_DOUBLE_EQ(follower.slot().forward_m, formation.slot(0).forward_m);
}

TEST(Controller, InvalidInputGivesAStopAndSaysSo) {
  const ControllerConfig cfg = small_config();
  Controller c = Controller::path_follower(cfg, {{0, 0}, {10, 0}});
  MovingDisc bad_disc;
  bad_disc.position = {1.0, 0.0};
  const std::vector<MovingDisc> good{{{2.0, 0.0}, {0, 0}, 0.3, 0}};
  struct Case {
    const char* what;
    Perception in;
  };
  std::vector<Case> cases;
  auto base = [&] {
    Perception in;
    in.pose = {0, 0, 0};
    in.velocity = {0.2, 0.0};
    in.dt_s = 0.01;
    return in;
  };
  for (double bad : {kNan, kInf, -kInf}) {
    Perception a = base(); a.pose.x = bad; cases.push_back({"pose.x", a});
    Perception b = base(); b.pose.theta = bad; cases.push_back({"pose.theta", b});
    Perception c2 = base(); c2.velocity.v = bad; cases.push_back({"velocity.v", c2});
    Perception d = base(); d.dt_s = bad; cases.push_back({"dt", d});
  }
  Perception zero_dt = base(); zero_dt.dt_s = 0.0; cases.push_back({"dt 0", zero_dt});
  Perception neg_dt = base(); neg_dt.dt_s = -0.01; cases.push_back({"dt < 0", neg_dt});
  std::vector<MovingDisc> nan_disc{bad_disc};
  nan_disc[0].velocity.x() = kNan;
  Perception e = base(); e.neighbours = nan_disc.data(); e.neighbour_count = 1; cases.push_back({"NaN disc", e});
  std::vector<MovingDisc> neg_disc{bad_disc};
  neg_disc[0].radius_m = -0.3;
  Perception f = base(); f.neighbours = neg_disc.data(); f.neighbour_count = 1; cases.push_back({"negative radius", f});
  Perception g = base(); g.neighbours = nullptr; g.neighbour_count = 3; cases.push_back({"null neighbours", g});
  for (const Case& k : cases) {
    SCOPED_TRACE(k.what);
    const ControlOutput out = c.update(k.in);
    EXPECT_TRUE(out.has(ControlFlag::invalid_input));
    EXPECT_EQ(out.plan, PlanStatus::invalid_input);
    EXPECT_EQ(out.command.v, 0.0);
    EXPECT_EQ(out.command.w, 0.0);
  }
  // A follower with a non-finite leader pose is invalid input too.
  Controller f2 = Controller::follower(cfg, v_slot(1.5, 0.5, FormationSide::right));
  Perception h = base();
  h.has_leader = true;
  h.leader_pose = {kNan, 0, 0};
  EXPECT_TRUE(f2.update(h).has(ControlFlag::invalid_input));
  // Empty input is valid: the robot drives its path.
  const ControlOutput empty = c.update(base());
  EXPECT_EQ(empty.flags, 0u);
  EXPECT_EQ(empty.plan, PlanStatus::free);
  EXPECT_GT(empty.command.v, 0.0);
  Perception with = base();
  with.neighbours = good.data();
  with.neighbour_count = good.size();
  EXPECT_FALSE(c.update(with).has(ControlFlag::invalid_input));
}

TEST(Controller, SeededRandomInputsGiveFiniteCommandsWithinLimits) {
  const ControllerConfig cfg = small_config();
  Controller c = Controller::path_follower(cfg, {{0, 0}, {10, 5}, {0, 10}});
  Controller f = Controller::follower(cfg, v_slot(1.2, 0.6, FormationSide::left));
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> u(-6.0, 6.0);
  const std::vector<StaticObstacle> statics = many_statics();
  for (int trial = 0; trial < 3000; ++trial) {
    SCOPED_TRACE("seed 2024 trial " + std::to_string(trial));
    std::vector<MovingDisc> discs(static_cast<std::size_t>(trial % 15));
    for (MovingDisc& d : discs) {
      d.position = {u(rng), u(rng)};
      d.velocity = {u(rng) / 6.0, u(rng) / 6.0};
      d.radius_m = 0.2 + std::abs(u(rng)) / 20.0;
    }
    Perception in;
    in.pose = {u(rng), u(rng), u(rng)};
    in.velocity = clamp_to_limits({std::abs(u(rng)) / 10.0, u(rng) / 6.0}, cfg.drive);
    in.neighbours = discs.data();
    in.neighbour_count = discs.size();
    in.statics = statics.data();
    in.static_count = trial % 3 == 0 ? 0 : statics.size();
    in.dt_s = 0.01;
    in.has_leader = trial % 4 != 0;
    in.leader_pose = {u(rng), u(rng), u(rng)};
    std::size_t in_range = 0;  // the flag speaks of the discs within the planner's range
    for (const MovingDisc& d : discs) {
      if ((d.position - in.pose.position()).norm() - d.radius_m <= cfg.vo.neighbour_range_m) ++in_range;
    }
    for (Controller* ctl : {&c, &f}) {
      const ControlOutput out = ctl->update(in);
      ASSERT_TRUE(within_limits(out.command, cfg.drive)) << out.command.v << " " << out.command.w;
      ASSERT_TRUE(dynamic_window(in.velocity, in.dt_s, cfg.drive).contains(out.command, 1e-9));
      if (!out.has(ControlFlag::no_leader)) {  // braking without a leader looks at nothing
        EXPECT_EQ(out.has(ControlFlag::neighbours_truncated), in_range > cfg.max_neighbours);
      }
      EXPECT_FALSE(out.has(ControlFlag::invalid_input));
    }
  }
}

TEST(Controller, BadConfigurationThrowsNamingTheField) {
  ControllerConfig cfg;
  cfg.max_neighbours = 0;
  try {
    (void)Controller::path_follower(cfg, {{1, 0}});
    FAIL() << "no exception";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "controller.max_neighbours");
  }
  cfg = ControllerConfig{};
  cfg.vo.horizon_s = -1;
  EXPECT_THROW((void)Controller::follower(cfg, SlotOffset{}), ConfigError);
  EXPECT_THROW((void)Controller::path_follower(ControllerConfig{}, {}), ConfigError);
}

// Live tuning: reconfigure() with the same parameters changes nothing of what follows (the
// path, the progress along it and the detour side are kept, bit for bit), new limits hold from
// the next cycle on, and a bad configuration is refused without touching the controller.
TEST(Controller, ReconfigureKeepsTheProgressAndAppliesTheNewLimits) {
  const ControllerConfig cfg = small_config();
  // A path that doubles back 1 m beside itself: a controller that lost its progress would
  // take the robot on the way back for one on the way out.
  const std::vector<Vec2> path{{0, 0}, {6, 0}, {6, 1}, {3, 1}, {0, 1}};
  Controller tuned = Controller::path_follower(cfg, path);
  Controller plain = Controller::path_follower(cfg, path);
  const std::vector<StaticObstacle> statics{StaticObstacle::make_circle({3.0, -1.5}, 0.3)};
  Perception in;
  in.statics = statics.data();
  in.static_count = statics.size();
  in.dt_s = 0.05;
  Pose2 pose{0, 0, 0};
  Twist velocity;
  auto step = [&](Controller& c) {
    in.pose = pose;
    in.velocity = velocity;
    return c.update(in);
  };
  for (int cycle = 0; cycle < 1000 && !(pose.y > 0.7 && pose.x < 1.5); ++cycle) {
    const ControlOutput a = step(tuned), b = step(plain);
    ASSERT_EQ(a.command.v, b.command.v);
    velocity = a.command;
    pose = integrate(pose, velocity, in.dt_s);
  }
  ASSERT_TRUE(pose.y > 0.7 && pose.x < 1.5) << "the robot is on the way back: " << pose.x << ", " << pose.y;
  tuned.reconfigure(cfg);
  for (int cycle = 0; cycle < 40; ++cycle) {
    const ControlOutput a = step(tuned), b = step(plain);
    ASSERT_EQ(a.command.v, b.command.v) << "cycle " << cycle;
    ASSERT_EQ(a.command.w, b.command.w) << "cycle " << cycle;
    ASSERT_EQ(a.target, b.target) << "cycle " << cycle;
    velocity = a.command;
    pose = integrate(pose, velocity, in.dt_s);
  }
  ControllerConfig slow = cfg;
  slow.drive.v_max_mps = 0.2;
  slow.max_neighbours = 3;
  tuned.reconfigure(slow);
  EXPECT_EQ(tuned.config().drive.v_max_mps, 0.2);
  for (int cycle = 0; cycle < 60; ++cycle) {
    const ControlOutput a = step(tuned);
    EXPECT_TRUE(within_limits(a.command, slow.drive)) << "cycle " << cycle << ": v " << a.command.v;
    EXPECT_GT(a.target.y(), 0.7) << "still on the way back, not on the way out";
    velocity = a.command;
    pose = integrate(pose, velocity, in.dt_s);
  }
  ControllerConfig bad = slow;
  bad.vo.horizon_s = -1.0;
  try {
    tuned.reconfigure(bad);
    FAIL() << "no exception";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "controller.vo.horizon_s");
  }
  EXPECT_EQ(tuned.config().vo.horizon_s, slow.vo.horizon_s) << "a refused configuration changes nothing";
}

// The leader's preferred command is scaled by leader_speed_scale of the error it is given, v and
// w alike (the same path, slower); followers ignore the field.
TEST(ControllerLeaderSlowdown, ScalesTheLeadersPreferredCommand) {
  ControllerConfig cfg;
  cfg.leader_slowdown.gain_per_m = 2.0;
  cfg.leader_slowdown.dead_band_m = 0.5;
  cfg.leader_slowdown.min_speed_fraction = 0.2;
  Controller leader = Controller::path_follower(cfg, {{0, 0}, {5, 3}});
  Perception in;
  in.pose = {0.0, 0.0, 0.3};
  in.velocity = {0.3, 0.0};
  in.dt_s = 0.1;
  const ControlOutput free = leader.update(in);  // NaN: unknown, no slowdown
  EXPECT_EQ(free.speed_scale, 1.0);
  ASSERT_GT(free.preferred.v, 0.0);
  ASSERT_NE(free.preferred.w, 0.0);
  for (const auto& [error, scale] : {std::pair<double, double>{0.4, 1.0}, {1.0, 0.5}, {1.5, 1.0 / 3.0}, {9.0, 0.2}}) {
    leader.reset();
    in.followers_error_m = error;
    const ControlOutput out = leader.update(in);
    SCOPED_TRACE("error " + std::to_string(error));
    EXPECT_DOUBLE_EQ(out.speed_scale, scale);
    EXPECT_DOUBLE_EQ(out.preferred.v, scale * free.preferred.v);
    EXPECT_DOUBLE_EQ(out.preferred.w, scale * free.preferred.w);
    EXPECT_DOUBLE_EQ(out.command.v, out.preferred.v);  // nothing in the way
  }
  // Off by default: the same error changes nothing.
  Controller plain = Controller::path_follower(ControllerConfig{}, {{0, 0}, {5, 3}});
  in.followers_error_m = 9.0;
  const ControlOutput off = plain.update(in);
  EXPECT_EQ(off.speed_scale, 1.0);
  EXPECT_EQ(off.preferred.v, free.preferred.v);
  // A follower is not slowed by it, and a non-finite leader velocity is invalid input.
  Controller follower = Controller::follower(cfg, v_slot(1.5, 0.5, FormationSide::left));
  in.has_leader = true;
  in.leader_pose = {3.0, 0.0, 0.0};
  EXPECT_EQ(follower.update(in).speed_scale, 1.0);
  in.leader_velocity = {kNan, 0.0};
  EXPECT_TRUE(follower.update(in).has(ControlFlag::invalid_input));
}

// Seeded symmetry breaking: a factor in [1 - speed_spread, 1], the same for the same seed, spread
// over seeds, multiplying the preferred v and w; off (exactly 1) by default.
TEST(ControllerSymmetryBreaking, ScalesThePreferredCommandByAFactorFixedPerSeed) {
  ControllerConfig cfg;
  EXPECT_EQ(cfg.symmetry_scale(), 1.0);
  cfg.speed_spread = 0.2;
  double lo = 1.0, hi = 0.0;
  for (std::uint64_t seed = 0; seed < 200; ++seed) {
    cfg.symmetry_seed = seed;
    const double scale = cfg.symmetry_scale();
    ASSERT_GT(scale, 0.8);
    ASSERT_LE(scale, 1.0);
    ASSERT_EQ(scale, cfg.symmetry_scale()) << "drawn from the seed alone";
    lo = std::min(lo, scale);
    hi = std::max(hi, scale);
  }
  EXPECT_LT(lo, 0.82) << "the draws cover the range";
  EXPECT_GT(hi, 0.98);

  cfg.symmetry_seed = 7;
  Perception in;
  in.pose = {0.0, 0.0, 0.3};
  in.velocity = {0.3, 0.0};
  in.dt_s = 0.1;
  const ControlOutput plain = Controller::path_follower(ControllerConfig{}, {{0, 0}, {5, 3}}).update(in);
  const ControlOutput scaled = Controller::path_follower(cfg, {{0, 0}, {5, 3}}).update(in);
  ASSERT_NE(plain.preferred.w, 0.0);
  EXPECT_DOUBLE_EQ(scaled.preferred.v, cfg.symmetry_scale() * plain.preferred.v);
  EXPECT_DOUBLE_EQ(scaled.preferred.w, cfg.symmetry_scale() * plain.preferred.w);

  // Out of [0, 0.5]: a ConfigError naming the field.
  for (double bad : {-0.1, 0.6, kNan}) {
    ControllerConfig c;
    c.speed_spread = bad;
    EXPECT_THROW(c.validate(), ConfigError) << bad;
  }
}

// The steer target and the target of a robot at the origin driving +x towards (10, 0) (at
// 0.5 m/s) with one disc and the static obstacles round it.
std::pair<Vec2, Vec2> oncoming_steer(const ControllerConfig& c, const MovingDisc& disc,
                                     const std::vector<StaticObstacle>& statics = {},
                                     double followers_error_m = kNan) {
  Controller robot = Controller::path_follower(c, {{0.0, 0.0}, {10.0, 0.0}});
  Perception in;
  in.followers_error_m = followers_error_m;
  in.pose = {0.0, 0.0, 0.0};
  in.velocity = {0.5, 0.0};
  in.dt_s = 0.1;
  in.neighbours = &disc;
  in.neighbour_count = 1;
  in.statics = statics.data();
  in.static_count = statics.size();
  const ControlOutput out = robot.update(in);
  EXPECT_FALSE(out.has(ControlFlag::invalid_input));
  return {out.target, out.steer_target};
}

MovingDisc disc_at(double x, double y, double vx, double vy) {
  MovingDisc d;
  d.position = {x, y};
  d.velocity = {vx, vy};
  d.radius_m = 0.3;
  d.id = 1;
  d.reciprocating = true;  // another robot
  return d;
}

// How far right (rad) the steer target is turned from the target about the origin.
double right_turn(const std::pair<Vec2, Vec2>& targets) {
  const auto& [target, steer_target] = targets;
  return std::atan2(target.y(), target.x()) - std::atan2(steer_target.y(), steer_target.x());
}

// Keeping right of oncoming traffic (DetourParams::oncoming_turn_rad), everywhere
// (oncoming_wall_range_m 0): the steer target turns right, about the robot, by the angle while a
// robot ahead within the range and width drives towards it; a robot behind, beside, too far,
// standing, crossing or driving away leaves the target alone, and so does a human (a disc not
// flagged reciprocating: it keeps to no rule).
TEST(ControllerOncoming, TurnsTheSteerTargetRightWhileTrafficComesTowardsTheRobot) {
  ControllerConfig cfg;
  cfg.detour.oncoming_turn_rad = 0.5;
  cfg.detour.oncoming_wall_range_m = 0.0;
  auto steer = [&](const ControllerConfig& c, const MovingDisc& disc) { return oncoming_steer(c, disc); };
  // Oncoming, straight ahead and a little to the left: turned right by the angle, same length.
  for (const MovingDisc& d : {disc_at(4.0, 0.0, -1.0, 0.0), disc_at(3.0, 1.2, -0.8, -0.3)}) {
    const auto targets = steer(cfg, d);
    EXPECT_NEAR(right_turn(targets), 0.5, 1e-12) << d.position.transpose();
    EXPECT_NEAR(targets.second.norm(), targets.first.norm(), 1e-12);
  }
  // Not oncoming: behind, beyond the width, beyond the range, standing, crossing, driving away,
  // coming at more than acos(0.5) = 60 degrees off the reverse direction.
  for (const MovingDisc& d : {disc_at(-2.0, 0.0, 1.0, 0.0), disc_at(3.0, 1.6, -1.0, 0.0), disc_at(6.5, 0.0, -1.0, 0.0),
                              disc_at(3.0, 0.0, -0.04, 0.0), disc_at(3.0, 0.5, 0.0, -1.0), disc_at(3.0, 0.0, 1.0, 0.0),
                              disc_at(3.0, 0.5, -0.45, -0.9)}) {
    const auto [target, steer_target] = steer(cfg, d);
    EXPECT_EQ(steer_target, target) << d.position.transpose() << " moving " << d.velocity.transpose();
  }
  MovingDisc human = disc_at(4.0, 0.0, -1.0, 0.0);
  human.reciprocating = false;
  const auto human_ahead = steer(cfg, human);
  EXPECT_EQ(human_ahead.second, human_ahead.first);
  // Off (a turn of 0): the same oncoming disc changes nothing.
  ControllerConfig off;
  off.detour.oncoming_turn_rad = 0.0;
  off.detour.oncoming_wall_range_m = 0.0;
  const auto [target, steer_target] = steer(off, disc_at(4.0, 0.0, -1.0, 0.0));
  EXPECT_EQ(steer_target, target);
  // Its checks: a turn beyond a right angle, a negative one, ranges not > 0 (>= 0 for the wall's
  // range and the clear distance), a cosine beyond 1.
  for (auto bad : std::vector<void (*)(DetourParams&)>{
           [](DetourParams& p) { p.oncoming_turn_rad = 1.6; }, [](DetourParams& p) { p.oncoming_turn_rad = -0.1; },
           [](DetourParams& p) { p.oncoming_range_m = 0.0; }, [](DetourParams& p) { p.oncoming_width_m = kNan; },
           [](DetourParams& p) { p.oncoming_min_cos = 1.5; }, [](DetourParams& p) { p.oncoming_wall_range_m = -1.0; },
           [](DetourParams& p) { p.oncoming_clear_m = kNan; }}) {
    DetourParams p;
    bad(p);
    EXPECT_THROW(p.validate(), ConfigError);
  }
}

// With the defaults the rule holds near walls only (oncoming_wall_range_m, 5 m): in the open and
// with the nearest wall 5.85 m away the oncoming disc changes nothing; with a wall 2.85 m to the
// left the steer target turns right by the whole oncoming_turn_rad (1 rad). With a wall 0.95 m to
// the right, a whole turn would lead into it within oncoming_clear_m (1 m): the turn is halved
// until that stretch keeps the robot's radius plus the safety margin (0.4 m) from it, here once,
// and the whole turn comes back with oncoming_clear_m 0. Neither a leader that hears its
// followers nor a follower keeps right.
TEST(ControllerOncoming, KeepsRightNearWallsOnlyAndNotIntoThem) {
  const ControllerConfig cfg;
  const MovingDisc oncoming = disc_at(4.0, 0.0, -1.0, 0.0);
  const DetourParams defaults;
  ASSERT_EQ(defaults.oncoming_turn_rad, 1.0);
  ASSERT_EQ(defaults.oncoming_wall_range_m, 5.0);
  ASSERT_EQ(defaults.oncoming_clear_m, 1.0);
  auto wall_at = [](double y) { return StaticObstacle::make_box({3.0, y}, 10.0, 0.3); };  // from y - 0.15 to y + 0.15
  auto open = oncoming_steer(cfg, oncoming);
  EXPECT_EQ(open.second, open.first);
  auto far = oncoming_steer(cfg, oncoming, {wall_at(6.0)});
  EXPECT_EQ(far.second, far.first);
  EXPECT_NEAR(right_turn(oncoming_steer(cfg, oncoming, {wall_at(3.0)})), 1.0, 1e-12);
  const std::vector<StaticObstacle> right_wall{wall_at(-1.1)};
  const auto beside = oncoming_steer(cfg, oncoming, right_wall);
  EXPECT_NEAR(right_turn(beside), 0.5, 1e-12);
  const Vec2 ray_end = beside.second.normalized() * cfg.detour.oncoming_clear_m;
  EXPECT_GE(point_obstacle_distance(right_wall[0], ray_end), cfg.radius_m + cfg.vo.safety_margin_m);
  ControllerConfig whole = cfg;
  whole.detour.oncoming_clear_m = 0.0;
  EXPECT_NEAR(right_turn(oncoming_steer(whole, oncoming, right_wall)), 1.0, 1e-12);
  // A leader that hears its followers (a finite followers_error_m) keeps its path: its own
  // followers, catching up, would count as oncoming.
  const auto leading = oncoming_steer(cfg, oncoming, {wall_at(3.0)}, 0.2);
  EXPECT_EQ(leading.second, leading.first);
  // A follower at the origin whose slot lies ahead along +x (its leader at (10, 0)): its slot
  // turns with the leader's path, not with the traffic.
  const std::vector<StaticObstacle> left_wall{wall_at(3.0)};
  Controller follower = Controller::follower(cfg, v_slot(1.5, 0.5236, FormationSide::left));
  Perception in;
  in.pose = {0.0, 0.0, 0.0};
  in.velocity = {0.5, 0.0};
  in.has_leader = true;
  in.leader_pose = {10.0, 0.0, 0.0};
  in.neighbours = &oncoming;
  in.neighbour_count = 1;
  in.statics = left_wall.data();
  in.static_count = left_wall.size();
  const ControlOutput out = follower.update(in);
  ASSERT_FALSE(out.has(ControlFlag::invalid_input));
  ASSERT_GT(out.target.x(), 5.0);
  ASSERT_LT(std::abs(out.target.y()), 1.5);  // the oncoming robot is ahead of it, within the width
  EXPECT_EQ(out.steer_target, out.target);
}

}  // namespace
