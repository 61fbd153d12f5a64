#include "vofleet/vo_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>

#include "vo_internal.hpp"
#include "vofleet/error.hpp"

namespace vofleet {

using vo_internal::closest_squared;
using vo_internal::comes_within;
using vo_internal::inf;
using vo_internal::Range;
using vo_internal::rotate;

namespace {

constexpr double static_contact_resolution_s = 1e-12;  // of a time to contact a static obstacle

/// First time (s) in [0, horizon] at which |p - u t| = r, or +inf when it never is.
double disc_contact_time(const Vec2& p, const Vec2& u, double r, double horizon_s) {
  const double c = p.squaredNorm() - r * r;
  const double b = p.dot(u);
  if (c < 0.0) return b > 0.0 ? 0.0 : inf;  // overlapping: approaching is contact now
  const double a = u.squaredNorm();
  if (a <= 0.0) return inf;
  const double disc = b * b - a * c;
  if (disc < 0.0 || b <= 0.0) return inf;
  const double t = (b - std::sqrt(disc)) / a;
  return t <= horizon_s ? t : inf;
}

// The passes over many samples at once: piece k of every sample (structure of arrays: its
// start sx, sy and velocity vx, vy) against one disc (at px, py at the piece's start, moving at
// dvx, dvy). The arrays do not overlap, so that GCC vectorises the loops (see CMakeLists.txt).

/// hit[i] = 1 where the piece comes within sqrt(limit[i]) of the disc within `span` (s) of its
/// start (comes_within<Now>); else kept.
template <bool Now>
inline __attribute__((always_inline)) void cone_pass(std::size_t n, double px, double py, const double* __restrict sx,
                                                     const double* __restrict sy, const double* __restrict vx,
                                                     const double* __restrict vy, double dvx, double dvy, double span,
                                                     const double* __restrict limit, double* __restrict hit) {
  for (std::size_t i = 0; i < n; ++i) {
    const double hit_i = hit[i];
    hit[i] = comes_within<Now>(px, py, sx[i], sy[i], vx[i], vy[i], dvx, dvy, span, limit[i]) ? 1.0 : hit_i;
  }
}

// With GCC on x86-64 grid_pass is built twice, for AVX2 (four doubles at a time) and for the
// baseline (two), and the loader picks the one the CPU runs (cone_pass and comes_within are
// always inlined, so that each clone has its own). AVX2 without FMA rounds every operation as
// SSE2 does, so the answers do not depend on the machine (a build with -mfma or -march=native
// contracts products into FMAs everywhere: its answers are its own anyway). With the AVX2 clone
// the planner took 6-8 % less time at n = 10 and 100 and 5 % less in the crowd (the same calls
// on two planner sets in one process). GCC 12 vectorises these loops at -O3 only (Release, the
// default build type); at -O2 (RelWithDebInfo) its cheap cost model leaves both clones scalar.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__AVX2__)
#define VOFLEET_SIMD_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define VOFLEET_SIMD_CLONES
#endif
/// cone_pass<now> over the grid's samples.
VOFLEET_SIMD_CLONES void grid_pass(bool now, std::size_t n, double px, double py, const double* __restrict sx,
                                   const double* __restrict sy, const double* __restrict vx,
                                   const double* __restrict vy, double dvx, double dvy, double span,
                                   const double* __restrict limit, double* __restrict hit) {
  if (now) {
    cone_pass<true>(n, px, py, sx, sy, vx, vy, dvx, dvy, span, limit, hit);
  } else {
    cone_pass<false>(n, px, py, sx, sy, vx, vy, dvx, dvy, span, limit, hit);
  }
}

}  // namespace

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::free: return "free";
    case PlanStatus::avoiding: return "avoiding";
    case PlanStatus::no_admissible: return "no_admissible";
    case PlanStatus::braking: return "braking";
    case PlanStatus::invalid_input: return "invalid_input";
  }
  return "unknown";
}

const char* to_string(Reciprocity reciprocity) {
  switch (reciprocity) {
    case Reciprocity::vo: return "vo";
    case Reciprocity::rvo: return "rvo";
    case Reciprocity::hrvo: return "hrvo";
  }
  return "unknown";
}

void VoParams::validate(const std::string& prefix) const {
  require_positive(join_field(prefix, "horizon_s"), horizon_s);
  require_positive(join_field(prefix, "static_horizon_s"), static_horizon_s);
  require_non_negative(join_field(prefix, "safety_margin_m"), safety_margin_m);
  require_at_least(join_field(prefix, "linear_samples"), linear_samples, 2);
  require_at_least(join_field(prefix, "angular_samples"), angular_samples, 2);
  if (static_cast<long long>(linear_samples) * angular_samples > 1000000) {
    throw ConfigError(join_field(prefix, "linear_samples"),
                      "times angular_samples must be <= 1000000",
                      static_cast<double>(linear_samples) * angular_samples);
  }
  require_non_negative(join_field(prefix, "weight_command"), weight_command);
  require_non_negative(join_field(prefix, "weight_heading"), weight_heading);
  require_non_negative(join_field(prefix, "weight_keep_right"), weight_keep_right);
  require_non_negative(join_field(prefix, "weight_slowdown"), weight_slowdown);
  require_positive(join_field(prefix, "neighbour_range_m"), neighbour_range_m);
  require_non_negative(join_field(prefix, "weight_slot"), weight_slot);
  require_positive(join_field(prefix, "slot_lookahead_s"), slot_lookahead_s);
  if (slot_lookahead_s > horizon_s) {
    throw ConfigError(join_field(prefix, "slot_lookahead_s"), "must be <= horizon_s", slot_lookahead_s);
  }
  require_at_least(join_field(prefix, "arc_segments"), arc_segments, 1);
  if (arc_segments > 16) {
    throw ConfigError(join_field(prefix, "arc_segments"), "must be <= 16", arc_segments);
  }
  if (reciprocity != Reciprocity::vo && reciprocity != Reciprocity::rvo && reciprocity != Reciprocity::hrvo) {
    throw ConfigError(join_field(prefix, "reciprocity"), "must be vo, rvo or hrvo",
                      static_cast<double>(static_cast<int>(reciprocity)));
  }
  require_non_negative(join_field(prefix, "position_sigma_m"), position_sigma_m);
  require_non_negative(join_field(prefix, "velocity_sigma_mps"), velocity_sigma_mps);
  require_non_negative(join_field(prefix, "uncertainty_k"), uncertainty_k);
}

VoPlanner::VoPlanner(VoParams params, DiffDriveParams drive)
    : params_(params), drive_(drive) {
  params_.validate();
  drive_.validate();
  pieces_per_sample_ = static_cast<std::size_t>(params_.arc_segments);
  piece_s_ = params_.horizon_s / static_cast<double>(pieces_per_sample_);
  static_piece_s_ = params_.static_horizon_s / static_cast<double>(pieces_per_sample_);
  moving_margin_m_ = params_.safety_margin_m + params_.uncertainty_inflation_m();
  // The grid and the stop command first, then the preferred and align samples of each call.
  grid_count_ = static_cast<std::size_t>(params_.grid_samples()) + 1;
  const std::size_t n = grid_count_ + 2;
  sample_count_ = n;
  const auto size = static_cast<Eigen::Index>(n);
  extra_.resize(2, pieces_per_sample_);
  period_.assign(n, PeriodMotion{});
  bucket_of_ = Eigen::ArrayXi::Zero(size);
  ttc_.assign(n, 0.0);
  limit_.assign(grid_count_, 0.0);
  hit_.assign(grid_count_, 0.0);
  penalty_ = Eigen::ArrayXd::Zero(size);
  order_.reserve(n);
  bucket_items_.resize(n);
  // About four samples a bucket: a bucket is sorted only when the search reaches it.
  bucket_count_ = static_cast<int>(std::clamp<std::size_t>(n / 4, 1, 1024));
  bucket_start_.resize(static_cast<std::size_t>(bucket_count_) + 2);  // and the one never searched
  // Without acceleration limits the window never moves: planners of the same parameters share
  // one grid (read only), so that a fleet's planners keep one copy in the cache, not one each.
  // With them every planner keeps its own, rebuilt whenever its window moves.
  const VelocityWindow window = dynamic_window({}, 0.0, drive_);
  if (drive_.has_acceleration_limits()) {
    own_grid_.resize(grid_count_, pieces_per_sample_);
    build_grid(window);
  } else {
    grid_ = shared_grid(window);
    grid_window_ = window;
    grid_valid_ = true;
  }
}

bool VoPlanner::clear_within_period(std::size_t index, const NearDisc& d, double extra_m) const {
  const Vec2 P(d.now_x, d.now_y);
  const PeriodMotion& period = period_[index];
  const Vec2 U(period.vx, period.vy);
  const double reach = d.contact_real + period.inflation_m + extra_m;
  const double limit = std::min(P.squaredNorm() - 1e-12, reach * reach);
  return closest_squared(P, U, period_s_) >= limit;
}

// A sample is admissible when no piece of its motion enters any obstacle's cone. For an
// obstacle already closer than the sum of radii plus the margin, the test becomes "gets no
// closer than now", so that a robot inside the margin can always move out of it.
//
// Everything is in the robot's frame (the discs were turned into it once per call), so a
// piece test is a few multiplications: the obstacle relative to the robot over piece k is
// P - U s, s in [0, h], with P = (disc at t_k) - (piece start) and U = (piece velocity) - (disc
// velocity). The disc that rejected the previous sample is tested first: neighbouring samples
// in penalty order are mostly rejected by the same disc. The answer does not depend on the order.
bool VoPlanner::admissible(std::size_t index, const Pose2& pose) {
  const std::size_t m = pieces_per_sample_;
  const Piece* pieces = sample_pieces(index);
  const SampleMotion& motion = sample_motion(index);
  const double inflation = motion.inflation_m;
  const bool may_stop = params_.neighbours_may_stop;
  // Every point the sample's pieces pass lies within its arc length of the start.
  const double travel = motion.travel_m;
  const std::size_t count = near_moving_.size();
  for (std::size_t q = 0; q < count; ++q) {
    std::size_t j = last_blocker_ + q;
    if (j >= count) j -= count;
    const NearDisc& d = near_moving_[j];
    if (d.may_skip(may_stop) && d.beyond_reach(inflation, travel)) continue;
    const double limit = d.limit_sq(inflation);
    const double* px = &near_piece_x_[j * m];
    const double* py = &near_piece_y_[j * m];
    for (std::size_t k = 0; k < m; ++k) {
      const Piece& pc = pieces[k];
      if (comes_within(px[k], py[k], pc.start_x, pc.start_y, pc.vel_x, pc.vel_y, d.vel_x, d.vel_y, piece_s_, limit)) {
        last_blocker_ = j;
        return false;
      }
    }
    if (may_stop && d.stop_check && !clear_within_period(index, d, 0.0)) {
      last_blocker_ = j;
      return false;
    }
  }
  return near_statics_.empty() || statics_admissible(index, pose);
}

// The first test of admissible() for disc j (its cone over the horizon) on every grid sample
// at once, in the same arithmetic: hit_[i] is 1 when the disc's cone alone rules sample i out.
void VoPlanner::cone_filter(std::size_t j) {
  const SampleSet& g = grid();
  const std::size_t n = grid_count_;
  const NearDisc d = near_moving_[j];  // (a copy: the stores below cannot change it)
  const bool may_skip = d.may_skip(params_.neighbours_may_stop);
  const double* inflation = g.inflation_lane.data();
  const double* travel = g.travel_lane.data();
  double* limit = limit_.data();
  double* hit = hit_.data();
  for (std::size_t i = 0; i < n; ++i) {
    limit[i] = d.limit_sq(inflation[i]);
    hit[i] = 0.0;
  }
  sweep_pieces(j, true, inf);
  if (!may_skip) return;
  for (std::size_t i = 0; i < n; ++i) hit[i] = d.beyond_reach(inflation[i], travel[i]) ? 0.0 : hit[i];
}

// For the fallback's search: hit_[i] is 1 when grid sample i surely touches disc j (with the
// margins, as time_to_collision counts) before until_s, so that its time to contact is below
// that. Surely: its path must enter the disc shrunk by a part in 1e9, which no rounding of the
// contact time's square root can undo; a sample that only grazes the disc is left to
// time_to_collision. Division- and root-free like cone_filter, and vectorised the same way.
void VoPlanner::contact_filter(std::size_t j, double until_s) {
  const SampleSet& g = grid();
  const std::size_t n = grid_count_;
  const NearDisc d = near_moving_[j];  // (a copy: the stores below cannot change it)
  const double reach = std::min(d.radius_m, d.distance_m) * (1.0 - 1e-9);
  const double* inflation = g.inflation_lane.data();
  double* limit = limit_.data();
  double* hit = hit_.data();
  for (std::size_t i = 0; i < n; ++i) {
    const double r = reach + inflation[i] * (1.0 - 1e-9);
    limit[i] = r * r;
    hit[i] = 0.0;
  }
  sweep_pieces(j, false, until_s);
}

// grid_pass of disc j against every grid sample's pieces that start before until_s, each over
// its part before until_s (all of every piece for until_s = +inf), with limit_ and into hit_.
void VoPlanner::sweep_pieces(std::size_t j, bool now, double until_s) {
  const SampleSet& g = grid();
  const std::size_t n = grid_count_, m = pieces_per_sample_;
  const NearDisc& d = near_moving_[j];
  for (std::size_t k = 0; k < m; ++k) {
    const double start_s = piece_s_ * static_cast<double>(k);
    if (start_s >= until_s) break;
    const double px = near_piece_x_[j * m + k], py = near_piece_y_[j * m + k];
    const SampleSet::PieceLanes l = g.piece_lanes(k);
    grid_pass(now, n, px, py, l.start_x, l.start_y, l.vel_x, l.vel_y, d.vel_x, d.vel_y,
              std::min(piece_s_, until_s - start_s), limit_.data(), hit_.data());
  }
}

bool VoPlanner::statics_admissible(std::size_t index, const Pose2& pose) const {
  const std::size_t m = pieces_per_sample_;
  const Piece* pieces = sample_static_pieces(index);
  const double inflation = sample_static_inflation(index);
  const double c = std::cos(pose.theta), sn = std::sin(pose.theta);
  const Vec2 p = pose.position();
  // The pieces in the world frame, once for all obstacles.
  Vec2 from[16], to[16];
  for (std::size_t k = 0; k < m; ++k) {
    from[k] = p + rotate(Vec2(pieces[k].start_x, pieces[k].start_y), c, sn);
    to[k] = from[k] + rotate(Vec2(pieces[k].vel_x, pieces[k].vel_y), c, sn) * static_piece_s_;
  }
  const double clearance = robot_radius_ + params_.safety_margin_m;
  for (const NearStatic& ns : near_statics_) {
    const StaticObstacle& o = *ns.obstacle;
    const bool inside_margin = ns.distance_m < clearance;
    for (std::size_t k = 0; k < m; ++k) {
      double dist;
      if (o.kind == StaticObstacle::Kind::circle) {
        dist = std::max(0.0, point_segment_distance(o.circle.center, from[k], to[k]) - o.circle.radius_m);
      } else {
        dist = segment_polygon_distance(o.polygon, from[k], to[k]);
      }
      if (inside_margin) {
        // As for discs: no closer than now, and the arc not into contact.
        const double least = ns.distance_m < robot_radius_
                                 ? ns.distance_m - 1e-9
                                 : std::max(ns.distance_m - 1e-9, robot_radius_ + inflation);
        if (dist < least) return false;
      } else if (dist < clearance + inflation) {
        return false;
      }
    }
  }
  return true;
}

double VoPlanner::time_to_collision(std::size_t index, const Pose2& pose, double cutoff_s, bool with_margin,
                                     std::size_t* first_disc) const {
  const std::size_t m = pieces_per_sample_;
  double first = params_.horizon_s;
  const Piece* pieces = sample_pieces(index);
  const double inflation = sample_motion(index).inflation_m;
  const std::size_t count = near_moving_.size();
  const std::size_t from = first_disc != nullptr && *first_disc < count ? *first_disc : 0;
  for (std::size_t q = 0; q < count; ++q) {
    std::size_t j = from + q;
    if (j >= count) j -= count;
    const NearDisc& d = near_moving_[j];
    // As in admissible(): close to contact, an arc that strays from its chord by more than
    // the gap may touch at once, whatever its chord does.
    const double gap = d.distance_m - d.contact_m;
    if (d.inside_margin && gap >= 0.0 && inflation > gap) {
      if (first_disc != nullptr) *first_disc = j;
      return 0.0;
    }
    const double reach = with_margin ? d.radius_m : d.contact_m;
    const double r = std::min(reach, d.distance_m) + inflation;
    for (std::size_t k = 0; k < m && piece_s_ * static_cast<double>(k) < first; ++k) {
      const Piece& pc = pieces[k];
      const Vec2 P(near_piece_x_[j * m + k] - pc.start_x, near_piece_y_[j * m + k] - pc.start_y);
      const Vec2 U(pc.vel_x - d.vel_x, pc.vel_y - d.vel_y);
      const double t = disc_contact_time(P, U, r, piece_s_);
      if (std::isfinite(t)) {
        first = std::min(first, piece_s_ * static_cast<double>(k) + t);
        break;
      }
    }
    if (first <= cutoff_s || first <= 0.0) {
      if (first_disc != nullptr) *first_disc = j;
      return std::max(0.0, first);  // (0 is exact)
    }
  }
  if (near_statics_.empty()) return std::max(0.0, first);
  const Piece* spieces = sample_static_pieces(index);
  const double static_inflation = sample_static_inflation(index);
  const double c = std::cos(pose.theta), sn = std::sin(pose.theta);
  const Vec2 p = pose.position();
  const double clearance = robot_radius_ + params_.safety_margin_m;
  const double reach = with_margin ? clearance : robot_radius_;
  for (const NearStatic& ns : near_statics_) {
    const StaticObstacle& o = *ns.obstacle;
    const double gap = ns.distance_m - robot_radius_;
    if (ns.distance_m < clearance && gap >= 0.0 && static_inflation > gap) return 0.0;
    const double limit = std::min(reach, ns.distance_m - 1e-9) + static_inflation;
    for (std::size_t k = 0; k < m && static_piece_s_ * static_cast<double>(k) < first; ++k) {
      const Piece& pc = spieces[k];
      const Vec2 a = p + rotate(Vec2(pc.start_x, pc.start_y), c, sn);
      const Vec2 velocity = rotate(Vec2(pc.vel_x, pc.vel_y), c, sn);
      auto distance_along = [&](double s) {
        const Vec2 b = a + velocity * s;
        if (o.kind == StaticObstacle::Kind::circle) {
          return std::max(0.0, point_segment_distance(o.circle.center, a, b) - o.circle.radius_m);
        }
        return segment_polygon_distance(o.polygon, a, b);
      };
      if (distance_along(static_piece_s_) >= limit) continue;
      // Bisection on the first time the swept piece comes too close (its distance never grows
      // with s), to static_contact_resolution_s: far below the fallback's tie of 1e-9 s, so that
      // the times it compares are the contact times (twenty halvings of a piece left up to 2 us,
      // and the fallback took a sample that touches a box at once over one clear for 3 ns). It
      // stops sooner once the rest cannot matter: contact surely at or before cutoff_s, or not
      // before the earliest contact found so far. lo never passes the contact time.
      const double t0 = static_piece_s_ * static_cast<double>(k);
      double lo = 0.0, hi = distance_along(0.0) < limit ? 0.0 : static_piece_s_;
      for (int it = 0; it < 64 && hi - lo > static_contact_resolution_s && t0 + hi > cutoff_s && t0 + lo < first;
           ++it) {
        const double mid = 0.5 * (lo + hi);
        if (distance_along(mid) < limit) hi = mid; else lo = mid;
      }
      first = std::min(first, t0 + lo);
      break;
    }
    if (first <= cutoff_s) break;
  }
  return std::max(0.0, first);
}

double VoPlanner::predicted_clearance(std::size_t index, const Pose2& pose, double until_s) const {
  const std::size_t m = pieces_per_sample_;
  const Piece* pieces = sample_pieces(index);
  const double inflation = sample_motion(index).inflation_m;
  double least = inf;
  for (std::size_t j = 0; j < near_moving_.size(); ++j) {
    const NearDisc& d = near_moving_[j];
    for (std::size_t k = 0; k < m; ++k) {
      const double t0 = piece_s_ * static_cast<double>(k);
      if (t0 >= until_s) break;
      const Piece& pc = pieces[k];
      const Vec2 P(near_piece_x_[j * m + k] - pc.start_x, near_piece_y_[j * m + k] - pc.start_y);
      const Vec2 U(pc.vel_x - d.vel_x, pc.vel_y - d.vel_y);
      const double span = std::min(piece_s_, until_s - t0);
      least = std::min(least, d.scale * (std::sqrt(closest_squared(P, U, span)) - d.radius_m - inflation));
    }
  }
  if (near_statics_.empty()) return least;
  const Piece* spieces = sample_static_pieces(index);
  const double static_inflation = sample_static_inflation(index);
  const double c = std::cos(pose.theta), sn = std::sin(pose.theta);
  const Vec2 p = pose.position();
  const double clearance = robot_radius_ + params_.safety_margin_m + static_inflation;
  for (const NearStatic& ns : near_statics_) {
    const StaticObstacle& o = *ns.obstacle;
    for (std::size_t k = 0; k < m; ++k) {
      const double t0 = static_piece_s_ * static_cast<double>(k);
      if (t0 >= until_s) break;
      const double span = std::min(static_piece_s_, until_s - t0);
      const Vec2 a = p + rotate(Vec2(spieces[k].start_x, spieces[k].start_y), c, sn);
      const Vec2 b = a + rotate(Vec2(spieces[k].vel_x, spieces[k].vel_y), c, sn) * span;
      // A distance, 0 when the piece enters the obstacle, as for polygons and in the tests of
      // contact: a circle's depth would rank two pieces through it by how deep they go, where
      // a box's cannot, and the ranking would no longer be by distance to the margins.
      const double dist = o.kind == StaticObstacle::Kind::circle
                              ? std::max(0.0, point_segment_distance(o.circle.center, a, b) - o.circle.radius_m)
                              : segment_polygon_distance(o.polygon, a, b);
      least = std::min(least, dist - clearance);
    }
  }
  return least;
}

bool VoPlanner::next_bucket() {
  const auto buckets = static_cast<std::size_t>(bucket_count_);
  while (next_bucket_ < buckets) {
    const std::size_t b = next_bucket_++;
    const int lo = bucket_start_[b], hi = bucket_start_[b + 1];
    if (lo == hi) continue;
    // Insertion sort by penalty: the bucket holds its samples in index order and the sort is
    // stable, so ties keep the lower index first, as a full sort by (penalty, index) would.
    for (int i = lo + 1; i < hi; ++i) {
      const int item = bucket_items_[static_cast<std::size_t>(i)];
      const double key = penalty_[item];
      int k = i - 1;
      while (k >= lo && penalty_[bucket_items_[static_cast<std::size_t>(k)]] > key) {
        bucket_items_[static_cast<std::size_t>(k + 1)] = bucket_items_[static_cast<std::size_t>(k)];
        --k;
      }
      bucket_items_[static_cast<std::size_t>(k + 1)] = item;
    }
    order_.insert(order_.end(), bucket_items_.begin() + lo, bucket_items_.begin() + hi);
    return true;
  }
  return false;
}

PlanResult VoPlanner::plan(const PlannerRobot& robot, const Twist& preferred, const Vec2& target,
                           const std::vector<MovingDisc>& moving,
                           const std::vector<StaticObstacle>& statics, double dt_s,
                           const Vec2* slot_ahead) {
  return plan(robot, preferred, target, moving.data(), moving.size(), statics.data(), statics.size(),
              dt_s, slot_ahead);
}

void VoPlanner::reserve(std::size_t moving, std::size_t statics) {
  near_moving_.reserve(moving);
  near_piece_x_.reserve(moving * pieces_per_sample_);
  near_piece_y_.reserve(moving * pieces_per_sample_);
  near_statics_.reserve(statics);
}

PlanResult VoPlanner::plan(const PlannerRobot& robot, const Twist& preferred, const Vec2& target,
                           const MovingDisc* moving, std::size_t moving_count,
                           const StaticObstacle* statics, std::size_t static_count, double dt_s,
                           const Vec2* slot_ahead) {
  PlanResult out;
  const bool robot_ok = is_finite(robot.pose) && is_finite(robot.current) &&
                        std::isfinite(robot.radius_m) && robot.radius_m > 0.0 &&
                        is_finite(preferred) && is_finite(target) && std::isfinite(dt_s) &&
                        dt_s > 0.0 && (slot_ahead == nullptr || is_finite(*slot_ahead));
  if (!robot_ok) {
    out.status = PlanStatus::invalid_input;
    return out;
  }
  for (const MovingDisc& d : Range<MovingDisc>{moving, moving_count}) {
    if (!is_finite(d.position) || !is_finite(d.velocity) || !std::isfinite(d.radius_m) ||
        !(d.radius_m > 0.0)) {
      out.status = PlanStatus::invalid_input;
      return out;
    }
  }

  // The samples' motion over the control period, for the stop test: recomputed only when the
  // period changes (the grid below fills it for the samples it rebuilds).
  if (dt_s != period_s_) {
    period_s_ = dt_s;
    for (std::size_t i = 0; i < sample_count_; ++i) fill_period(i);
  }
  // The window of reachable commands; rebuild the grid only when it moved.
  const VelocityWindow window = drive_.has_acceleration_limits()
                                    ? dynamic_window(robot.current, dt_s, drive_)
                                    : dynamic_window({}, 0.0, drive_);
  if (!grid_valid_ || window.v_lo != grid_window_.v_lo || window.v_hi != grid_window_.v_hi ||
      window.w_lo != grid_window_.w_lo || window.w_hi != grid_window_.w_hi) {
    build_grid(window);
  }
  const std::size_t stop_index = grid_count_ - 1, pref_index = grid_count_, align_index = grid_count_ + 1;
  Twist pref = apply_limits(preferred, robot.current, dt_s, drive_);
  pref.v = std::clamp(pref.v, window.v_lo, window.v_hi);
  pref.w = std::clamp(pref.w, window.w_lo, window.w_hi);
  // Its static pieces are made below if a static is in range, its heading only if it is not free.
  fill_motion(extra_, 0, pref, false);

  // Obstacles in range that the robot could reach within the horizon, turned into its frame.
  robot_radius_ = robot.radius_m;
  const Vec2 p = robot.pose.position();
  const double c = std::cos(robot.pose.theta), sn = std::sin(robot.pose.theta);
  const double reach = std::max(std::abs(window.v_lo), std::abs(window.v_hi));
  const std::size_t m = pieces_per_sample_;
  // Sized for every disc given, cut to those kept below (no call per element).
  near_moving_.resize(moving_count);
  std::size_t kept = 0;
  bool any_stop_check = false;  // some disc's period tests apply (NearDisc::stop_check)
  near_piece_x_.resize(moving_count * m);
  near_piece_y_.resize(moving_count * m);
  last_blocker_ = 0;
  // Reciprocal modes as a virtual disc. Let x(t) be the sample's arc (robot frame), p, v_B the
  // other robot's position and velocity, v_A the robot's own velocity now and R the sum of radii
  // plus the margin. Under rvo the other robot is taken to make the mirror image of the robot's
  // change of velocity, so over the horizon it is at p + v_B t - (x(t) - v_A t), and the sample
  // is admissible when |p + (v_A + v_B) t - 2 x(t)| >= R for t in [0, tau]: for a straight
  // sample u, 2u - v_A - v_B outside the truncated cone of (p, R). Halved, that is
  // |p / 2 + (v_A + v_B) t / 2 - x(t)| >= R / 2: the plain test of the robot's arc against a
  // virtual disc at p / 2 (the midpoint) that moves at (v_A + v_B) / 2 and has the combined
  // radius R / 2. So the piece-wise arc test below, its inflation (the robot's own arc-to-chord
  // deviation, unchanged) and the time to contact apply unchanged, at no cost per sample.
  // hrvo keeps that frame (same cap, R / 2 at p / 2) but moves the virtual disc at the hybrid
  // apex of Snape et al. (2011) instead: its untruncated cone is the HRVO exactly (the cone of
  // (p / 2, R / 2) is that of (p, R), translated to the apex). Clearances in this frame are half
  // the real ones: NearDisc::scale turns them back.
  const Vec2 own_local(robot.current.v, 0.0);  // v_A in the robot frame
  const bool reciprocal = params_.reciprocity != Reciprocity::vo;
  for (const MovingDisc& d : Range<MovingDisc>{moving, moving_count}) {
    const Vec2 rel = d.position - p;
    const double dist = rel.norm();
    const double combined = robot.radius_m + d.radius_m + moving_margin_m_;
    if (dist > params_.neighbour_range_m + d.radius_m) continue;
    Vec2 rel_local, vel_local;
    double r = combined, dist_frame = dist, speed = d.velocity.norm(), scale = 1.0;
    // Inside the margin the robot does not count on the other's share: "no closer than now"
    // on the real relative motion, as for a human, so that a press never tightens.
    if (reciprocal && d.reciprocating && dist >= combined) {
      rel_local = rotate(rel, c, -sn);
      vel_local = reciprocal_apex(params_.reciprocity, rel_local, own_local, rotate(d.velocity, c, -sn),
                                  combined);
      rel_local *= 0.5;
      r = 0.5 * combined;
      dist_frame = 0.5 * dist;
      speed = vel_local.norm();
      scale = 2.0;
    }
    // Piece inflation never exceeds the arc length, so 2 * reach * horizon bounds the reach.
    if (dist_frame - r > (2.0 * reach + speed) * params_.horizon_s) continue;
    if (scale == 1.0) {
      rel_local = rotate(rel, c, -sn);
      vel_local = rotate(d.velocity, c, -sn);
    }
    // Touching is the sum of radii; a virtual disc's frame halves its margin like its radius.
    // The tests over one control period (neighbours_may_stop, and passive safety's within
    // reach) concern only a disc the robot and it could close the gap to within the period:
    // the robot's arc strays from its chord by at most its length, so 2 reach dt for the
    // robot, its speed times dt for the disc.
    const double contact_real = robot.radius_m + d.radius_m;
    const double own_speed = d.velocity.norm();
    const bool stop_check = dist - contact_real <= (2.0 * reach + own_speed) * dt_s;
    const Vec2 now_local = scale == 1.0 ? rel_local : Vec2(2.0 * rel_local);
    // Assigned in place: GCC compiled push_back of this braced temporary to a `rep movs` copy,
    // slow for 120 bytes; without it the planner took 0.80 of its time at n = 10,000 (0.96-0.98
    // at n = 100 and in the crowd; the same calls on two planner sets in one process).
    near_moving_[kept] = {vel_local.x(), vel_local.y(), r, r - moving_margin_m_ / scale, dist_frame,
                          dist_frame * dist_frame, dist_frame < r, scale, stop_check, now_local.x(),
                          now_local.y(), contact_real, speed * params_.horizon_s, own_speed, d.reciprocating};
    any_stop_check = any_stop_check || stop_check;
    const std::size_t at = kept++ * m;
    for (std::size_t k = 0; k < m; ++k) {
      const double t0 = piece_s_ * static_cast<double>(k);
      near_piece_x_[at + k] = rel_local.x() + vel_local.x() * t0;
      near_piece_y_[at + k] = rel_local.y() + vel_local.y() * t0;
    }
  }
  near_moving_.resize(kept);
  // The period tests (clear_within_period) read this call's samples' period motion only for
  // a disc with stop_check: without one it is not made (two sines and a store fewer).
  if (any_stop_check) fill_period(pref_index);
  near_piece_x_.resize(kept * m);
  near_piece_y_.resize(kept * m);
  near_statics_.clear();
  const double static_reach = 2.0 * reach * params_.static_horizon_s + robot.radius_m +
                              params_.safety_margin_m;
  for (const StaticObstacle& o : Range<StaticObstacle>{statics, static_count}) {
    const double dist = point_obstacle_distance(o, p);
    if (dist > params_.neighbour_range_m || dist > static_reach) continue;
    near_statics_.push_back({&o, dist});
  }
  auto fill_static_pieces = [&](std::size_t index) {
    if (near_statics_.empty()) return;
    const std::size_t e = index - grid_count_;
    fill_pieces(&extra_.static_pieces[e * m], extra_.static_inflation[e], extra_.twist[e], params_.static_horizon_s);
  };
  fill_static_pieces(pref_index);
  out.obstacles_considered = static_cast<int>(near_moving_.size() + near_statics_.size());

  // The preferred command unchanged when it is admissible (no penalty is needed for that).
  out.samples_evaluated = 1;
  if (admissible(pref_index, robot.pose)) {
    out.command = pref;
    out.status = PlanStatus::free;
    last_evaluated_ = out.samples_evaluated;
    return out;
  }
  fill_heading(extra_, 0);

  // Turning on the spot until the robot faces its target at mid-horizon: the grid's turn rates
  // rarely hit that heading, and without it a robot whose way ahead is blocked weighs "stop"
  // against turns that overshoot, stops, and waits for ever.
  {
    const Vec2 to = target - p;
    const double bearing = to.squaredNorm() > 1e-18 ? std::atan2(to.y(), to.x()) : robot.pose.theta;
    const double turn = wrap_angle(bearing - robot.pose.theta);
    fill_sample(extra_, 1,
                {std::clamp(0.0, window.v_lo, window.v_hi),
                 std::clamp(2.0 * turn / params_.horizon_s, window.w_lo, window.w_hi)},
                false);
    if (any_stop_check) fill_period(align_index);
    fill_static_pieces(align_index);
  }

  // Penalties: distance to the preferred velocity and consistency with the target direction,
  // for every sample at once.
  const Vec2 to_target = target - p;
  const double target_dist = to_target.norm();
  const double speed_scale = 1.0 / std::max(drive_.v_max_mps, -drive_.v_min_mps);
  const double pvx = extra_.chord_vx[0], pvy = extra_.chord_vy[0], pref_speed = extra_.chord_speed[0];
  // The target direction in the robot frame; with the robot on its target the terms that use
  // it drop out (weight 0: a term that is 0 leaves the sum's bits as they were).
  const Vec2 local = target_dist > 1e-9 ? Vec2(rotate(to_target / target_dist, c, -sn)) : Vec2::Zero();
  const double weight_heading = target_dist > 1e-9 ? params_.weight_heading : 0.0;
  const double weight_keep_right = target_dist > 1e-9 ? params_.weight_keep_right : 0.0;
  // One pass over the samples, the terms summed in this order:
  // - the distance of the chord velocity from the preferred one;
  // - heading: how far the sample's direction turns from the target direction;
  // - keep right: a sample that drives left of the target direction pays for it, so that an
  //   avoiding robot passes others on their left and robots that meet head on pick mirrored
  //   sides instead of dancing;
  // - going round rather than slowing: a sample slower than the preferred command pays for the
  //   speed it loses, so that a robot does not slow down just to push a conflict beyond the
  //   horizon (the truncated cone's way into a standstill).
  // (The grid's samples and this call's two, from their two sets, into one array.)
  auto penalties = [&](const SampleSet& set, auto&& into) {
    into = (params_.weight_command * ((set.chord_vx - pvx).square() + (set.chord_vy - pvy).square()).sqrt()) *
               speed_scale +
           weight_heading * (0.5 * (1.0 - (set.dir_x * local.x() + set.dir_y * local.y()))) +
           weight_keep_right * (local.x() * set.dir_y - local.y() * set.dir_x).max(0.0) +
           (params_.weight_slowdown * speed_scale) * (pref_speed - set.chord_speed).max(0.0);
  };
  const auto grid_size = static_cast<Eigen::Index>(grid_count_);
  penalties(grid(), penalty_.head(grid_size));
  penalties(extra_, penalty_.tail(2));
  // Formation-aware avoidance: the distance from where the sample is at slot_lookahead_s to
  // where the slot will be then, in units of the farthest the robot drives in that time.
  if (slot_ahead != nullptr && params_.weight_slot > 0.0) {
    const Vec2 slot = rotate(*slot_ahead - p, c, -sn);  // robot frame
    const double reach_scale = speed_scale / params_.slot_lookahead_s;
    auto slot_term = [&](const SampleSet& set, auto&& into) {
      into += (params_.weight_slot * reach_scale) *
             ((set.ahead_x - slot.x()).square() + (set.ahead_y - slot.y()).square()).sqrt();
    };
    slot_term(grid(), penalty_.head(grid_size));
    slot_term(extra_, penalty_.tail(2));
  }

  // Best-first over the rest: the first admissible sample in penalty order is the optimum.
  // The order is built lazily: a counting sort into buckets by penalty (monotone, so bucket
  // order never contradicts penalty order), then each bucket is sorted only when reached.
  // The range over every sample (the preferred and unusable ones too: only monotony matters).
  // The preferred and unusable samples go to one more bucket, past the last, that the search
  // never reaches: the passes below then have no branch.
  const double lo = penalty_.minCoeff(), hi = penalty_.maxCoeff();
  const int buckets = bucket_count_;
  const double scale = hi > lo ? static_cast<double>(buckets) / (hi - lo) : 0.0;
  // (Raw pointers: the passes over every sample are a large share of a call that avoids.)
  bucket_of_ = ((penalty_ - lo) * scale).min(static_cast<double>(buckets - 1)).cast<int>();
  int* bucket_of = bucket_of_.data();
  int* start = bucket_start_.data();
  std::fill(bucket_start_.begin(), bucket_start_.end(), 0);
  const char* grid_usable = grid().usable.data();
  for (std::size_t i = 0; i < grid_count_; ++i) {
    const int b = grid_usable[i] != 0 ? bucket_of[i] : buckets;
    bucket_of[i] = b;
    ++start[b + 1];
  }
  bucket_of[pref_index] = buckets;
  if (extra_.usable[align_index - grid_count_] == 0) bucket_of[align_index] = buckets;
  ++start[buckets + 1];
  ++start[bucket_of[align_index] + 1];
  for (std::size_t b = 0; b + 1 < bucket_start_.size(); ++b) start[b + 1] += start[b];
  order_.assign(bucket_start_.begin(), bucket_start_.end() - 1);  // fill positions (scratch)
  int* fill = order_.data();
  int* items = bucket_items_.data();
  for (std::size_t i = 0; i < sample_count_; ++i) items[fill[bucket_of[i]]++] = static_cast<int>(i);
  order_.clear();
  next_bucket_ = 0;
  // A robot whose last search tested many samples (or found none admissible: it tested all)
  // is likely to again: for it the nearest disc's cone first rules out its samples for the
  // whole grid at once (cone_filter), and the search skips those without a test. The answer
  // and samples_evaluated stay the search's. (On the dense Circle, n = 100, thresholds from 30
  // to 403 samples of the default grid's 403 cost the same within 1 %, 4 % less than none.)
  constexpr int filter_from = 100;
  const bool filtered = !near_moving_.empty() && last_evaluated_ >= filter_from;
  if (filtered) cone_filter(0);
  for (std::size_t next = 0;; ++next) {
    if (next == order_.size() && !next_bucket()) break;
    const std::size_t index = static_cast<std::size_t>(order_[next]);
    ++out.samples_evaluated;
    if (filtered && index < grid_count_ && hit_[index] != 0.0) continue;
    if (admissible(index, robot.pose)) {
      out.command = sample_twist(index);
      out.status = PlanStatus::avoiding;
      last_evaluated_ = out.samples_evaluated;
      return out;
    }
  }
  // Nothing is admissible: take the sample that stays clear longest (the longest time to
  // contact, best_ttc), or rather, of those that stay clear within 1e-9 s of that long, the
  // one that enters the obstacles' margins least during the next control period (one that stays
  // out of them counts as 0; ties within 1e-12 m), then keeps farthest from them over the
  // horizon, then the least penalty. In a crowd that already presses on the robot
  // every sample "touches" at once (time 0); the clearances then tell backing off from driving
  // on into the press, which least penalty alone would choose.
  //
  // Which samples those are does not depend on the order they are visited in, so the search
  // starts where the last call's fallback was (a robot stuck in a press stays stuck for a
  // while, and its best sample moves little) and so sets a high bar early: a sample is dropped
  // as soon as one disc brings its contact 2e-9 s below the best so far, which puts it out of
  // the running for good. ttc_ then holds the exact time of every sample not dropped and, for
  // those dropped, a value below best_ttc - 1e-9 (-inf for those contact_filter drops).
  double best_ttc = -inf;
  auto visit = [&](std::size_t index) {
    const double ttc = ttc_[index] = time_to_collision(index, robot.pose, best_ttc - 2e-9, true, &last_dropper_);
    best_ttc = std::max(best_ttc, ttc);
  };
  const std::size_t hint = fallback_hint_;
  const bool hinted = hint < sample_count_ && hint != pref_index && bucket_of[hint] < buckets;
  if (hinted) visit(hint);
  visit(pref_index);
  // With that bar set, the nearest disc rules out at once every grid sample that surely
  // touches it before the bar (contact_filter): those are out of the running.
  const bool bounded = !near_moving_.empty() && best_ttc > 2e-9;
  if (bounded) contact_filter(0, best_ttc - 2e-9);
  for (int index : order_) {
    const auto i = static_cast<std::size_t>(index);
    if (hinted && i == hint) continue;
    if (bounded && i < grid_count_ && hit_[i] != 0.0) {
      ttc_[i] = -inf;
      continue;
    }
    visit(i);
  }
  std::size_t best = pref_index;
  double best_near = -inf, best_clearance = -inf;
  // "During the next control period" is the whole period, even when it spans more than one
  // piece (predicted_clearance takes any time span).
  auto consider = [&](std::size_t index) {
    if (ttc_[index] < best_ttc - 1e-9) return;
    const double near = std::min(0.0, predicted_clearance(index, robot.pose, dt_s));
    if (near < best_near - 1e-12) return;
    const double clearance = predicted_clearance(index, robot.pose, params_.horizon_s);
    if (near > best_near + 1e-12 || clearance > best_clearance) {
      best_near = near;
      best_clearance = clearance;
      best = index;
    }
  };
  consider(pref_index);
  for (int index : order_) consider(static_cast<std::size_t>(index));
  fallback_hint_ = best;
  last_evaluated_ = out.samples_evaluated;
  out.time_to_collision_s = best_ttc;
  // Passive safety: if even that sample touches (the sum of radii, without the margin) sooner
  // than the robot can stop, it stops (the slowest command within reach), so that the contact
  // finds it at rest rather than driving.
  if (params_.passive_safety) {
    double stop_s = dt_s;
    if (std::isfinite(drive_.accel_max_mps2)) stop_s += std::abs(robot.current.v) / drive_.accel_max_mps2;
    // (The time is capped at the horizon: a sample that touches nothing within it gives the
    // horizon, which is no contact, however long stopping takes.)
    const double touch_s = time_to_collision(best, robot.pose, stop_s, false);
    // It also stops when, within the period, the sample would come within reach of a disc that
    // moves on at its speed in any direction (a stopped disc is the least of these), or would
    // take more than half the gap to another robot: pressed like this one, it may pick its own
    // fallback towards this one in the same period, and two halves of a gap never meet.
    bool within_reach = false;
    for (const NearDisc& d : near_moving_) {
      if (!d.stop_check) continue;
      double extra = d.speed_mps * dt_s;
      if (d.reciprocating) extra = std::max(extra, 0.5 * (std::hypot(d.now_x, d.now_y) - d.contact_real));
      within_reach = within_reach || !clear_within_period(best, d, extra);
    }
    if ((touch_s <= stop_s && touch_s < params_.horizon_s) || within_reach) {
      out.command = sample_twist(stop_index);
      out.status = PlanStatus::braking;
      return out;
    }
  }
  out.command = sample_twist(best);
  out.status = PlanStatus::no_admissible;
  return out;
}

}  // namespace vofleet
