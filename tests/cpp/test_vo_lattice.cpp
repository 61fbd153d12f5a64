// With acceleration limits the planner's samples are the lattice's within the window
// (vo_planner.hpp, vo_grid.cpp): every command it returns is one of them (or the stop, the
// preferred command, the turn towards the target), within the window and the wheel limits as it
// is, never scaled; a search that finds nothing tests each of them once; windows at the ends of
// the range hold those ends; and neither a change of control period nor what the planner met
// before changes an answer, nor does a call allocate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "test_support.hpp"
#include "vo_brute_force.hpp"
#include "vo_scenes.hpp"
#include "vofleet/vo_planner.hpp"

namespace {

using namespace vofleet;
using vofleet_test::describe;
using vofleet_test::every_sample;
using vofleet_test::kPi;
using vofleet_test::PlannerCall;
using vofleet_test::random_params;
using vofleet_test::random_robot;
using vofleet_test::add_crowd;
using vofleet_test::same_result;
using vofleet_test::Scene;
using vofleet_test::window_of;

PlannerCall call_of(const Scene& s) {
  PlannerCall c;
  c.vo = s.vo;
  c.drive = s.drive;
  c.robot = s.robot;
  c.preferred = s.preferred;
  c.target = s.target;
  c.moving = s.moving;
  c.statics = s.statics;
  c.dt = s.dt;
  return c;
}

void add_limits(std::mt19937& rng, Scene& s) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  s.drive.accel_max_mps2 = 0.3 + 1.7 * unit(rng);
  s.drive.angular_accel_max_radps2 = 0.5 + 3.5 * unit(rng);
  // Now and then one axis alone, or limits so loose that the window spans the range.
  const auto kind = rng() % 6;
  if (kind == 0) s.drive.angular_accel_max_radps2 = vofleet_test::kInfinity;
  if (kind == 1) s.drive.accel_max_mps2 = vofleet_test::kInfinity;
  if (kind == 2) s.drive.accel_max_mps2 = 50.0;
}

// The current command at the edges of the range now and then: the window is cut there.
void edge_current(std::mt19937& rng, Scene& s) {
  const DiffDriveParams& d = s.drive;
  switch (rng() % 6) {
    case 0: s.robot.current = Twist{d.v_max_mps, d.w_max_radps}; break;
    case 1: s.robot.current = Twist{d.v_min_mps, -d.w_max_radps}; break;
    case 2: s.robot.current = Twist{d.v_max_mps, 0.0}; break;
    default: return;
  }
  // Within the wheel limit (a current the drive can be executing).
  if (!vofleet_test::limit_violation(s.robot.current, d, 0.0).empty()) s.robot.current = Twist{0.0, 0.0};
}

// A preferred command the drive can execute within the window, as a controller gives it (the
// planner then takes it as it is): random in the window, else the current command.
void executable_preferred(std::mt19937& rng, Scene& s) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const vofleet_test::SampleWindow w = window_of(call_of(s));
  s.preferred = s.robot.current;
  for (int attempt = 0; attempt < 50; ++attempt) {
    const Twist t{w.v_lo + (w.v_hi - w.v_lo) * unit(rng), w.w_lo + (w.w_hi - w.w_lo) * unit(rng)};
    if (vofleet_test::limit_violation(t, s.drive, 0.0).empty()) {
      s.preferred = t;
      return;
    }
  }
}

bool is_one_of(const Twist& t, const std::vector<Twist>& samples) {
  return std::any_of(samples.begin(), samples.end(), [&](const Twist& u) { return u.v == t.v && u.w == t.w; });
}

// The same, but for the turn towards the target, whose rate this test's header finds through
// another angle difference (a rounding apart): v equal, w within 1e-12.
bool is_a_sample(const Twist& t, const std::vector<Twist>& samples) {
  return is_one_of(t, samples) || std::any_of(samples.begin(), samples.end(), [&](const Twist& u) {
           return u.v == t.v && std::abs(u.w - t.w) <= 1e-12;
         });
}

// Every command is a sample as it is (bit for bit one of the lattice's, the stop, the preferred
// command or the turn), within the window without any tolerance and within the wheel limits; a
// call that finds nothing admissible tests every sample, each once.
TEST(VoPlannerLattice, CommandsAreLatticeSamplesWithinTheWindowAndTheWheelLimits) {
  std::mt19937 rng(4242);
  int counts[5] = {0, 0, 0, 0, 0}, pressed = 0;
  for (int block = 0; block < 60; ++block) {
    Scene base;
    random_params(rng, base);
    add_limits(rng, base);
    if (block % 2 == 0)  // a binding wheel limit in half of the blocks: samples left out
      base.drive.wheel_speed_max_radps = base.drive.v_max_mps / base.drive.wheel_radius_m * 0.9;
    VoPlanner planner(base.vo, base.drive);
    for (int k = 0; k < 40; ++k) {
      Scene s = base;
      random_robot(rng, s);
      edge_current(rng, s);
      if (k % 2 == 0) add_crowd(rng, s);  // (else random_robot's obstacles alone)
      executable_preferred(rng, s);
      const PlanResult r = planner.plan(s.robot, s.preferred, s.target, s.moving, s.statics, s.dt);
      SCOPED_TRACE("block " + std::to_string(block) + " call " + std::to_string(k) + ": " + describe(s) + " current " +
                   describe(s.robot.current) + " accel " + std::to_string(s.drive.accel_max_mps2) + ", " +
                   std::to_string(s.drive.angular_accel_max_radps2) + " status " + vofleet::to_string(r.status) +
                   " command " + describe(r.command));
      ++counts[static_cast<int>(r.status)];
      const PlannerCall call = call_of(s);
      const std::vector<Twist> samples = every_sample(call);
      ASSERT_TRUE(is_a_sample(r.command, samples));
      // The planner's own samples within the window as they are (the preferred command is the
      // caller's: apply_limits put it there).
      const vofleet_test::SampleWindow w = window_of(call);
      const bool preferred = r.command.v == s.preferred.v && r.command.w == s.preferred.w;
      ASSERT_TRUE(preferred || (r.command.v >= w.v_lo && r.command.v <= w.v_hi && r.command.w >= w.w_lo &&
                                r.command.w <= w.w_hi));
      ASSERT_EQ(vofleet_test::limit_violation(r.command, s.drive, 1e-12), "");
      if (r.status == PlanStatus::no_admissible || r.status == PlanStatus::braking) {
        // The preferred command, then every usable sample once (the stop and the turn among them).
        ASSERT_EQ(r.samples_evaluated, static_cast<int>(samples.size()));
        ++pressed;
      }
    }
  }
  std::cout << "[ lattice ] free " << counts[0] << ", avoiding " << counts[1] << ", no_admissible " << counts[2]
            << ", braking " << counts[4] << "\n";
  EXPECT_GT(counts[static_cast<int>(PlanStatus::avoiding)], 100);
  EXPECT_GT(pressed, 50);
}

// At the ends of the range the window is cut there, and the end itself is a sample: the full
// speed and the sharpest turns are reachable, as with the grid over the window.
TEST(VoPlannerLattice, WindowsAtTheEndsOfTheRangeHoldTheEnds) {
  VoParams vo;
  DiffDriveParams drive;  // v in [0, 0.5], w in [-1, 1]
  drive.accel_max_mps2 = 0.8;
  drive.angular_accel_max_radps2 = 2.0;
  for (const Twist current : {Twist{0.5, 1.0}, Twist{0.5, -1.0}, Twist{0.0, 0.0}, Twist{0.45, 0.93}}) {
    SCOPED_TRACE(describe(current));
    PlannerCall call;
    call.vo = vo;
    call.drive = drive;
    call.robot.current = current;
    const std::vector<Twist> samples = every_sample(call);
    const vofleet_test::SampleWindow w = window_of(call);
    auto has = [&](double v, double wr) { return is_one_of(Twist{v, wr}, samples); };
    // The window's own corner at the range's ends, when the window reaches them.
    const double v_end = w.v_hi == drive.v_max_mps ? drive.v_max_mps : w.v_lo == 0.0 ? 0.0 : -1.0;
    const double w_end = w.w_hi == drive.w_max_radps ? drive.w_max_radps
                         : w.w_lo == -drive.w_max_radps ? -drive.w_max_radps : -2.0;
    if (v_end >= 0.0 && w_end > -2.0) {
      EXPECT_TRUE(has(v_end, w_end));
    }
    // At most the grid's count of lattice samples, and never fewer than half of each axis.
    EXPECT_LE(samples.size(), static_cast<std::size_t>(vo.grid_samples() + 3));
    EXPECT_GE(samples.size(), static_cast<std::size_t>((vo.linear_samples / 2) * (vo.angular_samples / 2)));
    // Pressed on every side, the planner tests exactly these (and so holds the ends too).
    Scene s;
    s.vo = vo;
    s.drive = drive;
    s.robot.current = current;
    s.preferred = current;
    s.target = Vec2{5.0, 0.0};
    for (int k = 0; k < 8; ++k) {
      const double a = 2.0 * kPi * k / 8.0;
      s.moving.push_back({0.75 * Vec2{std::cos(a), std::sin(a)}, -0.5 * Vec2{std::cos(a), std::sin(a)}, 0.3, k, false});
    }
    VoPlanner planner(vo, drive);
    const PlanResult r = planner.plan(s.robot, s.preferred, s.target, s.moving, s.statics, s.dt);
    ASSERT_TRUE(r.status == PlanStatus::no_admissible || r.status == PlanStatus::braking) << vofleet::to_string(r.status);
    EXPECT_EQ(r.samples_evaluated, static_cast<int>(every_sample(call_of(s)).size()));
  }
}

// What a planner met before (its cache of the lattice's columns, its stop, its search hints)
// never changes an answer: a planner primed on other windows and periods answers as a fresh one.
TEST(VoPlannerLattice, TheAnswerDoesNotDependOnTheLastCallNorOnTheLastPeriod) {
  std::mt19937 rng(1717);
  const double periods[] = {0.1, 0.05, 0.1, 0.02, 0.2};
  int calls = 0;
  for (int block = 0; block < 20; ++block) {
    Scene base;
    random_params(rng, base);
    add_limits(rng, base);
    VoPlanner primed(base.vo, base.drive);
    for (int k = 0; k < 25; ++k) {
      Scene s = base;
      random_robot(rng, s);
      edge_current(rng, s);
      s.dt = periods[(block + k / 5) % 5];  // the period changes every fifth call
      if (k % 2 == 0) add_crowd(rng, s);  // (else random_robot's obstacles alone)
      executable_preferred(rng, s);
      VoPlanner fresh(s.vo, s.drive);
      const PlanResult expected = fresh.plan(s.robot, s.preferred, s.target, s.moving, s.statics, s.dt);
      const PlanResult got = primed.plan(s.robot, s.preferred, s.target, s.moving, s.statics, s.dt);
      ASSERT_TRUE(same_result(got, expected)) << "block " << block << " call " << k << " dt " << s.dt << ": "
                                              << describe(s) << " current " << describe(s.robot.current);
      ASSERT_EQ(got.time_to_collision_s, expected.time_to_collision_s);
      ++calls;
    }
  }
  EXPECT_EQ(calls, 500);
}

// The firmware contract with acceleration limits: after construction and reserve() no call
// allocates, whatever its window, and a new control period refills the planner's cache of
// columns in place (no allocation either).
TEST(VoPlannerLattice, NoCallAllocatesNotEvenWhenThePeriodChanges) {
  VOFLEET_REQUIRE_ALLOCATION_COUNTING();
  std::mt19937 rng(99);
  Scene base;
  random_params(rng, base);
  base.drive.accel_max_mps2 = 0.8;
  base.drive.angular_accel_max_radps2 = 2.0;
  base.vo.weight_slot = 1.0;  // the slot term's pass too
  VoPlanner planner(base.vo, base.drive);
  planner.reserve(32, 8);  // (random_robot's discs and a crowd)
  std::vector<Scene> scenes;
  for (int k = 0; k < 600; ++k) {
    Scene s = base;
    random_robot(rng, s);
    edge_current(rng, s);
    s.dt = k < 300 ? 0.1 : (k % 3 == 0 ? 0.01 : 0.05);
    if (k % 3 == 0) add_crowd(rng, s);  // (else random_robot's obstacles alone)
    executable_preferred(rng, s);
    scenes.push_back(s);
  }
  int counts[5] = {0, 0, 0, 0, 0};
  long allocations = 0;
  const Vec2 slot{1.0, 1.0};
  {
    vofleet_test::CountAllocations counter;
    for (const Scene& s : scenes) {
      const PlanResult r = planner.plan(s.robot, s.preferred, s.target, s.moving.data(), s.moving.size(),
                                        s.statics.data(), s.statics.size(), s.dt, &slot);
      ++counts[static_cast<int>(r.status)];
    }
    allocations = counter.count();
  }
  std::cout << "[ lattice ] 600 calls, " << allocations << " allocations; free " << counts[0] << ", avoiding "
            << counts[1] << ", no_admissible " << counts[2] << ", braking " << counts[4] << "\n";
  EXPECT_EQ(allocations, 0);
  EXPECT_GT(counts[static_cast<int>(PlanStatus::avoiding)], 10);
  EXPECT_GT(counts[static_cast<int>(PlanStatus::no_admissible)] + counts[static_cast<int>(PlanStatus::braking)], 10);
}

}  // namespace
