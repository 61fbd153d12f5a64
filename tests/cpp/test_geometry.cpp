// Tests of the static obstacle shapes and the 2-D distance queries.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "vofleet/error.hpp"
#include "vofleet/geometry.hpp"

namespace {

using vofleet::ConvexPolygon;
using vofleet::StaticObstacle;
using vofleet::Vec2;
using vofleet_test::kPi;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double signed_area(const std::vector<Vec2>& v) {
  double a = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2& p = v[i];
    const Vec2& q = v[(i + 1) % v.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return a / 2.0;
}

bool same_vertex_set(std::vector<Vec2> a, std::vector<Vec2> b, double eps = 1e-12) {
  if (a.size() != b.size()) return false;
  for (const Vec2& p : a) {
    const auto it = std::find_if(b.begin(), b.end(), [&](const Vec2& q) { return (p - q).norm() <= eps; });
    if (it == b.end()) return false;
    b.erase(it);
  }
  return true;
}

// Every consecutive triple turns left: counter-clockwise and convex.
bool strictly_ccw(const std::vector<Vec2>& v) {
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e0 = v[(i + 1) % n] - v[i];
    const Vec2 e1 = v[(i + 2) % n] - v[(i + 1) % n];
    if (e0.x() * e1.y() - e0.y() * e1.x() <= 0.0) return false;
  }
  return true;
}

void expect_rejected(const std::vector<Vec2>& vertices, const std::string& what) {
  try {
    (void)vofleet::make_convex_polygon(vertices, "statics[3].vertices");
    ADD_FAILURE() << what << ": accepted";
  } catch (const vofleet::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("statics[3].vertices"), std::string::npos)
        << what << ": message '" << e.what() << "' does not name the field";
  }
}

// ---------------------------------------------------------------- make_convex_polygon

TEST(ConvexPolygon, CounterClockwiseInputIsKept) {
  const std::vector<Vec2> square{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const ConvexPolygon p = vofleet::make_convex_polygon(square);
  EXPECT_TRUE(same_vertex_set(p.vertices, square));
  EXPECT_TRUE(strictly_ccw(p.vertices));
  EXPECT_NEAR(signed_area(p.vertices), 1.0, 1e-12);
}

TEST(ConvexPolygon, ClockwiseInputIsNormalisedToCounterClockwise) {
  const std::vector<Vec2> cw_square{{0, 0}, {0, 1}, {1, 1}, {1, 0}};
  ASSERT_LT(signed_area(cw_square), 0.0);
  const ConvexPolygon p = vofleet::make_convex_polygon(cw_square);
  EXPECT_TRUE(same_vertex_set(p.vertices, cw_square));
  EXPECT_TRUE(strictly_ccw(p.vertices));
  EXPECT_NEAR(signed_area(p.vertices), 1.0, 1e-12);

  const std::vector<Vec2> cw_triangle{{0, 0}, {-1, 2}, {3, 1}};
  ASSERT_LT(signed_area(cw_triangle), 0.0);
  const ConvexPolygon t = vofleet::make_convex_polygon(cw_triangle);
  EXPECT_TRUE(same_vertex_set(t.vertices, cw_triangle));
  EXPECT_TRUE(strictly_ccw(t.vertices));
  EXPECT_NEAR(signed_area(t.vertices), -signed_area(cw_triangle), 1e-12);
}

TEST(ConvexPolygon, RandomConvexPolygonsInBothOrientations) {
  std::mt19937 rng(4242u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 500; ++i) {
    SCOPED_TRACE("case " + std::to_string(i));
    // A regular n-gon, stretched, rotated and shifted: an affine image stays strictly convex.
    const int n = 3 + i % 6;
    const double sx = 0.2 + 2.0 * unit(rng);
    const double sy = 0.2 + 2.0 * unit(rng);
    const double yaw = 2.0 * kPi * unit(rng);
    const Vec2 shift{10.0 * unit(rng) - 5.0, 10.0 * unit(rng) - 5.0};
    std::vector<Vec2> v;
    for (int k = 0; k < n; ++k) {
      const double a = 2.0 * kPi * k / n;
      const double x = sx * std::cos(a);
      const double y = sy * std::sin(a);
      v.emplace_back(shift.x() + std::cos(yaw) * x - std::sin(yaw) * y,
                     shift.y() + std::sin(yaw) * x + std::cos(yaw) * y);
    }
    if (i % 2 == 1) std::reverse(v.begin(), v.end());
    const ConvexPolygon p = vofleet::make_convex_polygon(v);
    ASSERT_TRUE(same_vertex_set(p.vertices, v));
    ASSERT_TRUE(strictly_ccw(p.vertices));
  }
}

TEST(ConvexPolygon, RejectsNonConvex) {
  // An arrow head: the vertex (1, 0.5) points inwards.
  expect_rejected({{0, 0}, {2, 0}, {2, 2}, {1, 0.5}, {0, 2}}, "dart");
  expect_rejected({{0, 0}, {2, 2}, {0, 2}, {1, 1.2}}, "concave quad");  // reflex at (1, 1.2)
}

TEST(ConvexPolygon, RejectsSelfIntersecting) {
  // The bow-tie: edges (0,0)-(1,1) and (1,0)-(0,1) cross.
  expect_rejected({{0, 0}, {1, 1}, {1, 0}, {0, 1}}, "bow-tie");
  // A pentagram turns the same way at every vertex but winds twice round its centre.
  std::vector<Vec2> star;
  for (int k = 0; k < 5; ++k) {
    const double a = 2.0 * kPi * (2 * k) / 5.0;
    star.emplace_back(std::cos(a), std::sin(a));
  }
  expect_rejected(star, "pentagram");
}

TEST(ConvexPolygon, RejectsDegenerate) {
  expect_rejected({{0, 0}, {1, 0}, {2, 0}}, "three collinear points");
  expect_rejected({{0, 0}, {1, 1}, {2, 2}, {3, 3}}, "four collinear points");
  // Strictly convex: a vertex in the middle of an edge is degenerate.
  expect_rejected({{0, 0}, {1, 0}, {2, 0}, {2, 2}, {0, 2}}, "vertex on an edge");
  expect_rejected({{0, 0}, {1, 0}, {1, 0}, {0, 1}}, "repeated point");
  expect_rejected({{0, 0}, {1, 0}, {1, 1}, {0, 0}}, "closing point repeated");
  expect_rejected({}, "no vertex");
  expect_rejected({{0, 0}}, "one vertex");
  expect_rejected({{0, 0}, {1, 0}}, "two vertices");
}

TEST(ConvexPolygon, RejectsNonFinite) {
  expect_rejected({{0, 0}, {1, 0}, {kNaN, 1}}, "NaN x");
  expect_rejected({{0, 0}, {1, kInf}, {0, 1}}, "infinite y");
}

TEST(ConvexPolygon, BoxPolygonCorners) {
  // Centre (1, 2), 4 m along a yaw of pi/2 (so along +y), 2 m across.
  const ConvexPolygon b = vofleet::box_polygon(Vec2{1, 2}, 4.0, 2.0, kPi / 2.0);
  EXPECT_TRUE(same_vertex_set(b.vertices, {{0, 0}, {2, 0}, {2, 4}, {0, 4}}, 1e-12));
  EXPECT_TRUE(strictly_ccw(b.vertices));
  const ConvexPolygon a = vofleet::box_polygon(Vec2{0, 0}, 2.0, 1.0, 0.0);
  EXPECT_TRUE(same_vertex_set(a.vertices, {{-1, -0.5}, {1, -0.5}, {1, 0.5}, {-1, 0.5}}, 1e-12));
  EXPECT_TRUE(strictly_ccw(a.vertices));
}

// ---------------------------------------------------------------- distances

TEST(GeometryDistance, PointSegment) {
  EXPECT_NEAR(vofleet::point_segment_distance({0, 1}, {-1, 0}, {1, 0}), 1.0, 1e-12);  // above
  EXPECT_NEAR(vofleet::point_segment_distance({3, 4}, {0, 0}, {1, 0}), std::sqrt(20.0), 1e-12);  // past b
  EXPECT_NEAR(vofleet::point_segment_distance({-3, -4}, {0, 0}, {1, 0}), 5.0, 1e-12);  // before a
  EXPECT_NEAR(vofleet::point_segment_distance({0.5, 0}, {0, 0}, {1, 0}), 0.0, 1e-12);  // on it
  EXPECT_NEAR(vofleet::point_segment_distance({1, 1}, {0, 0}, {2, 2}), 0.0, 1e-12);    // on a diagonal
  EXPECT_NEAR(vofleet::point_segment_distance({0, 2}, {0, 0}, {2, 2}), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(vofleet::point_segment_distance({4, 5}, {1, 1}, {1, 1}), 5.0, 1e-12);  // degenerate
}

TEST(GeometryDistance, SegmentSegment) {
  // Crossing.
  EXPECT_NEAR(vofleet::segment_segment_distance({0, 0}, {2, 2}, {0, 2}, {2, 0}), 0.0, 1e-12);
  // Parallel, 1 m apart.
  EXPECT_NEAR(vofleet::segment_segment_distance({0, 0}, {1, 0}, {0, 1}, {1, 1}), 1.0, 1e-12);
  // Skew, closest between the end points (1, 0) and (2, 1).
  EXPECT_NEAR(vofleet::segment_segment_distance({0, 0}, {1, 0}, {2, 1}, {3, 5}), std::sqrt(2.0), 1e-12);
  // T: the end (1, 0.5) is 0.5 above the middle of the other.
  EXPECT_NEAR(vofleet::segment_segment_distance({0, 0}, {2, 0}, {1, 0.5}, {1, 3}), 0.5, 1e-12);
  // Collinear and disjoint: a gap of 2.
  EXPECT_NEAR(vofleet::segment_segment_distance({0, 0}, {1, 0}, {3, 0}, {4, 0}), 2.0, 1e-12);
  // Collinear and overlapping.
  EXPECT_NEAR(vofleet::segment_segment_distance({0, 0}, {2, 0}, {1, 0}, {4, 0}), 0.0, 1e-12);
  // Touching at an end.
  EXPECT_NEAR(vofleet::segment_segment_distance({0, 0}, {1, 0}, {1, 0}, {1, 5}), 0.0, 1e-12);
  // Symmetric in its arguments.
  EXPECT_NEAR(vofleet::segment_segment_distance({2, 1}, {3, 5}, {0, 0}, {1, 0}), std::sqrt(2.0), 1e-12);
  // Both degenerate.
  EXPECT_NEAR(vofleet::segment_segment_distance({0, 0}, {0, 0}, {3, 4}, {3, 4}), 5.0, 1e-12);
}

TEST(GeometryDistance, SegmentSegmentAgainstBruteForce) {
  std::mt19937 rng(77u);
  std::uniform_real_distribution<double> c(-3.0, 3.0);
  for (int i = 0; i < 2000; ++i) {
    const Vec2 a0{c(rng), c(rng)}, a1{c(rng), c(rng)}, b0{c(rng), c(rng)}, b1{c(rng), c(rng)};
    // Brute force: the least over a fine sampling of one segment against the other, or 0
    // when they cross (a sign change of the orientation tests).
    auto orient = [](const Vec2& p, const Vec2& q, const Vec2& r) {
      return (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
    };
    const bool cross = orient(a0, a1, b0) * orient(a0, a1, b1) < 0.0 &&
                       orient(b0, b1, a0) * orient(b0, b1, a1) < 0.0;
    double brute = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 2000; ++k) {
      const double u = k / 2000.0;
      brute = std::min(brute, vofleet_test::seg_distance(a0 + u * (a1 - a0), b0, b1));
      brute = std::min(brute, vofleet_test::seg_distance(b0 + u * (b1 - b0), a0, a1));
    }
    if (cross) brute = 0.0;
    const double got = vofleet::segment_segment_distance(a0, a1, b0, b1);
    ASSERT_LE(got, brute + 1e-9) << "case " << i;
    ASSERT_GE(got, brute - 1e-2) << "case " << i;  // the sampling overestimates by < 1e-2
    ASSERT_GE(got, 0.0) << "case " << i;
  }
}

TEST(GeometryDistance, PolygonQueries) {
  const ConvexPolygon sq = vofleet::make_convex_polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_TRUE(vofleet::polygon_contains(sq, {0.5, 0.5}));
  EXPECT_TRUE(vofleet::polygon_contains(sq, {1.0, 0.5}));  // on the boundary
  EXPECT_TRUE(vofleet::polygon_contains(sq, {0.0, 0.0}));  // a corner
  EXPECT_FALSE(vofleet::polygon_contains(sq, {1.01, 0.5}));
  EXPECT_FALSE(vofleet::polygon_contains(sq, {-0.5, -0.5}));

  EXPECT_NEAR(vofleet::point_polygon_distance(sq, {0.5, 0.5}), 0.0, 1e-12);
  EXPECT_NEAR(vofleet::point_polygon_distance(sq, {0.5, -1.0}), 1.0, 1e-12);
  EXPECT_NEAR(vofleet::point_polygon_distance(sq, {2.0, 2.0}), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(vofleet::point_polygon_distance(sq, {-3.0, 0.5}), 3.0, 1e-12);

  // Segment beside the square: 1 m from the edge x = 1.
  EXPECT_NEAR(vofleet::segment_polygon_distance(sq, {2, 0.5}, {3, 0.5}), 1.0, 1e-12);
  // Segment through it.
  EXPECT_NEAR(vofleet::segment_polygon_distance(sq, {-1, 0.5}, {2, 0.5}), 0.0, 1e-12);
  // Segment entirely inside it.
  EXPECT_NEAR(vofleet::segment_polygon_distance(sq, {0.2, 0.2}, {0.8, 0.7}), 0.0, 1e-12);
  // Segment with one end inside.
  EXPECT_NEAR(vofleet::segment_polygon_distance(sq, {0.5, 0.5}, {5, 5}), 0.0, 1e-12);
  // Segment on the line x + y = 3 passes the corner (1, 1) at 1 / sqrt(2).
  EXPECT_NEAR(vofleet::segment_polygon_distance(sq, {3, 0}, {0, 3}), 1.0 / std::sqrt(2.0), 1e-12);
  // Segment whose end is nearest: (1, 3)-(1, 5) is 2 above the top edge.
  EXPECT_NEAR(vofleet::segment_polygon_distance(sq, {0.5, 3}, {0.5, 5}), 2.0, 1e-12);
  // Segment over the top, parallel to it at 0.25.
  EXPECT_NEAR(vofleet::segment_polygon_distance(sq, {-2, 1.25}, {3, 1.25}), 0.25, 1e-12);

  // A triangle, hand-computed: (0,0), (4,0), (0,3); the point (4, 3) is 12/5 from the
  // hypotenuse 3x + 4y = 12.
  const ConvexPolygon tri = vofleet::make_convex_polygon({{0, 0}, {4, 0}, {0, 3}});
  EXPECT_NEAR(vofleet::point_polygon_distance(tri, {4, 3}), 12.0 / 5.0, 1e-12);
  EXPECT_FALSE(vofleet::polygon_contains(tri, {2.5, 1.5}));
  EXPECT_TRUE(vofleet::polygon_contains(tri, {1.0, 1.0}));
}

TEST(GeometryDistance, PointObstacle) {
  const StaticObstacle circle = StaticObstacle::make_circle(Vec2{0, 0}, 1.0, "c");
  EXPECT_EQ(circle.kind, StaticObstacle::Kind::circle);
  EXPECT_EQ(circle.name, "c");
  EXPECT_NEAR(vofleet::point_obstacle_distance(circle, {3, 4}), 4.0, 1e-12);
  EXPECT_NEAR(vofleet::point_obstacle_distance(circle, {0.2, 0.1}), 0.0, 1e-12);

  const StaticObstacle box = StaticObstacle::make_box(Vec2{1, 2}, 4.0, 2.0, kPi / 2.0, "b");
  EXPECT_EQ(box.kind, StaticObstacle::Kind::box);
  EXPECT_TRUE(same_vertex_set(box.polygon.vertices, {{0, 0}, {2, 0}, {2, 4}, {0, 4}}, 1e-12));
  EXPECT_NEAR(vofleet::point_obstacle_distance(box, {1, 2}), 0.0, 1e-12);
  EXPECT_NEAR(vofleet::point_obstacle_distance(box, {1, 6}), 2.0, 1e-12);
  EXPECT_NEAR(vofleet::point_obstacle_distance(box, {5, 2}), 3.0, 1e-12);
  EXPECT_NEAR(vofleet::point_obstacle_distance(box, {5, 8}), 5.0, 1e-12);  // corner (2, 4)

  const StaticObstacle poly = StaticObstacle::make_polygon({{0, 0}, {0, 3}, {4, 0}}, "p");  // clockwise
  EXPECT_EQ(poly.kind, StaticObstacle::Kind::polygon);
  EXPECT_TRUE(strictly_ccw(poly.polygon.vertices));
  EXPECT_NEAR(vofleet::point_obstacle_distance(poly, {4, 3}), 12.0 / 5.0, 1e-12);
  EXPECT_NEAR(vofleet::point_obstacle_distance(poly, {-1, -1}), std::sqrt(2.0), 1e-12);
}

TEST(GeometryDistance, ObstacleDistanceAgainstIndependentCheck) {
  std::mt19937 rng(3u);
  std::uniform_real_distribution<double> c(-4.0, 4.0);
  std::uniform_real_distribution<double> size(0.2, 3.0);
  std::uniform_real_distribution<double> ang(-kPi, kPi);
  for (int i = 0; i < 500; ++i) {
    const StaticObstacle box =
        StaticObstacle::make_box(Vec2{c(rng), c(rng)}, size(rng), size(rng), ang(rng));
    for (int k = 0; k < 10; ++k) {
      const Vec2 p{c(rng), c(rng)};
      ASSERT_NEAR(vofleet::point_obstacle_distance(box, p), vofleet_test::obstacle_distance(box, p), 1e-9)
          << "case " << i << "." << k;
      ASSERT_NEAR(vofleet::point_polygon_distance(box.polygon, p), vofleet_test::obstacle_distance(box, p),
                  1e-9)
          << "case " << i << "." << k;
    }
  }
}

// first_time_within against a dense walk along the path: the first of 4001 points closer than
// the limit is at most one step after the time it gives, never before it; the point at that time
// is on the grown shape's boundary (or the start, already within); a path no point of which comes
// that close gets +inf, or a time at which it only grazes the grown shape.
TEST(GeometryDistance, FirstTimeWithinAgainstAWalkAlongThePath) {
  std::mt19937 rng(11u);
  std::uniform_real_distribution<double> c(-4.0, 4.0), size(0.2, 3.0), ang(-kPi, kPi), speed(0.0, 3.0),
      limit_of(0.02, 1.0), span_of(0.1, 3.0);
  constexpr int points = 4000;
  int entered = 0, started_within = 0, never = 0;
  for (int i = 0; i < 3000; ++i) {
    const StaticObstacle o = i % 3 == 0 ? StaticObstacle::make_circle(Vec2{c(rng), c(rng)}, 0.5 * size(rng))
                                        : StaticObstacle::make_box(Vec2{c(rng), c(rng)}, size(rng), size(rng), ang(rng));
    const Vec2 a{c(rng), c(rng)};
    // Two paths in three aimed near the obstacle, so that many enter it.
    const Vec2 to = o.kind == StaticObstacle::Kind::circle ? o.circle.center - a : o.box_center - a;
    const double heading = i % 3 == 2 ? ang(rng) : std::atan2(to.y(), to.x()) + 0.3 * ang(rng) / kPi;
    const double limit = limit_of(rng), span = span_of(rng);
    const Vec2 v = speed(rng) * Vec2{std::cos(heading), std::sin(heading)};
    const double t = vofleet::first_time_within(o, a, v, limit, span);
    SCOPED_TRACE("case " + std::to_string(i));
    int first_index = -1;
    for (int k = 0; k <= points && first_index < 0; ++k) {
      if (vofleet::point_obstacle_distance(o, a + v * (span * k / points)) < limit) first_index = k;
    }
    if (first_index == 0) {
      ++started_within;
      ASSERT_EQ(t, 0.0);
      continue;
    }
    if (first_index < 0) {
      ++never;
      if (std::isfinite(t)) {  // grazing between two points of the walk
        ASSERT_NEAR(vofleet::point_obstacle_distance(o, a + v * t), limit, 1e-6);
      }
      continue;
    }
    ++entered;
    const double walked = span * first_index / points, step = span / points;
    ASSERT_TRUE(std::isfinite(t));
    ASSERT_LE(t, walked + 1e-12);
    ASSERT_GE(t, walked - step - 1e-12);
    ASSERT_NEAR(vofleet::point_obstacle_distance(o, a + v * t), limit, 1e-9);
  }
  // The draws exercise all three answers.
  EXPECT_GT(entered, 300);
  EXPECT_GT(started_within, 100);
  EXPECT_GT(never, 300);
  // A limit that is not > 0 is never come within (a distance is >= 0).
  const StaticObstacle box = StaticObstacle::make_box(Vec2{0, 0}, 1.0, 1.0, 0.0);
  EXPECT_TRUE(std::isinf(vofleet::first_time_within(box, Vec2{-3, 0}, Vec2{1, 0}, 0.0, 10.0)));
  EXPECT_TRUE(std::isinf(vofleet::first_time_within(box, Vec2{0, 0}, Vec2{1, 0}, -1e-9, 10.0)));
  // Head on at a box's face: the face at x = -0.5 grown by 0.25 is reached after 2.25 m.
  EXPECT_NEAR(vofleet::first_time_within(box, Vec2{-3, 0}, Vec2{1, 0}, 0.25, 10.0), 2.25, 1e-12);
  EXPECT_TRUE(std::isinf(vofleet::first_time_within(box, Vec2{-3, 0}, Vec2{1, 0}, 0.25, 2.0)));
  // Past a corner: the corner's disc decides.
  EXPECT_NEAR(vofleet::first_time_within(box, Vec2{-3, 0.7}, Vec2{1, 0}, 0.25, 10.0),
              2.5 - std::sqrt(0.25 * 0.25 - 0.2 * 0.2), 1e-12);
}

// circle_entry_time, which the times to contact with discs and with static obstacles share:
// each case of its contract, and against a walk along the relative motion.
TEST(GeometryDistance, CircleEntryTimeKeepsItsContract) {
  constexpr double never = std::numeric_limits<double>::infinity();
  // From 3 m away, closing at 1 m/s on a circle of radius 1: enters after 2 s, not within 1.5 s.
  EXPECT_NEAR(vofleet::circle_entry_time(Vec2{3, 0}, Vec2{1, 0}, 1.0, 5.0), 2.0, 1e-12);
  EXPECT_EQ(vofleet::circle_entry_time(Vec2{3, 0}, Vec2{1, 0}, 1.0, 1.5), never);
  // Moving away, standing, or passing by outside: never.
  EXPECT_EQ(vofleet::circle_entry_time(Vec2{3, 0}, Vec2{-1, 0}, 1.0, 5.0), never);
  EXPECT_EQ(vofleet::circle_entry_time(Vec2{3, 0}, Vec2{0, 0}, 1.0, 5.0), never);
  EXPECT_EQ(vofleet::circle_entry_time(Vec2{3, 2}, Vec2{1, 0}, 1.0, 10.0), never);
  // Grazing (passing at exactly r) is not entering; passing a hair inside is.
  EXPECT_EQ(vofleet::circle_entry_time(Vec2{3, 1}, Vec2{1, 0}, 1.0, 10.0), never);
  EXPECT_NEAR(vofleet::circle_entry_time(Vec2{3, 1 - 1e-6}, Vec2{1, 0}, 1.0, 10.0), 3.0, 2e-3);
  // Inside already: 0 while approaching the centre, never while not.
  EXPECT_EQ(vofleet::circle_entry_time(Vec2{0.5, 0}, Vec2{1, 0}, 1.0, 5.0), 0.0);
  EXPECT_EQ(vofleet::circle_entry_time(Vec2{0.5, 0}, Vec2{-1, 0}, 1.0, 5.0), never);
  EXPECT_EQ(vofleet::circle_entry_time(Vec2{0.5, 0}, Vec2{0, 0}, 1.0, 5.0), never);
  // On the circle and approaching: 0.
  EXPECT_EQ(vofleet::circle_entry_time(Vec2{1, 0}, Vec2{1, 0}, 1.0, 5.0), 0.0);
  // Against a walk of 4001 points: the first point inside is at most one step after the time.
  std::mt19937 rng(5u);
  std::uniform_real_distribution<double> c(-4.0, 4.0), r_of(0.1, 2.0), span_of(0.1, 4.0);
  int entered = 0, inside = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec2 p{c(rng), c(rng)}, u{c(rng), c(rng)};
    const double r = r_of(rng), span = span_of(rng);
    const double t = vofleet::circle_entry_time(p, u, r, span);
    SCOPED_TRACE("case " + std::to_string(i));
    int first = -1;
    for (int k = 0; k <= 4000 && first < 0; ++k) {
      if ((p - u * (span * k / 4000)).norm() < r) first = k;
    }
    if (first == 0) {
      // Inside at the start: 0 when approaching, else never.
      ++inside;
      ASSERT_EQ(t, p.dot(u) > 0.0 ? 0.0 : never);
    } else if (first < 0) {
      if (std::isfinite(t)) {  // entered between two points of the walk
        ASSERT_NEAR((p - u * t).norm(), r, 1e-6);
      }
    } else {
      ++entered;
      ASSERT_LE(t, span * first / 4000 + 1e-12);
      ASSERT_GE(t, span * (first - 1) / 4000 - 1e-12);
      ASSERT_NEAR((p - u * t).norm(), r, 1e-9);
    }
  }
  // The draws exercise both finite answers.
  EXPECT_GT(entered, 100);
  EXPECT_GT(inside, 50);
}

TEST(StaticObstacleValidate, RejectsBadShapes) {
  StaticObstacle c = StaticObstacle::make_circle(Vec2{0, 0}, 1.0);
  EXPECT_NO_THROW(c.validate());
  c.circle.radius_m = -1.0;
  EXPECT_THROW(c.validate("statics[0]"), vofleet::ConfigError);
  try {
    c.validate("statics[0]");
  } catch (const vofleet::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("statics[0]"), std::string::npos) << e.what();
  }
  c.circle.radius_m = 1.0;
  c.circle.center = Vec2{kNaN, 0.0};
  EXPECT_THROW(c.validate(), vofleet::ConfigError);

  StaticObstacle b = StaticObstacle::make_box(Vec2{0, 0}, 1.0, 1.0);
  EXPECT_NO_THROW(b.validate());
  b.box_length_m = 0.0;
  EXPECT_THROW(b.validate(), vofleet::ConfigError);

  EXPECT_THROW((void)StaticObstacle::make_polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), vofleet::ConfigError);
}

}  // namespace

// EdgeBound's bound never exceeds the distance it bounds, on random boxes, pentagons and
// segments; it equals it when the segment's near end faces an edge's interior (a robot beside a
// wall), so that the planner's tests mostly need no distance; it is -inf for a circle.
TEST(GeometryDistance, EdgeBoundIsALowerBoundThatIsTightBesideAnEdge) {
  std::mt19937 rng(5u);
  std::uniform_real_distribution<double> c(-4.0, 4.0), size(0.2, 3.0), ang(-kPi, kPi), unit(0.0, 1.0);
  int tight = 0, touching = 0;
  for (int i = 0; i < 5000; ++i) {
    StaticObstacle o;
    if (i % 2 == 0) {
      o = StaticObstacle::make_box(Vec2{c(rng), c(rng)}, size(rng), size(rng), ang(rng));
    } else {
      const Vec2 centre{c(rng), c(rng)};
      const double r = size(rng), turn = ang(rng);
      std::vector<Vec2> pentagon;
      for (int k = 0; k < 5; ++k) {
        const double t = turn + 2.0 * kPi * k / 5.0;
        pentagon.push_back(centre + r * Vec2{std::cos(t), std::sin(t)});
      }
      o = StaticObstacle::make_polygon(pentagon);
    }
    const vofleet::EdgeBound bound(o);
    ASSERT_EQ(bound.edge_count, o.polygon.vertices.size());
    const Vec2 a{c(rng), c(rng)}, b{c(rng), c(rng)};
    const double dist = vofleet::segment_polygon_distance(o.polygon, a, b);
    const double lower = bound.segment_distance_bound(a, b);
    SCOPED_TRACE("case " + std::to_string(i));
    ASSERT_LE(lower, dist + 1e-12);
    if (dist == 0.0) {
      ++touching;
      ASSERT_LE(lower, 1e-12);
    }
    // A segment along an edge, at a height above it, within the edge's length: tight.
    const std::size_t e = static_cast<std::size_t>(i) % o.polygon.vertices.size();
    const Vec2 e0 = o.polygon.vertices[e], e1 = o.polygon.vertices[(e + 1) % o.polygon.vertices.size()];
    const Vec2 normal(bound.nx[e], bound.ny[e]);
    const double height = 0.05 + unit(rng);
    const Vec2 p0 = e0 + (e1 - e0) * (0.2 + 0.6 * unit(rng)) + height * normal;
    const Vec2 p1 = p0 + height * unit(rng) * normal + 0.1 * unit(rng) * (e1 - e0);
    const double along = vofleet::segment_polygon_distance(o.polygon, p0, p1);
    if (std::abs(along - height) < 1e-12) {
      ++tight;
      ASSERT_NEAR(bound.segment_distance_bound(p0, p1), height, 1e-12);
    }
  }
  EXPECT_GT(touching, 500);
  EXPECT_GT(tight, 2000);
  const StaticObstacle circle = StaticObstacle::make_circle(Vec2{0, 0}, 1.0);
  EXPECT_EQ(vofleet::EdgeBound(circle).edge_count, 0u);
  EXPECT_TRUE(std::isinf(vofleet::EdgeBound(circle).segment_distance_bound(Vec2{3, 0}, Vec2{4, 0})));
}
