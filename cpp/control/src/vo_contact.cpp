// Time to contact: when a sample's pieces first come within the margins (or within contact)
// of an obstacle, and how far from the margins they keep: what the fallback ranks samples by
// when none is admissible, and passive safety brakes for.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "vo_internal.hpp"
#include "vofleet/vo_planner.hpp"

namespace vofleet {

using vo_internal::bound_slack_m;
using vo_internal::closest_squared;
using vo_internal::inf;
using vo_internal::rotate;

double VoPlanner::time_to_collision(std::size_t index, const Pose2& pose, double cutoff_s, bool with_margin,
                                     std::size_t* first_disc) const {
  const std::size_t m = pieces_per_sample_;
  double first = params_.horizon_s;
  Piece scratch[16], static_scratch[16];  // (arc_segments <= 16)
  const Piece* pieces = sample_pieces(index, scratch);
  const SampleMotion& motion = sample_motion(index);
  const double inflation = motion.inflation_m;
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
    // A disc out of the sample's reach over the horizon (by more than any rounding of the times
    // below) is never touched: its test would find no time.
    if (d.beyond_reach(inflation + bound_slack_m, motion.travel_m)) continue;
    const double reach = with_margin ? d.radius_m : d.contact_m;
    const double r = std::min(reach, d.distance_m) + inflation;
    for (std::size_t k = 0; k < m && piece_s_ * static_cast<double>(k) < first; ++k) {
      const Piece& pc = pieces[k];
      const Vec2 P(near_piece_x_[j * m + k] - pc.start_x, near_piece_y_[j * m + k] - pc.start_y);
      const Vec2 U(pc.vel_x - d.vel_x, pc.vel_y - d.vel_y);
      const double t = circle_entry_time(P, U, r, piece_s_);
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
  const Piece* spieces = sample_static_pieces(index, static_scratch);
  const double static_inflation = sample_static_inflation(index);
  const double c = heading_cos_, sn = heading_sin_;  // (of pose: this call's)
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
      if (ns.edges.segment_distance_bound(a, a + velocity * static_piece_s_) >= limit + bound_slack_m) continue;  // never near
      // The first time the piece comes too close, in closed form (the entry into the obstacle
      // grown by the limit; the swept piece's distance never grows with s).
      const double s = first_time_within(o, a, velocity, limit, static_piece_s_);
      if (std::isfinite(s)) {
        first = std::min(first, static_piece_s_ * static_cast<double>(k) + s);
        break;
      }
    }
    if (first <= cutoff_s) break;
  }
  return std::max(0.0, first);
}

double VoPlanner::predicted_clearance(std::size_t index, const Pose2& pose, double until_s, double floor_m) const {
  const std::size_t m = pieces_per_sample_;
  Piece scratch[16], static_scratch[16];  // (arc_segments <= 16)
  const Piece* pieces = sample_pieces(index, scratch);
  const SampleMotion& motion = sample_motion(index);
  const double inflation = motion.inflation_m;
  // Within until_s a sample's chords keep within |v| t of the start, a disc within its speed
  // times t of where it is now: the share of their travels over the horizon that they close the
  // gap by at most.
  const double part = std::min(until_s, params_.horizon_s) / params_.horizon_s;
  double least = inf;
  for (std::size_t j = 0; j < near_moving_.size(); ++j) {
    const NearDisc& d = near_moving_[j];
    // A disc whose clearance is surely no lower than the least so far cannot lower it.
    const double lowest = d.distance_m - (motion.travel_m + d.travel_m) * part - d.radius_m - inflation;
    if (d.scale * lowest >= least + bound_slack_m) continue;
    for (std::size_t k = 0; k < m; ++k) {
      const double t0 = piece_s_ * static_cast<double>(k);
      if (t0 >= until_s) break;
      const Piece& pc = pieces[k];
      const Vec2 P(near_piece_x_[j * m + k] - pc.start_x, near_piece_y_[j * m + k] - pc.start_y);
      const Vec2 U(pc.vel_x - d.vel_x, pc.vel_y - d.vel_y);
      const double span = std::min(piece_s_, until_s - t0);
      least = std::min(least, d.scale * (std::sqrt(closest_squared(P, U, span)) - d.radius_m - inflation));
    }
    if (least < floor_m) return least;
  }
  if (near_statics_.empty()) return least;
  const Piece* spieces = sample_static_pieces(index, static_scratch);
  const double static_inflation = sample_static_inflation(index);
  const double c = heading_cos_, sn = heading_sin_;  // (of pose: this call's)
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
      if (ns.edges.segment_distance_bound(a, b) - clearance >= least + bound_slack_m) continue;  // cannot lower least
      // A distance, 0 when the piece enters the obstacle, as for polygons and in the tests of
      // contact: a circle's depth would rank two pieces through it by how deep they go, where
      // a box's cannot, and the ranking would no longer be by distance to the margins.
      const double dist = o.kind == StaticObstacle::Kind::circle
                              ? std::max(0.0, point_segment_distance(o.circle.center, a, b) - o.circle.radius_m)
                              : segment_polygon_distance(o.polygon, a, b);
      least = std::min(least, dist - clearance);
    }
    if (least < floor_m) return least;
  }
  return least;
}

}  // namespace vofleet
