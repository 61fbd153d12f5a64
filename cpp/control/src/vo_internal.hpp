// Helpers that several of the planner's source files (vo_*.cpp) share. Private to
// vofleet::control: not installed, not included by anything outside cpp/control/src.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>

#include "vofleet/types.hpp"

namespace vofleet {
namespace vo_internal {

inline constexpr double inf = std::numeric_limits<double>::infinity();

/// Closest squared distance to the origin of P - U s for s in [0, T].
inline double closest_squared(const Vec2& P, const Vec2& U, double T) {
  const double b = P.dot(U);
  if (b <= 0.0) return P.squaredNorm();
  const double a = U.squaredNorm();
  const double s = std::min(b / a, T);
  return (P - U * s).squaredNorm();
}

/// closest_squared(P, U, T) < limit for P = (px - sx, py - sy), U = (vx - dvx, vy - dvy), without
/// its division: between the ends the closest squared distance is |P|^2 - b^2 / a (b = P.U,
/// a = |U|^2 > 0), compared after multiplying by a. Written without branches, so that the
/// loops over many samples at once (cone_filter, vo_filters.cpp) vectorise, and used by the test
/// of one sample (admissible, vo_admissible.cpp) too: both give the same bits. With Now false, a
/// motion that does not approach (b <= 0) never counts, even when it starts within:
/// contact_filter's test of "touches within T".
template <bool Now = true>
inline __attribute__((always_inline)) bool comes_within(double px, double py, double sx, double sy, double vx,
                                                        double vy, double dvx, double dvy, double T, double limit) {
  const double Px = px - sx, Py = py - sy, Ux = vx - dvx, Uy = vy - dvy;
  const double pp = Px * Px + Py * Py;
  const double b = Px * Ux + Py * Uy;
  const double a = Ux * Ux + Uy * Uy;
  const double lhs_end = pp - 2.0 * T * b + T * T * a, lhs_mid = pp * a - b * b, rhs_mid = limit * a;
  // The closest point is now (b <= 0), at the end (b >= a T) or between.
  const bool before = b <= 0.0, after = b >= a * T;
  const double lhs = before ? (Now ? pp : inf) : (after ? lhs_end : lhs_mid);
  const double rhs = before ? limit : (after ? limit : rhs_mid);
  return lhs < rhs;
}

/// How far (m) a cheap lower bound of a distance must clear a threshold before a test trusts it
/// instead of the distance (NearStatic::distance_bound): far more than the rounding of either
/// computation, so that every answer stays the distance's, bit for bit.
inline constexpr double bound_slack_m = 1e-9;

/// A pointer and a count as a range for `for`.
template <class T>
struct Range {
  const T* first;
  std::size_t count;
  const T* begin() const { return first; }
  const T* end() const { return first + count; }
};

/// The planner's order of samples, best first: by penalty, ties by index. Strict and total, as
/// every penalty is finite.
struct PenaltyOrder {
  const double* penalty;
  bool operator()(int x, int y) const { return penalty[x] < penalty[y] || (penalty[x] == penalty[y] && x < y); }
};

/// v turned by the angle whose cosine and sine are c and s.
inline Vec2 rotate(const Vec2& v, double c, double s) { return {c * v.x() - s * v.y(), s * v.x() + c * v.y()}; }

}  // namespace vo_internal
}  // namespace vofleet
