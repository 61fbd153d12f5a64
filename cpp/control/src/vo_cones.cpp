// The velocity obstacles: the truncated cone of a disc (eq 12), the apex a reciprocating disc's
// cone moves to under rvo and hrvo, and the obstacles of one call in the robot's frame (the
// reciprocal modes as a virtual disc: the derivation is in gather_moving below).
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "vo_internal.hpp"
#include "vofleet/vo_planner.hpp"

namespace vofleet {

using vo_internal::inf;
using vo_internal::Range;
using vo_internal::rotate;

Vec2 reciprocal_apex(Reciprocity reciprocity, const Vec2& p, const Vec2& va, const Vec2& vb, double r) {
  if (reciprocity == Reciprocity::vo) return vb;
  const Vec2 rvo = 0.5 * (va + vb);
  if (reciprocity == Reciprocity::rvo) return rvo;
  const double dist = p.norm();
  if (!(dist > r)) return rvo;  // overlapping: no legs (Snape et al. fall back to the RVO too)
  const double opening = std::asin(r / dist);
  const double sin_twice = std::sin(2.0 * opening);  // det(right leg, left leg)
  if (sin_twice < 1e-6) return rvo;                   // legs almost parallel: no intersection
  const double bearing = std::atan2(p.y(), p.x());
  const Vec2 right(std::cos(bearing - opening), std::sin(bearing - opening));
  const Vec2 left(std::cos(bearing + opening), std::sin(bearing + opening));
  const Vec2 dv = va - vb;
  auto det = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
  if (det(p, dv) > 0.0) {
    // v_A left of the centre line: the RVO's left leg (rvo + t left) meets the VO's right leg
    // (vb + s right) where s det(right, left) = det(rvo - vb, left).
    return vb + (0.5 * det(dv, left) / sin_twice) * right;
  }
  // v_A right of (or on) the centre line: the RVO's right leg meets the VO's left leg, where
  // s det(left, right) = det(rvo - vb, right), det(left, right) = -sin_twice.
  return vb - (0.5 * det(dv, right) / sin_twice) * left;
}

bool in_truncated_cone(const Vec2& p, const Vec2& u, double r, double horizon_s) {
  const double pp = p.squaredNorm();
  const double c = pp - r * r;
  const double b = p.dot(u);
  if (c < 0.0) return b > 0.0;  // already overlapping: inside when closing in
  if (b <= 0.0) return false;   // moving apart (or sideways): the closest point is now
  const double a = u.squaredNorm();
  const double t = std::min(b / a, horizon_s);
  // |p - u t|^2 < r^2 at the closest time within the horizon.
  return pp - 2.0 * t * b + t * t * a < r * r;
}

VoCone truncated_cone(const Vec2& p, const Vec2& vb, double r, double horizon_s) {
  VoCone cone;
  cone.apex = vb;
  cone.cap_center = vb + p / horizon_s;
  cone.cap_radius = r / horizon_s;
  const double d = p.norm();
  cone.overlapping = d <= r;
  if (cone.overlapping || d <= 0.0) return cone;
  const double bearing = std::atan2(p.y(), p.x());
  const double half = std::asin(r / d);
  cone.left = Vec2(std::cos(bearing + half), std::sin(bearing + half));
  cone.right = Vec2(std::cos(bearing - half), std::sin(bearing - half));
  return cone;
}

// Obstacles in range that the robot could reach within the horizon, turned into its frame.
bool VoPlanner::gather_moving(const PlannerRobot& robot, const VelocityWindow& window, const MovingDisc* moving,
                              std::size_t moving_count, double dt_s) {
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
    // Another robot within reach in the period: this one takes at most half the gap to it
    // within the period (keeps_to_half_gap).
    const double half_gap = d.reciprocating && stop_check && dist > contact_real ? 0.5 * (dist - contact_real) : inf;
    // Assigned in place: GCC compiled push_back of this braced temporary to a `rep movs` copy,
    // slow for 120 bytes; without it the planner took 0.80 of its time at n = 10,000 (0.96-0.98
    // at n = 100 and in the crowd; the same calls on two planner sets in one process).
    near_moving_[kept] = {vel_local.x(), vel_local.y(), r, r - moving_margin_m_ / scale, dist_frame,
                          dist_frame * dist_frame, dist_frame < r, scale, stop_check, now_local.x(),
                          now_local.y(), contact_real, speed * params_.horizon_s, own_speed, d.reciprocating, half_gap};
    any_stop_check = any_stop_check || stop_check;
    const std::size_t at = kept++ * m;
    for (std::size_t k = 0; k < m; ++k) {
      const double t0 = piece_s_ * static_cast<double>(k);
      near_piece_x_[at + k] = rel_local.x() + vel_local.x() * t0;
      near_piece_y_[at + k] = rel_local.y() + vel_local.y() * t0;
    }
  }
  near_moving_.resize(kept);
  near_piece_x_.resize(kept * m);
  near_piece_y_.resize(kept * m);
  return any_stop_check;
}

// The static obstacles in range that the robot could reach within the static horizon.
void VoPlanner::gather_statics(const PlannerRobot& robot, const VelocityWindow& window, const StaticObstacle* statics,
                               std::size_t static_count) {
  const Vec2 p = robot.pose.position();
  const double reach = std::max(std::abs(window.v_lo), std::abs(window.v_hi));
  near_statics_.clear();
  heading_cos_ = std::cos(robot.pose.theta);
  heading_sin_ = std::sin(robot.pose.theta);
  const double static_reach = 2.0 * reach * params_.static_horizon_s + robot.radius_m +
                              params_.safety_margin_m;
  for (const StaticObstacle& o : Range<StaticObstacle>{statics, static_count}) {
    const double dist = point_obstacle_distance(o, p);
    if (dist > params_.neighbour_range_m || dist > static_reach) continue;
    near_statics_.push_back({&o, dist, EdgeBound(o)});
  }
}

}  // namespace vofleet
