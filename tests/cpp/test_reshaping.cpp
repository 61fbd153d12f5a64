// Formation shapes (geometry of each), the corridor measurement against hand-computed cases,
// the crossing-free slot assignment on seeded random cases, and the reshaping with its
// hysteresis and hold time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "vofleet/error.hpp"
#include "vofleet/formation_shapes.hpp"
#include "vofleet/reshaping.hpp"
#include "vofleet/sim/simulation.hpp"

namespace {

using namespace vofleet;
using vofleet_test::kPi;

// Orientation and proper crossing, written here from their definitions.
double cross(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}
bool segments_cross(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const double d1 = cross(a0, a1, b0), d2 = cross(a0, a1, b1);
  const double d3 = cross(b0, b1, a0), d4 = cross(b0, b1, a1);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

void expect_slots(const std::vector<SlotOffset>& got, const std::vector<SlotOffset>& want, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_NEAR(got[k].forward_m, want[k].forward_m, 1e-12) << what << " slot " << k;
    EXPECT_NEAR(got[k].left_m, want[k].left_m, 1e-12) << what << " slot " << k;
  }
}

/// Least distance between any two robots of the shape, the leader at (0, 0) included.
double min_separation(const std::vector<SlotOffset>& slots) {
  std::vector<Vec2> p{Vec2::Zero()};
  for (const SlotOffset& s : slots) p.emplace_back(s.forward_m, s.left_m);
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) best = std::min(best, (p[i] - p[j]).norm());
  return best;
}

TEST(FormationShapes, LineAbreastAlternatesRightAndLeft) {
  expect_slots(line_formation(5, 1.2), {{0, -1.2}, {0, 1.2}, {0, -2.4}, {0, 2.4}, {0, -3.6}}, "line of 5");
  EXPECT_TRUE(line_formation(0, 1.0).empty());
}

TEST(FormationShapes, ColumnIsStraightBehind) {
  expect_slots(column_formation(4, 0.9), {{-0.9, 0}, {-1.8, 0}, {-2.7, 0}, {-3.6, 0}}, "column of 4");
}

TEST(FormationShapes, WedgeIsATriangularLatticeFilledOutsideIn) {
  const double s = 1.0, r = std::sqrt(3.0) / 2.0;
  // Row 1: right, left; row 2: right-most, left-most, centre; row 3 begins at its outside.
  expect_slots(wedge_formation(6, s), {{-r, -0.5}, {-r, 0.5}, {-2 * r, -1}, {-2 * r, 1}, {-2 * r, 0},
                                       {-3 * r, -1.5}},
               "wedge of 6");
  for (std::size_t n = 1; n <= 15; ++n) {
    const std::vector<SlotOffset> w = wedge_formation(n, 0.8);
    EXPECT_NEAR(min_separation(w), 0.8, 1e-12) << "wedge of " << n << ": neighbours one spacing apart";
    // Inside the wedge: |left| <= depth / sqrt(3) (the 30 deg half-angle).
    for (const SlotOffset& o : w) EXPECT_LE(std::abs(o.left_m), -o.forward_m / std::sqrt(3.0) + 1e-12);
  }
}

TEST(FormationShapes, DiamondChainsSquaresTurnedFortyFiveDegrees) {
  const double h = 1.0 / std::sqrt(2.0);
  expect_slots(diamond_formation(5, 1.0), {{-h, -h}, {-h, h}, {-2 * h, 0}, {-3 * h, -h}, {-3 * h, h}},
               "diamond of 5");
  // Three followers: the four corners of a square of side `spacing`.
  const std::vector<SlotOffset> d = diamond_formation(3, 2.0);
  const Vec2 leader(0, 0), right(d[0].forward_m, d[0].left_m), left(d[1].forward_m, d[1].left_m),
      tail(d[2].forward_m, d[2].left_m);
  for (const auto& [a, b] : {std::pair{leader, right}, {leader, left}, {right, tail}, {left, tail}}) {
    EXPECT_NEAR((a - b).norm(), 2.0, 1e-12);
  }
  EXPECT_NEAR((right - left).norm(), 2.0 * std::sqrt(2.0), 1e-12);
}

TEST(FormationShapes, ShapeSlotsDispatchAndCheckOffsets) {
  FormationShape v;  // defaults: a V, d = 1.5, phi = 30 deg
  expect_slots(shape_slots(v, 3), v_formation(3, 1.5, kPi / 6), "default V");
  FormationShape custom;
  custom.kind = ShapeKind::offsets;
  custom.offsets = {{-1, 0.5}, {-2, -0.5}};
  expect_slots(shape_slots(custom, 2), custom.offsets, "offsets");
  try {
    shape_slots(custom, 3, "formations[0].shapes[1]");
    ADD_FAILURE() << "two offsets accepted for three followers";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "formations[0].shapes[1].offsets");
  }
  custom.offsets = {{-1, 0.5}, {-1, 0.5}};
  EXPECT_THROW(shape_slots(custom, 2), ConfigError);
  custom.offsets = {{0, 0}, {-1, 0.5}};
  EXPECT_THROW(shape_slots(custom, 2), ConfigError);
  FormationShape bad;
  bad.kind = ShapeKind::column;
  bad.spacing_m = 0.0;
  try {
    shape_slots(bad, 2, "s");
    ADD_FAILURE() << "spacing 0 accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "s.spacing_m");
  }
}

TEST(FormationShapes, WidthIsTheLateralExtentWithTheLeader) {
  EXPECT_DOUBLE_EQ(shape_width_m(column_formation(4, 1.0)), 0.0);
  EXPECT_DOUBLE_EQ(shape_width_m(line_formation(3, 1.0)), 3.0);  // -2 .. +1
  EXPECT_NEAR(shape_width_m(v_formation(4, 1.5, kPi / 6)), 3.0, 1e-12);  // +-2 d sin 30
  EXPECT_DOUBLE_EQ(shape_width_m({{-1, 0.4}, {-2, 0.9}}), 0.9);  // all on the left: from the leader
}

// ---- the corridor -------------------------------------------------------------------------

TEST(Corridor, DoorwayBetweenTwoBoxes) {
  // A wall across x = 3 (0.2 thick) with a gap from y = -0.6 to y = 0.8.
  const std::vector<StaticObstacle> wall{StaticObstacle::make_box({3.0, 3.4}, 0.2, 5.2),
                                         StaticObstacle::make_box({3.0, -3.3}, 0.2, 5.4)};
  Corridor c = measure_corridor({0, 0, 0}, 1.0, 4.0, 5.0, wall.data(), wall.size());
  EXPECT_NEAR(c.left_m, 0.8, 1e-12);
  EXPECT_NEAR(c.right_m, 0.6, 1e-12);
  EXPECT_NEAR(c.width_m(), 1.4, 1e-12);
  // Not yet in the band (the wall 3 m ahead, the band 2.8 m): free up to the range.
  c = measure_corridor({0, 0, 0}, 1.0, 2.8, 5.0, wall.data(), wall.size());
  EXPECT_DOUBLE_EQ(c.left_m, 5.0);
  EXPECT_DOUBLE_EQ(c.right_m, 5.0);
  // Behind the leader it still counts while within behind_m, not beyond.
  EXPECT_NEAR(measure_corridor({4.0, 0.1, 0}, 1.5, 2.0, 5.0, wall.data(), wall.size()).left_m, 0.7, 1e-12);
  EXPECT_DOUBLE_EQ(measure_corridor({4.5, 0.1, 0}, 1.3, 2.0, 5.0, wall.data(), wall.size()).left_m, 5.0);
  // The same scene turned by 90 deg about the origin, the leader facing +y: the same answer.
  const double q = kPi / 2;
  const std::vector<StaticObstacle> turned{StaticObstacle::make_box({-3.4, 3.0}, 0.2, 5.2, q),
                                           StaticObstacle::make_box({3.3, 3.0}, 0.2, 5.4, q)};
  c = measure_corridor({0, 0, q}, 1.0, 4.0, 5.0, turned.data(), turned.size());
  EXPECT_NEAR(c.left_m, 0.8, 1e-9);
  EXPECT_NEAR(c.right_m, 0.6, 1e-9);
}

TEST(Corridor, CirclesArePartlyInsideTheSlab) {
  // Centre 0.3 beyond the band's front: the chord at x = 2 is 2 sqrt(0.5^2 - 0.3^2) = 0.8 long.
  const std::vector<StaticObstacle> o{StaticObstacle::make_circle({2.3, 1.0}, 0.5),
                                      StaticObstacle::make_circle({0.5, -2.0}, 0.25),
                                      StaticObstacle::make_circle({-3.0, 0.5}, 0.4)};  // behind the band
  const Corridor c = measure_corridor({0, 0, 0}, 1.0, 2.0, 5.0, o.data(), o.size());
  EXPECT_NEAR(c.left_m, 1.0 - 0.4, 1e-12);
  EXPECT_NEAR(c.right_m, 2.0 - 0.25, 1e-12);
}

TEST(Corridor, PolygonClippedByTheSlab) {
  // A triangle (2, 1), (6, 3), (2, 3): inside x <= 4 its lowest point is the vertex (2, 1);
  // a second one (3, -1), (5, -1), (5, -3) reaches into the band x <= 4 only up to y = -1 on the
  // right, and (4.5, -0.2), (6, -0.2), (6, -1) lies beyond the band.
  const std::vector<StaticObstacle> o{StaticObstacle::make_polygon({{2, 1}, {6, 3}, {2, 3}}),
                                      StaticObstacle::make_polygon({{3, -1}, {5, -1}, {5, -3}}),
                                      StaticObstacle::make_polygon({{4.5, -0.2}, {6, -0.2}, {6, -1}})};
  const Corridor c = measure_corridor({0, 0, 0}, 0.5, 4.0, 5.0, o.data(), o.size());
  EXPECT_NEAR(c.left_m, 1.0, 1e-12);
  EXPECT_NEAR(c.right_m, 1.0, 1e-12);
  // Seen from (0, 0.5) heading +x, an edge of the first triangle meets x = 2.5 at y = 1.25.
  const Corridor d = measure_corridor({0, 0.5, 0}, 0.0, 4.0, 5.0, o.data(), o.size());
  EXPECT_NEAR(d.left_m, 0.5, 1e-12);
  EXPECT_NEAR(d.right_m, 1.5, 1e-12);
}

TEST(Corridor, AnObstacleAcrossTheLineClosesIt) {
  const std::vector<StaticObstacle> o{StaticObstacle::make_box({3.0, 0.2}, 0.5, 1.0)};
  const Corridor c = measure_corridor({0, 0, 0}, 1.0, 4.0, 5.0, o.data(), o.size());
  EXPECT_DOUBLE_EQ(c.width_m(), 0.0);
  EXPECT_DOUBLE_EQ(measure_corridor({0, 0, kPi}, 1.0, 4.0, 5.0, o.data(), o.size()).width_m(), 10.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_DOUBLE_EQ(measure_corridor({nan, 0, 0}, 1.0, 4.0, 5.0, o.data(), o.size()).width_m(), 0.0);
}

// ---- the assignment -----------------------------------------------------------------------

TEST(SlotAssignment, RandomCasesAreOptimalPermutationsThatNeverCross) {
  const unsigned seed = 20240508;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-3.0, 3.0);
  std::uniform_int_distribution<int> size(1, 9);
  int crossings_before = 0;  // pairs that cross under the identity assignment: the test has teeth
  for (int c = 0; c < 600; ++c) {
    const std::size_t n = static_cast<std::size_t>(size(rng));
    std::vector<Vec2> from(n), to(n);
    for (auto& p : from) p = Vec2(coord(rng), coord(rng));
    for (auto& p : to) p = Vec2(coord(rng), coord(rng));
    const std::vector<std::size_t> a = assign_slots(from, to);
    SCOPED_TRACE("seed " + std::to_string(seed) + " case " + std::to_string(c) + " n " + std::to_string(n));
    ASSERT_EQ(a.size(), n);
    std::vector<std::size_t> sorted = a;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t k = 0; k < n; ++k) ASSERT_EQ(sorted[k], k) << "not a permutation";
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        EXPECT_FALSE(segments_cross(from[i], to[a[i]], from[j], to[a[j]])) << "moves " << i << ", " << j;
        EXPECT_GT(segment_segment_distance(from[i], to[a[i]], from[j], to[a[j]]), 0.0);
        crossings_before += segments_cross(from[i], to[i], from[j], to[j]) ? 1 : 0;
      }
    }
    if (n <= 7) {  // against every permutation
      double total = 0.0;
      for (std::size_t i = 0; i < n; ++i) total += (from[i] - to[a[i]]).norm();
      std::vector<std::size_t> perm(n);
      std::iota(perm.begin(), perm.end(), 0);
      double best = std::numeric_limits<double>::infinity();
      do {
        double t = 0.0;
        for (std::size_t i = 0; i < n; ++i) t += (from[i] - to[perm[i]]).norm();
        best = std::min(best, t);
      } while (std::next_permutation(perm.begin(), perm.end()));
      EXPECT_NEAR(total, best, 1e-9);
    }
  }
  EXPECT_GT(crossings_before, 500);
  EXPECT_THROW(assign_slots({{0, 0}}, {}), ConfigError);
}

// ---- reshaping ----------------------------------------------------------------------------

/// Two long walls along x, leaving a corridor of `width` centred on y = 0.
std::vector<StaticObstacle> corridor_walls(double width) {
  return {StaticObstacle::make_box({0, width / 2 + 1.0}, 40.0, 2.0),
          StaticObstacle::make_box({0, -width / 2 - 1.0}, 40.0, 2.0)};
}

std::vector<FormationShape> v_then_column() {
  FormationShape v;  // d = 1.5, 30 deg: 4 followers span 3.0 m
  FormationShape column;
  column.kind = ShapeKind::column;
  column.spacing_m = 1.0;
  return {v, column};
}

TEST(Reshaping, NarrowsBelowTheWidthAndWidensOnlyPastTheHysteresis) {
  ReshapeParams p;
  p.margin_m = 0.3;
  p.hysteresis_m = 0.4;
  p.hold_s = 0.0;
  ReshapingFormation f(v_then_column(), 4, 0.3, p);
  const double v_needs = 3.0 + 2 * (0.3 + 0.3);
  EXPECT_NEAR(f.required_width_m(0), v_needs, 1e-12);
  EXPECT_NEAR(f.required_width_m(1), 1.2, 1e-12);
  EXPECT_NEAR(f.behind_m(), 4.0 + 0.3, 1e-12);
  const Pose2 leader{0, 0, 0};
  std::vector<Vec2> pos;
  auto place = [&]() {
    pos.clear();
    for (std::size_t k = 0; k < 4; ++k) pos.push_back(slot_position(leader, f.slot(k)));
  };
  place();
  double t = 0.0;
  auto step = [&](double width) {
    const std::vector<StaticObstacle> w = corridor_walls(width);
    const bool changed = f.update(leader, pos.data(), w.data(), w.size(), t += 0.1);
    EXPECT_NEAR(f.corridor().width_m(), width, 1e-9);
    place();
    return changed;
  };
  EXPECT_FALSE(step(v_needs + 0.01));  // fits
  EXPECT_EQ(f.shape(), 0u);
  EXPECT_TRUE(step(v_needs - 0.01));  // just too narrow
  EXPECT_EQ(f.shape(), 1u);
  EXPECT_FALSE(step(v_needs + 0.01));  // wide enough for the V, not past the hysteresis
  EXPECT_FALSE(step(v_needs + 0.39));
  EXPECT_EQ(f.shape(), 1u);
  EXPECT_TRUE(step(v_needs + 0.41));
  EXPECT_EQ(f.shape(), 0u);
  // Narrower than even the column: the last shape is the last resort.
  EXPECT_TRUE(step(0.5));
  EXPECT_EQ(f.shape(), 1u);
  EXPECT_FALSE(step(0.5));
}

TEST(Reshaping, HoldsAShapeForHoldSeconds) {
  ReshapeParams p;
  p.hold_s = 2.0;
  ReshapingFormation f(v_then_column(), 4, 0.3, p);
  std::vector<Vec2> pos;
  for (std::size_t k = 0; k < 4; ++k) pos.push_back(slot_position({0, 0, 0}, f.slot(k)));
  const std::vector<StaticObstacle> narrow = corridor_walls(1.5), open;
  EXPECT_TRUE(f.update({0, 0, 0}, pos.data(), narrow.data(), narrow.size(), 10.0));
  EXPECT_FALSE(f.update({0, 0, 0}, pos.data(), open.data(), 0, 11.9));  // held
  EXPECT_EQ(f.shape(), 1u);
  EXPECT_TRUE(f.update({0, 0, 0}, pos.data(), open.data(), 0, 12.0));
  EXPECT_EQ(f.shape(), 0u);
  f.reset();
  EXPECT_EQ(f.assigned_slot(3), 3u);
}

TEST(Reshaping, SwitchAssignsEveryFollowerASlotWithoutCrossing) {
  const unsigned seed = 99;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.4, 0.4), heading(-kPi, kPi);
  ReshapeParams p;
  p.hold_s = 0.0;
  for (int c = 0; c < 200; ++c) {
    const std::size_t n = 3 + static_cast<std::size_t>(c % 6);
    FormationShape wedge, diamond;
    wedge.kind = ShapeKind::wedge;
    diamond.kind = ShapeKind::diamond;
    diamond.spacing_m = 1.0;
    ReshapingFormation f({wedge, diamond}, n, 0.3, p);
    const Pose2 leader{jitter(rng), jitter(rng), heading(rng)};
    std::vector<Vec2> pos;
    for (std::size_t k = 0; k < n; ++k) pos.push_back(slot_position(leader, f.slot(k)) + Vec2(jitter(rng), jitter(rng)));
    const std::vector<StaticObstacle> none;
    const std::vector<StaticObstacle> closed{StaticObstacle::make_circle(slot_position(leader, {2.0, 0.0}), 0.3)};
    SCOPED_TRACE("seed " + std::to_string(seed) + " case " + std::to_string(c));
    ASSERT_TRUE(f.update(leader, pos.data(), closed.data(), closed.size(), 1.0));
    std::vector<bool> taken(n, false);
    for (std::size_t i = 0; i < n; ++i) {
      ASSERT_FALSE(taken[f.assigned_slot(i)]);
      taken[f.assigned_slot(i)] = true;
      const Vec2 to_i = slot_position(leader, f.slot(i));
      for (std::size_t j = 0; j < i; ++j) {
        EXPECT_FALSE(segments_cross(pos[i], to_i, pos[j], slot_position(leader, f.slot(j))));
      }
    }
  }
}

TEST(Reshaping, AFollowerLaggingInTheDoorwayKeepsTheNarrowShape) {
  ReshapeParams p;
  p.hold_s = 0.0;
  ReshapingFormation f(v_then_column(), 4, 0.3, p);
  // A wall across x = 10 with a 1.6 m doorway.
  const std::vector<StaticObstacle> wall{StaticObstacle::make_box({10.0, 4.8}, 0.3, 8.0),
                                         StaticObstacle::make_box({10.0, -4.8}, 0.3, 8.0)};
  std::vector<Vec2> pos;
  for (std::size_t k = 0; k < 4; ++k) pos.push_back(slot_position({7.0, 0, 0}, f.slot(k)));
  ASSERT_TRUE(f.update({7.0, 0, 0}, pos.data(), wall.data(), wall.size(), 0.0));  // to the column
  // The leader 0.1 m farther than behind_m past the wall: its slots are all clear of it, but the
  // last follower still stands in the doorway.
  const Pose2 leader{10.15 + f.behind_m() + 0.1, 0, 0};
  for (std::size_t k = 0; k < 4; ++k) pos[k] = slot_position(leader, f.slot(k));
  pos[3] = Vec2(10.0, 0.0);
  EXPECT_FALSE(f.update(leader, pos.data(), wall.data(), wall.size(), 1.0));
  EXPECT_NEAR(f.corridor().width_m(), 1.6, 1e-9);
  pos[3] = slot_position(leader, f.slot(3));  // through: the V comes back
  EXPECT_TRUE(f.update(leader, pos.data(), wall.data(), wall.size(), 2.0));
  EXPECT_EQ(f.shape(), 0u);
}

TEST(Reshaping, ConstructorChecksItsInput) {
  EXPECT_THROW(ReshapingFormation({}, 3, 0.3), ConfigError);
  EXPECT_THROW(ReshapingFormation(v_then_column(), 0, 0.3), ConfigError);
  EXPECT_THROW(ReshapingFormation(v_then_column(), 3, 0.0), ConfigError);
  ReshapeParams p;
  p.lookahead_m = 0.0;
  try {
    ReshapingFormation(v_then_column(), 3, 0.3, p);
    ADD_FAILURE() << "lookahead 0 accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), "reshape.lookahead_m");
  }
}

// ---- in the simulation ----------------------------------------------------------------------

RobotConfig robot(const std::string& name, const Pose2& start) {
  RobotConfig r;
  r.name = name;
  r.start = start;
  return r;
}

WorldConfig formation_world(double corridor) {
  WorldConfig w;
  w.time_limit_s = 1.0;
  RobotConfig lead = robot("lead", {0, 0, 0});
  lead.path = {{0, 0}, {10, 0}};
  w.robots.push_back(lead);
  FormationConfig fc;
  fc.leader = "lead";
  fc.shapes = v_then_column();
  fc.reshape.hold_s = 0.0;
  const std::vector<SlotOffset> v = v_formation(3, 1.5, kPi / 6);
  for (int k = 0; k < 3; ++k) {
    RobotConfig f = robot("f" + std::to_string(k), {v[k].forward_m, v[k].left_m, 0});
    f.leader = "lead";
    w.robots.push_back(f);
    fc.followers.push_back(f.name);
  }
  w.formations.push_back(fc);
  w.statics = corridor_walls(corridor);
  return w;
}

TEST(ReshapingSimulation, FollowersTakeTheirSlotsFromTheCurrentShape) {
  Simulation wide(formation_world(8.0));
  wide.step();
  const std::vector<SlotOffset> v = v_formation(3, 1.5, kPi / 6);
  for (int k = 0; k < 3; ++k) {
    const Vec2 expect = slot_position(Pose2{0, 0, 0}, v[k]);
    EXPECT_NEAR((wide.robots()[1 + k].target - expect).norm(), 0.0, 1e-12);
  }
  EXPECT_TRUE(wide.reshape_events().empty());

  Simulation narrow(formation_world(2.0));
  narrow.step();
  ASSERT_EQ(narrow.reshape_events().size(), 1u);
  const ReshapeEvent& e = narrow.reshape_events()[0];
  EXPECT_EQ(e.from_shape, 0);
  EXPECT_EQ(e.to_shape, 1);
  EXPECT_NEAR(e.corridor_width_m, 2.0, 1e-9);
  for (int k = 0; k < 3; ++k) {
    const Vec2 slot = narrow.robots()[1 + k].target;
    EXPECT_NEAR(slot.y(), 0.0, 1e-12) << "a column slot";
    EXPECT_NEAR((slot - e.to_positions[k]).norm(), 0.0, 1e-12);
  }
  const FormationSeries& s = narrow.recording().formations.at(0);
  ASSERT_EQ(s.shape.size(), 2u);
  EXPECT_EQ(s.shape[0], 0);
  EXPECT_EQ(s.shape[1], 1);
  EXPECT_EQ(narrow.metrics().reshapes, 1);
}

void expect_invalid_field(const WorldConfig& w, const std::string& field) {
  try {
    w.validate();
    ADD_FAILURE() << field << ": accepted";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
  }
}

TEST(ReshapingSimulation, FormationsAreValidatedAgainstTheRobots) {
  EXPECT_NO_THROW(formation_world(3.0).validate());
  WorldConfig w = formation_world(3.0);
  w.formations[0].followers[1] = "nobody";
  expect_invalid_field(w, "formations[0].followers[1]");
  w = formation_world(3.0);
  w.formations[0].followers[2] = "lead";  // not a follower of lead
  expect_invalid_field(w, "formations[0].followers[2]");
  w = formation_world(3.0);
  w.formations.push_back(w.formations[0]);
  expect_invalid_field(w, "formations[1].followers[0]");
  w = formation_world(3.0);
  w.formations[0].leader = "f0";
  expect_invalid_field(w, "formations[0].followers[0]");
  w = formation_world(3.0);
  w.formations[0].shapes[1].kind = ShapeKind::offsets;
  expect_invalid_field(w, "formations[0].shapes[1].offsets");
  w = formation_world(3.0);
  w.formations[0].reshape.hysteresis_m = -1.0;
  expect_invalid_field(w, "formations[0].reshape.hysteresis_m");
  w = formation_world(3.0);
  w.formations[0].shapes.clear();
  expect_invalid_field(w, "formations[0].shapes");
}

}  // namespace
