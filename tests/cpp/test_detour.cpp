// The detour round a static obstacle or a group of standing discs in the way (detour.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "vofleet/detour.hpp"
#include "vofleet/geometry.hpp"

namespace {

using vofleet::DetourDisc;
using vofleet::DetourParams;
using vofleet::DetourState;
using vofleet::StaticObstacle;
using vofleet::Vec2;

constexpr double kClearance = 0.4;  // robot radius 0.3 + safety margin 0.1

/// The least distance from the segment position -> p to the disc's edge.
double segment_gap(const Vec2& position, const Vec2& p, const DetourDisc& d) {
  return vofleet::point_segment_distance(d.center, position, p) - d.radius_m;
}

TEST(Detour, AFreeLineKeepsTheTarget) {
  DetourState state;
  const std::vector<DetourDisc> aside{{{3.0, 2.0}, 0.3, 0}};
  const Vec2 out = vofleet::detour_target({0.0, 0.0}, {6.0, 0.0}, {}, aside, kClearance, DetourParams{}, state);
  EXPECT_EQ(out, Vec2(6.0, 0.0));
  EXPECT_EQ(state.obstacle, -1);
}

TEST(Detour, AStaticCircleInTheWayIsGoneRoundOnATangent) {
  DetourState state;
  const std::vector<StaticObstacle> statics{StaticObstacle::make_circle({3.0, 0.1}, 0.5)};
  const DetourParams params;
  const Vec2 out = vofleet::detour_target({0.0, 0.0}, {6.0, 0.0}, statics, {}, kClearance, params, state);
  // On the tangent to the circle grown by the detour clearance: the line to it just clears.
  const double grown = 0.5 + kClearance + params.extra_clearance_m;
  EXPECT_NEAR(vofleet::point_segment_distance({3.0, 0.1}, {0.0, 0.0}, out), grown, 1e-9);
  EXPECT_LT(out.y(), 0.0) << "the centre lies left of the line: it passes on the right";
  EXPECT_EQ(state.obstacle, 0);
  EXPECT_FALSE(state.disc);
}

// Three standing robots side by side, 0.9 m apart: no robot fits between them (a gap of 0.3 m
// where 0.8 m plus the detour clearance are needed), so the detour goes round all three, and the
// line to the detour point clears each of them.
TEST(Detour, StandingDiscsWithoutAGapAreGoneRoundAsOne) {
  const std::vector<DetourDisc> wall{{{3.0, -0.9}, 0.3, 7}, {{3.0, 0.0}, 0.3, 8}, {{3.0, 0.9}, 0.3, 9}};
  const DetourParams params;
  const double grown = kClearance + params.extra_clearance_m;
  DetourState state;
  const Vec2 out = vofleet::detour_target({0.0, 0.05}, {6.0, 0.05}, {}, wall, kClearance, params, state);
  for (const DetourDisc& d : wall) {
    EXPECT_GE(segment_gap({0.0, 0.05}, out, d), grown - 1e-9) << "disc " << d.id;
  }
  EXPECT_TRUE(state.disc);
  EXPECT_EQ(state.obstacle, 8) << "the side is kept for the disc that blocks";
  // Round the group: the detour point lies beyond its outermost disc.
  EXPECT_GT(std::abs(out.y()), 0.9);
}

// The same discs 2.2 m apart leave room between them: only the one in the way is gone round,
// and the detour point lies in the gap, not outside the row.
TEST(Detour, StandingDiscsWithRoomBetweenAreGoneRoundOneByOne) {
  const std::vector<DetourDisc> row{{{3.0, -2.2}, 0.3, 7}, {{3.0, 0.0}, 0.3, 8}, {{3.0, 2.2}, 0.3, 9}};
  const DetourParams params;
  DetourState state;
  const Vec2 out = vofleet::detour_target({0.0, 0.05}, {6.0, 0.05}, {}, row, kClearance, params, state);
  EXPECT_GE(segment_gap({0.0, 0.05}, out, row[1]), kClearance + params.extra_clearance_m - 1e-9);
  EXPECT_LT(std::abs(out.y()), 2.2 - 0.3) << "through the gap";
  EXPECT_EQ(state.obstacle, 8);
}

// A jam that reaches further to the right than to the left of the line: the left is the
// shorter way round, but every robot going round a jam keeps right (keep_right_round_groups),
// so that they stream past it one way. Without the rule, or for a single standing disc, the
// side that deviates less.
TEST(Detour, AJamIsGoneRoundKeepingRightASingleDiscTheShorterWay) {
  const std::vector<DetourDisc> jam{{{3.0, 0.3}, 0.3, 7}, {{3.0, -0.6}, 0.3, 8}, {{3.0, -1.5}, 0.3, 9}};
  const Vec2 from(0.0, 0.0), to(6.0, 0.0);
  DetourParams params;
  ASSERT_TRUE(params.keep_right_round_groups) << "on by default";
  DetourState state;
  const Vec2 round = vofleet::detour_target(from, to, {}, jam, kClearance, params, state);
  EXPECT_LT(round.y(), -1.5) << "right of the whole jam";
  EXPECT_EQ(state.side, -1);
  for (const DetourDisc& d : jam) {
    EXPECT_GE(segment_gap(from, round, d), kClearance + params.extra_clearance_m - 1e-9) << "disc " << d.id;
  }

  params.keep_right_round_groups = false;
  DetourState shorter;
  const Vec2 left = vofleet::detour_target(from, to, {}, jam, kClearance, params, shorter);
  EXPECT_GT(left.y(), 0.3) << "left of the jam: the shorter way";
  EXPECT_EQ(shorter.side, +1);

  const std::vector<DetourDisc> single{{{3.0, -0.2}, 0.3, 4}};
  DetourState alone;
  const Vec2 by = vofleet::detour_target(from, to, {}, single, kClearance, DetourParams{}, alone);
  EXPECT_GT(by.y(), 0.0) << "a single standing disc below the line is passed above it";
  EXPECT_EQ(alone.side, +1);
}

// Pressed against a standing robot (0.01 m apart, well inside the detour clearance), a robot
// whose way leads away from it or past its side keeps its target; one whose way leads into it
// goes round.
TEST(Detour, AStandingDiscBehindOrBesideDoesNotBlock) {
  const std::vector<DetourDisc> neighbour{{{0.0, 0.61}, 0.3, 3}};
  const Vec2 from(0.0, 0.0);
  for (const Vec2& to : {Vec2(0.0, -6.0), Vec2(6.0, 0.0), Vec2(-6.0, 0.0)}) {
    DetourState state;
    EXPECT_EQ(vofleet::detour_target(from, to, {}, neighbour, kClearance, DetourParams{}, state), to)
        << "towards " << to.transpose();
    EXPECT_EQ(state.obstacle, -1);
  }
  DetourState state;
  const Vec2 into = vofleet::detour_target(from, {0.5, 6.0}, {}, neighbour, kClearance, DetourParams{}, state);
  EXPECT_NE(into, Vec2(0.5, 6.0)) << "the way into it is blocked";
  EXPECT_EQ(state.obstacle, 3);
}

// The same for a wall: a robot inside the clearance of a long wall (0.01 m from its face) is not
// blocked by it when its way runs along or away from it, so a standing group ahead is gone round
// on the open side (not along the wall towards its far corner); a way into the wall is blocked.
TEST(Detour, AWallTheRobotIsPressedToBlocksOnlyAWayCloserToIt) {
  const std::vector<StaticObstacle> wall{StaticObstacle::make_box({0.0, -2.15}, 20.0, 0.3, 0.0)};
  const Vec2 from(0.0, -1.69);  // 0.31 m from the wall's face at y = -2: inside kClearance
  DetourState free_way;
  EXPECT_EQ(vofleet::detour_target(from, {-6.0, -1.69}, wall, {}, kClearance, DetourParams{}, free_way),
            Vec2(-6.0, -1.69)) << "along the wall";
  EXPECT_EQ(free_way.obstacle, -1);
  DetourState away;
  EXPECT_EQ(vofleet::detour_target(from, {-6.0, 0.5}, wall, {}, kClearance, DetourParams{}, away), Vec2(-6.0, 0.5));
  DetourState into;
  EXPECT_NE(vofleet::detour_target(from, {-6.0, -1.9}, wall, {}, kClearance, DetourParams{}, into), Vec2(-6.0, -1.9))
      << "closer to the wall: blocked";
  EXPECT_EQ(into.obstacle, 0);
  EXPECT_FALSE(into.disc);

  // Robots standing in a row along the wall ahead (as in a corridor's jam): round them, north.
  const std::vector<DetourDisc> row{{{-0.67, -1.5}, 0.3, 0}, {{-1.34, -1.6}, 0.3, 3}, {{-2.08, -1.5}, 0.3, 4}};
  DetourState state;
  const DetourParams params;
  const Vec2 round = vofleet::detour_target(from, {-6.0, -1.0}, wall, row, kClearance, params, state);
  EXPECT_TRUE(state.disc) << "the row blocks, not the wall";
  EXPECT_EQ(state.side, -1) << "a group: kept right, away from the wall";
  EXPECT_GT(round.y(), from.y());
  EXPECT_GE(vofleet::segment_obstacle_distance(wall[0], from, round), 0.31 - 1e-9) << "no closer to the wall";
  // The nearest robot is within the detour's clearance already: the way gets no closer to it;
  // the others it clears by the whole clearance.
  EXPECT_GE(segment_gap(from, round, row[0]), segment_gap(from, from, row[0]) - 1e-9);
  for (const DetourDisc& d : {row[1], row[2]}) {
    EXPECT_GE(segment_gap(from, round, d), kClearance + params.extra_clearance_m - 1e-9) << "disc " << d.id;
  }
}

TEST(Detour, DisabledOrDegenerateInputKeepsTheTarget) {
  DetourParams off;
  off.enabled = false;
  DetourState state;
  const std::vector<DetourDisc> ahead{{{3.0, 0.0}, 0.3, 0}};
  EXPECT_EQ(vofleet::detour_target({0.0, 0.0}, {6.0, 0.0}, {}, ahead, kClearance, off, state), Vec2(6.0, 0.0));
  const double nan = std::nan("");
  EXPECT_EQ(vofleet::detour_target({nan, 0.0}, {6.0, 0.0}, {}, ahead, kClearance, DetourParams{}, state),
            Vec2(6.0, 0.0));
}

}  // namespace
