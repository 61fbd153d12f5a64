#include "vofleet/controller.hpp"

#include <algorithm>
#include <cmath>

#include "vofleet/error.hpp"
#include "vofleet/seed.hpp"

namespace vofleet {

namespace {

bool finite_disc(const MovingDisc& d) {
  return is_finite(d.position) && is_finite(d.velocity) && std::isfinite(d.radius_m) && d.radius_m > 0.0;
}

/// Whether a static obstacle is within `range_m` of `p` (0: p inside or on one).
bool within_any(const StaticObstacle* statics, std::size_t count, const Vec2& p, double range_m) {
  for (std::size_t i = 0; i < count; ++i) {
    if (point_obstacle_distance(statics[i], p) <= range_m) return true;
  }
  return false;
}

/// Whether the segment [a, b] keeps `clearance_m` from every static obstacle.
bool clear_of_statics(const StaticObstacle* statics, std::size_t count, const Vec2& a, const Vec2& b,
                      double clearance_m) {
  for (std::size_t i = 0; i < count; ++i) {
    if (segment_obstacle_distance(statics[i], a, b) < clearance_m) return false;
  }
  return true;
}

/// DetourParams::oncoming_turn_rad: `steer_target` turned right about `position` when another
/// robot (a reciprocating disc) ahead drives towards the robot near a static obstacle, by the
/// turn or by half of it, a quarter and so on while that direction would lead into a static
/// obstacle within oncoming_clear_m (see the fields for what counts); else unchanged. The
/// traffic is looked at first: it is the cheaper test, and most calls meet none.
Vec2 keep_right_of_oncoming(const Vec2& position, const Vec2& steer_target, const MovingDisc* discs,
                            std::size_t count, const StaticObstacle* statics, std::size_t static_count,
                            const DetourParams& params, double clearance_m) {
  const Vec2 to = steer_target - position;
  const double length = to.norm();
  if (!(params.oncoming_turn_rad > 0.0) || length < 1e-9) return steer_target;
  const Vec2 dir = to / length;
  bool oncoming = false;
  for (std::size_t j = 0; j < count && !oncoming; ++j) {
    const MovingDisc& d = discs[j];
    const Vec2 rel = d.position - position;
    const double ahead = rel.dot(dir), beside = dir.x() * rel.y() - dir.y() * rel.x();
    const double speed = d.velocity.norm();
    if (!d.reciprocating || ahead <= 0.0 || ahead > params.oncoming_range_m ||
        std::abs(beside) > params.oncoming_width_m) {
      continue;
    }
    oncoming = speed > params.standing_speed_mps && -d.velocity.dot(dir) >= params.oncoming_min_cos * speed;
  }
  if (!oncoming) return steer_target;
  const double wall_range_m = params.oncoming_wall_range_m;
  if (wall_range_m > 0.0 && !within_any(statics, static_count, position, wall_range_m)) return steer_target;
  constexpr double smallest_turn_rad = 0.05;
  for (double turn = params.oncoming_turn_rad; turn >= smallest_turn_rad; turn *= 0.5) {
    const double c = std::cos(turn), s = std::sin(turn);
    const Vec2 turned(c * dir.x() + s * dir.y(), -s * dir.x() + c * dir.y());
    if (params.oncoming_clear_m <= 0.0 ||
        clear_of_statics(statics, static_count, position, position + params.oncoming_clear_m * turned, clearance_m)) {
      return position + length * turned;
    }
  }
  return steer_target;
}

}  // namespace

void RobotParams::validate(const std::string& prefix) const {
  check_fields(*this, prefix);
  drive.validate(join_field(prefix, "drive"));
  pursuit.validate(join_field(prefix, "pursuit"));
  tracker.validate(join_field(prefix, "tracker"));
  vo.validate(join_field(prefix, "vo"));
  detour.validate(join_field(prefix, "detour"));
  leader_slowdown.validate(join_field(prefix, "leader_slowdown"));
}

void ControllerConfig::validate(const std::string& prefix) const {
  RobotParams::validate(prefix);
  check_field_table(*this, prefix, capacity_fields());
}

double ControllerConfig::symmetry_scale() const {
  if (speed_spread == 0.0) return 1.0;
  // A 53-bit uniform in [0, 1) from one SplitMix64 step of the seed.
  const double u = static_cast<double>(stream_seed(symmetry_seed, 0) >> 11) * 0x1.0p-53;
  return 1.0 - speed_spread * u;
}

Controller::Controller(const ControllerConfig& config, std::vector<Vec2> path, bool follower,
                       const SlotOffset& slot)
    : config_(config), follower_(follower), slot_(slot), planner_(config.vo, config.drive),
      symmetry_scale_(config.symmetry_scale()) {
  config_.validate();
  if (!follower_) pursuit_.emplace(std::move(path), config_.pursuit);
  if (!std::isfinite(slot_.forward_m) || !std::isfinite(slot_.left_m)) {
    throw ConfigError("slot", "must be finite", "a non-finite offset");
  }
  reserve_buffers();
}

// Every buffer at its capacity, so that update() never allocates.
void Controller::reserve_buffers() {
  planner_.reserve(config_.max_neighbours, config_.max_statics);
  neighbours_.reserve(config_.max_neighbours);
  standing_.reserve(config_.max_neighbours);
  statics_.resize(config_.max_statics);
  for (StaticObstacle& o : statics_) o.polygon.vertices.reserve(config_.max_polygon_vertices);
  heap_.reserve(std::max(config_.max_neighbours, config_.max_statics));
}

void Controller::reconfigure(const ControllerConfig& config) {
  config.validate();
  VoPlanner planner(config.vo, config.drive);  // may throw too: before anything changes
  if (pursuit_) pursuit_->set_params(config.pursuit);
  config_ = config;
  planner_ = std::move(planner);
  symmetry_scale_ = config_.symmetry_scale();
  reserve_buffers();
}

Controller Controller::path_follower(const ControllerConfig& config, std::vector<Vec2> path) {
  return Controller(config, std::move(path), false, SlotOffset{});
}

Controller Controller::follower(const ControllerConfig& config, const SlotOffset& slot) {
  return Controller(config, {}, true, slot);
}

void Controller::reset() {
  if (pursuit_) pursuit_->reset();
  detour_state_ = DetourState{};
}

bool Controller::set_slot(const SlotOffset& slot) noexcept {
  if (!std::isfinite(slot.forward_m) || !std::isfinite(slot.left_m)) return false;
  slot_ = slot;
  return true;
}

bool Controller::reached() const { return pursuit_ && pursuit_->reached(); }

// The nearest max_neighbours discs within range (edge to edge), with a bounded max-heap on
// (distance, index) when more than that are given: O(n log k) and no allocation. The discs as
// given when they fit (no more than max_neighbours, all within range); otherwise those kept,
// copied into the buffer.
const MovingDisc* Controller::select_neighbours(const Perception& in, std::size_t& count, ControlOutput& out) {
  const Vec2 p = in.pose.position();
  const std::size_t k = config_.max_neighbours;
  const double range = config_.vo.neighbour_range_m;
  const auto gap_of = [&](const MovingDisc& d) { return (d.position - p).norm() - d.radius_m; };
  if (in.neighbour_count <= k) {  // no more than k given: every one within range, in input order
    std::size_t i = 0;
    while (i < in.neighbour_count && gap_of(in.neighbours[i]) <= range) ++i;
    if (i == in.neighbour_count) {
      count = in.neighbour_count;
      return in.neighbours;
    }
    neighbours_.assign(in.neighbours, in.neighbours + i);
    for (++i; i < in.neighbour_count; ++i) {
      if (gap_of(in.neighbours[i]) <= range) neighbours_.push_back(in.neighbours[i]);
    }
    count = neighbours_.size();
    return neighbours_.data();
  }
  heap_.clear();
  for (std::size_t i = 0; i < in.neighbour_count; ++i) {
    const double gap = gap_of(in.neighbours[i]);
    if (gap > range) continue;
    if (heap_.size() < k) {
      heap_.emplace_back(gap, i);
      std::push_heap(heap_.begin(), heap_.end());
    } else {
      out.raise(ControlFlag::neighbours_truncated);
      if (gap < heap_.front().first) {
        std::pop_heap(heap_.begin(), heap_.end());
        heap_.back() = {gap, i};
        std::push_heap(heap_.begin(), heap_.end());
      }
    }
  }
  // In input order, so that the result does not depend on the heap's layout.
  std::sort(heap_.begin(), heap_.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  neighbours_.clear();
  for (const auto& entry : heap_) neighbours_.push_back(in.neighbours[entry.second]);
  count = neighbours_.size();
  return neighbours_.data();
}

// The statics as given when they fit; otherwise the nearest max_statics, copied into the
// buffers (a polygon too large for them becomes its enclosing circle).
const StaticObstacle* Controller::select_statics(const Perception& in, std::size_t& count,
                                                 ControlOutput& out) {
  if (in.static_count <= config_.max_statics) {
    count = in.static_count;
    return in.statics;
  }
  out.raise(ControlFlag::statics_truncated);
  const Vec2 p = in.pose.position();
  const std::size_t k = config_.max_statics;
  heap_.clear();
  for (std::size_t i = 0; i < in.static_count; ++i) {
    const double d = point_obstacle_distance(in.statics[i], p);
    if (heap_.size() < k) {
      heap_.emplace_back(d, i);
      std::push_heap(heap_.begin(), heap_.end());
    } else if (d < heap_.front().first) {
      std::pop_heap(heap_.begin(), heap_.end());
      heap_.back() = {d, i};
      std::push_heap(heap_.begin(), heap_.end());
    }
  }
  std::sort(heap_.begin(), heap_.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  count = heap_.size();
  for (std::size_t j = 0; j < count; ++j) {
    const StaticObstacle& src = in.statics[heap_[j].second];
    StaticObstacle& dst = statics_[j];
    dst.kind = src.kind;
    dst.circle = src.circle;
    dst.box_center = src.box_center;
    dst.box_length_m = src.box_length_m;
    dst.box_width_m = src.box_width_m;
    dst.box_yaw_rad = src.box_yaw_rad;
    const std::vector<Vec2>& v = src.polygon.vertices;
    if (src.kind != StaticObstacle::Kind::circle && v.size() > config_.max_polygon_vertices) {
      Vec2 centre = Vec2::Zero();
      for (const Vec2& q : v) centre += q;
      centre /= static_cast<double>(v.size());
      double radius = 0.0;
      for (const Vec2& q : v) radius = std::max(radius, (q - centre).norm());
      dst.kind = StaticObstacle::Kind::circle;
      dst.circle = Circle{centre, radius};
      dst.polygon.vertices.clear();
      out.raise(ControlFlag::polygon_simplified);
    } else {
      dst.polygon.vertices.assign(v.begin(), v.end());  // within the reserved capacity
    }
  }
  return statics_.data();
}

ControlOutput Controller::update(const Perception& in) noexcept {
  ControlOutput out;
  bool valid = is_finite(in.pose) && is_finite(in.velocity) && std::isfinite(in.dt_s) && in.dt_s > 0.0 &&
               (!in.has_leader || (is_finite(in.leader_pose) && is_finite(in.leader_velocity))) &&
               (in.neighbour_count == 0 || in.neighbours != nullptr) &&
               (in.static_count == 0 || in.statics != nullptr);
  for (std::size_t i = 0; valid && i < in.neighbour_count; ++i) valid = finite_disc(in.neighbours[i]);
  if (!valid) {
    out.raise(ControlFlag::invalid_input);
    out.plan = PlanStatus::invalid_input;
    return out;  // a stop
  }
  const DiffDriveParams& drive = config_.drive;
  const Vec2 position = in.pose.position();
  std::size_t static_count = 0;
  const StaticObstacle* statics = select_statics(in, static_count, out);

  // 1. The preferred command: slot tracking (eq 7-11) or Pure Pursuit (eq 3, 4).
  double time_constant = 0.0, target_distance = 0.0;
  Vec2 slot_ahead = Vec2::Zero();  // followers: the slot at slot_lookahead_s, for the planner
  if (follower_) {
    if (!in.has_leader) {
      // No fresh leader pose: brake as hard as the drive allows.
      out.raise(ControlFlag::no_leader);
      out.command = apply_limits({}, in.velocity, in.dt_s, drive);
      return out;
    }
    const Vec2 slot = slot_position(in.leader_pose, slot_);
    const SlotCommand sc = track_slot(in.pose, slot, config_.tracker, drive);
    out.preferred = sc.command;
    out.target = slot;
    out.formation_error_m = sc.distance_m;
    // Where the slot will be: the leader driven on at its current (v, w), exactly on its arc.
    slot_ahead = slot_position(integrate(in.leader_pose, in.leader_velocity, config_.vo.slot_lookahead_s), slot_);
    time_constant = config_.tracker.time_constant_s;
    target_distance = sc.command.v == 0.0 && sc.command.w == 0.0 ? 0.0 : sc.distance_m;
  } else {
    const PursuitCommand pc = pursuit_->update(in.pose, drive);
    out.preferred = pc.command;
    out.target = pc.target;
    time_constant = config_.pursuit.time_constant_s;
    target_distance = pc.reached ? 0.0 : (pc.target - position).norm();
    if (pc.reached) out.raise(ControlFlag::reached);
  }
  std::size_t neighbour_count = 0;
  const MovingDisc* neighbours = select_neighbours(in, neighbour_count, out);

  // 2. Round a static obstacle or a standing robot or human in the way. A slot inside a
  //    static obstacle can not be reached round it: the follower waits beside it instead.
  out.steer_target = out.target;
  const bool reachable = !follower_ || !within_any(statics, static_count, out.target, 0.0);
  if (config_.avoidance && config_.detour.enabled && target_distance > 0.0 && reachable) {
    standing_.clear();
    for (std::size_t j = 0; j < neighbour_count; ++j) {
      const MovingDisc& d = neighbours[j];
      if (d.velocity.norm() > config_.detour.standing_speed_mps) continue;
      standing_.push_back({d.position, d.radius_m, d.id >= 0 ? d.id : static_cast<int>(j)});
    }
    out.steer_target = detour_target(position, out.target, statics, static_count, standing_.data(),
                                     standing_.size(), config_.radius_m + config_.vo.safety_margin_m,
                                     config_.detour, detour_state_);
    // 2b. Keep right of oncoming traffic (DetourParams::oncoming_turn_rad), for a robot that
    //     drives alone: a follower's place is its slot, which turns with its leader's path, and
    //     a leader's own followers (catching up, or turning with it) would count as oncoming.
    const bool leads = !std::isnan(in.followers_error_m);
    if (!follower_ && !leads) {
      out.steer_target = keep_right_of_oncoming(position, out.steer_target, neighbours, neighbour_count, statics,
                                                static_count, config_.detour,
                                                config_.radius_m + config_.vo.safety_margin_m);
    }
    if (out.steer_target != out.target) {
      out.preferred = steer_towards(in.pose, out.steer_target, time_constant, drive, target_distance);
    }
  }

  // A leader whose followers lag slows down along the same path (the curvature is kept).
  if (!follower_) {
    out.speed_scale = leader_speed_scale(in.followers_error_m, config_.leader_slowdown);
    out.preferred.v *= out.speed_scale;
    out.preferred.w *= out.speed_scale;
  }
  // Seeded symmetry breaking (ControllerConfig::speed_spread): a factor fixed per robot.
  out.preferred.v *= symmetry_scale_;
  out.preferred.w *= symmetry_scale_;

  // 3. The VO planner keeps the command safe (a follower's samples also weigh the distance to
  //    its slot when VoParams::weight_slot > 0); 4. the drive's limits.
  Twist command = out.preferred;
  if (config_.avoidance) {
    const PlanResult plan = planner_.plan({in.pose, in.velocity, config_.radius_m}, out.preferred,
                                          out.steer_target, neighbours, neighbour_count,
                                          statics, static_count, in.dt_s,
                                          follower_ ? &slot_ahead : nullptr);
    command = plan.command;
    out.plan = plan.status;
    out.samples_evaluated = plan.samples_evaluated;
  }
  out.command = apply_limits(command, in.velocity, in.dt_s, drive);
  return out;
}

}  // namespace vofleet
