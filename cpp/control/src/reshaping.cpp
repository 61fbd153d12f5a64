#include "vofleet/reshaping.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "vofleet/error.hpp"

namespace vofleet {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

/// The y-interval [lo, hi] (leader frame) of the part of `o` inside the slab x0 <= x <= x1;
/// false when nothing of it is inside.
bool slab_interval(const StaticObstacle& o, const Pose2& leader, double x0, double x1, double& lo,
                   double& hi) {
  const double c = std::cos(leader.theta), s = std::sin(leader.theta);
  auto to_leader = [&](const Vec2& p) {
    const double dx = p.x() - leader.x, dy = p.y() - leader.y;
    return Vec2(c * dx + s * dy, -s * dx + c * dy);
  };
  lo = inf;
  hi = -inf;
  if (o.kind == StaticObstacle::Kind::circle) {
    // The disc is widest across at the x of the slab nearest to its centre.
    const Vec2 q = to_leader(o.circle.center);
    const double dx = q.x() - std::clamp(q.x(), x0, x1);
    const double r = o.circle.radius_m;
    if (std::abs(dx) > r) return false;
    const double half = std::sqrt(r * r - dx * dx);
    lo = q.y() - half;
    hi = q.y() + half;
    return true;
  }
  // A convex polygon (or a box's corners): the extremes of its part inside the slab lie at
  // vertices inside it or where edges meet the slab's two lines.
  const std::vector<Vec2>& v = o.polygon.vertices;
  const std::size_t n = v.size();
  auto take = [&](double y) {
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 a = to_leader(v[i]);
    const Vec2 b = to_leader(v[(i + 1) % n]);
    if (a.x() >= x0 && a.x() <= x1) take(a.y());
    for (const double xl : {x0, x1}) {
      // The edge crosses the line x = xl strictly between its ends.
      if ((a.x() - xl) * (b.x() - xl) < 0.0) {
        const double t = (xl - a.x()) / (b.x() - a.x());
        take(a.y() + t * (b.y() - a.y()));
      }
    }
  }
  return lo <= hi;
}

/// Orientation of c relative to the line a -> b: > 0 left, < 0 right.
double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
}

/// True when [a0, a1] and [b0, b1] cross at a point inside both (not at an end, not collinear).
bool properly_cross(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  return orient(a0, a1, b0) * orient(a0, a1, b1) < 0.0 && orient(b0, b1, a0) * orient(b0, b1, a1) < 0.0;
}

/// Workspace of the Hungarian method for an n x n cost matrix (row-major, `cost`), with
/// 1-based potentials as in the classic O(n^3) formulation. Writes result[row] = column.
void hungarian(std::size_t n, const std::vector<double>& cost, std::vector<double>& u,
               std::vector<double>& v, std::vector<double>& minv, std::vector<std::size_t>& p,
               std::vector<std::size_t>& way, std::vector<char>& used, std::vector<std::size_t>& result) {
  std::fill(u.begin(), u.begin() + static_cast<std::ptrdiff_t>(n + 1), 0.0);
  std::fill(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n + 1), 0.0);
  std::fill(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(n + 1), 0);
  std::fill(way.begin(), way.begin() + static_cast<std::ptrdiff_t>(n + 1), 0);
  for (std::size_t i = 1; i <= n; ++i) {
    p[0] = i;
    std::size_t j0 = 0;
    std::fill(minv.begin(), minv.begin() + static_cast<std::ptrdiff_t>(n + 1), inf);
    std::fill(used.begin(), used.begin() + static_cast<std::ptrdiff_t>(n + 1), 0);
    do {
      used[j0] = 1;
      const std::size_t i0 = p[j0];
      double delta = inf;
      std::size_t j1 = 0;
      for (std::size_t j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = cost[(i0 - 1) * n + (j - 1)] - u[i0] - v[j];
        if (cur < minv[j]) {
          minv[j] = cur;
          way[j] = j0;
        }
        if (minv[j] < delta) {
          delta = minv[j];
          j1 = j;
        }
      }
      for (std::size_t j = 0; j <= n; ++j) {
        if (used[j]) {
          u[p[j]] += delta;
          v[j] -= delta;
        } else {
          minv[j] -= delta;
        }
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const std::size_t j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  for (std::size_t j = 1; j <= n; ++j) result[p[j] - 1] = j - 1;
}

/// Swaps the targets of any two moves that still cross (after rounding): each swap shortens
/// the total strictly, so this ends; bounded anyway.
void uncross(std::size_t n, const Vec2* from, const std::vector<Vec2>& to, std::vector<std::size_t>& result) {
  for (std::size_t pass = 0; pass < n * n + 1; ++pass) {
    bool swapped = false;
    for (std::size_t i = 0; i < n; ++i) {
      for (std::size_t j = i + 1; j < n; ++j) {
        if (properly_cross(from[i], to[result[i]], from[j], to[result[j]])) {
          std::swap(result[i], result[j]);
          swapped = true;
        }
      }
    }
    if (!swapped) return;
  }
}

void size_workspace(std::size_t n, std::vector<double>& cost, std::vector<double>& u, std::vector<double>& v,
                    std::vector<double>& minv, std::vector<std::size_t>& p, std::vector<std::size_t>& way,
                    std::vector<char>& used, std::vector<std::size_t>& result) {
  cost.assign(n * n, 0.0);
  u.assign(n + 1, 0.0);
  v.assign(n + 1, 0.0);
  minv.assign(n + 1, 0.0);
  p.assign(n + 1, 0);
  way.assign(n + 1, 0);
  used.assign(n + 1, 0);
  result.assign(n, 0);
}

}  // namespace

Corridor measure_corridor(const Pose2& leader, double behind_m, double ahead_m, double range_m,
                          const StaticObstacle* statics, std::size_t static_count) {
  Corridor out;
  if (!is_finite(leader) || !std::isfinite(behind_m) || !std::isfinite(ahead_m) || !(range_m >= 0.0) ||
      (static_count > 0 && statics == nullptr)) {
    return out;  // closed
  }
  out.left_m = range_m;
  out.right_m = range_m;
  const double x0 = -behind_m, x1 = ahead_m;
  for (std::size_t i = 0; i < static_count; ++i) {
    double lo = 0.0, hi = 0.0;
    if (!slab_interval(statics[i], leader, x0, x1, lo, hi)) continue;
    if (lo > 0.0) {
      out.left_m = std::min(out.left_m, lo);
    } else if (hi < 0.0) {
      out.right_m = std::min(out.right_m, -hi);
    } else {
      return Corridor{};  // across the line of travel: closed
    }
  }
  return out;
}

std::vector<std::size_t> assign_slots(const std::vector<Vec2>& from, const std::vector<Vec2>& to) {
  if (from.size() != to.size()) {
    throw ConfigError("to", "must hold as many slots as there are robots (" + std::to_string(from.size()) + ")",
                      std::to_string(to.size()));
  }
  for (std::size_t i = 0; i < from.size(); ++i) {
    if (!is_finite(from[i])) throw ConfigError("from[" + std::to_string(i) + "]", "must be finite", "non-finite");
    if (!is_finite(to[i])) throw ConfigError("to[" + std::to_string(i) + "]", "must be finite", "non-finite");
  }
  const std::size_t n = from.size();
  std::vector<double> cost, u, v, minv;
  std::vector<std::size_t> p, way, result;
  std::vector<char> used;
  size_workspace(n, cost, u, v, minv, p, way, used, result);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < n; ++j) cost[i * n + j] = (from[i] - to[j]).norm();
  }
  if (n > 0) hungarian(n, cost, u, v, minv, p, way, used, result);
  uncross(n, from.data(), to, result);
  return result;
}

void ReshapeParams::validate(const std::string& prefix) const { check_fields(*this, prefix); }

ReshapingFormation::ReshapingFormation(std::vector<FormationShape> shapes, std::size_t followers,
                                       double footprint_radius_m, const ReshapeParams& params)
    : shapes_(std::move(shapes)), followers_(followers), params_(params) {
  params_.validate();
  require_positive("footprint_radius_m", footprint_radius_m);
  require_at_least("followers", static_cast<long long>(followers_), 1);
  if (shapes_.empty()) throw ConfigError("shapes", "needs at least one shape", "none");
  double deepest = 0.0;
  for (std::size_t s = 0; s < shapes_.size(); ++s) {
    slots_.push_back(vofleet::shape_slots(shapes_[s], followers_, "shapes[" + std::to_string(s) + "]"));
    required_.push_back(shape_width_m(slots_.back()) + 2.0 * (footprint_radius_m + params_.margin_m));
    for (const SlotOffset& o : slots_.back()) deepest = std::max(deepest, -o.forward_m);
  }
  behind_m_ = deepest + footprint_radius_m;
  footprint_m_ = footprint_radius_m;
  targets_.assign(followers_, Vec2::Zero());
  size_workspace(followers_, cost_, u_, v_, minv_, p_, way_, used_, result_);
  reset();
}

void ReshapingFormation::reset() {
  current_ = 0;
  assigned_.resize(followers_);
  for (std::size_t k = 0; k < followers_; ++k) assigned_[k] = k;
  last_switch_s_ = -inf;
}

bool ReshapingFormation::update(const Pose2& leader, const Vec2* follower_positions,
                                const StaticObstacle* statics, std::size_t static_count,
                                double time_s) noexcept {
  if (!is_finite(leader) || !std::isfinite(time_s) || follower_positions == nullptr) return false;
  for (std::size_t k = 0; k < followers_; ++k) {
    if (!is_finite(follower_positions[k])) return false;
  }
  // Behind the leader: the deepest slot, or the deepest follower if one lags farther back.
  double behind = behind_m_;
  const Vec2 heading = leader.heading();
  for (std::size_t k = 0; k < followers_; ++k) {
    const double along = (follower_positions[k] - leader.position()).dot(heading);
    behind = std::max(behind, -along + footprint_m_);
  }
  corridor_ = measure_corridor(leader, behind, params_.lookahead_m, params_.range_m, statics, static_count);
  if (time_s - last_switch_s_ < params_.hold_s) return false;
  const double width = corridor_.width_m();
  std::size_t wanted = shape_count() - 1;  // none fits: the last resort
  for (std::size_t s = 0; s < shape_count(); ++s) {
    const double need = required_[s] + (s < current_ ? params_.hysteresis_m : 0.0);
    if (width >= need) {
      wanted = s;
      break;
    }
  }
  if (wanted == current_) return false;
  // The new slots where the leader is now, and the assignment of the followers to them.
  const std::vector<SlotOffset>& next = slots_[wanted];
  for (std::size_t j = 0; j < followers_; ++j) targets_[j] = slot_position(leader, next[j]);
  for (std::size_t i = 0; i < followers_; ++i) {
    for (std::size_t j = 0; j < followers_; ++j) {
      cost_[i * followers_ + j] = (follower_positions[i] - targets_[j]).norm();
    }
  }
  hungarian(followers_, cost_, u_, v_, minv_, p_, way_, used_, result_);
  uncross(followers_, follower_positions, targets_, result_);
  std::copy(result_.begin(), result_.end(), assigned_.begin());
  current_ = wanted;
  last_switch_s_ = time_s;
  return true;
}

}  // namespace vofleet
