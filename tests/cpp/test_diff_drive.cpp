// Tests of the differential-drive kinematics (eq 1, 2), the command limits and the exact
// unicycle integration.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/error.hpp"

namespace {

using vofleet::DiffDriveParams;
using vofleet::Pose2;
using vofleet::Twist;
using vofleet::Vec2;
using vofleet::WheelSpeeds;
using vofleet_test::angle_diff;
using vofleet_test::arc_position;
using vofleet_test::describe;
using vofleet_test::kPi;
using vofleet_test::limit_violation;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

DiffDriveParams drive_with(double wheel_radius, double track_width) {
  DiffDriveParams p;
  p.wheel_radius_m = wheel_radius;
  p.track_width_m = track_width;
  return p;
}

// ---------------------------------------------------------------- kinematics, eq (1), (2)

TEST(DiffDriveKinematics, ForwardThenInverseIsIdentity) {
  std::mt19937 rng(20240601u);
  std::uniform_real_distribution<double> wheel(-20.0, 20.0);
  const double radii[] = {0.03, 0.1, 0.25};
  const double tracks[] = {0.2, 0.5, 1.3};
  int case_index = 0;
  for (double r : radii) {
    for (double l : tracks) {
      const DiffDriveParams p = drive_with(r, l);
      for (int i = 0; i < 500; ++i, ++case_index) {
        const WheelSpeeds in{wheel(rng), wheel(rng)};
        const WheelSpeeds out = vofleet::inverse_kinematics(vofleet::forward_kinematics(in, p), p);
        ASSERT_NEAR(out.left, in.left, 1e-9) << "case " << case_index << " R=" << r << " L=" << l;
        ASSERT_NEAR(out.right, in.right, 1e-9) << "case " << case_index << " R=" << r << " L=" << l;
      }
    }
  }
}

TEST(DiffDriveKinematics, InverseThenForwardIsIdentity) {
  std::mt19937 rng(7u);
  std::uniform_real_distribution<double> lin(-2.0, 2.0);
  std::uniform_real_distribution<double> ang(-4.0, 4.0);
  const double radii[] = {0.03, 0.1, 0.25};
  const double tracks[] = {0.2, 0.5, 1.3};
  int case_index = 0;
  for (double r : radii) {
    for (double l : tracks) {
      const DiffDriveParams p = drive_with(r, l);
      for (int i = 0; i < 500; ++i, ++case_index) {
        const Twist in{lin(rng), ang(rng)};
        const Twist out = vofleet::forward_kinematics(vofleet::inverse_kinematics(in, p), p);
        ASSERT_NEAR(out.v, in.v, 1e-12) << "case " << case_index << " " << describe(in);
        ASSERT_NEAR(out.w, in.w, 1e-12) << "case " << case_index << " " << describe(in);
      }
    }
  }
}

TEST(DiffDriveKinematics, EquationSpotCheck) {
  // R = 0.1 m, L = 0.5 m, wL = 2 rad/s, wR = 4 rad/s:
  // eq (1): v = 0.1 / 2 * (4 + 2) = 0.3 m/s, w = 0.1 / 0.5 * (4 - 2) = 0.4 rad/s.
  const DiffDriveParams p = drive_with(0.1, 0.5);
  const Twist t = vofleet::forward_kinematics(WheelSpeeds{2.0, 4.0}, p);
  EXPECT_NEAR(t.v, 0.3, 1e-12);
  EXPECT_NEAR(t.w, 0.4, 1e-12);
  // eq (2) corrected: wL = (0.3 - 0.4 * 0.25) / 0.1 = 2, wR = (0.3 + 0.4 * 0.25) / 0.1 = 4.
  const WheelSpeeds w = vofleet::inverse_kinematics(Twist{0.3, 0.4}, p);
  EXPECT_NEAR(w.left, 2.0, 1e-12);
  EXPECT_NEAR(w.right, 4.0, 1e-12);
  // A positive w turns counter-clockwise: the right wheel is the faster one.
  const WheelSpeeds spin = vofleet::inverse_kinematics(Twist{0.0, 1.0}, p);
  EXPECT_NEAR(spin.left, -2.5, 1e-12);
  EXPECT_NEAR(spin.right, 2.5, 1e-12);
}

// ---------------------------------------------------------------- clamp_to_limits

// The largest common factor k in [0, 1] that brings (v, w) within the limits, computed here
// from the limits alone (for a command the robot may drive, i.e. not a forbidden reverse).
double expected_scale(const Twist& t, const DiffDriveParams& p) {
  double k = 1.0;
  if (t.v > 0.0) k = std::min(k, p.v_max_mps / t.v);
  if (t.v < 0.0) k = std::min(k, p.v_min_mps / t.v);
  if (t.w != 0.0) k = std::min(k, p.w_max_radps / std::abs(t.w));
  double wl = 0.0;
  double wr = 0.0;
  vofleet_test::wheel_speeds(t, p, wl, wr);
  const double wheel = std::max(std::abs(wl), std::abs(wr));
  if (wheel > 0.0 && std::isfinite(p.wheel_speed_max_radps))
    k = std::min(k, p.wheel_speed_max_radps / wheel);
  return k;
}

TEST(DiffDriveClamp, KeepsCurvatureAndRespectsLimits) {
  std::mt19937 rng(1234u);
  std::uniform_real_distribution<double> lin(-3.0, 3.0);
  std::uniform_real_distribution<double> ang(-6.0, 6.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 5000; ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    DiffDriveParams p;
    p.v_max_mps = 0.2 + unit(rng);
    p.v_min_mps = (i % 2 == 0) ? -(0.05 + 0.5 * unit(rng)) : -0.3;  // this test: reversing robots
    p.w_max_radps = 0.3 + 2.0 * unit(rng);
    p.wheel_speed_max_radps = (i % 3 == 0) ? kInf : 2.0 + 8.0 * unit(rng);
    const Twist in{lin(rng), ang(rng)};
    const Twist out = vofleet::clamp_to_limits(in, p);
    SCOPED_TRACE(describe(in) + " -> " + describe(out));
    ASSERT_EQ(limit_violation(out, p), "");
    // Curvature kept: out is in * k with one common k in [0, 1], the largest that fits.
    const double k = expected_scale(in, p);
    ASSERT_NEAR(out.v, k * in.v, 1e-9);
    ASSERT_NEAR(out.w, k * in.w, 1e-9);
  }
}

TEST(DiffDriveClamp, CommandWithinLimitsIsUnchanged) {
  DiffDriveParams p;  // v in [0, 0.5], |w| <= 1
  const Twist cases[] = {{0.0, 0.0}, {0.5, 0.0}, {0.2, -1.0}, {0.4, 0.3}, {0.0, 1.0}};
  for (const Twist& in : cases) {
    const Twist out = vofleet::clamp_to_limits(in, p);
    EXPECT_EQ(out.v, in.v) << describe(in);
    EXPECT_EQ(out.w, in.w) << describe(in);
  }
}

TEST(DiffDriveClamp, EachLimitBinds) {
  DiffDriveParams p;  // R 0.1, L 0.5, v_max 0.5, w_max 1
  // v_max binds: (1.0, 0.4) -> factor 0.5 -> (0.5, 0.2).
  Twist out = vofleet::clamp_to_limits(Twist{1.0, 0.4}, p);
  EXPECT_NEAR(out.v, 0.5, 1e-12);
  EXPECT_NEAR(out.w, 0.2, 1e-12);
  // w_max binds: (0.3, -3.0) -> factor 1/3 -> (0.1, -1.0).
  out = vofleet::clamp_to_limits(Twist{0.3, -3.0}, p);
  EXPECT_NEAR(out.v, 0.1, 1e-12);
  EXPECT_NEAR(out.w, -1.0, 1e-12);
  // Wheel speed binds: wheel max 4 rad/s; (0.5, 1.0) needs wR = (0.5 + 0.25) / 0.1 = 7.5,
  // factor 4 / 7.5 -> (0.26667, 0.53333).
  p.wheel_speed_max_radps = 4.0;
  out = vofleet::clamp_to_limits(Twist{0.5, 1.0}, p);
  EXPECT_NEAR(out.v, 0.5 * 4.0 / 7.5, 1e-12);
  EXPECT_NEAR(out.w, 1.0 * 4.0 / 7.5, 1e-12);
  const WheelSpeeds wheels = vofleet::inverse_kinematics(out, p);
  EXPECT_LE(std::abs(wheels.right), 4.0 + 1e-9);
  EXPECT_LE(std::abs(wheels.left), 4.0 + 1e-9);
  // Reverse within a reversing robot's limit is scaled like forwards: v_min = -0.2,
  // (-0.8, 0.4) -> factor 0.25 -> (-0.2, 0.1).
  DiffDriveParams rev;
  rev.v_min_mps = -0.2;
  out = vofleet::clamp_to_limits(Twist{-0.8, 0.4}, rev);
  EXPECT_NEAR(out.v, -0.2, 1e-12);
  EXPECT_NEAR(out.w, 0.1, 1e-12);
}

TEST(DiffDriveClamp, ReverseWithoutReverseTurnsInPlace) {
  DiffDriveParams p;  // v_min = 0: never reverse
  ASSERT_EQ(p.v_min_mps, 0.0);
  Twist out = vofleet::clamp_to_limits(Twist{-0.3, 0.5}, p);
  EXPECT_EQ(out.v, 0.0);
  EXPECT_NEAR(out.w, 0.5, 1e-12);
  out = vofleet::clamp_to_limits(Twist{-0.3, -0.7}, p);
  EXPECT_EQ(out.v, 0.0);
  EXPECT_NEAR(out.w, -0.7, 1e-12);
  // The kept w is still limited by w_max.
  out = vofleet::clamp_to_limits(Twist{-0.3, 3.0}, p);
  EXPECT_EQ(out.v, 0.0);
  EXPECT_NEAR(out.w, 1.0, 1e-12);
  // And by the wheel speeds: at v = 0, |wheel| = |w| L / 2 / R = 2.5 |w|; limit 1.5 rad/s
  // gives |w| <= 0.6.
  p.wheel_speed_max_radps = 1.5;
  out = vofleet::clamp_to_limits(Twist{-0.3, 0.9}, p);
  EXPECT_EQ(out.v, 0.0);
  EXPECT_NEAR(out.w, 0.6, 1e-12);
  // A pure reverse gives a stop.
  out = vofleet::clamp_to_limits(Twist{-0.4, 0.0}, p);
  EXPECT_EQ(out.v, 0.0);
  EXPECT_EQ(out.w, 0.0);
}

TEST(DiffDriveClamp, NonFiniteGivesStop) {
  const DiffDriveParams p;
  const Twist cases[] = {{kNaN, 0.2}, {0.2, kNaN}, {kNaN, kNaN}, {kInf, 0.0}, {0.1, -kInf}};
  for (const Twist& in : cases) {
    const Twist out = vofleet::clamp_to_limits(in, p);
    EXPECT_EQ(out.v, 0.0) << describe(in);
    EXPECT_EQ(out.w, 0.0) << describe(in);
  }
}

// ---------------------------------------------------------------- integration

TEST(DiffDriveIntegrate, MatchesClosedFormCircle) {
  std::mt19937 rng(99u);
  std::uniform_real_distribution<double> pos(-10.0, 10.0);
  std::uniform_real_distribution<double> ang(-kPi, kPi);
  std::uniform_real_distribution<double> lin(-1.0, 1.0);
  std::uniform_real_distribution<double> turn(-2.0, 2.0);
  std::uniform_real_distribution<double> dt(0.01, 3.0);
  for (int i = 0; i < 3000; ++i) {
    const Pose2 start{pos(rng), pos(rng), ang(rng)};
    Twist cmd{lin(rng), turn(rng)};
    if (std::abs(cmd.w) < 0.05) cmd.w = 0.05;  // a real circle; straight lines tested below
    const double t = dt(rng);
    SCOPED_TRACE("case " + std::to_string(i) + " " + describe(start) + " " + describe(cmd) +
                 " t=" + std::to_string(t));
    const Pose2 end = vofleet::integrate(start, cmd, t);
    const double r = cmd.v / cmd.w;
    // Centre at (x - v/w sin th, y + v/w cos th), radius |v/w|, heading th + w t.
    const Vec2 centre{start.x - r * std::sin(start.theta), start.y + r * std::cos(start.theta)};
    const Vec2 expected{centre.x() + r * std::sin(start.theta + cmd.w * t),
                        centre.y() - r * std::cos(start.theta + cmd.w * t)};
    ASSERT_NEAR((end.position() - centre).norm(), std::abs(r), 1e-9);
    ASSERT_NEAR(end.x, expected.x(), 1e-9);
    ASSERT_NEAR(end.y, expected.y(), 1e-9);
    ASSERT_NEAR(angle_diff(end.theta, start.theta + cmd.w * t), 0.0, 1e-9);
  }
}

TEST(DiffDriveIntegrate, ManySmallStepsEqualOneBigStep) {
  std::mt19937 rng(5u);
  std::uniform_real_distribution<double> pos(-5.0, 5.0);
  std::uniform_real_distribution<double> ang(-kPi, kPi);
  std::uniform_real_distribution<double> lin(-1.0, 1.0);
  std::uniform_real_distribution<double> turn(-2.0, 2.0);
  for (int i = 0; i < 300; ++i) {
    const Pose2 start{pos(rng), pos(rng), ang(rng)};
    Twist cmd{lin(rng), turn(rng)};
    if (i % 10 == 0) cmd.w = 0.0;  // straight lines compose too
    const double total = 5.0;
    const int steps = 200;
    SCOPED_TRACE("case " + std::to_string(i) + " " + describe(start) + " " + describe(cmd));
    Pose2 pose = start;
    for (int k = 0; k < steps; ++k) pose = vofleet::integrate(pose, cmd, total / steps);
    const Pose2 big = vofleet::integrate(start, cmd, total);
    ASSERT_NEAR(pose.x, big.x, 1e-8);
    ASSERT_NEAR(pose.y, big.y, 1e-8);
    ASSERT_NEAR(angle_diff(pose.theta, big.theta), 0.0, 1e-8);
    // And both are on the closed-form arc.
    const Vec2 exact = arc_position(start, cmd, total);
    ASSERT_NEAR(big.x, exact.x(), 1e-8);
    ASSERT_NEAR(big.y, exact.y(), 1e-8);
  }
}

TEST(DiffDriveIntegrate, StraightLineAtZeroAndTinyTurnRate) {
  const Pose2 start{1.0, -2.0, 0.7};
  const double v = 0.8;
  const double t = 2.5;
  // w = 0: a straight line along the heading.
  const Pose2 line = vofleet::integrate(start, Twist{v, 0.0}, t);
  EXPECT_NEAR(line.x, start.x + v * t * std::cos(start.theta), 1e-12);
  EXPECT_NEAR(line.y, start.y + v * t * std::sin(start.theta), 1e-12);
  EXPECT_NEAR(angle_diff(line.theta, start.theta), 0.0, 1e-15);
  // Tiny w (1e-12): the same line, no division blow-up.
  for (double w : {1e-12, -1e-12, 1e-15, -1e-300}) {
    const Pose2 tiny = vofleet::integrate(start, Twist{v, w}, t);
    ASSERT_TRUE(vofleet::is_finite(tiny)) << "w=" << w;
    EXPECT_NEAR(tiny.x, line.x, 1e-9) << "w=" << w;
    EXPECT_NEAR(tiny.y, line.y, 1e-9) << "w=" << w;
    EXPECT_NEAR(angle_diff(tiny.theta, start.theta + w * t), 0.0, 1e-12) << "w=" << w;
  }
  // Turning in place: v = 0 only rotates.
  const Pose2 spin = vofleet::integrate(start, Twist{0.0, 1.0}, 0.5);
  EXPECT_NEAR(spin.x, start.x, 1e-15);
  EXPECT_NEAR(spin.y, start.y, 1e-15);
  EXPECT_NEAR(angle_diff(spin.theta, start.theta + 0.5), 0.0, 1e-12);
}

TEST(DiffDriveIntegrate, ClosedFormHoldsAcrossSmallTurnRates) {
  // Continuity: as w -> 0 the end point moves towards the line, by about v w t^2 / 2, and at
  // every w it is the closed-form arc to 1e-9 m (no cancellation in 1 - cos(w t)).
  const Pose2 start{1.0, -2.0, 0.7};
  const double v = 0.8;
  const double t = 2.5;
  const Pose2 line = vofleet::integrate(start, Twist{v, 0.0}, t);
  for (double w = 1e-1; w > 1e-14; w /= 10.0) {
    const Pose2 end = vofleet::integrate(start, Twist{v, w}, t);
    const Vec2 exact = arc_position(start, Twist{v, w}, t);
    const double gap = (end.position() - line.position()).norm();
    EXPECT_NEAR(end.x, exact.x(), 1e-9) << "w=" << w;
    EXPECT_NEAR(end.y, exact.y(), 1e-9) << "w=" << w;
    EXPECT_LE(gap, std::abs(v) * w * t * t / 2.0 * 1.01 + 1e-9) << "w=" << w;
  }
}

TEST(DiffDriveIntegrate, ArcDisplacementFormula) {
  // (v/w sin(w t), v/w (1 - cos(w t))), or (v t, 0) at w = 0.
  const Vec2 d = vofleet::arc_displacement(Twist{0.5, 0.5}, 2.0);
  EXPECT_NEAR(d.x(), std::sin(1.0), 1e-12);
  EXPECT_NEAR(d.y(), 1.0 - std::cos(1.0), 1e-12);
  const Vec2 s = vofleet::arc_displacement(Twist{0.5, 0.0}, 2.0);
  EXPECT_NEAR(s.x(), 1.0, 1e-15);
  EXPECT_NEAR(s.y(), 0.0, 1e-15);
  const Vec2 tiny = vofleet::arc_displacement(Twist{0.5, 1e-12}, 2.0);
  EXPECT_NEAR(tiny.x(), 1.0, 1e-9);
  EXPECT_NEAR(tiny.y(), 0.0, 1e-9);
  // Half a turn at radius 1: displaced by the diameter to the left.
  const Vec2 half = vofleet::arc_displacement(Twist{1.0, 1.0}, kPi);
  EXPECT_NEAR(half.x(), 0.0, 1e-12);
  EXPECT_NEAR(half.y(), 2.0, 1e-12);
}

// ---------------------------------------------------------------- acceleration limits

TEST(DiffDriveWindow, RespectsAccelerationAndSpeedLimits) {
  DiffDriveParams p;
  p.v_min_mps = -0.2;
  p.accel_max_mps2 = 1.0;
  p.angular_accel_max_radps2 = 2.0;
  ASSERT_TRUE(p.has_acceleration_limits());
  // From (0.2, 0.1), dt 0.1: v in [0.1, 0.3], w in [-0.1, 0.3].
  vofleet::VelocityWindow win = vofleet::dynamic_window(Twist{0.2, 0.1}, 0.1, p);
  EXPECT_NEAR(win.v_lo, 0.1, 1e-12);
  EXPECT_NEAR(win.v_hi, 0.3, 1e-12);
  EXPECT_NEAR(win.w_lo, -0.1, 1e-12);
  EXPECT_NEAR(win.w_hi, 0.3, 1e-12);
  // Near the speed limits the window is cut by them.
  win = vofleet::dynamic_window(Twist{0.45, -0.9}, 0.1, p);
  EXPECT_NEAR(win.v_lo, 0.35, 1e-12);
  EXPECT_NEAR(win.v_hi, 0.5, 1e-12);
  EXPECT_NEAR(win.w_lo, -1.0, 1e-12);
  EXPECT_NEAR(win.w_hi, -0.7, 1e-12);
  win = vofleet::dynamic_window(Twist{-0.15, 0.0}, 0.1, p);
  EXPECT_NEAR(win.v_lo, -0.2, 1e-12);
  EXPECT_NEAR(win.v_hi, -0.05, 1e-12);
  // Without acceleration limits the window is the whole speed range.
  DiffDriveParams free_drive;
  ASSERT_FALSE(free_drive.has_acceleration_limits());
  win = vofleet::dynamic_window(Twist{0.2, 0.1}, 0.1, free_drive);
  EXPECT_NEAR(win.v_lo, free_drive.v_min_mps, 1e-12);
  EXPECT_NEAR(win.v_hi, free_drive.v_max_mps, 1e-12);
  EXPECT_NEAR(win.w_lo, -free_drive.w_max_radps, 1e-12);
  EXPECT_NEAR(win.w_hi, free_drive.w_max_radps, 1e-12);
}

TEST(DiffDriveWindow, ApplyLimitsStaysInWindowAndLimits) {
  std::mt19937 rng(31u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> lin(-2.0, 2.0);
  std::uniform_real_distribution<double> ang(-4.0, 4.0);
  for (int i = 0; i < 3000; ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    DiffDriveParams p;
    p.v_max_mps = 0.3 + unit(rng);
    p.v_min_mps = (i % 2 == 0) ? 0.0 : -0.3 * unit(rng);
    p.w_max_radps = 0.5 + 2.0 * unit(rng);
    p.accel_max_mps2 = 0.2 + 2.0 * unit(rng);
    p.angular_accel_max_radps2 = 0.5 + 4.0 * unit(rng);
    const double dt = 0.05 + 0.2 * unit(rng);
    // The current command is one the robot can drive.
    const Twist current{p.v_min_mps + (p.v_max_mps - p.v_min_mps) * unit(rng),
                        p.w_max_radps * (2.0 * unit(rng) - 1.0)};
    const Twist command{lin(rng), ang(rng)};
    const Twist out = vofleet::apply_limits(command, current, dt, p);
    SCOPED_TRACE(describe(current) + " + " + describe(command) + " -> " + describe(out));
    ASSERT_LE(std::abs(out.v - current.v), p.accel_max_mps2 * dt + 1e-9);
    ASSERT_LE(std::abs(out.w - current.w), p.angular_accel_max_radps2 * dt + 1e-9);
    ASSERT_TRUE(vofleet::dynamic_window(current, dt, p).contains(out));
    ASSERT_EQ(limit_violation(out, p), "");
  }
  // A step from rest towards full speed gains a dt's worth of acceleration.
  DiffDriveParams p;
  p.accel_max_mps2 = 1.0;
  p.angular_accel_max_radps2 = 2.0;
  const Twist out = vofleet::apply_limits(Twist{0.5, 1.0}, Twist{0.0, 0.0}, 0.1, p);
  EXPECT_NEAR(out.v, 0.1, 1e-12);
  EXPECT_NEAR(out.w, 0.2, 1e-12);
}

TEST(DiffDriveWindow, ApplyLimitsRespectsWheelLimits) {
  // "What the robot can actually execute over the next step": the wheel-speed limit too.
  // Hand case: R 0.1, L 0.5, wheels <= 4.5 rad/s, accel 2 m/s^2 and 2 rad/s^2, dt 0.1.
  // The current (0.35, 0.3) is executable (wheels 2.75, 4.25); (0.5, 0.1) asks for more
  // speed and less turn. Clamping it to the wheels gives (0.4286, 0.0857); the window then
  // lifts w to 0.1 and the right wheel to 4.536 > 4.5 unless the result is scaled again.
  DiffDriveParams p;
  p.wheel_speed_max_radps = 4.5;
  p.accel_max_mps2 = 2.0;
  p.angular_accel_max_radps2 = 2.0;
  const Twist current{0.35, 0.3};
  ASSERT_EQ(limit_violation(current, p), "");
  const Twist out = vofleet::apply_limits(Twist{0.5, 0.1}, current, 0.1, p);
  EXPECT_EQ(limit_violation(out, p), "") << describe(out);
  EXPECT_TRUE(vofleet::dynamic_window(current, 0.1, p).contains(out)) << describe(out);

  std::mt19937 rng(2718u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_real_distribution<double> lin(-1.0, 1.5);
  std::uniform_real_distribution<double> ang(-3.0, 3.0);
  int violations = 0;
  int first_violation = -1;
  for (int i = 0; i < 3000; ++i) {
    DiffDriveParams q;
    q.v_max_mps = 0.3 + unit(rng);
    q.w_max_radps = 0.5 + 2.0 * unit(rng);
    q.wheel_speed_max_radps = q.v_max_mps / q.wheel_radius_m * (0.6 + 0.6 * unit(rng));
    q.accel_max_mps2 = 0.2 + 2.0 * unit(rng);
    q.angular_accel_max_radps2 = 0.5 + 4.0 * unit(rng);
    // An executable current command (rejection sampling).
    Twist cur{0.0, 0.0};
    for (int attempt = 0; attempt < 100; ++attempt) {
      const Twist t{q.v_max_mps * unit(rng), q.w_max_radps * (2.0 * unit(rng) - 1.0)};
      if (limit_violation(t, q, 0.0).empty()) {
        cur = t;
        break;
      }
    }
    const Twist r = vofleet::apply_limits(Twist{lin(rng), ang(rng)}, cur, 0.1, q);
    if (!limit_violation(r, q).empty()) {
      ++violations;
      if (first_violation < 0) first_violation = i;
    }
  }
  EXPECT_EQ(violations, 0) << "of 3000 random cases; the first is case " << first_violation;
}

// ---------------------------------------------------------------- validation

void expect_config_error(const DiffDriveParams& p, const std::string& field,
                         const std::string& prefix = "drive") {
  try {
    p.validate(prefix);
    ADD_FAILURE() << "no ConfigError for " << field;
  } catch (const vofleet::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos)
        << "message '" << e.what() << "' does not name " << field;
    EXPECT_NE(e.field().find(field), std::string::npos) << "field() is '" << e.field() << "'";
  }
}

TEST(DiffDriveParamsValidate, DefaultsAreValid) {
  EXPECT_NO_THROW(DiffDriveParams{}.validate());
  DiffDriveParams p;
  p.v_min_mps = -0.3;
  p.wheel_speed_max_radps = 10.0;
  p.accel_max_mps2 = 1.0;
  p.angular_accel_max_radps2 = 2.0;
  EXPECT_NO_THROW(p.validate());
}

TEST(DiffDriveParamsValidate, RejectsBadValuesNamingTheField) {
  DiffDriveParams p;
  p.track_width_m = -0.5;
  expect_config_error(p, "drive.track_width_m");
  expect_config_error(p, "robots[1].drive.track_width_m", "robots[1].drive");

  p = DiffDriveParams{};
  p.wheel_radius_m = 0.0;
  expect_config_error(p, "drive.wheel_radius_m");

  p = DiffDriveParams{};
  p.v_max_mps = kNaN;
  expect_config_error(p, "drive.v_max_mps");

  p = DiffDriveParams{};
  p.v_max_mps = -1.0;
  expect_config_error(p, "drive.v_max_mps");

  p = DiffDriveParams{};
  p.v_min_mps = 0.1;  // must be <= 0
  expect_config_error(p, "drive.v_min_mps");

  p = DiffDriveParams{};
  p.w_max_radps = -1.0;
  expect_config_error(p, "drive.w_max_radps");

  p = DiffDriveParams{};
  p.wheel_speed_max_radps = 0.0;
  expect_config_error(p, "drive.wheel_speed_max_radps");

  p = DiffDriveParams{};
  p.accel_max_mps2 = -2.0;
  expect_config_error(p, "drive.accel_max_mps2");

  p = DiffDriveParams{};
  p.angular_accel_max_radps2 = kNaN;
  expect_config_error(p, "drive.angular_accel_max_radps2");
}

TEST(DiffDriveParamsValidate, MessageNamesTheValue) {
  DiffDriveParams p;
  p.track_width_m = -1.5;
  try {
    p.validate();
    FAIL() << "no ConfigError";
  } catch (const vofleet::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("-1.5"), std::string::npos) << e.what();
  }
}

}  // namespace
