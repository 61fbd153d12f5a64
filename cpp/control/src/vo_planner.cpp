#include "vofleet/vo_planner.hpp"

#include <algorithm>
#include <cmath>

#include "vo_internal.hpp"
#include "vofleet/error.hpp"

namespace vofleet {

using vo_internal::inf;
using vo_internal::Range;
using vo_internal::rotate;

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
