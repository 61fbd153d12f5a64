// The planner's answer when no sample is admissible, against a brute force over every sample
// written here from the documented rule (README.md, "What the planner guarantees", and
// vo_planner.hpp), on dense scenes that evolve call after call in front of the same planner:
//
// - no_admissible: of the samples within 1e-9 s of the longest time to first contact with the
//   margins (capped at the horizon), the one that enters the margins least during the next
//   control period (not at all counts as 0: ties within 1e-12 m), then keeps farthest from them
//   over the horizon (then the least penalty, which this test does not check);
// - braking (VoParams::passive_safety): the stop, exactly when that sample touches (the sum of
//   radii, no margin) within the stopping time (one period, plus |v| / accel_max_mps2) and within
//   the horizon, or during the period comes within contact of anywhere a disc can reach moving
//   on at its speed, or takes more than half the gap to another robot.
//
// Every sample and its motion are modelled as the README states the planner checks them
// (vo_brute_force.hpp). Which sample the fallback picked is asked of a twin planner with passive
// safety off, which by the header drives it (no_admissible) in every case; both planners, and a
// fresh one for comparison, see the same calls.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "vo_brute_force.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/geometry.hpp"
#include "vofleet/vo_planner.hpp"

namespace {

using vofleet::DiffDriveParams;
using vofleet::MovingDisc;
using vofleet::PlanResult;
using vofleet::PlanStatus;
using vofleet::Pose2;
using vofleet::StaticObstacle;
using vofleet::Twist;
using vofleet::Vec2;
using vofleet::VoParams;
using vofleet::VoPlanner;
using vofleet_test::arc_position;
using vofleet_test::BruteForce;
using vofleet_test::clamped_to;
using vofleet_test::describe;
using vofleet_test::every_sample;
using vofleet_test::fastest_wheel;
using vofleet_test::kPi;
using vofleet_test::PlannerCall;
using vofleet_test::SampleWindow;
using vofleet_test::scaled_into_limits;
using vofleet_test::window_of;

constexpr double kInf = std::numeric_limits<double>::infinity();
// The documented tie of the fallback's times to contact (s).
constexpr double kTimeTieS = 1e-9;
// How far this test's times may stray from the planner's by rounding alone (s): the same roots
// computed in another frame and order differ in the last bits (at most 9e-13 s measured over
// these calls, printed as "largest gap"), and the planner resolves a contact with a static
// obstacle to 1e-12 s. A chord that only grazes a disc could move its root further (the square
// root of a near-zero discriminant); such a case would fail here, loudly, rather than pass.
constexpr double kTimeRoundingS = 1e-11;
// The planner's tie of the clearances during the period (m), and the band inside it within which
// two samples count as tied here, safely within it whatever the rounding of both.
constexpr double kNearTieM = 1e-12;
constexpr double kNearTiedHereM = 1e-13;
// Rounding of a clearance (m): distances of a few metres computed in two frames.
constexpr double kClearanceRoundingM = 1e-11;

int property_cases(int fallback) {
  if (const char* env = std::getenv("VOFLEET_PROPERTY_CASES")) {
    const int n = std::atoi(env);
    if (n > 0) return n;
  }
  return fallback;
}

std::string describe(const PlannerCall& s) {
  std::ostringstream out;
  out.precision(17);
  out << "robot " << describe(s.robot.pose) << " current " << describe(s.robot.current) << " r " << s.robot.radius_m
      << " preferred " << describe(s.preferred) << " target (" << s.target.x() << ", " << s.target.y() << ") dt "
      << s.dt << " drive{v " << s.drive.v_min_mps << ".." << s.drive.v_max_mps << ", w_max " << s.drive.w_max_radps
      << ", wheel_max " << s.drive.wheel_speed_max_radps << ", accel " << s.drive.accel_max_mps2 << ", "
      << s.drive.angular_accel_max_radps2 << "} vo{tau " << s.vo.horizon_s << ", static tau " << s.vo.static_horizon_s
      << ", margin " << s.vo.safety_margin_m << ", pieces " << s.vo.arc_segments << ", grid " << s.vo.linear_samples
      << "x" << s.vo.angular_samples << "}";
  for (const MovingDisc& d : s.moving) {
    out << " disc{(" << d.position.x() << ", " << d.position.y() << ") v (" << d.velocity.x() << ", "
        << d.velocity.y() << ") r " << d.radius_m << (d.reciprocating ? " robot" : "") << "}";
  }
  for (const StaticObstacle& o : s.statics) {
    out << " static{kind " << static_cast<int>(o.kind);
    if (o.kind == StaticObstacle::Kind::circle) {
      out << " (" << o.circle.center.x() << ", " << o.circle.center.y() << ") r " << o.circle.radius_m;
    } else {
      for (const Vec2& v : vofleet_test::obstacle_corners(o)) out << " (" << v.x() << ", " << v.y() << ")";
    }
    out << "}";
  }
  return out.str();
}

// ------------------------------------------------------------ dense scenes that evolve

struct World {
  std::mt19937 rng;
  PlannerCall scene;
  Vec2 goal = Vec2::Zero();
  double unit() { return std::uniform_real_distribution<double>(0.0, 1.0)(rng); }
};

void random_parameters(World& w, bool acceleration_limits) {
  PlannerCall& s = w.scene;
  s.vo = VoParams{};
  const double horizons[] = {2.0, 3.0, 4.0}, margins[] = {0.0, 0.1, 0.2}, periods[] = {0.05, 0.1, 0.2};
  const int pieces[] = {1, 2, 3, 5, 8, 16};
  s.vo.horizon_s = horizons[w.rng() % 3];
  s.vo.static_horizon_s = w.rng() % 2 == 0 ? 2.0 : 1.5;
  s.vo.safety_margin_m = margins[w.rng() % 3];
  s.vo.linear_samples = 3 + static_cast<int>(w.rng() % 9);
  s.vo.angular_samples = 3 + static_cast<int>(w.rng() % 19);
  s.vo.arc_segments = pieces[w.rng() % 6];
  s.vo.weight_command = 0.5 + w.unit();
  s.vo.weight_heading = w.unit();
  s.dt = periods[w.rng() % 3];
  s.drive = DiffDriveParams{};
  s.drive.v_max_mps = 0.3 + 0.7 * w.unit();
  s.drive.v_min_mps = w.rng() % 3 == 0 ? -(0.1 + 0.2 * w.unit()) : 0.0;
  s.drive.w_max_radps = 0.5 + 1.5 * w.unit();
  if (w.rng() % 3 == 0) s.drive.wheel_speed_max_radps = s.drive.v_max_mps / s.drive.wheel_radius_m * (0.8 + 0.5 * w.unit());
  if (acceleration_limits) {
    s.drive.accel_max_mps2 = 0.3 + 1.7 * w.unit();
    s.drive.angular_accel_max_radps2 = 0.5 + 3.5 * w.unit();
  }
}

// A disc near the robot: sometimes inside the margin already, half of them heading for it.
MovingDisc random_disc(World& w) {
  const PlannerCall& s = w.scene;
  MovingDisc d;
  d.radius_m = 0.2 + 0.25 * w.unit();
  d.reciprocating = w.rng() % 5 < 2;
  const double need = s.robot.radius_m + d.radius_m + s.vo.safety_margin_m;
  const double bearing = 2.0 * kPi * w.unit(), range = need - 0.08 + 2.2 * w.unit();
  d.position = s.robot.pose.position() + range * Vec2{std::cos(bearing), std::sin(bearing)};
  double heading = 2.0 * kPi * w.unit();
  if (w.rng() % 2 == 0) {
    const Vec2 to_robot = s.robot.pose.position() - d.position;
    heading = std::atan2(to_robot.y(), to_robot.x()) + 0.8 * (w.unit() - 0.5);
  }
  d.velocity = 1.2 * w.unit() * Vec2{std::cos(heading), std::sin(heading)};
  return d;
}

StaticObstacle random_static(World& w) {
  const Pose2& pose = w.scene.robot.pose;
  const double bearing = 2.0 * kPi * w.unit(), range = 0.8 + 2.2 * w.unit();
  const Vec2 c = pose.position() + range * Vec2{std::cos(bearing), std::sin(bearing)};
  switch (w.rng() % 3) {
    case 0: return StaticObstacle::make_circle(c, 0.2 + 0.5 * w.unit());
    case 1: return StaticObstacle::make_box(c, 0.3 + 1.2 * w.unit(), 0.3 + 1.2 * w.unit(), 2.0 * kPi * w.unit());
    default: {
      std::vector<Vec2> v;
      const int n = 3 + static_cast<int>(w.rng() % 4);
      const double size = 0.2 + 0.5 * w.unit(), yaw = 2.0 * kPi * w.unit();
      for (int k = 0; k < n; ++k) v.push_back(c + size * Vec2{std::cos(yaw + 2.0 * kPi * k / n), std::sin(yaw + 2.0 * kPi * k / n)});
      return StaticObstacle::make_polygon(v);
    }
  }
}

void new_block(World& w, bool acceleration_limits) {
  random_parameters(w, acceleration_limits);
  PlannerCall& s = w.scene;
  s.robot.pose = Pose2{20.0 * w.unit() - 10.0, 20.0 * w.unit() - 10.0, 2.0 * kPi * w.unit() - kPi};
  s.robot.radius_m = 0.2 + 0.2 * w.unit();
  s.robot.current = Twist{};
  const double heading = s.robot.pose.theta + (w.unit() - 0.5) * kPi;
  w.goal = s.robot.pose.position() + 8.0 * Vec2{std::cos(heading), std::sin(heading)};
  s.moving.clear();
  const int discs = 6 + static_cast<int>(w.rng() % 9);
  for (int i = 0; i < discs; ++i) s.moving.push_back(random_disc(w));
  s.statics.clear();
  const int statics = static_cast<int>(w.rng() % 4);
  for (int i = 0; i < statics; ++i) s.statics.push_back(random_static(w));
}

// The preferred command heads for the goal; it is made executable and reachable (within the
// window and the wheel limits), so that the planner takes it as it is.
void prefer_the_goal(World& w) {
  PlannerCall& s = w.scene;
  const Vec2 to = w.goal - s.robot.pose.position();
  const double error = vofleet_test::angle_diff(std::atan2(to.y(), to.x()), s.robot.pose.theta);
  const SampleWindow win = window_of(s);
  s.target = s.robot.pose.position() + std::min(1.0, to.norm()) * to.normalized();
  s.preferred = clamped_to(scaled_into_limits({s.drive.v_max_mps * std::max(0.0, std::cos(error)), 1.5 * error}, s.drive), win);
  if (fastest_wheel(s.preferred, s.drive) > s.drive.wheel_speed_max_radps) s.preferred = clamped_to(s.robot.current, win);
}

// The robot executes the command for one period; the discs walk on, and one that fell behind is
// replaced by a new one near the robot, so that the crowd stays dense.
void advance(World& w, const Twist& command) {
  PlannerCall& s = w.scene;
  const Vec2 p = arc_position(s.robot.pose, command, s.dt);
  s.robot.pose = Pose2{p.x(), p.y(), vofleet_test::angle_diff(s.robot.pose.theta + command.w * s.dt, 0.0)};
  s.robot.current = command;
  for (MovingDisc& d : s.moving) {
    d.position += d.velocity * s.dt;
    if ((d.position - p).norm() > 3.5) d = random_disc(w);
    if (w.rng() % 30 == 0) d.velocity = Vec2{w.unit() - 0.5, w.unit() - 0.5} * 2.0;
  }
  if ((w.goal - p).norm() < 0.5) w.goal = p + Vec2{8.0 * w.unit() - 4.0, 8.0 * w.unit() - 4.0};
}

bool same_result(const PlanResult& a, const PlanResult& b) {
  return a.status == b.status && a.command.v == b.command.v && a.command.w == b.command.w &&
         a.samples_evaluated == b.samples_evaluated && a.obstacles_considered == b.obstacles_considered &&
         a.time_to_collision_s == b.time_to_collision_s;
}

struct Tally {
  int calls = 0, no_admissible = 0, braking = 0;
  int undecided_braking = 0;   // the braking rule within rounding of its threshold: not judged
  int decided_by_horizon = 0;  // calls where another sample tied with the fallback during the period
  int braking_for_contact = 0, braking_for_reach = 0;  // what the rule braked for (both may hold)
  double worst_time_gap = 0.0;  // largest |planner's longest time - this test's| (s)
};

// Checks one fallback call: the sample the twin drove is of the longest time to contact (within
// the tie), enters the margins least during the period, then keeps farthest from them over the
// horizon; and the planner braked exactly when the rule says.
void check_fallback(const PlannerCall& s, const PlanResult& main, const PlanResult& twin, Tally& tally) {
  const BruteForce brute(s);
  ASSERT_EQ(twin.obstacles_considered, static_cast<int>(brute.obstacles_in_range()));
  const std::vector<Twist> samples = every_sample(s);
  std::vector<double> ttc(samples.size());
  double longest = -kInf;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    ttc[i] = brute.time_to_contact(samples[i], true);
    longest = std::max(longest, ttc[i]);
  }
  const Twist chosen = twin.command;
  const bool is_a_sample = std::any_of(samples.begin(), samples.end(), [&](const Twist& t) {
    return std::abs(t.v - chosen.v) <= 1e-12 && std::abs(t.w - chosen.w) <= 1e-12;
  });
  ASSERT_TRUE(is_a_sample) << "the fallback " << describe(chosen) << " is none of the " << samples.size() << " samples";
  tally.worst_time_gap = std::max(tally.worst_time_gap, std::abs(twin.time_to_collision_s - longest));
  ASSERT_NEAR(twin.time_to_collision_s, longest, kTimeRoundingS) << "the longest time to contact of any sample";
  ASSERT_EQ(main.time_to_collision_s, twin.time_to_collision_s);

  // Of the longest time to contact, within the tie.
  const double chosen_ttc = brute.time_to_contact(chosen, true);
  ASSERT_GE(chosen_ttc, longest - kTimeTieS - 2.0 * kTimeRoundingS) << describe(chosen) << " touches the margins sooner";
  // Of those surely within the tie, none enters the margins less during the period, and none of
  // those tied with it there keeps farther from them over the horizon.
  const double near_chosen = std::min(0.0, brute.clearance(chosen, s.dt));
  const double far_chosen = brute.clearance(chosen, s.vo.horizon_s);
  bool tied = false;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (ttc[i] < longest - kTimeTieS + 2.0 * kTimeRoundingS) continue;
    const double near = std::min(0.0, brute.clearance(samples[i], s.dt));
    ASSERT_LE(near, near_chosen + kNearTieM + kClearanceRoundingM)
        << describe(samples[i]) << " (time to contact " << ttc[i] << " s) enters the margins less during the period"
        << " than the fallback " << describe(chosen) << " (" << chosen_ttc << " s): " << near << " m against " << near_chosen;
    if (std::abs(near - near_chosen) > kNearTiedHereM) continue;
    tied = tied || samples[i].v != chosen.v || samples[i].w != chosen.w;
    const double far = brute.clearance(samples[i], s.vo.horizon_s);
    ASSERT_LE(far, far_chosen + kClearanceRoundingM)
        << describe(samples[i]) << " (time to contact " << ttc[i] << " s) keeps farther from the margins over the"
        << " horizon than the fallback " << describe(chosen) << " (" << chosen_ttc << " s): " << far << " m against "
        << far_chosen << " (during the period " << near << " m against " << near_chosen << ")";
  }

  tally.decided_by_horizon += tied ? 1 : 0;

  // Passive safety.
  double stop_s = s.dt;
  if (std::isfinite(s.drive.accel_max_mps2)) stop_s += std::abs(s.robot.current.v) / s.drive.accel_max_mps2;
  const double touch_s = brute.time_to_contact(chosen, false);
  const BruteForce::PeriodTest period = brute.within_reach_of_a_disc(chosen);
  const bool touches = touch_s <= stop_s && touch_s < s.vo.horizon_s;
  const bool close_call = std::abs(touch_s - stop_s) < 1e-9 || (touch_s < s.vo.horizon_s && touch_s > s.vo.horizon_s - 1e-9) ||
                          period.margin < 1e-13;
  tally.braking_for_contact += main.status == PlanStatus::braking && touches ? 1 : 0;
  tally.braking_for_reach += main.status == PlanStatus::braking && period.hit ? 1 : 0;
  if (close_call) {
    ++tally.undecided_braking;
  } else {
    ASSERT_EQ(main.status == PlanStatus::braking, touches || period.hit)
        << "touches in " << touch_s << " s (stopping takes " << stop_s << " s), within reach of a disc in the period: "
        << period.hit << "; the fallback " << describe(chosen);
  }
  if (main.status == PlanStatus::braking) {
    const SampleWindow win = window_of(s);
    ASSERT_EQ(main.command.v, std::clamp(0.0, win.v_lo, win.v_hi)) << "the stop is the slowest command within reach";
    ASSERT_EQ(main.command.w, std::clamp(0.0, win.w_lo, win.w_hi));
  } else {
    ASSERT_EQ(main.command.v, chosen.v);
    ASSERT_EQ(main.command.w, chosen.w);
  }
}

void run_fallback_property(bool acceleration_limits, unsigned seed, int calls, Tally& tally) {
  constexpr int calls_per_block = 40;
  World w{std::mt19937(seed), {}, Vec2::Zero()};
  std::unique_ptr<VoPlanner> planner, twin;
  for (int call = 0; call < calls; ++call) {
    if (call % calls_per_block == 0) {
      new_block(w, acceleration_limits);
      planner = std::make_unique<VoPlanner>(w.scene.vo, w.scene.drive);
      VoParams off = w.scene.vo;
      off.passive_safety = false;
      twin = std::make_unique<VoPlanner>(off, w.scene.drive);
    }
    prefer_the_goal(w);
    const PlannerCall& s = w.scene;
    SCOPED_TRACE("seed " + std::to_string(seed) + " call " + std::to_string(call) + " (block " +
                 std::to_string(call / calls_per_block) + "): " + describe(s));
    const PlanResult main = planner->plan(s.robot, s.preferred, s.target, s.moving, s.statics, s.dt);
    const PlanResult other = twin->plan(s.robot, s.preferred, s.target, s.moving, s.statics, s.dt);
    SCOPED_TRACE(std::string("status ") + vofleet::to_string(main.status) + " command " + describe(main.command) +
                 ", without passive safety " + vofleet::to_string(other.status) + " " + describe(other.command));
    ++tally.calls;
    // What the planner did before (its last search, its last fallback) does not change this answer.
    VoPlanner fresh(s.vo, s.drive);
    ASSERT_TRUE(same_result(main, fresh.plan(s.robot, s.preferred, s.target, s.moving, s.statics, s.dt)))
        << "a fresh planner answers otherwise";
    ASSERT_NE(main.status, PlanStatus::invalid_input);
    const bool fallback = main.status == PlanStatus::no_admissible || main.status == PlanStatus::braking;
    // Passive safety changes nothing but the fallback's command and status.
    ASSERT_EQ(other.status, fallback ? PlanStatus::no_admissible : main.status);
    ASSERT_EQ(other.samples_evaluated, main.samples_evaluated);
    if (fallback) {
      tally.no_admissible += main.status == PlanStatus::no_admissible ? 1 : 0;
      tally.braking += main.status == PlanStatus::braking ? 1 : 0;
      check_fallback(s, main, other, tally);
      if (testing::Test::HasFatalFailure()) return;
    } else {
      ASSERT_EQ(other.command.v, main.command.v);
      ASSERT_EQ(other.command.w, main.command.w);
    }
    advance(w, main.command);
  }
}

void report_and_require(const char* what, const Tally& t) {
  std::cout << "[ fallback ] " << what << ": " << t.calls << " calls, no_admissible " << t.no_admissible
            << ", braking " << t.braking << " (for a contact " << t.braking_for_contact << ", within reach "
            << t.braking_for_reach << "), braking not judged (within rounding of its threshold) " << t.undecided_braking
            << ", fallbacks decided over the horizon " << t.decided_by_horizon
            << ", largest gap to the planner's longest time to contact " << t.worst_time_gap << " s\n";
  // The scenes are dense enough that the fallback is a large share of the calls, both ways, and
  // that every part of the rule decides some of them.
  EXPECT_GE(t.no_admissible, t.calls / 10);
  EXPECT_GE(t.braking, t.calls / 10);
  EXPECT_GE(t.decided_by_horizon, t.calls / 20);
  EXPECT_GE(t.braking_for_contact, t.calls / 50);
  EXPECT_GE(t.braking_for_reach, t.calls / 50);
  EXPECT_LE(t.undecided_braking, (t.no_admissible + t.braking) / 100);
}

TEST(VoPlannerFallback, IsTheLatestContactThenTheClearestAndBrakesByTheRule) {
  Tally tally;
  run_fallback_property(false, 20270101u, property_cases(4000), tally);
  report_and_require("without acceleration limits", tally);
}

TEST(VoPlannerFallback, WithAccelerationLimitsIsTheLatestContactThenTheClearestAndBrakesByTheRule) {
  Tally tally;
  run_fallback_property(true, 20270102u, property_cases(4000), tally);
  report_and_require("with acceleration limits", tally);
}

}  // namespace
