// CollisionWorld against closed-form contacts, depths and distances of discs, boxes and
// polygons (computed here, not by the library).
//
// Tolerances: the penetration depth between two discs is exact to rounding (checked to
// 1e-9 m); against a box or polygon it is computed in closed form and checked to 1e-9 m too. The
// clearance comes from FCL's GJK at a 1e-8 m tolerance and is checked to 1e-6 m. Exactly
// touching bodies may or may not be in contact, so no test puts a body on that boundary:
// the random scenes skip pairs within 1e-6 m of it.
#include "vofleet/sim/collision_world.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "test_support.hpp"
#include "vofleet/error.hpp"
#include "vofleet/geometry.hpp"

namespace {

using vofleet::CollisionWorld;
using vofleet::ConfigError;
using vofleet::Contact;
using vofleet::ContactClass;
using vofleet::StaticObstacle;
using vofleet::Vec2;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;
constexpr double kClearanceTol = 1e-6;
constexpr double kPolytopeDepthTol = 1e-9;

std::vector<Vec2> none() { return {}; }

std::vector<Vec2> box_corners(const Vec2& center, double length, double width, double yaw) {
  const Vec2 a = 0.5 * length * Vec2(std::cos(yaw), std::sin(yaw));
  const Vec2 b = 0.5 * width * Vec2(-std::sin(yaw), std::cos(yaw));
  return {center - a - b, center + a - b, center + a + b, center - a + b};
}

/// Signed distance (m) from p to the obstacle's boundary, negative inside.
double signed_obstacle_distance(const StaticObstacle& o, const Vec2& p) {
  if (o.kind == StaticObstacle::Kind::circle) return (p - o.circle.center).norm() - o.circle.radius_m;
  const std::vector<Vec2> corners =
      o.kind == StaticObstacle::Kind::box
          ? box_corners(o.box_center, o.box_length_m, o.box_width_m, o.box_yaw_rad)
          : o.polygon.vertices;
  const double outside = vofleet_test::convex_distance(corners, p);
  if (outside > 0.0) return outside;
  double inside = kInf;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    inside = std::min(inside, vofleet_test::seg_distance(p, corners[i], corners[(i + 1) % corners.size()]));
  }
  return -inside;
}

TEST(CollisionWorld, ToStringNamesEveryClass) {
  EXPECT_STREQ(vofleet::to_string(ContactClass::robot_robot), "robot_robot");
  EXPECT_STREQ(vofleet::to_string(ContactClass::robot_human), "robot_human");
  EXPECT_STREQ(vofleet::to_string(ContactClass::robot_static), "robot_static");
}

TEST(CollisionWorld, StartsEmpty) {
  CollisionWorld world({0.3, 0.3}, {0.25}, {});
  EXPECT_EQ(world.robot_count(), 2u);
  EXPECT_EQ(world.human_count(), 1u);
  EXPECT_EQ(world.episodes().total(), 0);
  EXPECT_EQ(world.steps_in_contact(), 0);
  EXPECT_EQ(world.robot_episodes().size(), 2u);
  EXPECT_EQ(world.robot_steps_in_contact(), (std::vector<int>{0, 0}));
  EXPECT_EQ(world.min_clearance_m(), kInf);
}

TEST(CollisionWorld, CountsKnownOverlapOnce) {
  CollisionWorld world({0.3, 0.3}, {}, {});
  const int steps = 5;
  for (int k = 0; k < steps; ++k) {
    // 0.5 m apart: 0.1 m of overlap, held (and slightly moved) for every step.
    const Vec2 shift(0.01 * k, 0.0);
    const auto& step = world.update({Vec2(1.0, 2.0) + shift, Vec2(1.5, 2.0) + shift}, none());
    ASSERT_EQ(step.contacts.size(), 1u) << "step " << k;
    EXPECT_EQ(step.contacts[0].kind, ContactClass::robot_robot);
    EXPECT_EQ(step.contacts[0].robot, 0);
    EXPECT_EQ(step.contacts[0].other, 1);
    EXPECT_EQ(step.new_episodes, k == 0 ? 1 : 0) << "step " << k;
  }
  EXPECT_EQ(world.episodes().robot_robot, 1);
  EXPECT_EQ(world.episodes().total(), 1);
  ASSERT_EQ(world.robot_episodes().size(), 2u);
  // A robot-robot episode counts for both robots, once in the total.
  EXPECT_EQ(world.robot_episodes()[0].robot_robot, 1);
  EXPECT_EQ(world.robot_episodes()[1].robot_robot, 1);
  EXPECT_EQ(world.robot_episodes()[0].total(), 1);
  EXPECT_EQ(world.steps_in_contact(), steps);
  EXPECT_EQ(world.robot_steps_in_contact(), (std::vector<int>{steps, steps}));
}

TEST(CollisionWorld, CountsAgainAfterSeparatingAndTouching) {
  CollisionWorld world({0.3, 0.3}, {}, {});
  const std::vector<Vec2> overlap{Vec2(0.0, 0.0), Vec2(0.5, 0.0)};
  const std::vector<Vec2> apart{Vec2(0.0, 0.0), Vec2(2.0, 0.0)};
  int new_episodes = 0;
  for (const auto* positions : {&overlap, &overlap, &apart, &apart, &overlap, &overlap, &overlap}) {
    new_episodes += world.update(*positions, none()).new_episodes;
  }
  EXPECT_EQ(new_episodes, 2);
  EXPECT_EQ(world.episodes().robot_robot, 2);
  EXPECT_EQ(world.episodes().total(), 2);
  EXPECT_EQ(world.robot_episodes()[0].robot_robot, 2);
  EXPECT_EQ(world.robot_episodes()[1].robot_robot, 2);
  EXPECT_EQ(world.steps_in_contact(), 5);
  EXPECT_EQ(world.robot_steps_in_contact(), (std::vector<int>{5, 5}));
}

TEST(CollisionWorld, RobotTouchingTwoRobotsCountsTwoEpisodesForIt) {
  CollisionWorld world({0.3, 0.3, 0.3}, {}, {});
  world.update({Vec2(0.0, 0.0), Vec2(0.5, 0.0), Vec2(1.0, 0.0)}, none());
  const auto& step = world.update({Vec2(0.0, 0.0), Vec2(0.5, 0.0), Vec2(1.0, 0.0)}, none());
  ASSERT_EQ(step.contacts.size(), 2u);
  // Sorted by class, robot, other.
  EXPECT_EQ(std::make_pair(step.contacts[0].robot, step.contacts[0].other), std::make_pair(0, 1));
  EXPECT_EQ(std::make_pair(step.contacts[1].robot, step.contacts[1].other), std::make_pair(1, 2));
  EXPECT_EQ(world.episodes().robot_robot, 2);
  EXPECT_EQ(world.robot_episodes()[0].robot_robot, 1);
  EXPECT_EQ(world.robot_episodes()[1].robot_robot, 2);
  EXPECT_EQ(world.robot_episodes()[2].robot_robot, 1);
  EXPECT_EQ(world.steps_in_contact(), 2);
  EXPECT_EQ(world.robot_steps_in_contact(), (std::vector<int>{2, 2, 2}));
}

TEST(CollisionWorld, NearMissCountsNoneAndReportsClearance) {
  CollisionWorld world({0.3, 0.25}, {}, {});
  // Centres 0.56 m apart on a diagonal: a 1 cm gap.
  const Vec2 dir = Vec2(3.0, 4.0).normalized();
  const auto& step = world.update({Vec2(-1.0, 0.5), Vec2(-1.0, 0.5) + 0.56 * dir}, none());
  EXPECT_TRUE(step.contacts.empty());
  EXPECT_EQ(step.new_episodes, 0);
  ASSERT_EQ(step.robot_clearance_m.size(), 2u);
  EXPECT_NEAR(step.robot_clearance_m[0], 0.01, kClearanceTol);
  EXPECT_NEAR(step.robot_clearance_m[1], 0.01, kClearanceTol);
  EXPECT_NEAR(world.min_clearance_m(), 0.01, kClearanceTol);
  EXPECT_EQ(world.episodes().total(), 0);
  EXPECT_EQ(world.steps_in_contact(), 0);
}

TEST(CollisionWorld, PenetrationOfTwoDiscsIsTheAnalyticOverlap) {
  const double r0 = 0.3, r1 = 0.45;
  CollisionWorld world({r0, r1}, {}, {});
  for (double d : {0.74, 0.7, 0.5, 0.3, 0.1}) {
    for (double angle : {0.0, 0.4, 2.0, -2.9}) {
      const Vec2 a(2.0, -1.0);
      const Vec2 b = a + d * Vec2(std::cos(angle), std::sin(angle));
      const auto& step = world.update({a, b}, none());
      ASSERT_EQ(step.contacts.size(), 1u) << "d " << d << " angle " << angle;
      const double overlap = r0 + r1 - d;
      EXPECT_NEAR(step.contacts[0].penetration_m, overlap, 1e-9) << "d " << d << " angle " << angle;
      // The clearance of an overlapping robot is minus its penetration depth.
      EXPECT_NEAR(step.robot_clearance_m[0], -overlap, 1e-9);
      EXPECT_NEAR(step.robot_clearance_m[1], -overlap, 1e-9);
    }
  }
  EXPECT_NEAR(world.min_clearance_m(), -(r0 + r1 - 0.1), 1e-9);
}

TEST(CollisionWorld, DetectsRobotHumanContact) {
  CollisionWorld world({0.3, 0.3}, {0.25, 0.25}, {});
  const auto& step =
      world.update({Vec2(0.0, 0.0), Vec2(5.0, 0.0)}, {Vec2(-3.0, 0.0), Vec2(5.0, 0.5)});
  ASSERT_EQ(step.contacts.size(), 1u);
  EXPECT_EQ(step.contacts[0].kind, ContactClass::robot_human);
  EXPECT_EQ(step.contacts[0].robot, 1);
  EXPECT_EQ(step.contacts[0].other, 1);
  EXPECT_NEAR(step.contacts[0].penetration_m, 0.05, 1e-9);
  EXPECT_EQ(world.episodes().robot_human, 1);
  EXPECT_EQ(world.episodes().total(), 1);
  EXPECT_EQ(world.robot_episodes()[0].total(), 0);
  EXPECT_EQ(world.robot_episodes()[1].robot_human, 1);
  EXPECT_EQ(world.robot_steps_in_contact(), (std::vector<int>{0, 1}));
  // Robot 0 is 3 m from human 0 (surfaces 2.45 m apart) and farther from everything else.
  EXPECT_NEAR(step.robot_clearance_m[0], 3.0 - 0.55, kClearanceTol);
}

TEST(CollisionWorld, DetectsRobotStaticCircleContact) {
  const std::vector<StaticObstacle> statics{StaticObstacle::make_circle(Vec2(10.0, 0.0), 1.0),
                                            StaticObstacle::make_circle(Vec2(0.0, 2.0), 0.5)};
  CollisionWorld world({0.3}, {}, statics);
  const auto& step = world.update({Vec2(0.0, 1.3)}, none());
  ASSERT_EQ(step.contacts.size(), 1u);
  EXPECT_EQ(step.contacts[0].kind, ContactClass::robot_static);
  EXPECT_EQ(step.contacts[0].robot, 0);
  EXPECT_EQ(step.contacts[0].other, 1);
  EXPECT_NEAR(step.contacts[0].penetration_m, 0.1, 1e-9);
  EXPECT_EQ(world.episodes().robot_static, 1);
  EXPECT_EQ(world.robot_episodes()[0].robot_static, 1);
}

TEST(CollisionWorld, DetectsRobotRotatedBoxContact) {
  // A 2 m square turned by 45 degrees: a diamond with corners 1.414 m from its centre on
  // the axes. At (1.5, 0) a robot touches the turned corner (an unturned box is 0.5 m
  // away); at (1.1, 1.1) it would overlap the unturned box's corner but is clear of the
  // diamond.
  const double r = 0.2;
  const std::vector<StaticObstacle> statics{
      StaticObstacle::make_circle(Vec2(-10.0, 0.0), 1.0),
      StaticObstacle::make_box(Vec2(0.0, 0.0), 2.0, 2.0, kPi / 4.0)};
  CollisionWorld world({r, r}, {}, statics);
  const auto& step = world.update({Vec2(1.5, 0.0), Vec2(1.1, 1.1)}, none());
  ASSERT_EQ(step.contacts.size(), 1u);
  EXPECT_EQ(step.contacts[0].kind, ContactClass::robot_static);
  EXPECT_EQ(step.contacts[0].robot, 0);
  EXPECT_EQ(step.contacts[0].other, 1);
  EXPECT_NEAR(step.contacts[0].penetration_m, r - (1.5 - std::sqrt(2.0)), kPolytopeDepthTol);
  const double gap = vofleet_test::box_distance(Vec2::Zero(), 2.0, 2.0, kPi / 4.0, Vec2(1.1, 1.1));
  EXPECT_NEAR(step.robot_clearance_m[1], gap - r, kClearanceTol);
}

TEST(CollisionWorld, PenetrationIntoBoxAndPolygonIsTheLeastTranslation) {
  // Near a corner, off its diagonal, and with the centre inside: FCL's MPR depth is off by
  // up to the obstacle's size there; the world reports the least translation instead.
  const Vec2 center(1.0, 2.0);
  const double length = 4.0, width = 2.0, yaw = 0.5;
  const std::vector<StaticObstacle> statics{
      StaticObstacle::make_box(center, length, width, yaw),
      StaticObstacle::make_polygon({Vec2(10.0, 0.0), Vec2(13.0, 0.0), Vec2(10.0, 3.0)})};
  const double r = 0.3;
  CollisionWorld world({r}, {}, statics);
  const Vec2 along(std::cos(yaw), std::sin(yaw));
  const Vec2 across(-along.y(), along.x());
  const Vec2 corner = center + 0.5 * length * along + 0.5 * width * across;
  const std::vector<Vec2> points{
      corner + 0.1 * along + 0.15 * across,  // off the corner, centre outside
      corner - 0.05 * along + 0.2 * across,  // over the long face, near the corner
      center + 1.0 * along + 0.3 * across,   // inside, nearest the long face
      center + 1.7 * along - 0.1 * across,   // inside, nearest the short face
      Vec2(10.5, 0.8),                       // inside the triangle, nearest its left edge
      Vec2(12.0, 1.2),                       // outside the hypotenuse, within r
      Vec2(13.1, -0.1)};                     // off the triangle's sharp corner
  for (const Vec2& p : points) {
    double expected = kInf;
    int other = -1;
    for (int j = 0; j < static_cast<int>(statics.size()); ++j) {
      const double gap = signed_obstacle_distance(statics[j], p) - r;
      if (gap < expected) {
        expected = gap;
        other = j;
      }
    }
    ASSERT_LT(expected, -1e-3) << "test point " << p.transpose() << " is not in contact";
    const auto& step = world.update({p}, none());
    ASSERT_EQ(step.contacts.size(), 1u) << "at " << p.transpose();
    EXPECT_EQ(step.contacts[0].other, other);
    EXPECT_NEAR(step.contacts[0].penetration_m, -expected, kPolytopeDepthTol) << "at " << p.transpose();
    EXPECT_NEAR(step.robot_clearance_m[0], expected, kPolytopeDepthTol) << "at " << p.transpose();
  }
}

TEST(CollisionWorld, DetectsRobotConvexTriangleContact) {
  const std::vector<StaticObstacle> statics{
      StaticObstacle::make_box(Vec2(20.0, 0.0), 1.0, 1.0),
      StaticObstacle::make_circle(Vec2(-20.0, 0.0), 1.0),
      StaticObstacle::make_polygon({Vec2(0.0, 0.0), Vec2(2.0, 0.0), Vec2(0.0, 2.0)})};
  const double r = 0.3;
  CollisionWorld world({r, r, r}, {}, statics);
  // Robot 1 overlaps the hypotenuse x + y = 2 by 0.1 m; robot 0 is clear of the right
  // angle's corner; robot 2 is below the bottom edge, clear by 0.05 m.
  const Vec2 normal = Vec2(1.0, 1.0).normalized();
  const Vec2 on_hypotenuse(1.2, 0.8);
  const auto& step = world.update(
      {Vec2(-0.3, -0.3), on_hypotenuse + (r - 0.1) * normal, Vec2(1.0, -0.35)}, none());
  ASSERT_EQ(step.contacts.size(), 1u);
  EXPECT_EQ(step.contacts[0].kind, ContactClass::robot_static);
  EXPECT_EQ(step.contacts[0].robot, 1);
  EXPECT_EQ(step.contacts[0].other, 2);
  EXPECT_NEAR(step.contacts[0].penetration_m, 0.1, kPolytopeDepthTol);
  EXPECT_NEAR(step.robot_clearance_m[0], std::hypot(0.3, 0.3) - r, kClearanceTol);
  EXPECT_NEAR(step.robot_clearance_m[2], 0.05, kClearanceTol);
}

TEST(CollisionWorld, AcceptsClockwisePolygonSetByHand) {
  // validate() accepts either orientation, so a polygon filled in by hand may be clockwise.
  StaticObstacle triangle;
  triangle.kind = StaticObstacle::Kind::polygon;
  triangle.polygon.vertices = {Vec2(0.0, 0.0), Vec2(0.0, 2.0), Vec2(2.0, 0.0)};
  CollisionWorld world({0.3, 0.3}, {}, {triangle});
  const auto& step = world.update({Vec2(0.5, 0.5), Vec2(1.0, -0.4)}, none());
  ASSERT_EQ(step.contacts.size(), 1u);
  EXPECT_EQ(step.contacts[0].robot, 0);
  EXPECT_NEAR(step.robot_clearance_m[1], 0.1, kClearanceTol);
}

TEST(CollisionWorld, IgnoresHumanHumanAndHumanStaticOverlaps) {
  const std::vector<StaticObstacle> statics{StaticObstacle::make_circle(Vec2(0.0, 3.0), 0.5),
                                            StaticObstacle::make_circle(Vec2(0.0, 3.6), 0.5)};
  CollisionWorld world({0.3}, {0.25, 0.25, 0.25}, statics);
  for (int k = 0; k < 3; ++k) {
    // Humans 0 and 1 overlap each other, human 2 overlaps static 0, the statics overlap.
    const auto& step =
        world.update({Vec2(10.0, 0.0)}, {Vec2(0.0, 0.0), Vec2(0.3, 0.0), Vec2(0.0, 2.4)});
    EXPECT_TRUE(step.contacts.empty());
    EXPECT_EQ(step.new_episodes, 0);
  }
  EXPECT_EQ(world.episodes().total(), 0);
  EXPECT_EQ(world.steps_in_contact(), 0);
  EXPECT_EQ(world.robot_steps_in_contact(), (std::vector<int>{0}));
}

TEST(CollisionWorld, ClearanceToBoxFaceIsTheAnalyticDistance) {
  const Vec2 center(1.0, -2.0);
  const double length = 3.0, width = 1.0, yaw = 0.6;
  const StaticObstacle box = StaticObstacle::make_box(center, length, width, yaw);
  const double r = 0.25;
  CollisionWorld world({r}, {}, {box}, 10.0);
  const Vec2 along(std::cos(yaw), std::sin(yaw));
  const Vec2 across(-along.y(), along.x());
  // In front of the long face, the short face, and off a corner.
  for (double gap : {0.01, 0.3, 2.0}) {
    for (double offset : {-1.2, 0.0, 0.7}) {
      const Vec2 p = center + (0.5 * width + r + gap) * across + offset * along;
      const auto& step = world.update({p}, none());
      ASSERT_TRUE(step.contacts.empty());
      EXPECT_NEAR(step.robot_clearance_m[0], gap, kClearanceTol) << "gap " << gap << " offset " << offset;
    }
    const Vec2 q = center - (0.5 * length + r + gap) * along + 0.2 * across;
    EXPECT_NEAR(world.update({q}, none()).robot_clearance_m[0], gap, kClearanceTol);
    const Vec2 corner = center + 0.5 * length * along + 0.5 * width * across;
    const Vec2 c = corner + (r + gap) * (along + across).normalized();
    EXPECT_NEAR(world.update({c}, none()).robot_clearance_m[0], gap, kClearanceTol);
  }
  EXPECT_NEAR(world.min_clearance_m(), 0.01, kClearanceTol);
}

TEST(CollisionWorld, ClearanceBeyondRangeIsInfinite) {
  const std::vector<StaticObstacle> statics{StaticObstacle::make_circle(Vec2(0.0, 10.0), 1.0)};
  CollisionWorld world({0.3, 0.3}, {0.25}, statics, 2.0);
  // Robot 0: the nearest body is 1.45 m away; robot 1: nothing within 2 m.
  const auto& step = world.update({Vec2(0.0, 0.0), Vec2(20.0, 0.0)}, {Vec2(2.0, 0.0)});
  EXPECT_NEAR(step.robot_clearance_m[0], 1.45, kClearanceTol);
  EXPECT_EQ(step.robot_clearance_m[1], kInf);
  EXPECT_NEAR(world.min_clearance_m(), 1.45, kClearanceTol);
  // Moving robot 0 away: every clearance is out of range, the minimum stays.
  const auto& later = world.update({Vec2(-10.0, 0.0), Vec2(20.0, 0.0)}, {Vec2(2.0, 0.0)});
  EXPECT_EQ(later.robot_clearance_m[0], kInf);
  EXPECT_NEAR(world.min_clearance_m(), 1.45, kClearanceTol);
}

TEST(CollisionWorld, MinClearanceIsTheLeastOverUpdates) {
  CollisionWorld world({0.3, 0.3}, {}, {});
  world.update({Vec2(0.0, 0.0), Vec2(1.0, 0.0)}, none());  // 0.4
  world.update({Vec2(0.0, 0.0), Vec2(0.7, 0.0)}, none());  // 0.1
  world.update({Vec2(0.0, 0.0), Vec2(1.6, 0.0)}, none());  // 1.0
  EXPECT_NEAR(world.min_clearance_m(), 0.1, kClearanceTol);
}

TEST(CollisionWorld, NonFinitePositionIsLeftOut) {
  CollisionWorld world({0.3, 0.3}, {0.25}, {});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const auto& step = world.update({Vec2(nan, 0.0), Vec2(0.0, 0.0)}, {Vec2(0.3, 0.0)});
  ASSERT_EQ(step.contacts.size(), 1u);
  EXPECT_EQ(step.contacts[0].kind, ContactClass::robot_human);
  EXPECT_EQ(step.contacts[0].robot, 1);
  EXPECT_TRUE(std::isnan(step.robot_clearance_m[0]));
  EXPECT_NEAR(world.min_clearance_m(), -0.25, 1e-9);
}

TEST(CollisionWorld, RejectsBadConfiguration) {
  const auto field_of = [](auto&& make) -> std::string {
    try {
      make();
    } catch (const ConfigError& e) {
      return e.field();
    }
    return "(no ConfigError)";
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(field_of([] { CollisionWorld w({0.3, 0.0}, {}, {}); }), "robot_radii_m[1]");
  EXPECT_EQ(field_of([] { CollisionWorld w({-0.3}, {}, {}); }), "robot_radii_m[0]");
  EXPECT_EQ(field_of([&] { CollisionWorld w({nan}, {}, {}); }), "robot_radii_m[0]");
  EXPECT_EQ(field_of([] { CollisionWorld w({kInf}, {}, {}); }), "robot_radii_m[0]");
  EXPECT_EQ(field_of([] { CollisionWorld w({0.3}, {0.2, -1.0}, {}); }), "human_radii_m[1]");
  EXPECT_EQ(field_of([] { CollisionWorld w({0.3}, {}, {}, 0.0); }), "clearance_range_m");
  const std::vector<StaticObstacle> bad_box{StaticObstacle::make_circle(Vec2::Zero(), 1.0),
                                            StaticObstacle::make_box(Vec2::Zero(), 1.0, 0.0)};
  EXPECT_EQ(field_of([&] { CollisionWorld w({0.3}, {}, bad_box); }), "statics[1].width_m");
  StaticObstacle line;
  line.kind = StaticObstacle::Kind::polygon;
  line.polygon.vertices = {Vec2(0.0, 0.0), Vec2(1.0, 0.0), Vec2(2.0, 0.0)};
  EXPECT_EQ(field_of([&] { CollisionWorld w({0.3}, {}, {line}); }), "statics[0].vertices");
  EXPECT_THROW(CollisionWorld({0.0}, {}, {}), ConfigError);
}

TEST(CollisionWorld, MovedWorldKeepsItsState) {
  CollisionWorld world({0.3, 0.3}, {}, {});
  world.update({Vec2(0.0, 0.0), Vec2(0.5, 0.0)}, none());
  CollisionWorld moved(std::move(world));
  EXPECT_EQ(moved.update({Vec2(0.0, 0.0), Vec2(0.5, 0.0)}, none()).new_episodes, 0);
  EXPECT_EQ(moved.episodes().total(), 1);
  EXPECT_EQ(moved.steps_in_contact(), 2);
}

// Random scenes of robots, humans and every kind of static obstacle, checked against
// brute-force closed-form overlaps and distances. The seed is printed on failure.
TEST(CollisionWorld, RandomScenesMatchBruteForce) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> coord(-8.0, 8.0);
    std::uniform_real_distribution<double> radius(0.15, 0.5);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const int robots = 40, humans = 15;
    std::vector<double> robot_r(robots), human_r(humans);
    for (double& r : robot_r) r = radius(rng);
    for (double& r : human_r) r = radius(rng);
    std::vector<StaticObstacle> statics;
    for (int i = 0; i < 6; ++i) {
      const Vec2 c(coord(rng), coord(rng));
      switch (i % 3) {
        case 0:
          statics.push_back(StaticObstacle::make_circle(c, 0.3 + unit(rng)));
          break;
        case 1:
          statics.push_back(
              StaticObstacle::make_box(c, 0.5 + 2.0 * unit(rng), 0.3 + unit(rng), 6.0 * unit(rng)));
          break;
        default: {
          // A random convex pentagon: points on an ellipse at sorted angles.
          std::vector<double> angles(5);
          for (double& a : angles) a = 2.0 * kPi * unit(rng);
          std::sort(angles.begin(), angles.end());
          std::vector<Vec2> vertices;
          for (double a : angles) vertices.push_back(c + Vec2(1.5 * std::cos(a), 0.8 * std::sin(a)));
          try {
            statics.push_back(StaticObstacle::make_polygon(vertices));
          } catch (const ConfigError&) {
            statics.push_back(StaticObstacle::make_circle(c, 0.5));  // nearly repeated angles
          }
        }
      }
    }
    const double range = 3.0;
    CollisionWorld world(robot_r, human_r, statics, range);
    for (int update = 0; update < 3; ++update) {
      std::vector<Vec2> robot_p(robots), human_p(humans);
      for (Vec2& p : robot_p) p = Vec2(coord(rng), coord(rng));
      for (Vec2& p : human_p) p = Vec2(coord(rng), coord(rng));
      const auto& step = world.update(robot_p, human_p);

      // Brute force: the signed surface gap of every pair with a robot.
      std::map<std::tuple<int, int, int>, double> expected;  // overlaps: their gaps
      std::set<std::tuple<int, int, int>> ambiguous;
      std::vector<double> nearest(robots, kInf);
      const auto consider = [&](ContactClass kind, int robot, int other, double gap) {
        nearest[robot] = std::min(nearest[robot], gap);
        const auto key = std::make_tuple(static_cast<int>(kind), robot, other);
        if (std::abs(gap) < 1e-6) ambiguous.insert(key);  // touching: either answer
        else if (gap < 0.0) expected[key] = gap;
      };
      for (int i = 0; i < robots; ++i) {
        for (int j = 0; j < robots; ++j) {
          if (j == i) continue;
          const double gap = (robot_p[i] - robot_p[j]).norm() - robot_r[i] - robot_r[j];
          nearest[i] = std::min(nearest[i], gap);
          if (j > i) consider(ContactClass::robot_robot, i, j, gap);
        }
        for (int j = 0; j < humans; ++j) {
          consider(ContactClass::robot_human, i, j,
                   (robot_p[i] - human_p[j]).norm() - robot_r[i] - human_r[j]);
        }
        for (int j = 0; j < static_cast<int>(statics.size()); ++j) {
          consider(ContactClass::robot_static, i, j,
                   signed_obstacle_distance(statics[j], robot_p[i]) - robot_r[i]);
        }
      }

      std::set<std::tuple<int, int, int>> found;
      for (const Contact& c : step.contacts) {
        const auto key = std::make_tuple(static_cast<int>(c.kind), c.robot, c.other);
        found.insert(key);
        EXPECT_GE(c.penetration_m, 0.0);
        const auto it = expected.find(key);
        if (it != expected.end()) {
          EXPECT_NEAR(c.penetration_m, -it->second, kPolytopeDepthTol)
              << "depth of class " << std::get<0>(key) << " robot " << c.robot << " other " << c.other;
        }
      }
      for (const auto& [key, gap] : expected) {
        EXPECT_TRUE(found.count(key)) << "missed contact class " << std::get<0>(key) << " robot "
                                      << std::get<1>(key) << " other " << std::get<2>(key)
                                      << " overlapping by " << -gap;
      }
      for (const auto& key : found) {
        EXPECT_TRUE(expected.count(key) || ambiguous.count(key))
            << "false contact class " << std::get<0>(key) << " robot " << std::get<1>(key)
            << " other " << std::get<2>(key);
      }
      ASSERT_EQ(step.robot_clearance_m.size(), static_cast<std::size_t>(robots));
      for (int i = 0; i < robots; ++i) {
        const double got = step.robot_clearance_m[i];
        if (nearest[i] < -1e-6) {
          EXPECT_NEAR(got, nearest[i], kPolytopeDepthTol) << "robot " << i;
        } else if (nearest[i] > range + 1e-6) {
          EXPECT_EQ(got, kInf) << "robot " << i;
        } else if (nearest[i] > 1e-6 && nearest[i] < range - 1e-6) {
          EXPECT_NEAR(got, nearest[i], kClearanceTol) << "robot " << i;
        }
      }
    }
  }
}

}  // namespace

// Bodies of very different sizes: before the depths were computed in closed form, libccd's
// EPA aborted the process on a 1e12 m box beside a 0.3 m robot and never returned on a
// 1e12 m robot beside a box. Every update must end and give the exact depth.
TEST(CollisionWorld, BodiesOfVeryDifferentSizesNeitherAbortNorHang) {
  for (const double huge : {1e4, 1e6, 1e12}) {
    SCOPED_TRACE(huge);
    const double r = 0.3;
    const std::vector<StaticObstacle> statics{
        StaticObstacle::make_box(Vec2(0.0, 0.0), huge, 1.0, 0.0),
        StaticObstacle::make_polygon({Vec2(0.0, 5.0), Vec2(1.0, 5.0), Vec2(0.5, 6.0)}),
        StaticObstacle::make_circle(Vec2(0.0, -10.0), 1.0)};
    // A small robot overlapping the long box by 0.1 m; a huge robot over all three obstacles.
    CollisionWorld world({r, huge}, {}, statics);
    const auto& step = world.update({Vec2(3.0, 0.7), Vec2(0.0, 0.0)}, none());
    std::map<std::pair<int, int>, double> depth;
    for (const Contact& c : step.contacts) {
      if (c.kind == ContactClass::robot_static) depth[std::make_pair(c.robot, c.other)] = c.penetration_m;
    }
    const auto of = [&](int robot, int other) {
      const auto it = depth.find(std::make_pair(robot, other));
      return it == depth.end() ? -1.0 : it->second;  // -1: no contact reported
    };
    EXPECT_NEAR(of(0, 0), 0.1, 1e-9);
    // The huge robot covers every obstacle: its depth is its radius less the signed distance.
    EXPECT_NEAR(of(1, 0), huge + 0.5, 1e-9 * huge);
    EXPECT_GT(of(1, 1), 0.0);
    EXPECT_NEAR(of(1, 2), huge - 9.0, 1e-9 * huge);
  }
}
