// Reciprocal modes of the VO planner (VoParams::reciprocity): other robots taking their share
// of the avoidance under rvo and hrvo, humans never. The reciprocal conditions are checked here
// on the exact arc (closed form, test_support.hpp), not through the planner's cones.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "vofleet/error.hpp"
#include "vofleet/sim/simulation.hpp"
#include "vofleet/vo_planner.hpp"

namespace {

using vofleet::HumanConfig;
using vofleet::MovingDisc;
using vofleet::PlannerRobot;
using vofleet::PlanResult;
using vofleet::PlanStatus;
using vofleet::Pose2;
using vofleet::Reciprocity;
using vofleet::RobotConfig;
using vofleet::RunMetrics;
using vofleet::Simulation;
using vofleet::Twist;
using vofleet::Vec2;
using vofleet::VoParams;
using vofleet::VoPlanner;
using vofleet::WorldConfig;
using vofleet_test::arc_position;
using vofleet_test::describe;
using vofleet_test::kPi;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// ---------------------------------------------------------------- the apex

TEST(ReciprocalApex, RvoIsTheMeanAndVoTheOthersVelocity) {
  const Vec2 p(3.0, 1.0), va(0.5, 0.1), vb(-0.4, 0.2);
  EXPECT_EQ(vofleet::reciprocal_apex(Reciprocity::vo, p, va, vb, 0.7), vb);
  EXPECT_NEAR((vofleet::reciprocal_apex(Reciprocity::rvo, p, va, vb, 0.7) - 0.5 * (va + vb)).norm(), 0.0, 1e-15);
}

// The hybrid apex lies on a leg of the VO (apex v_B) and on the opposite leg of the RVO (apex
// (v_A + v_B) / 2), the RVO's leg being the one on v_A's side of the centre line.
TEST(ReciprocalApex, HybridApexIsWhereTheRvoLegMeetsTheOppositeVoLeg) {
  const unsigned seed = 8u;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int left_cases = 0, right_cases = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p(4.0 * u(rng), 4.0 * u(rng));
    const double r = 0.3 + 0.5 * (u(rng) + 1.0);
    if (p.norm() <= r * 1.05) continue;
    const Vec2 va(u(rng), u(rng)), vb(u(rng), u(rng));
    SCOPED_TRACE("seed " + std::to_string(seed) + " case " + std::to_string(i));
    const Vec2 apex = vofleet::reciprocal_apex(Reciprocity::hrvo, p, va, vb, r);
    const double bearing = std::atan2(p.y(), p.x()), half = std::asin(r / p.norm());
    const Vec2 right(std::cos(bearing - half), std::sin(bearing - half));
    const Vec2 left(std::cos(bearing + half), std::sin(bearing + half));
    const Vec2 rvo = 0.5 * (va + vb);
    const bool va_left = cross(p, va - rvo) > 0.0;
    (va_left ? left_cases : right_cases)++;
    const double scale = 1.0 + (apex - vb).norm();
    if (va_left) {  // the RVO's left leg and the VO's right leg
      EXPECT_NEAR(cross(apex - rvo, left), 0.0, 1e-9 * scale);
      EXPECT_NEAR(cross(apex - vb, right), 0.0, 1e-9 * scale);
    } else {        // the RVO's right leg and the VO's left leg
      EXPECT_NEAR(cross(apex - rvo, right), 0.0, 1e-9 * scale);
      EXPECT_NEAR(cross(apex - vb, left), 0.0, 1e-9 * scale);
    }
  }
  EXPECT_GT(left_cases, 100);
  EXPECT_GT(right_cases, 100);
  // Overlapping discs have no legs: the RVO's apex.
  const Vec2 va(0.3, 0.0), vb(-0.2, 0.1);
  EXPECT_NEAR((vofleet::reciprocal_apex(Reciprocity::hrvo, Vec2(0.5, 0.0), va, vb, 0.7) - 0.5 * (va + vb)).norm(),
              0.0, 1e-15);
}

TEST(ReciprocityValidate, NamesTheFieldAndTheValue) {
  VoParams vo;
  vo.reciprocity = static_cast<Reciprocity>(7);
  try {
    vo.validate("robots[1].vo");
    FAIL() << "no ConfigError";
  } catch (const vofleet::ConfigError& e) {
    EXPECT_EQ(e.field(), "robots[1].vo.reciprocity");
    EXPECT_NE(std::string(e.what()).find("vo, rvo or hrvo"), std::string::npos) << e.what();
  }
  EXPECT_STREQ(vofleet::to_string(Reciprocity::vo), "vo");
  EXPECT_STREQ(vofleet::to_string(Reciprocity::rvo), "rvo");
  EXPECT_STREQ(vofleet::to_string(Reciprocity::hrvo), "hrvo");
}

// ---------------------------------------------------------------- the planner's admissibility

struct Case {
  PlannerRobot robot;
  Twist preferred;
  Vec2 target;
  std::vector<MovingDisc> moving;
};

// A robot with one to four discs near it, some flagged reciprocating; seeded.
Case random_case(std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Case c;
  c.robot.pose = Pose2{10.0 * unit(rng) - 5.0, 10.0 * unit(rng) - 5.0, 2.0 * kPi * unit(rng) - kPi};
  c.robot.radius_m = 0.3;
  c.robot.current = Twist{0.5 * unit(rng), 2.0 * unit(rng) - 1.0};
  c.preferred = Twist{0.5, 0.4 * unit(rng) - 0.2};
  c.target = c.robot.pose.position() + 5.0 * Vec2(std::cos(c.robot.pose.theta), std::sin(c.robot.pose.theta));
  const int count = 1 + static_cast<int>(rng() % 4);
  for (int k = 0; k < count; ++k) {
    const double bearing = c.robot.pose.theta + 1.6 * unit(rng) - 0.8;
    const double dist = 0.9 + 2.5 * unit(rng);
    MovingDisc d;
    d.position = c.robot.pose.position() + dist * Vec2(std::cos(bearing), std::sin(bearing));
    const double heading = bearing + kPi + 1.0 * unit(rng) - 0.5;  // roughly towards the robot
    d.velocity = 0.5 * unit(rng) * Vec2(std::cos(heading), std::sin(heading));
    d.radius_m = 0.3;
    d.id = k;
    d.reciprocating = rng() % 4 != 0;
    c.moving.push_back(d);
  }
  return c;
}

// Least distance over [0, horizon] of the relative motion a mode assumes, minus what it needs:
// vo: |p + v_B t - x(t)| >= R; rvo: |p + (v_A + v_B) t - 2 x(t)| >= R (the other robot mirrors
// the change); hrvo: |p / 2 + apex t - x(t)| >= R / 2. x(t) is the exact arc.
double least_margin(Reciprocity mode, const Case& c, const MovingDisc& d, const Twist& command, double horizon_s,
                    double margin_m) {
  const Vec2 a0 = c.robot.pose.position();
  const Vec2 va = c.robot.current.v * Vec2(std::cos(c.robot.pose.theta), std::sin(c.robot.pose.theta));
  const Vec2 p = d.position - a0;
  const double need = c.robot.radius_m + d.radius_m + margin_m;
  const Vec2 apex = vofleet::reciprocal_apex(Reciprocity::hrvo, p, va, d.velocity, need);
  double least = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= 600; ++k) {
    const double t = horizon_s * k / 600;
    const Vec2 x = arc_position(c.robot.pose, command, t) - a0;
    double gap;
    if (!d.reciprocating || mode == Reciprocity::vo) {
      gap = (p + d.velocity * t - x).norm() - need;
    } else if (mode == Reciprocity::rvo) {
      gap = (p + (va + d.velocity) * t - 2.0 * x).norm() - need;
    } else {
      gap = 2.0 * ((0.5 * p + apex * t - x).norm() - 0.5 * need);
    }
    least = std::min(least, gap);
  }
  return least;
}

// What the planner returns as free or avoiding is outside the cone of the mode (on the actual
// arc, within the sampled inflation's tolerance), and rvo, hrvo do change the answer.
TEST(ReciprocalPlanner, AdmissibleCommandsAreOutsideTheModesCone) {
  const unsigned seed = 20251108u;
  std::mt19937 rng(seed);
  VoParams vo;
  vofleet::DiffDriveParams drive;
  int checked[3] = {0, 0, 0}, differ[3] = {0, 0, 0}, outside_vo[3] = {0, 0, 0};
  for (int i = 0; i < 1500; ++i) {
    const Case c = random_case(rng);
    PlanResult by_mode[3];
    for (int m = 0; m < 3; ++m) {
      const Reciprocity mode = static_cast<Reciprocity>(m);
      vo.reciprocity = mode;
      VoPlanner planner(vo, drive);
      const PlanResult r = planner.plan(c.robot, c.preferred, c.target, c.moving, {}, 0.1);
      by_mode[m] = r;
      if (r.status != PlanStatus::free && r.status != PlanStatus::avoiding) continue;
      ++checked[m];
      bool in_vo = false;
      for (std::size_t j = 0; j < c.moving.size(); ++j) {
        const MovingDisc& d = c.moving[j];
        const Vec2 rel = d.position - c.robot.pose.position();
        if (rel.norm() < c.robot.radius_m + d.radius_m + vo.safety_margin_m) continue;  // "no closer than now"
        SCOPED_TRACE("seed " + std::to_string(seed) + " case " + std::to_string(i) + " mode " +
                     vofleet::to_string(mode) + " disc " + std::to_string(j) + " command " + describe(r.command));
        EXPECT_GE(least_margin(mode, c, d, r.command, vo.horizon_s, vo.safety_margin_m), -1e-6);
        if (d.reciprocating && least_margin(Reciprocity::vo, c, d, r.command, vo.horizon_s, vo.safety_margin_m) < 0.0)
          in_vo = true;
      }
      outside_vo[m] += in_vo ? 0 : 1;
    }
    for (int m = 1; m < 3; ++m) {
      if (by_mode[m].command.v != by_mode[0].command.v || by_mode[m].command.w != by_mode[0].command.w) ++differ[m];
    }
  }
  std::cout << "[ reciprocity ] checked vo " << checked[0] << ", rvo " << checked[1] << ", hrvo " << checked[2]
            << "; commands other than vo's: rvo " << differ[1] << ", hrvo " << differ[2]
            << "; inside some robot's VO: rvo " << checked[1] - outside_vo[1] << ", hrvo "
            << checked[2] - outside_vo[2] << "\n";
  for (int m = 0; m < 3; ++m) EXPECT_GT(checked[m], 300);
  // The modes matter: the reciprocal cones admit commands that the plain VO rejects.
  EXPECT_GT(differ[1], 50);
  EXPECT_GT(differ[2], 50);
  EXPECT_GT(checked[1] - outside_vo[1], 20);
  EXPECT_EQ(checked[0] - outside_vo[0], 0);
}

// A disc without the flag (a human) is a plain VO in every mode: identical results.
TEST(ReciprocalPlanner, DiscsNotFlaggedAreNeverTreatedReciprocally) {
  const unsigned seed = 77u;
  std::mt19937 rng(seed);
  VoParams vo;
  vofleet::DiffDriveParams drive;
  int avoiding = 0;
  for (int i = 0; i < 1000; ++i) {
    Case c = random_case(rng);
    for (MovingDisc& d : c.moving) d.reciprocating = false;
    vo.reciprocity = Reciprocity::vo;
    const PlanResult base = VoPlanner(vo, drive).plan(c.robot, c.preferred, c.target, c.moving, {}, 0.1);
    avoiding += base.status != PlanStatus::free;
    for (Reciprocity mode : {Reciprocity::rvo, Reciprocity::hrvo}) {
      vo.reciprocity = mode;
      const PlanResult r = VoPlanner(vo, drive).plan(c.robot, c.preferred, c.target, c.moving, {}, 0.1);
      SCOPED_TRACE("seed " + std::to_string(seed) + " case " + std::to_string(i) + " " + vofleet::to_string(mode));
      ASSERT_EQ(r.status, base.status);
      ASSERT_EQ(r.command.v, base.command.v);
      ASSERT_EQ(r.command.w, base.command.w);
      ASSERT_EQ(r.samples_evaluated, base.samples_evaluated);
      ASSERT_EQ(r.time_to_collision_s, base.time_to_collision_s);
    }
  }
  EXPECT_GT(avoiding, 200);  // the cases make it avoid
}

// Two robots that see each other (both flagged reciprocating) plan at the same time, each taking
// the other to keep its velocity: whichever commands they pick, each takes at most half the gap
// between them along the line between their centres over the control period
// (keeps_to_half_gap), so that their arcs never touch. The pairs start inside the margin (gaps
// up to 0.08 m, most of them small), turning on the spot (velocity 0: each takes the other for
// standing), each with the other ahead to one side and preferring to drive on and turn away:
// arcs that first close in and then leave, which the cones allow inside the margin (by up to a
// piece's deviation). Up to three standing robots round them crowd the samples. Checked on the
// exact arcs at 200 instants of the period, in every mode, at the default horizon and at 1.5, 2
// and 2.5 s. (Before the rule, 52 of these 3600
// pairs touched and 393 robots took more than half the gap; in a Circle of 50 at a horizon of
// 1.5 s two robots touched like this.)
TEST(ReciprocalPlanner, TwoRobotsPlanningAtOnceNeverTouchWithinThePeriod) {
  const unsigned seed = 20261225u;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double radius = 0.3, dt = 0.1;
  vofleet::DiffDriveParams drive;
  drive.v_max_mps = 1.0;
  drive.w_max_radps = 2.0;
  int approached = 0, cases = 0;
  auto side = [&] { return rng() % 2 == 0 ? 1.0 : -1.0; };
  const VoParams defaults;
  for (int i = 0; i < 1200; ++i) {
    // The default horizon and others about it (the rule must not depend on it).
    const double horizon = i % 4 == 0 ? defaults.horizon_s : 1.0 + 0.5 * (i % 4);
    const double piece_s = horizon / defaults.arc_segments;
    const double u = unit(rng), gap = 0.001 + 0.08 * u * u;
    // Each prefers to drive on at full speed and turn away from the other, the other about where
    // the first chord of that arc runs past it square (the arc bulges towards it).
    double w[2], bearing[2];
    for (int r = 0; r < 2; ++r) {
      const double s = side();
      w[r] = -s * (0.8 + 1.2 * unit(rng));
      bearing[r] = s * (0.5 * kPi - 0.5 * std::abs(w[r]) * piece_s + 0.3 * unit(rng) - 0.15);
    }
    const double heading = 2.0 * kPi * unit(rng), towards = heading + bearing[0];
    const Vec2 b = (2.0 * radius + gap) * Vec2(std::cos(towards), std::sin(towards));
    Pose2 pose[2] = {{0.0, 0.0, heading}, {b.x(), b.y(), towards + kPi - bearing[1]}};
    Twist current[2], preferred[2];
    Vec2 target[2];
    for (int r = 0; r < 2; ++r) {
      current[r] = Twist{0.0, 4.0 * unit(rng) - 2.0};
      preferred[r] = Twist{1.0, w[r]};
      const double ahead = pose[r].theta + 0.5 * w[r];
      target[r] = pose[r].position() + 3.0 * Vec2(std::cos(ahead), std::sin(ahead));
    }
    std::vector<MovingDisc> standing;
    const int crowd = static_cast<int>(rng() % 4);
    while (static_cast<int>(standing.size()) < crowd) {
      const double a = 2.0 * kPi * unit(rng), d = 0.7 + 1.5 * unit(rng);
      const Vec2 at = 0.5 * b + d * Vec2(std::cos(a), std::sin(a));
      if ((at - pose[0].position()).norm() < 0.65 || (at - pose[1].position()).norm() < 0.65) continue;
      standing.push_back(MovingDisc{at, Vec2::Zero(), radius, 10 + static_cast<int>(standing.size()), true});
    }
    for (int m = 0; m < 3; ++m) {
      VoParams vo;
      vo.reciprocity = static_cast<Reciprocity>(m);
      vo.horizon_s = horizon;
      Twist command[2];
      for (int r = 0; r < 2; ++r) {
        const Pose2& o = pose[1 - r];
        std::vector<MovingDisc> moving = standing;
        moving.push_back(MovingDisc{o.position(), current[1 - r].v * Vec2(std::cos(o.theta), std::sin(o.theta)),
                                    radius, 1 - r, true});
        VoPlanner planner(vo, drive);
        command[r] = planner.plan({pose[r], current[r], radius}, preferred[r], target[r], moving, {}, dt).command;
      }
      // Each takes at most half the gap along the line between them, and so they never touch.
      const Vec2 n = b.normalized();  // from A to B
      double least = std::numeric_limits<double>::infinity(), taken[2] = {0.0, 0.0};
      for (int k = 0; k <= 200; ++k) {
        const double t = dt * k / 200;
        const Vec2 a_t = arc_position(pose[0], command[0], t), b_t = arc_position(pose[1], command[1], t);
        least = std::min(least, (a_t - b_t).norm());
        taken[0] = std::max(taken[0], (a_t - pose[0].position()).dot(n));
        taken[1] = std::max(taken[1], -(b_t - pose[1].position()).dot(n));
      }
      for (int r = 0; r < 2; ++r) {
        EXPECT_LE(taken[r], 0.5 * gap + 1e-12) << "seed " << seed << " case " << i << " robot " << r << " mode "
                                               << vofleet::to_string(vo.reciprocity) << " horizon " << horizon;
      }
      ++cases;
      const double end = (arc_position(pose[0], command[0], dt) - arc_position(pose[1], command[1], dt)).norm();
      if (end < 2.0 * radius + gap - 1e-6) ++approached;
      ASSERT_GE(least, 2.0 * radius - 1e-12)
          << "seed " << seed << " case " << i << " mode " << vofleet::to_string(vo.reciprocity) << " horizon "
          << horizon << " gap " << gap << " commands " << describe(command[0]) << ", " << describe(command[1]);
    }
  }
  std::cout << "[ reciprocity ] pairs planning at once: " << cases << " cases, " << approached
            << " came closer, none touched\n";
  // The pairs do close in on each other (by at most the gap): the test is not of robots that stand.
  EXPECT_GT(approached, cases / 10);
}

// ---------------------------------------------------------------- whole runs

RobotConfig path_robot(const std::string& name, const Pose2& start, const Vec2& goal, Reciprocity mode) {
  RobotConfig r;
  r.name = name;
  r.start = start;
  r.path = {start.position(), goal};
  r.vo.reciprocity = mode;
  return r;
}

struct SwapRun {
  RunMetrics metrics;
  double deviation_m[2] = {0.0, 0.0};  // largest |y - y_start| of each robot over the run
  double least_gap_m = std::numeric_limits<double>::infinity();  // from the poses, every step
};

// Two robots swapping places exactly head on along y = 0 (dt 0.1 s, 60 s at most).
SwapRun head_on(Reciprocity mode, bool b_avoids = true) {
  WorldConfig w;
  w.time_limit_s = 60.0;
  w.robots.push_back(path_robot("a", Pose2{0, 0, 0}, {8, 0}, mode));
  w.robots.push_back(path_robot("b", Pose2{8, 0, kPi}, {0, 0}, mode));
  w.robots[1].avoidance = b_avoids;
  Simulation sim(w);
  SwapRun out;
  while (sim.step() == vofleet::RunState::running) {
    const auto& r = sim.robots();
    for (int i = 0; i < 2; ++i) out.deviation_m[i] = std::max(out.deviation_m[i], std::abs(r[static_cast<std::size_t>(i)].pose.y));
    out.least_gap_m = std::min(out.least_gap_m, (r[0].pose.position() - r[1].pose.position()).norm() - 0.6);
  }
  out.metrics = sim.metrics();
  return out;
}

// Under rvo each of two robots meeting head on takes about half of the avoidance that one robot
// takes alone when the other drives straight on (it does not avoid, so it is no reciprocating
// disc), the two halves are the same (the scene is symmetric), and they never touch (FCL).
TEST(ReciprocalRun, HeadOnUnderRvoEachTakesAboutHalfTheAvoidance) {
  const SwapRun alone = head_on(Reciprocity::rvo, false);
  ASSERT_EQ(alone.metrics.collisions.total(), 0);
  const double full = alone.deviation_m[0];
  ASSERT_GT(full, 0.3) << "the scene is a conflict";
  EXPECT_LT(alone.deviation_m[1], 1e-9) << "b drives straight";
  for (Reciprocity mode : {Reciprocity::rvo, Reciprocity::hrvo}) {
    SCOPED_TRACE(vofleet::to_string(mode));
    const SwapRun both = head_on(mode);
    std::cout << "[ reciprocity ] head on, " << vofleet::to_string(mode) << ": deviations a " << both.deviation_m[0]
              << " m, b " << both.deviation_m[1] << " m (one robot alone " << full << " m), least gap "
              << both.least_gap_m << " m, steps " << both.metrics.steps << "\n";
    EXPECT_TRUE(both.metrics.completed);
    EXPECT_EQ(both.metrics.collisions.total(), 0);
    EXPECT_GE(both.metrics.min_clearance_m, 0.0);
    EXPECT_GE(both.least_gap_m, 0.0);
    EXPECT_NEAR(both.deviation_m[0], both.deviation_m[1], 0.1 * full) << "symmetric";
    for (double d : both.deviation_m) {
      EXPECT_GT(d, 0.3 * full);
      EXPECT_LT(d, 0.7 * full);
    }
  }
  // Under vo both avoid as if the other did not: each takes (about) the whole avoidance.
  const SwapRun plain = head_on(Reciprocity::vo);
  std::cout << "[ reciprocity ] head on, vo: deviations a " << plain.deviation_m[0] << " m, b "
            << plain.deviation_m[1] << " m\n";
  EXPECT_EQ(plain.metrics.collisions.total(), 0);
}

// A robot and a human: the Simulation never flags humans, so every mode runs the same.
TEST(ReciprocalRun, HumansAreNeverReciprocal) {
  auto run = [](Reciprocity mode) {
    WorldConfig w;
    w.time_limit_s = 60.0;
    w.robots.push_back(path_robot("r", Pose2{0, 0, 0}, {10, 0}, mode));
    HumanConfig h;
    h.radius_m = 0.3;
    h.start = Vec2{10.0, 0.05};
    h.velocity = Vec2{-0.4, 0.0};  // head on
    w.humans.push_back(h);
    Simulation sim(w);
    std::vector<Pose2> poses;
    while (sim.step() == vofleet::RunState::running) poses.push_back(sim.robots()[0].pose);
    return std::make_pair(poses, sim.metrics());
  };
  const auto base = run(Reciprocity::vo);
  EXPECT_EQ(base.second.collisions.total(), 0);
  EXPECT_GT(base.second.robots[0].avoiding_s, 0.0);
  for (Reciprocity mode : {Reciprocity::rvo, Reciprocity::hrvo}) {
    SCOPED_TRACE(vofleet::to_string(mode));
    const auto other = run(mode);
    ASSERT_EQ(other.first.size(), base.first.size());
    for (std::size_t k = 0; k < base.first.size(); ++k) {
      ASSERT_EQ(other.first[k].x, base.first[k].x) << "step " << k;
      ASSERT_EQ(other.first[k].y, base.first[k].y) << "step " << k;
    }
  }
}

}  // namespace
