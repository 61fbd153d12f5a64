// Tests of the formation slots (eq 5, 6) and the slot tracker (eq 7-11).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/error.hpp"
#include "vofleet/formation.hpp"

namespace {

using vofleet::DiffDriveParams;
using vofleet::FormationSide;
using vofleet::LeaderSlowdownParams;
using vofleet::Pose2;
using vofleet::SlotCommand;
using vofleet::SlotOffset;
using vofleet::SlotTrackerParams;
using vofleet::Twist;
using vofleet::Vec2;
using vofleet_test::angle_diff;
using vofleet_test::describe;
using vofleet_test::kPi;
using vofleet_test::limit_violation;

TEST(FormationSlot, MatchesEquationsFiveAndSixLiterally) {
  const Pose2 leaders[] = {{0, 0, 0},       {3, -2, 0.7},        {-1, 4, kPi / 2},
                           {5, 5, -2.5},    {0.5, 0.25, kPi},    {-7, 2, -kPi / 3}};
  const double distances[] = {0.8, 1.0, 2.5};
  const double angles[] = {kPi / 6, kPi / 4, 0.3, 1.2};
  int case_index = 0;
  for (const Pose2& leader : leaders) {
    for (double d : distances) {
      for (double phi : angles) {
        SCOPED_TRACE("case " + std::to_string(case_index++) + " leader " + describe(leader) +
                     " d=" + std::to_string(d) + " phi=" + std::to_string(phi));
        // "+phi" is the right side.
        const Vec2 right = vofleet::slot_position(leader, vofleet::v_slot(d, phi, FormationSide::right));
        EXPECT_NEAR(right.x(), leader.x - d * std::cos(leader.theta + phi), 1e-12);
        EXPECT_NEAR(right.y(), leader.y - d * std::sin(leader.theta + phi), 1e-12);
        // "-phi" is the left side.
        const Vec2 left = vofleet::slot_position(leader, vofleet::v_slot(d, phi, FormationSide::left));
        EXPECT_NEAR(left.x(), leader.x - d * std::cos(leader.theta - phi), 1e-12);
        EXPECT_NEAR(left.y(), leader.y - d * std::sin(leader.theta - phi), 1e-12);
        // Seen from the leader: both behind, the right one to its right (negative left_m).
        const SlotOffset r = vofleet::v_slot(d, phi, FormationSide::right);
        const SlotOffset l = vofleet::v_slot(d, phi, FormationSide::left);
        EXPECT_LT(r.forward_m, 0.0);
        EXPECT_LT(l.forward_m, 0.0);
        EXPECT_LT(r.left_m, 0.0);
        EXPECT_GT(l.left_m, 0.0);
        EXPECT_NEAR(std::hypot(r.forward_m, r.left_m), d, 1e-12);
      }
    }
  }
}

TEST(FormationSlot, OffsetValues) {
  const SlotOffset r = vofleet::v_slot(2.0, kPi / 6, FormationSide::right);
  EXPECT_NEAR(r.forward_m, -2.0 * std::cos(kPi / 6), 1e-12);
  EXPECT_NEAR(r.left_m, -1.0, 1e-12);
  const SlotOffset l = vofleet::v_slot(2.0, kPi / 6, FormationSide::left);
  EXPECT_NEAR(l.forward_m, -2.0 * std::cos(kPi / 6), 1e-12);
  EXPECT_NEAR(l.left_m, 1.0, 1e-12);
  // slot_position = leader + R(thetaL) * offset.
  const Vec2 p = vofleet::slot_position(Pose2{1, 2, kPi / 2}, SlotOffset{1.0, 0.0});
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 3.0, 1e-12);
  const Vec2 q = vofleet::slot_position(Pose2{1, 2, kPi / 2}, SlotOffset{0.0, 1.0});
  EXPECT_NEAR(q.x(), 0.0, 1e-12);
  EXPECT_NEAR(q.y(), 2.0, 1e-12);
}

TEST(FormationSlot, VFormationLayout) {
  const double d = 1.5;
  const double phi = 0.4;
  EXPECT_TRUE(vofleet::v_formation(0, d, phi).empty());
  const std::vector<SlotOffset> v = vofleet::v_formation(5, d, phi);
  ASSERT_EQ(v.size(), 5u);
  // follower 0 right at d, 1 left at d, 2 right at 2d, 3 left at 2d, 4 right at 3d.
  const FormationSide sides[] = {FormationSide::right, FormationSide::left, FormationSide::right,
                                 FormationSide::left, FormationSide::right};
  const double scale[] = {1, 1, 2, 2, 3};
  for (std::size_t i = 0; i < v.size(); ++i) {
    const SlotOffset expected = vofleet::v_slot(scale[i] * d, phi, sides[i]);
    EXPECT_NEAR(v[i].forward_m, expected.forward_m, 1e-12) << "follower " << i;
    EXPECT_NEAR(v[i].left_m, expected.left_m, 1e-12) << "follower " << i;
  }
  EXPECT_LT(v[0].left_m, 0.0);  // right
  EXPECT_GT(v[1].left_m, 0.0);  // left
}

TEST(SlotTracker, SpeedIsMinOfDistanceOverTimeAndVmax) {
  DiffDriveParams drive;
  drive.v_max_mps = 0.65;
  SlotTrackerParams params;
  for (double t : {0.5, 1.0, 2.0}) {
    params.time_constant_s = t;
    for (double l : {0.1, 0.3, 0.6, 1.0, 2.0, 5.0}) {
      // Slot straight ahead of a follower at an arbitrary pose: alpha = 0, w = 0.
      const Pose2 f{1.0, -1.0, 0.6};
      const Vec2 slot = f.position() + l * f.heading();
      const SlotCommand c = vofleet::track_slot(f, slot, params, drive);
      EXPECT_NEAR(c.command.v, std::min(l / t, drive.v_max_mps), 1e-12) << "l=" << l << " t=" << t;
      EXPECT_NEAR(c.command.w, 0.0, 1e-12) << "l=" << l << " t=" << t;
      EXPECT_NEAR(c.distance_m, l, 1e-12);
      EXPECT_NEAR(c.heading_error_rad, 0.0, 1e-12);
    }
  }
}

TEST(SlotTracker, HeadingErrorAndTurnRate) {
  DiffDriveParams drive;
  drive.w_max_radps = 1.2;
  SlotTrackerParams params;  // t = 1
  // Slot 0.3 m away at 30 degrees to the left: eq (10) thetaT = atan2(ly, lx), eq (11)
  // alpha = thetaT - thetaF = pi/6 > 0; v = 0.3, w = 2 v sin(alpha) / l = 1.0.
  const Pose2 f{0, 0, 0};
  const Vec2 slot{0.3 * std::cos(kPi / 6), 0.3 * std::sin(kPi / 6)};
  SlotCommand c = vofleet::track_slot(f, slot, params, drive);
  EXPECT_NEAR(c.distance_m, 0.3, 1e-12);
  EXPECT_NEAR(c.heading_error_rad, kPi / 6, 1e-12);
  EXPECT_NEAR(c.command.v, 0.3, 1e-12);
  EXPECT_NEAR(c.command.w, 1.0, 1e-12);
  // The follower rotated: eq (11) sign, alpha = wrap(thetaT - thetaF).
  const Pose2 g{2, 1, 3.0};
  const Vec2 s2{-1, -1};  // thetaT = atan2(-2, -3)
  c = vofleet::track_slot(g, s2, params, drive);
  EXPECT_NEAR(c.heading_error_rad, angle_diff(std::atan2(-2.0, -3.0), 3.0), 1e-12);
  EXPECT_NEAR(c.distance_m, std::hypot(3.0, 2.0), 1e-12);
  EXPECT_GT(c.heading_error_rad, 0.0);
  EXPECT_GT(c.command.w, 0.0);
  // A slot behind: turn on the spot towards it.
  c = vofleet::track_slot(f, Vec2{-1.0, -0.2}, params, drive);
  EXPECT_EQ(c.command.v, 0.0);
  EXPECT_LT(c.command.w, 0.0);
  EXPECT_EQ(limit_violation(c.command, drive), "");
  // Within the arrival tolerance: a stop.
  c = vofleet::track_slot(f, Vec2{0.03, 0.02}, params, drive);
  EXPECT_EQ(c.command.v, 0.0);
  EXPECT_EQ(c.command.w, 0.0);
  EXPECT_NEAR(c.distance_m, std::hypot(0.03, 0.02), 1e-12);
}

TEST(SlotTracker, FollowerReachesTheSlotOfAStraightMovingLeader) {
  DiffDriveParams leader_drive;       // v_max 0.5
  DiffDriveParams follower_drive;
  follower_drive.v_max_mps = 0.65;    // the followers a little faster (NOTES.md, Table I)
  SlotTrackerParams params;           // t 1
  const double dt = 0.1;
  const double leader_speed = 0.4;
  const SlotOffset offsets[] = {vofleet::v_slot(1.0, kPi / 6, FormationSide::right),
                                vofleet::v_slot(1.0, kPi / 6, FormationSide::left)};
  const Pose2 starts[] = {{-3, -3, 0.5}, {-2, 3, -2.0}, {1, 0.5, kPi}};
  int case_index = 0;
  for (const SlotOffset& offset : offsets) {
    for (const Pose2& start : starts) {
      SCOPED_TRACE("case " + std::to_string(case_index++) + " start " + describe(start));
      Pose2 leader{0, 0, 0};
      Pose2 follower = start;
      const double initial = (vofleet::slot_position(leader, offset) - follower.position()).norm();
      double late_max = 0.0;
      double error = initial;
      for (int k = 0; k < 600; ++k) {
        const Vec2 slot = vofleet::slot_position(leader, offset);
        const SlotCommand c = vofleet::track_slot(follower, slot, params, follower_drive);
        ASSERT_EQ(limit_violation(c.command, follower_drive), "") << "step " << k;
        ASSERT_NEAR(c.distance_m, (slot - follower.position()).norm(), 1e-12);
        follower = vofleet::integrate(follower, c.command, dt);
        leader = vofleet::integrate(leader, Twist{leader_speed, 0.0}, dt);
        error = (vofleet::slot_position(leader, offset) - follower.position()).norm();
        if (k >= 400) late_max = std::max(late_max, error);
      }
      // A proportional law lags a slot moving at u by about u t (0.4 m): the error settles
      // below 0.5 m, a quarter of the start error or less.
      EXPECT_LT(late_max, 0.5);
      EXPECT_LT(error, 0.5);
      EXPECT_LT(error, initial / 4.0);
      EXPECT_LT(std::abs(angle_diff(follower.theta, 0.0)), 0.1);
    }
  }
}

TEST(SlotTracker, ValidateRejectsBadValues) {
  EXPECT_NO_THROW(SlotTrackerParams{}.validate());
  SlotTrackerParams p;
  p.time_constant_s = 0.0;
  try {
    p.validate("robots[1].tracker");
    ADD_FAILURE() << "no ConfigError";
  } catch (const vofleet::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("robots[1].tracker.time_constant_s"), std::string::npos) << e.what();
  }
  p = SlotTrackerParams{};
  p.arrival_tolerance_m = -0.1;
  EXPECT_THROW(p.validate(), vofleet::ConfigError);
  p.arrival_tolerance_m = 0.0;  // >= 0 is allowed
  EXPECT_NO_THROW(p.validate());
}

// ---- formation-aware avoidance: the leader slows down while its followers lag

// s = max(floor, 1 / (1 + k * max(0, e - e0))), values worked out by hand.
TEST(LeaderSlowdown, FollowsTheDocumentedLaw) {
  LeaderSlowdownParams p;
  p.gain_per_m = 2.0;
  p.dead_band_m = 0.5;
  p.min_speed_fraction = 0.1;
  EXPECT_EQ(vofleet::leader_speed_scale(0.0, p), 1.0);
  EXPECT_EQ(vofleet::leader_speed_scale(0.3, p), 1.0);   // inside the dead band
  EXPECT_EQ(vofleet::leader_speed_scale(0.5, p), 1.0);   // at its edge
  EXPECT_DOUBLE_EQ(vofleet::leader_speed_scale(1.0, p), 0.5);        // 1 / (1 + 2 * 0.5)
  EXPECT_DOUBLE_EQ(vofleet::leader_speed_scale(0.75, p), 1.0 / 1.5);  // 1 / (1 + 2 * 0.25)
  EXPECT_DOUBLE_EQ(vofleet::leader_speed_scale(2.5, p), 0.2);        // 1 / (1 + 2 * 2)
  EXPECT_DOUBLE_EQ(vofleet::leader_speed_scale(5.0, p), 0.1);        // 1 / 10 = the floor
  EXPECT_DOUBLE_EQ(vofleet::leader_speed_scale(50.0, p), 0.1);       // below the floor: the floor
  // Unknown (NaN) is no slowdown; an infinite error is the floor, never zero.
  EXPECT_EQ(vofleet::leader_speed_scale(std::numeric_limits<double>::quiet_NaN(), p), 1.0);
  EXPECT_EQ(vofleet::leader_speed_scale(std::numeric_limits<double>::infinity(), p), 0.1);
}

// What a leader hears: the largest known error of its followers, NaN when none is known.
TEST(LeaderSlowdown, FollowersErrorIsTheLargestKnown) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> mixed{0.2, nan, 0.7, 0.1};
  EXPECT_EQ(vofleet::followers_error(mixed.data(), mixed.size()), 0.7);
  const std::vector<double> nan_first{nan, 0.3};
  EXPECT_EQ(vofleet::followers_error(nan_first.data(), nan_first.size()), 0.3);
  const std::vector<double> unknown{nan, nan};
  EXPECT_TRUE(std::isnan(vofleet::followers_error(unknown.data(), unknown.size())));
  EXPECT_TRUE(std::isnan(vofleet::followers_error(nullptr, 0)));  // no followers
  // A follower infinitely far is known to be far: the leader slows down to its floor.
  const std::vector<double> far{1.0, inf};
  EXPECT_EQ(vofleet::followers_error(far.data(), far.size()), inf);
}

TEST(LeaderSlowdown, BoundedAndMonotoneInTheError) {
  for (double k : {0.5, 1.0, 4.0, 100.0}) {
    for (double floor : {0.05, 0.3, 1.0}) {
      LeaderSlowdownParams p;
      p.gain_per_m = k;
      p.dead_band_m = 0.4;
      p.min_speed_fraction = floor;
      double previous = 1.0;
      for (int i = 0; i <= 2000; ++i) {
        const double e = 0.005 * i;  // 0 to 10 m
        const double s = vofleet::leader_speed_scale(e, p);
        ASSERT_GE(s, floor) << "k " << k << " e " << e;
        ASSERT_LE(s, 1.0) << "k " << k << " e " << e;
        ASSERT_LE(s, previous) << "k " << k << " e " << e;  // a larger error never speeds it up
        previous = s;
      }
    }
  }
}

TEST(LeaderSlowdown, OffByDefault) {
  const LeaderSlowdownParams p{};
  EXPECT_EQ(p.gain_per_m, 0.0);
  for (double e : {0.0, 0.5, 3.0, 1e6, std::numeric_limits<double>::infinity()}) {
    EXPECT_EQ(vofleet::leader_speed_scale(e, p), 1.0) << e;
  }
}

TEST(LeaderSlowdown, ValidateRejectsBadValuesNamingTheField) {
  EXPECT_NO_THROW(LeaderSlowdownParams{}.validate());
  auto expect_bad = [](LeaderSlowdownParams p, const std::string& field) {
    try {
      p.validate("robots[0].leader_slowdown");
      ADD_FAILURE() << "no ConfigError for " << field;
    } catch (const vofleet::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("robots[0].leader_slowdown." + field), std::string::npos) << e.what();
    }
  };
  LeaderSlowdownParams p;
  p.gain_per_m = -1.0;
  expect_bad(p, "gain_per_m");
  p = LeaderSlowdownParams{};
  p.dead_band_m = std::numeric_limits<double>::quiet_NaN();
  expect_bad(p, "dead_band_m");
  p = LeaderSlowdownParams{};
  p.min_speed_fraction = 0.0;  // a leader that may stop for ever
  expect_bad(p, "min_speed_fraction");
  p.min_speed_fraction = 1.5;
  expect_bad(p, "min_speed_fraction");
  p.min_speed_fraction = 1.0;
  EXPECT_NO_THROW(p.validate());
}

}  // namespace
