// The test of one sample against this call's obstacles: no piece of its motion may enter a
// moving disc's cone or come too near a static obstacle, and with neighbours_may_stop it must
// keep out of contact during the control period with every disc held where it is now.
#include <algorithm>
#include <cmath>

#include "vo_internal.hpp"
#include "vofleet/vo_planner.hpp"

namespace vofleet {

using vo_internal::bound_slack_m;
using vo_internal::closest_squared;
using vo_internal::comes_within;
using vo_internal::inf;
using vo_internal::rotate;

bool VoPlanner::clear_within_period(std::size_t index, const NearDisc& d, double extra_m) const {
  const Vec2 P(d.now_x, d.now_y);
  const PeriodMotion period = sample_period(index);
  const Vec2 U(period.vx, period.vy);
  const double reach = d.contact_real + period.inflation_m + extra_m;
  const double limit = std::min(P.squaredNorm() - 1e-12, reach * reach);
  return closest_squared(P, U, period_s_) >= limit;
}

// Two robots that run this planner never meet within a control period: each takes at most half
// of the gap between them, measured along the line between their centres now. With n the unit
// vector from the robot to the other and d(t) the robot's displacement, d(t).n <= gap / 2 for
// the one and -d'(t).n <= gap / 2 for the other give (p' - p)(t).n >= distance - gap = the sum
// of radii, so they cannot touch, whichever command each picks. (A ball round the other's
// position now, of radius distance - gap / 2, would not do: moving sideways, both could take
// more than half the gap along the line.) A robot that does not apply it to the other (the gap
// is more than its stop_check reach) cannot take half the gap within the period anyway. Over
// the period the displacement's part along n is at most the chord's (>= 0) plus the arc's
// deviation from the chord point, and never more than the arc's length.
bool VoPlanner::keeps_to_half_gap(std::size_t index, const NearDisc& d) const {
  if (!(d.half_gap_m < inf)) return true;
  const PeriodMotion period = sample_period(index);
  const double along = (period.vx * d.now_x + period.vy * d.now_y) / std::sqrt(d.now_x * d.now_x + d.now_y * d.now_y);
  const double length = std::abs(sample_twist(index).v) * period_s_;
  return std::min(std::max(0.0, along * period_s_) + period.inflation_m, length) <= d.half_gap_m - 1e-12;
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
  Piece scratch[16];  // (arc_segments <= 16)
  const Piece* pieces = sample_pieces(index, scratch);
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
    if (d.stop_check && ((may_stop && !clear_within_period(index, d, 0.0)) ||
                         !keeps_to_half_gap(index, d))) {
      last_blocker_ = j;
      return false;
    }
  }
  return near_statics_.empty() || statics_admissible(index, pose);
}

bool VoPlanner::statics_admissible(std::size_t index, const Pose2& pose) const {
  const std::size_t m = pieces_per_sample_;
  Piece scratch[16];
  const Piece* pieces = sample_static_pieces(index, scratch);
  const double inflation = sample_static_inflation(index);
  const double c = heading_cos_, sn = heading_sin_;  // (of pose: this call's)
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
    // As for discs: inside the margin no closer than now, and the arc not into contact.
    const double least = !inside_margin              ? clearance + inflation
                         : ns.distance_m < robot_radius_ ? ns.distance_m - 1e-9
                                                         : std::max(ns.distance_m - 1e-9, robot_radius_ + inflation);
    for (std::size_t k = 0; k < m; ++k) {
      if (ns.edges.segment_distance_bound(from[k], to[k]) >= least + bound_slack_m) continue;  // surely far enough
      double dist;
      if (o.kind == StaticObstacle::Kind::circle) {
        dist = std::max(0.0, point_segment_distance(o.circle.center, from[k], to[k]) - o.circle.radius_m);
      } else {
        dist = segment_polygon_distance(o.polygon, from[k], to[k]);
      }
      if (dist < least) return false;
    }
  }
  return true;
}

}  // namespace vofleet
