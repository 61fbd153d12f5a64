#include "vofleet/vo_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vofleet/error.hpp"

namespace vofleet {

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();
constexpr int deviation_points = 16;  // time samples per piece for the arc-to-chord deviation

/// Closest squared distance to the origin of P - U s for s in [0, T].
double closest_squared(const Vec2& P, const Vec2& U, double T) {
  const double b = P.dot(U);
  if (b <= 0.0) return P.squaredNorm();
  const double a = U.squaredNorm();
  const double s = std::min(b / a, T);
  return (P - U * s).squaredNorm();
}

/// A pointer and a count as a range for `for`.
template <class T>
struct Range {
  const T* first;
  std::size_t count;
  const T* begin() const { return first; }
  const T* end() const { return first + count; }
};

Vec2 rotate(const Vec2& v, double c, double s) { return {c * v.x() - s * v.y(), s * v.x() + c * v.y()}; }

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

}  // namespace

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::free: return "free";
    case PlanStatus::avoiding: return "avoiding";
    case PlanStatus::no_admissible: return "no_admissible";
    case PlanStatus::invalid_input: return "invalid_input";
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
  require_positive(join_field(prefix, "neighbour_range_m"), neighbour_range_m);
  require_at_least(join_field(prefix, "arc_segments"), arc_segments, 1);
  if (arc_segments > 16) {
    throw ConfigError(join_field(prefix, "arc_segments"), "must be <= 16", arc_segments);
  }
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

VoPlanner::VoPlanner(VoParams params, DiffDriveParams drive)
    : params_(params), drive_(drive) {
  params_.validate();
  drive_.validate();
  pieces_per_sample_ = static_cast<std::size_t>(params_.arc_segments);
  const std::size_t n = static_cast<std::size_t>(params_.grid_samples()) + 3;
  grid_.resize(n);
  pieces_.resize(n * pieces_per_sample_);
  static_pieces_.resize(n * pieces_per_sample_);
  order_.reserve(n);
  build_grid(dynamic_window({}, 0.0, drive_));
}

void VoPlanner::fill_pieces(Piece* pieces, const Twist& twist, double horizon_s) const {
  const std::size_t m = pieces_per_sample_;
  const double piece_s = horizon_s / static_cast<double>(m);
  for (std::size_t k = 0; k < m; ++k) {
    Piece& pc = pieces[k];
    pc.t0_s = piece_s * static_cast<double>(k);
    pc.t1_s = pc.t0_s + piece_s;
    pc.start = arc_displacement(twist, pc.t0_s);
    const Vec2 end = arc_displacement(twist, pc.t1_s);
    pc.velocity = (end - pc.start) / piece_s;
    pc.inflation_m = 0.0;
    if (!params_.arc_inflation || twist.v == 0.0 || std::abs(twist.w * piece_s) < 1e-9) continue;
    double worst = 0.0;
    for (int j = 1; j < deviation_points; ++j) {
      const double s = piece_s * j / deviation_points;
      worst = std::max(worst, (arc_displacement(twist, pc.t0_s + s) - pc.start - pc.velocity * s).norm());
    }
    // The sampled maximum of this smooth function falls short of the true one by O(h^2):
    // 2% more covers it for any turn up to a full circle within one piece.
    pc.inflation_m = worst * 1.02;
  }
}

void VoPlanner::fill_sample(std::size_t index, const Twist& twist) {
  Sample& s = grid_[index];
  s.twist = twist;
  s.penalty = 0.0;
  const WheelSpeeds wheels = inverse_kinematics(twist, drive_);
  const double wheel_limit = drive_.wheel_speed_max_radps * (1.0 + 1e-12);
  s.usable = std::abs(wheels.left) <= wheel_limit && std::abs(wheels.right) <= wheel_limit;
  // The direction it drives over the horizon: its chord, or its heading at mid-horizon when
  // it turns on the spot.
  const Vec2 chord = arc_displacement(twist, params_.horizon_s);
  const double len = chord.norm();
  const double mid = 0.5 * twist.w * params_.horizon_s;
  s.direction = len > 1e-12 ? Vec2(chord / len) : Vec2(std::cos(mid), std::sin(mid));
  s.chord_velocity = chord / params_.horizon_s;
  fill_pieces(&pieces_[index * pieces_per_sample_], twist, params_.horizon_s);
  fill_pieces(&static_pieces_[index * pieces_per_sample_], twist, params_.static_horizon_s);
}

void VoPlanner::build_grid(const VelocityWindow& window) {
  const int nv = params_.linear_samples, nw = params_.angular_samples;
  for (int i = 0; i < nv; ++i) {
    const double v = window.v_lo + (window.v_hi - window.v_lo) * i / (nv - 1);
    for (int j = 0; j < nw; ++j) {
      const double w = window.w_lo + (window.w_hi - window.w_lo) * j / (nw - 1);
      // Corners of the (v, w) box may exceed the wheel-speed limit: scale them back. If the
      // window then still holds no such command along that ray, the sample is not usable.
      Twist t = clamp_to_limits({v, w}, drive_);
      t.v = std::clamp(t.v, window.v_lo, window.v_hi);
      t.w = std::clamp(t.w, window.w_lo, window.w_hi);
      fill_sample(static_cast<std::size_t>(i * nw + j), t);
    }
  }
  grid_window_ = window;
  grid_valid_ = true;
}

// A sample is admissible when no piece of its motion enters any obstacle's cone. For an
// obstacle already closer than the sum of radii plus the margin, the test becomes "gets no
// closer than now", so that a robot inside the margin can always move out of it.
bool VoPlanner::admissible(std::size_t index, const Pose2& pose) const {
  const double c = std::cos(pose.theta), sn = std::sin(pose.theta);
  const Piece* pieces = &pieces_[index * pieces_per_sample_];
  const std::size_t m = pieces_per_sample_;
  for (const NearDisc& d : near_moving_) {
    const bool inside_margin = d.distance_m < d.radius_m;
    for (std::size_t k = 0; k < m; ++k) {
      const Piece& pc = pieces[k];
      // Obstacle relative to the robot over the piece: P - U s, s in [0, t1 - t0].
      const Vec2 P = d.position + d.velocity * pc.t0_s - rotate(pc.start, c, sn);
      const Vec2 U = rotate(pc.velocity, c, sn) - d.velocity;
      const double closest = closest_squared(P, U, pc.t1_s - pc.t0_s);
      if (inside_margin) {
        if (closest < d.distance_m * d.distance_m - 1e-12) return false;
      } else {
        const double r = d.radius_m + pc.inflation_m;
        if (closest < r * r) return false;
      }
    }
  }
  if (near_statics_.empty()) return true;
  const Piece* spieces = &static_pieces_[index * pieces_per_sample_];
  const Vec2 p = pose.position();
  const double clearance = robot_radius_ + params_.safety_margin_m;
  for (const NearStatic& ns : near_statics_) {
    const StaticObstacle& o = *ns.obstacle;
    const bool inside_margin = ns.distance_m < clearance;
    for (std::size_t k = 0; k < m; ++k) {
      const Piece& pc = spieces[k];
      const Vec2 a = p + rotate(pc.start, c, sn);
      const Vec2 b = a + rotate(pc.velocity, c, sn) * (pc.t1_s - pc.t0_s);
      double dist;
      if (o.kind == StaticObstacle::Kind::circle) {
        dist = std::max(0.0, point_segment_distance(o.circle.center, a, b) - o.circle.radius_m);
      } else {
        dist = segment_polygon_distance(o.polygon, a, b);
      }
      if (inside_margin) {
        if (dist < ns.distance_m - 1e-9) return false;
      } else if (dist < clearance + pc.inflation_m) {
        return false;
      }
    }
  }
  return true;
}

double VoPlanner::time_to_collision(std::size_t index, const Pose2& pose) const {
  const double c = std::cos(pose.theta), sn = std::sin(pose.theta);
  const std::size_t m = pieces_per_sample_;
  double first = params_.horizon_s;
  const Piece* pieces = &pieces_[index * m];
  for (const NearDisc& d : near_moving_) {
    for (std::size_t k = 0; k < m && pieces[k].t0_s < first; ++k) {
      const Piece& pc = pieces[k];
      const Vec2 P = d.position + d.velocity * pc.t0_s - rotate(pc.start, c, sn);
      const Vec2 U = rotate(pc.velocity, c, sn) - d.velocity;
      const double r = std::min(d.radius_m, d.distance_m) + pc.inflation_m;
      const double t = disc_contact_time(P, U, r, pc.t1_s - pc.t0_s);
      if (std::isfinite(t)) {
        first = std::min(first, pc.t0_s + t);
        break;
      }
    }
  }
  const Piece* spieces = &static_pieces_[index * m];
  const Vec2 p = pose.position();
  const double clearance = robot_radius_ + params_.safety_margin_m;
  for (const NearStatic& ns : near_statics_) {
    const StaticObstacle& o = *ns.obstacle;
    const double limit = std::min(clearance, ns.distance_m - 1e-9);
    auto distance_along = [&](const Piece& pc, double s) {
      const Vec2 a = p + rotate(pc.start, c, sn);
      const Vec2 b = a + rotate(pc.velocity, c, sn) * s;
      if (o.kind == StaticObstacle::Kind::circle) {
        return std::max(0.0, point_segment_distance(o.circle.center, a, b) - o.circle.radius_m);
      }
      return segment_polygon_distance(o.polygon, a, b);
    };
    for (std::size_t k = 0; k < m && spieces[k].t0_s < first; ++k) {
      const Piece& pc = spieces[k];
      const double span = pc.t1_s - pc.t0_s;
      if (distance_along(pc, span) >= limit + pc.inflation_m) continue;
      // Bisection on the first time the swept piece comes too close.
      double lo = 0.0, hi = span;
      for (int it = 0; it < 20; ++it) {
        const double mid = 0.5 * (lo + hi);
        if (distance_along(pc, mid) < limit + pc.inflation_m) hi = mid; else lo = mid;
      }
      first = std::min(first, pc.t0_s + lo);
      break;
    }
  }
  return std::max(0.0, first);
}

PlanResult VoPlanner::plan(const PlannerRobot& robot, const Twist& preferred, const Vec2& target,
                           const std::vector<MovingDisc>& moving,
                           const std::vector<StaticObstacle>& statics, double dt_s) {
  return plan(robot, preferred, target, moving.data(), moving.size(), statics.data(), statics.size(),
              dt_s);
}

void VoPlanner::reserve(std::size_t moving, std::size_t statics) {
  near_moving_.reserve(moving);
  near_statics_.reserve(statics);
}

PlanResult VoPlanner::plan(const PlannerRobot& robot, const Twist& preferred, const Vec2& target,
                           const MovingDisc* moving, std::size_t moving_count,
                           const StaticObstacle* statics, std::size_t static_count, double dt_s) {
  PlanResult out;
  const bool robot_ok = is_finite(robot.pose) && is_finite(robot.current) &&
                        std::isfinite(robot.radius_m) && robot.radius_m > 0.0 &&
                        is_finite(preferred) && is_finite(target) && std::isfinite(dt_s) &&
                        dt_s > 0.0;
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

  // The window of reachable commands; rebuild the grid only when it moved.
  const VelocityWindow window = drive_.has_acceleration_limits()
                                    ? dynamic_window(robot.current, dt_s, drive_)
                                    : dynamic_window({}, 0.0, drive_);
  if (!grid_valid_ || window.v_lo != grid_window_.v_lo || window.v_hi != grid_window_.v_hi ||
      window.w_lo != grid_window_.w_lo || window.w_hi != grid_window_.w_hi) {
    build_grid(window);
  }
  const std::size_t n_grid = static_cast<std::size_t>(params_.grid_samples());
  const std::size_t pref_index = n_grid, stop_index = n_grid + 1, align_index = n_grid + 2;
  Twist pref = apply_limits(preferred, robot.current, dt_s, drive_);
  pref.v = std::clamp(pref.v, window.v_lo, window.v_hi);
  pref.w = std::clamp(pref.w, window.w_lo, window.w_hi);
  fill_sample(pref_index, pref);
  fill_sample(stop_index, {std::clamp(0.0, window.v_lo, window.v_hi),
                           std::clamp(0.0, window.w_lo, window.w_hi)});
  // Turning on the spot until the robot faces its target at mid-horizon: the grid's turn rates
  // rarely hit that heading, and without it a robot whose way ahead is blocked weighs "stop"
  // against turns that overshoot, stops, and waits for ever.
  {
    const Vec2 to = target - robot.pose.position();
    const double bearing = to.squaredNorm() > 1e-18 ? std::atan2(to.y(), to.x()) : robot.pose.theta;
    const double turn = wrap_angle(bearing - robot.pose.theta);
    fill_sample(align_index, {std::clamp(0.0, window.v_lo, window.v_hi),
                              std::clamp(2.0 * turn / params_.horizon_s, window.w_lo, window.w_hi)});
  }

  // Obstacles in range that the robot could reach within the horizon, relative to it.
  robot_radius_ = robot.radius_m;
  const Vec2 p = robot.pose.position();
  const double reach = std::max(std::abs(window.v_lo), std::abs(window.v_hi));
  near_moving_.clear();
  for (const MovingDisc& d : Range<MovingDisc>{moving, moving_count}) {
    const Vec2 rel = d.position - p;
    const double dist = rel.norm();
    const double combined = robot.radius_m + d.radius_m + params_.safety_margin_m;
    if (dist > params_.neighbour_range_m + d.radius_m) continue;
    // Piece inflation never exceeds the arc length, so 2 * reach * horizon bounds the reach.
    if (dist - combined > (2.0 * reach + d.velocity.norm()) * params_.horizon_s) continue;
    near_moving_.push_back({rel, d.velocity, combined, dist});
  }
  near_statics_.clear();
  const double static_reach = 2.0 * reach * params_.static_horizon_s + robot.radius_m +
                              params_.safety_margin_m;
  for (const StaticObstacle& o : Range<StaticObstacle>{statics, static_count}) {
    const double dist = point_obstacle_distance(o, p);
    if (dist > params_.neighbour_range_m || dist > static_reach) continue;
    near_statics_.push_back({&o, dist});
  }
  out.obstacles_considered = static_cast<int>(near_moving_.size() + near_statics_.size());

  // Penalties: distance to the preferred velocity and consistency with the target direction.
  const Vec2 to_target = target - p;
  const double target_dist = to_target.norm();
  const double c = std::cos(robot.pose.theta), sn = std::sin(robot.pose.theta);
  Vec2 target_dir_local = Vec2::Zero();  // target direction in the robot's frame
  if (target_dist > 1e-9) target_dir_local = rotate(to_target / target_dist, c, -sn);
  const Vec2 pref_velocity = grid_[pref_index].chord_velocity;
  const double speed_scale = 1.0 / std::max(drive_.v_max_mps, -drive_.v_min_mps);
  for (Sample& s : grid_) {
    const double heading_term = target_dist > 1e-9 ? 0.5 * (1.0 - s.direction.dot(target_dir_local)) : 0.0;
    s.penalty = params_.weight_command * (s.chord_velocity - pref_velocity).norm() * speed_scale +
                params_.weight_heading * heading_term;
  }

  // The preferred command unchanged when it is admissible.
  out.samples_evaluated = 1;
  if (admissible(pref_index, robot.pose)) {
    out.command = pref;
    out.status = PlanStatus::free;
    return out;
  }
  // Best-first over the rest: the first admissible sample in penalty order is the optimum.
  order_.clear();
  for (std::size_t i = 0; i < grid_.size(); ++i) {
    if (i != pref_index && grid_[i].usable) order_.push_back(static_cast<int>(i));
  }
  std::sort(order_.begin(), order_.end(), [this](int a, int b) {
    const double pa = grid_[static_cast<std::size_t>(a)].penalty;
    const double pb = grid_[static_cast<std::size_t>(b)].penalty;
    return pa < pb || (pa == pb && a < b);
  });
  for (int index : order_) {
    ++out.samples_evaluated;
    if (admissible(static_cast<std::size_t>(index), robot.pose)) {
      out.command = grid_[static_cast<std::size_t>(index)].twist;
      out.status = PlanStatus::avoiding;
      return out;
    }
  }
  // Nothing is admissible: take the sample that stays clear longest (least penalty on ties).
  double best_ttc = time_to_collision(pref_index, robot.pose);
  Twist best = pref;
  for (int index : order_) {
    const double ttc = time_to_collision(static_cast<std::size_t>(index), robot.pose);
    if (ttc > best_ttc + 1e-9) {
      best_ttc = ttc;
      best = grid_[static_cast<std::size_t>(index)].twist;
    }
  }
  out.command = best;
  out.status = PlanStatus::no_admissible;
  out.time_to_collision_s = best_ttc;
  return out;
}

}  // namespace vofleet
