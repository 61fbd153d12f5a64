// The velocity obstacle test itself (vo_cones.hpp): worked cases, agreement with the sampled
// relative motion, and the drawn shape of a cone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "test_support.hpp"
#include "vofleet/vo_cones.hpp"

namespace {

using vofleet::Vec2;
using vofleet_test::kPi;

// ---------------------------------------------------------------- (g) the cone test itself

TEST(InTruncatedCone, HandWorkedCases) {
  using vofleet::in_truncated_cone;
  // Head on: the obstacle 5 m ahead, closing at 1 m/s, combined radius 1: contact at t = 4.
  EXPECT_TRUE(in_truncated_cone(Vec2{5, 0}, Vec2{1, 0}, 1.0, 10.0));
  EXPECT_TRUE(in_truncated_cone(Vec2{5, 0}, Vec2{1, 0}, 1.0, 4.5));
  // The same beyond the horizon: at t = 3 still 2 m apart.
  EXPECT_FALSE(in_truncated_cone(Vec2{5, 0}, Vec2{1, 0}, 1.0, 3.0));
  EXPECT_FALSE(in_truncated_cone(Vec2{5, 0}, Vec2{1, 0}, 1.0, 3.9));
  // Passing wide: closest approach 2 m > 1.
  EXPECT_FALSE(in_truncated_cone(Vec2{5, 2}, Vec2{1, 0}, 1.0, 10.0));
  // Passing narrow: closest approach 0.5 m < 1, at t = 5.
  EXPECT_TRUE(in_truncated_cone(Vec2{5, 0.5}, Vec2{1, 0}, 1.0, 10.0));
  // Just outside and just inside the cone's edge.
  EXPECT_FALSE(in_truncated_cone(Vec2{5, 1.001}, Vec2{1, 0}, 1.0, 10.0));
  EXPECT_TRUE(in_truncated_cone(Vec2{5, 0.999}, Vec2{1, 0}, 1.0, 10.0));
  // Moving away, and an obstacle behind.
  EXPECT_FALSE(in_truncated_cone(Vec2{5, 0}, Vec2{-1, 0}, 1.0, 10.0));
  EXPECT_FALSE(in_truncated_cone(Vec2{-5, 0}, Vec2{1, 0}, 1.0, 10.0));
  // No relative motion, apart.
  EXPECT_FALSE(in_truncated_cone(Vec2{5, 0}, Vec2{0, 0}, 1.0, 10.0));
  // The closest approach happens after the horizon but contact begins within it:
  // p(t) = (3, 0.5) - (1, 0) t enters the disc of radius 1 at t = 3 - sqrt(0.75) = 2.13.
  EXPECT_TRUE(in_truncated_cone(Vec2{3, 0.5}, Vec2{1, 0}, 1.0, 2.5));
  EXPECT_FALSE(in_truncated_cone(Vec2{3, 0.5}, Vec2{1, 0}, 1.0, 2.0));
  // A diagonal: obstacle at (3, 4) (5 m), velocity (0.6, 0.8) straight at it: contact at t = 4.
  EXPECT_TRUE(in_truncated_cone(Vec2{3, 4}, Vec2{0.6, 0.8}, 1.0, 4.2));
  EXPECT_FALSE(in_truncated_cone(Vec2{3, 4}, Vec2{0.6, 0.8}, 1.0, 3.8));
  // Already overlapping: inside only when the velocity brings them closer.
  EXPECT_FALSE(in_truncated_cone(Vec2{0.5, 0}, Vec2{-1, 0}, 1.0, 3.0));  // separating
  EXPECT_FALSE(in_truncated_cone(Vec2{0.5, 0}, Vec2{-1, 0.2}, 1.0, 3.0));  // separating at an angle
  EXPECT_TRUE(in_truncated_cone(Vec2{0.5, 0}, Vec2{1, 0}, 1.0, 3.0));    // closing
  EXPECT_TRUE(in_truncated_cone(Vec2{0.5, 0}, Vec2{0.5, 0.3}, 1.0, 3.0));  // closing at an angle
}

TEST(InTruncatedCone, AgreesWithSampledRelativeMotion) {
  // For pairs not overlapping at t = 0, the definition itself sampled finely.
  std::mt19937 rng(8u);
  std::uniform_real_distribution<double> pos(-6.0, 6.0);
  std::uniform_real_distribution<double> vel(-2.0, 2.0);
  std::uniform_real_distribution<double> rad(0.2, 1.5);
  std::uniform_real_distribution<double> hor(0.5, 5.0);
  int inside = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vec2 p{pos(rng), pos(rng)};
    const Vec2 v{vel(rng), vel(rng)};
    const double r = rad(rng);
    const double tau = hor(rng);
    if (p.norm() <= r) continue;
    // Closest approach of p - v t over [0, tau], in closed form.
    const double vv = v.squaredNorm();
    const double t_star = vv > 0.0 ? std::clamp(p.dot(v) / vv, 0.0, tau) : 0.0;
    const double closest = (p - v * t_star).norm();
    if (std::abs(closest - r) < 1e-6) continue;  // too close to the edge to call
    const bool expected = closest < r;
    inside += expected ? 1 : 0;
    ASSERT_EQ(vofleet::in_truncated_cone(p, v, r, tau), expected)
        << "case " << i << " p (" << p.x() << ", " << p.y() << ") v (" << v.x() << ", " << v.y() << ") r " << r
        << " tau " << tau << " closest " << closest;
  }
  EXPECT_GT(inside, 100);
}

TEST(TruncatedConeShape, ApexCapAndTangentLegs) {
  // Obstacle 5 m along +x, combined radius 1, horizon 2 s, moving at (0.3, -0.2): apex at its
  // velocity, cap centred at v_B + p / tau = (2.8, -0.2) with radius r / tau = 0.5, legs at
  // asin(r / |p|) = asin(0.2) either side of p, tangent to the cap.
  const Vec2 p{5.0, 0.0};
  const Vec2 vb{0.3, -0.2};
  const vofleet::VoCone cone = vofleet::truncated_cone(p, vb, 1.0, 2.0);
  EXPECT_FALSE(cone.overlapping);
  EXPECT_NEAR((cone.apex - vb).norm(), 0.0, 1e-12);
  EXPECT_NEAR((cone.cap_center - Vec2{2.8, -0.2}).norm(), 0.0, 1e-12);
  EXPECT_NEAR(cone.cap_radius, 0.5, 1e-12);
  const double half = std::asin(0.2);
  EXPECT_NEAR((cone.left - Vec2{std::cos(half), std::sin(half)}).norm(), 0.0, 1e-12);
  EXPECT_NEAR((cone.right - Vec2{std::cos(half), -std::sin(half)}).norm(), 0.0, 1e-12);
  // Tangent: the cap centre is cap_radius from each leg's line.
  for (const Vec2& leg : {cone.left, cone.right}) {
    const Vec2 d = cone.cap_center - cone.apex;
    EXPECT_NEAR(std::abs(leg.x() * d.y() - leg.y() * d.x()), cone.cap_radius, 1e-12);
  }
  // A rotated case agrees with in_truncated_cone: just inside either leg, beyond the cap, is in
  // the cone; just outside is not.
  std::mt19937 rng(12u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    const double a = 2.0 * kPi * unit(rng);
    const double dist = 2.0 + 4.0 * unit(rng);
    const double r = 0.3 + 1.2 * unit(rng);
    const double tau = 1.0 + 3.0 * unit(rng);
    const Vec2 rel{dist * std::cos(a), dist * std::sin(a)};
    const Vec2 vel{unit(rng) - 0.5, unit(rng) - 0.5};
    const vofleet::VoCone c = vofleet::truncated_cone(rel, vel, r, tau);
    ASSERT_FALSE(c.overlapping) << "case " << i;
    const Vec2 axis = rel.normalized();
    for (const Vec2& leg : {c.left, c.right}) {
      ASSERT_NEAR(leg.norm(), 1.0, 1e-12) << "case " << i;
      ASSERT_NEAR(leg.dot(axis), std::sqrt(1.0 - (r / dist) * (r / dist)), 1e-9) << "case " << i;
      // Points on the leg, well beyond the cap (speed 2 |p| / tau), nudged in and out.
      const Vec2 on_leg = leg * (2.0 * dist / tau);
      const Vec2 inward = (axis - leg * leg.dot(axis)).normalized();
      ASSERT_TRUE(vofleet::in_truncated_cone(rel, on_leg + 1e-6 * inward, r, tau)) << "case " << i;
      ASSERT_FALSE(vofleet::in_truncated_cone(rel, on_leg - 1e-6 * inward, r, tau)) << "case " << i;
    }
  }
  // Overlapping pair: flagged.
  EXPECT_TRUE(vofleet::truncated_cone(Vec2{0.5, 0.0}, Vec2{0, 0}, 1.0, 2.0).overlapping);
}

}  // namespace
