// The neighbour index against the brute force it replaces: for random, clustered and
// tied discs, a query returns exactly the K nearest within range (edge to edge), nearest first,
// ties to the lower index.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "vofleet/sim/neighbours.hpp"

namespace {

using vofleet::Neighbour;
using vofleet::NeighbourIndex;
using vofleet::Vec2;

std::vector<Neighbour> brute_force(const std::vector<Vec2>& centers, const std::vector<double>& radii,
                                   const Vec2& p, double range, std::size_t k, std::size_t exclude) {
  std::vector<Neighbour> all;
  for (std::size_t j = 0; j < centers.size(); ++j) {
    if (j == exclude || !std::isfinite(centers[j].x()) || !std::isfinite(centers[j].y())) continue;
    const double d = (centers[j] - p).norm() - radii[j];
    if (d <= range) all.push_back({j, d});
  }
  std::sort(all.begin(), all.end(), [](const Neighbour& a, const Neighbour& b) {
    return a.distance_m < b.distance_m || (a.distance_m == b.distance_m && a.index < b.index);
  });
  if (all.size() > k) all.resize(k);
  return all;
}

void expect_same(const std::vector<Neighbour>& got, const std::vector<Neighbour>& want, const std::string& what) {
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].index, want[i].index) << what << " hit " << i;
    ASSERT_EQ(got[i].distance_m, want[i].distance_m) << what << " hit " << i;
  }
}

TEST(NeighbourIndex, MatchesBruteForceOnRandomAndClusteredDiscs) {
  const unsigned seed = 4242u;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  NeighbourIndex index;
  std::vector<Neighbour> got;
  int nonempty = 0;
  for (int scene = 0; scene < 60; ++scene) {
    const std::size_t n = 1 + rng() % 700;
    std::vector<Vec2> centers(n);
    std::vector<double> radii(n);
    const int kind = scene % 4;
    for (std::size_t j = 0; j < n; ++j) {
      if (kind == 0) {  // uniform in a square
        centers[j] = Vec2(100.0 * unit(rng), 100.0 * unit(rng));
      } else if (kind == 1) {  // a ring round an empty centre and a dense cluster in it
        const double a = 6.283185307179586 * unit(rng);
        centers[j] = j % 3 == 0 ? Vec2(0.5 * unit(rng), 0.5 * unit(rng)) : Vec2(80.0 * std::cos(a), 80.0 * std::sin(a));
      } else if (kind == 2) {  // a lattice: many exact ties
        centers[j] = Vec2(static_cast<double>(j % 20), static_cast<double>(j / 20));
      } else {  // duplicates, a line, and a few non-finite centres
        centers[j] = j % 5 == 0 ? Vec2(3.0, 3.0) : Vec2(0.37 * static_cast<double>(j), 1.0);
        if (j % 97 == 13) centers[j].x() = std::numeric_limits<double>::quiet_NaN();
      }
      radii[j] = kind == 2 ? 0.3 : 0.1 + 0.5 * unit(rng);
    }
    index.build(centers, radii);
    ASSERT_EQ(index.size(), n);
    for (int q = 0; q < 80; ++q) {
      const std::size_t exclude = q % 3 == 0 ? n : rng() % n;
      const Vec2 p = q % 4 == 0 && std::isfinite(centers[exclude % n].x())
                         ? centers[exclude % n]
                         : Vec2(-10.0 + 120.0 * unit(rng), -10.0 + 120.0 * unit(rng));
      const double ranges[] = {0.5, 3.0, 10.0, 1e9, std::numeric_limits<double>::infinity()};
      const double range = ranges[rng() % 5];
      const std::size_t k = 1 + rng() % 16;
      index.nearest(p, range, k, exclude, got);
      const auto want = brute_force(centers, radii, p, range, k, exclude);
      nonempty += want.empty() ? 0 : 1;
      expect_same(got, want, "seed " + std::to_string(seed) + " scene " + std::to_string(scene) + " query " +
                                 std::to_string(q) + " k " + std::to_string(k) + " range " + std::to_string(range));
    }
  }
  EXPECT_GT(nonempty, 1000);
}

TEST(NeighbourIndex, EmptyAndDegenerateInputs) {
  NeighbourIndex index;
  std::vector<Neighbour> got{{1, 2.0}};
  index.nearest(Vec2(0, 0), 10.0, 5, 0, got);  // never built
  EXPECT_TRUE(got.empty());
  index.build({}, {});
  index.nearest(Vec2(0, 0), 10.0, 5, 0, got);
  EXPECT_TRUE(got.empty());
  index.build({Vec2(1, 0), Vec2(2, 0)}, {0.3, 0.3});
  index.nearest(Vec2(0, 0), 10.0, 0, 5, got);  // k = 0
  EXPECT_TRUE(got.empty());
  index.nearest(Vec2(std::numeric_limits<double>::quiet_NaN(), 0), 10.0, 5, 5, got);
  EXPECT_TRUE(got.empty());
  index.nearest(Vec2(0, 0), 10.0, 5, 0, got);  // excludes disc 0
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].index, 1u);
  EXPECT_DOUBLE_EQ(got[0].distance_m, 1.7);
  // Overlapping discs have negative edge distances and come first.
  index.nearest(Vec2(1.1, 0), 0.0, 5, 5, got);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].index, 0u);
  EXPECT_LT(got[0].distance_m, 0.0);
}

// The simulation's order of its discs: the humans first, the last one first, then the robots.
TEST(NeighbourPosition, HumansLastFirstThenRobotsByIndex) {
  // 3 robots (ids 0, 1, 2), 2 humans (ids 3, 4).
  EXPECT_EQ(vofleet::neighbour_position(4, 3, 2), 0u);
  EXPECT_EQ(vofleet::neighbour_position(3, 3, 2), 1u);
  EXPECT_EQ(vofleet::neighbour_position(0, 3, 2), 2u);
  EXPECT_EQ(vofleet::neighbour_position(2, 3, 2), 4u);
  for (std::size_t robots : {0u, 1u, 5u}) {
    for (std::size_t humans : {0u, 1u, 4u}) {
      std::vector<bool> taken(robots + humans, false);
      for (std::size_t id = 0; id < robots + humans; ++id) {
        const std::size_t k = vofleet::neighbour_position(id, robots, humans);
        ASSERT_LT(k, taken.size()) << "id " << id;
        EXPECT_FALSE(taken[k]) << "id " << id << ": position " << k << " twice";
        taken[k] = true;
      }
    }
  }
}

}  // namespace
