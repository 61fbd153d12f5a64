// Tests of how the planner searches and what it keeps between calls: the slot term orders the
// admissible samples and never changes which are admissible, the grid shared between planners,
// and answers that do not depend on the last call.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <ostream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "vo_scenes.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/error.hpp"
#include "vofleet/geometry.hpp"
#include "vofleet/vo_planner.hpp"

namespace {

using vofleet::DiffDriveParams;
using vofleet::MovingDisc;
using vofleet::PlannerRobot;
using vofleet::PlanResult;
using vofleet::PlanStatus;
using vofleet::Pose2;
using vofleet::Twist;
using vofleet::Vec2;
using vofleet::VoParams;
using vofleet::VoPlanner;
using vofleet_test::arc_position;
using vofleet_test::describe;
using vofleet_test::kPi;
using vofleet_test::property_cases;
using vofleet_test::random_params;
using vofleet_test::random_robot;
using vofleet_test::same_result;
using vofleet_test::Scene;

constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------- formation-aware avoidance

// A random slot ahead, within a few metres of the robot (where a lagging follower's slot is).
Vec2 random_slot(std::mt19937& rng, const Pose2& pose) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double bearing = 2.0 * kPi * unit(rng), range = 4.0 * unit(rng);
  return pose.position() + range * Vec2{std::cos(bearing), std::sin(bearing)};
}

// The slot term only orders the samples: on random scenes the status is the same with and
// without it, the preferred command is returned unchanged when it is free, and the command
// chosen while avoiding is admissible for the planner without the slot term (the preferred
// command of a plan returns unchanged exactly when it is admissible).
TEST(VoPlannerSlotTerm, NeverChangesWhatIsAdmissible) {
  const int cases = property_cases(2000);
  const unsigned seed = 20261215u;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Scene scene;
  std::unique_ptr<VoPlanner> plain, with_slot;
  int avoiding = 0, changed = 0;
  for (int i = 0; i < cases; ++i) {
    if (i % 50 == 0) {
      random_params(rng, scene);
      VoParams slot_params = scene.vo;
      slot_params.weight_slot = 0.5 + 4.0 * unit(rng);
      slot_params.slot_lookahead_s = scene.vo.horizon_s * (0.2 + 0.8 * unit(rng));
      scene.vo.slot_lookahead_s = slot_params.slot_lookahead_s;
      plain = std::make_unique<VoPlanner>(scene.vo, scene.drive);
      with_slot = std::make_unique<VoPlanner>(slot_params, scene.drive);
    }
    random_robot(rng, scene);
    const Vec2 slot = random_slot(rng, scene.robot.pose);
    SCOPED_TRACE("seed " + std::to_string(seed) + " case " + std::to_string(i) + ": " + describe(scene) +
                 " slot (" + std::to_string(slot.x()) + ", " + std::to_string(slot.y()) + ")");
    const PlanResult a = plain->plan(scene.robot, scene.preferred, scene.target, scene.moving, scene.statics,
                                     scene.dt);
    const PlanResult b = with_slot->plan(scene.robot, scene.preferred, scene.target, scene.moving,
                                         scene.statics, scene.dt, &slot);
    ASSERT_EQ(a.status, b.status);
    // Without a slot the term is off: the same result in every respect.
    const PlanResult no_slot = with_slot->plan(scene.robot, scene.preferred, scene.target, scene.moving,
                                               scene.statics, scene.dt);
    ASSERT_TRUE(same_result(a, no_slot));
    if (a.status == PlanStatus::free) {
      EXPECT_EQ(b.command.v, a.command.v);
      EXPECT_EQ(b.command.w, a.command.w);
    } else if (b.status == PlanStatus::avoiding) {
      ++avoiding;
      if (b.command.v != a.command.v || b.command.w != a.command.w) ++changed;
      const PlanResult check = plain->plan(scene.robot, b.command, scene.target, scene.moving, scene.statics,
                                           scene.dt);
      EXPECT_EQ(check.status, PlanStatus::free) << "chosen (" << b.command.v << ", " << b.command.w << ")";
    }
  }
  // The scenes exercise the term: many avoid, and the slot changes the choice in some of them.
  EXPECT_GT(avoiding, cases / 10);
  EXPECT_GT(changed, avoiding / 10);
}

// With the slot term alone, the command chosen while avoiding is, of every admissible grid
// sample, one whose position at slot_lookahead_s (the closed-form arc, computed here) is
// nearest the slot.
TEST(VoPlannerSlotTerm, ChoosesTheAdmissibleSampleNearestTheSlot) {
  const unsigned seed = 815u;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    Scene scene;
    random_params(rng, scene);
    scene.drive.wheel_speed_max_radps = kInf;  // the grid is then the plain (v, w) box
    scene.vo.linear_samples = 4 + static_cast<int>(rng() % 5);
    scene.vo.angular_samples = 5 + static_cast<int>(rng() % 7);
    scene.vo.weight_command = scene.vo.weight_heading = 0.0;
    scene.vo.weight_keep_right = scene.vo.weight_slowdown = 0.0;
    VoParams slot_params = scene.vo;
    slot_params.weight_slot = 1.0;
    slot_params.slot_lookahead_s = scene.vo.horizon_s * (0.2 + 0.8 * unit(rng));
    VoPlanner plain(scene.vo, scene.drive), with_slot(slot_params, scene.drive);
    random_robot(rng, scene);
    const Vec2 slot = random_slot(rng, scene.robot.pose);
    SCOPED_TRACE("seed " + std::to_string(seed) + " case " + std::to_string(i) + ": " + describe(scene));
    const PlanResult b = with_slot.plan(scene.robot, scene.preferred, scene.target, scene.moving, scene.statics,
                                        scene.dt, &slot);
    if (b.status != PlanStatus::avoiding) continue;
    const double T = slot_params.slot_lookahead_s;
    const double chosen = (arc_position(scene.robot.pose, b.command, T) - slot).norm();
    const int nv = scene.vo.linear_samples, nw = scene.vo.angular_samples;
    for (int iv = 0; iv < nv; ++iv) {
      for (int iw = 0; iw < nw; ++iw) {
        const Twist g{scene.drive.v_min_mps + (scene.drive.v_max_mps - scene.drive.v_min_mps) * iv / (nv - 1),
                      scene.drive.w_max_radps * (2.0 * iw / (nw - 1) - 1.0)};
        const PlanResult oracle = plain.plan(scene.robot, g, scene.target, scene.moving, scene.statics, scene.dt);
        if (oracle.status != PlanStatus::free) continue;  // not admissible
        EXPECT_LE(chosen, (arc_position(scene.robot.pose, g, T) - slot).norm() + 1e-9)
            << "chosen (" << b.command.v << ", " << b.command.w << "), nearer admissible (" << g.v << ", " << g.w
            << ")";
      }
    }
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

TEST(VoPlanner, StatusNamesAreDistinct) {
  const PlanStatus all[] = {PlanStatus::free, PlanStatus::avoiding, PlanStatus::no_admissible,
                            PlanStatus::invalid_input, PlanStatus::braking};
  for (PlanStatus a : all) {
    ASSERT_NE(vofleet::to_string(a), nullptr);
    EXPECT_GT(std::string(vofleet::to_string(a)).size(), 0u);
    for (PlanStatus b : all) {
      if (a != b) {
        EXPECT_NE(std::string(vofleet::to_string(a)), std::string(vofleet::to_string(b)));
      }
    }
  }
}

// ---------------------------------------------------------------- the shared grid

// Planners whose grid comes out the same share one (read only). Each variant below differs from
// the first in one thing the grid depends on (the wheel's size and track width matter only with
// a wheel-speed limit: those two differ from the limited variant instead); run together they
// must answer exactly as each does alone (created after the last one is gone, so that nothing
// is shared), call for call.
TEST(VoPlannerSharedGrid, PlannersAliveTogetherAnswerAsEachAlone) {
  VoParams base_vo;
  base_vo.weight_slot = 1.0;  // so that slot_lookahead_s shows in the answers
  const DiffDriveParams base_drive;
  std::vector<std::pair<VoParams, DiffDriveParams>> variants(14, {base_vo, base_drive});
  variants[1].first.linear_samples += 1;
  variants[2].first.angular_samples += 2;
  variants[3].first.arc_segments = 5;
  variants[4].first.horizon_s = 2.0;
  variants[5].first.static_horizon_s = 1.0;
  variants[6].first.slot_lookahead_s = 0.5;
  variants[7].first.arc_inflation = false;
  for (std::size_t v : {8, 9, 13}) variants[v].second.wheel_speed_max_radps = 4.0;
  variants[8].second.wheel_radius_m = 0.12;
  variants[9].second.track_width_m = 0.3;
  variants[10].second.v_max_mps = 0.8;
  variants[11].second.v_min_mps = -0.2;
  variants[12].second.w_max_radps = 1.5;
  std::mt19937 rng(20261215);
  std::vector<Scene> scenes(40);
  for (Scene& scene : scenes) {
    scene.vo = base_vo;
    scene.drive = base_drive;
    random_robot(rng, scene);
  }
  auto run = [&](VoPlanner& planner, const Scene& scene) {
    const Vec2 slot = scene.target + Vec2(0.5, -0.5);
    return planner.plan(scene.robot, scene.preferred, scene.target, scene.moving, scene.statics, scene.dt, &slot);
  };
  std::vector<std::vector<PlanResult>> alone(variants.size());
  for (std::size_t v = 0; v < variants.size(); ++v) {
    VoPlanner planner(variants[v].first, variants[v].second);
    for (const Scene& scene : scenes) alone[v].push_back(run(planner, scene));
  }
  std::vector<VoPlanner> together;
  for (const auto& [vo, drive] : variants) together.emplace_back(vo, drive);
  int differing = 0;  // answers that differ from the first variant's: the variants do matter
  for (std::size_t k = 0; k < scenes.size(); ++k) {
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const PlanResult result = run(together[v], scenes[k]);
      EXPECT_TRUE(same_result(result, alone[v][k])) << "variant " << v << ", " << describe(scenes[k]);
      if (!same_result(alone[v][k], alone[0][k])) ++differing;
    }
  }
  EXPECT_GT(differing, 0);
}

// A planner's answer depends on its inputs alone. What its last call saw only decides how it
// searches: after a call that tested many samples (100 or more) it first rules out the nearest
// disc's cone for the whole grid at once, and a search for the fallback starts where the last
// one ended. A planner that has planned a crowd before answers every call as a new one does.
TEST(VoPlannerHistory, TheAnswerDoesNotDependOnTheLastCall) {
  std::mt19937 rng(20261217);
  int after_long = 0, avoiding_after_long = 0, none_after_long = 0;
  for (int block = 0; block < 30; ++block) {
    Scene base;
    random_params(rng, base);
    VoPlanner primed(base.vo, base.drive);
    int last_evaluated = 0;
    for (int k = 0; k < 20; ++k) {
      Scene s = base;
      random_robot(rng, s);
      vofleet_test::add_crowd(rng, s);
      VoPlanner fresh(s.vo, s.drive);
      const PlanResult expected = fresh.plan(s.robot, s.preferred, s.target, s.moving, s.statics, s.dt);
      const PlanResult got = primed.plan(s.robot, s.preferred, s.target, s.moving, s.statics, s.dt);
      EXPECT_TRUE(same_result(got, expected)) << "block " << block << " call " << k << ": " << describe(s);
      EXPECT_EQ(got.time_to_collision_s, expected.time_to_collision_s) << describe(s);
      if (last_evaluated >= 100) {
        ++after_long;
        avoiding_after_long += got.status == PlanStatus::avoiding ? 1 : 0;
        none_after_long += got.status == PlanStatus::no_admissible || got.status == PlanStatus::braking ? 1 : 0;
      }
      last_evaluated = got.samples_evaluated;
    }
  }
  // The cases that matter occurred: calls after a long search that avoid and that find nothing.
  EXPECT_GT(avoiding_after_long, 10) << after_long;
  EXPECT_GT(none_after_long, 10) << after_long;
}

// With acceleration limits each planner keeps its own samples of the lattice and its own cache
// of columns: a copy that plans from another speed leaves the original's alone.
TEST(VoPlannerSharedGrid, ACopyWithAccelerationLimitsHasItsOwnGrid) {
  DiffDriveParams drive;
  drive.accel_max_mps2 = 0.5;
  drive.angular_accel_max_radps2 = 2.0;
  std::mt19937 rng(7);
  Scene scene;
  scene.drive = drive;
  random_robot(rng, scene);
  scene.robot.current = Twist{0.1, 0.0};
  VoPlanner original(scene.vo, drive);
  const PlanResult first = original.plan(scene.robot, scene.preferred, scene.target, scene.moving, scene.statics,
                                         scene.dt);
  VoPlanner copy = original;
  PlannerRobot fast = scene.robot;
  fast.current = Twist{0.45, 0.5};  // another window
  copy.plan(fast, scene.preferred, scene.target, scene.moving, scene.statics, scene.dt);
  const PlanResult again = original.plan(scene.robot, scene.preferred, scene.target, scene.moving, scene.statics,
                                         scene.dt);
  EXPECT_TRUE(same_result(first, again));
  VoPlanner fresh(scene.vo, drive);
  EXPECT_TRUE(same_result(first, fresh.plan(scene.robot, scene.preferred, scene.target, scene.moving,
                                            scene.statics, scene.dt)));
}

}  // namespace
