// The simulation's Recorder (recorder.hpp): the metrics of a run as running sums, the fault of
// each contact, stalls and oscillation, and the time series.
#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "recorder.hpp"

namespace vofleet::detail {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

void add_episode(CollisionCounts& counts, ContactClass kind) {
  switch (kind) {
    case ContactClass::robot_robot: ++counts.robot_robot; break;
    case ContactClass::robot_human: ++counts.robot_human; break;
    case ContactClass::robot_static: ++counts.robot_static; break;
  }
}

CollisionCounts& operator+=(CollisionCounts& a, const CollisionCounts& b) {
  a.robot_robot += b.robot_robot;
  a.robot_human += b.robot_human;
  a.robot_static += b.robot_static;
  return a;
}
}  // namespace

Recorder::Recorder(const WorldConfig& config) : config_(config) {
  acc_.resize(config.robots.size());
  const auto window_steps = static_cast<std::size_t>(std::max(1.0, std::round(config.stall_window_s / config.dt_s)));
  for (Accumulator& a : acc_) a.window.assign(window_steps, Vec2::Zero());
  recording_.robots.resize(config.robots.size());
  recording_.humans.resize(config.humans.size());
  recording_.formations.resize(config.formations.size());
}

void Recorder::moved(std::size_t i, const Twist& previous, const RobotState& r) {
  const double dt = config_.dt_s;
  Accumulator& a = acc_[i];
  a.accel.add(previous, r.command, dt, config_.robots[i].drive);
  a.sum_v += r.command.v;
  a.sum_w += r.command.w;
  a.sum_abs_w += std::abs(r.command.w);
  a.distance += std::abs(r.command.v) * dt;  // the arc length driven, exactly
  a.samples += r.samples_evaluated;
  if (std::abs(r.command.v - r.preferred.v) > 1e-9 || std::abs(r.command.w - r.preferred.w) > 1e-9) {
    ++a.avoiding_steps;
  }
}

void Recorder::stepped(const std::vector<RobotState>& robots) {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    if (!config_.robots[i].is_follower()) continue;
    Accumulator& a = acc_[i];
    const double e = robots[i].formation_error_m;
    a.fe_sum += e;
    a.fe_sq += e * e;
    a.fe_max = std::max(a.fe_max, e);
    a.fe_final = e;
    ++a.fe_count;
  }
  for (std::size_t i = 0; i < robots.size(); ++i) watch_progress(i, robots[i]);
}

void Recorder::watch_progress(std::size_t i, const RobotState& r) {
  Accumulator& a = acc_[i];
  const int sign = r.command.w > 1e-3 ? 1 : (r.command.w < -1e-3 ? -1 : 0);
  if (sign != 0) {
    if (a.last_w_sign != 0 && sign != a.last_w_sign) ++a.w_sign_changes;
    a.last_w_sign = sign;
  }
  const std::size_t n = a.window.size();
  const Vec2 now = r.pose.position();
  const Vec2 then = a.window[a.window_next];  // the oldest entry once the ring is full
  a.window[a.window_next] = now;
  a.window_next = (a.window_next + 1) % n;
  if (a.window_filled < n) {
    ++a.window_filled;
    return;
  }
  const bool at_goal = config_.robots[i].is_follower() ? r.formation_error_m <= config_.stall_distance_m : r.reached;
  const bool stalled = !at_goal && (now - then).norm() < config_.stall_distance_m;
  if (stalled && !a.stalled) ++a.stalls;
  a.stalled = stalled;
  a.stalled_steps += stalled ? 1 : 0;
}

void Recorder::contacts(const CollisionStep& step, const std::vector<RobotState>& robots) {
  for (std::size_t i = 0; i < robots.size(); ++i) {
    acc_[i].min_clearance = std::min(acc_[i].min_clearance, step.robot_clearance_m[i]);
  }
  // A contact that begins is the fault of each robot in it that was moving; a robot standing
  // still was run into (passive).
  auto classify = [this, &robots](std::size_t i, ContactClass kind) {
    const bool moving = std::abs(robots[i].command.v) > config_.moving_threshold_mps;
    add_episode(moving ? acc_[i].at_fault : acc_[i].passive, kind);
  };
  for (const Contact& c : step.contacts) {
    if (!c.new_episode) continue;
    classify(static_cast<std::size_t>(c.robot), c.kind);
    if (c.kind == ContactClass::robot_robot) classify(static_cast<std::size_t>(c.other), c.kind);
  }
}

void Recorder::record(double time, std::size_t steps, const std::vector<RobotState>& robots,
                      const std::vector<Human>& humans, const std::vector<ReshapingFormation>& formations) {
  if (!config_.record) return;
  recording_.t.push_back(time);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotState& r = robots[i];
    RobotSeries& s = recording_.robots[i];
    s.x.push_back(r.pose.x);
    s.y.push_back(r.pose.y);
    s.theta.push_back(r.pose.theta);
    s.v.push_back(r.command.v);
    s.w.push_back(r.command.w);
    s.v_preferred.push_back(r.preferred.v);
    s.w_preferred.push_back(r.preferred.w);
    // Before the first step the target is not computed yet.
    s.target_x.push_back(steps == 0 ? nan : r.target.x());
    s.target_y.push_back(steps == 0 ? nan : r.target.y());
    s.formation_error.push_back(r.formation_error_m);
    s.status.push_back(static_cast<int>(r.status));
    s.samples_evaluated.push_back(r.samples_evaluated);
  }
  for (std::size_t h = 0; h < humans.size(); ++h) {
    recording_.humans[h].x.push_back(humans[h].position().x());
    recording_.humans[h].y.push_back(humans[h].position().y());
  }
  for (std::size_t f = 0; f < formations.size(); ++f) {
    recording_.formations[f].shape.push_back(static_cast<int>(formations[f].shape()));
    recording_.formations[f].corridor_width_m.push_back(formations[f].corridor().width_m());
  }
}

RunMetrics Recorder::metrics(double time, std::size_t steps, bool completed, const std::vector<RobotRole>& roles,
                             const std::vector<RobotState>& robots, const CollisionWorld* world,
                             int reshapes) const {
  RunMetrics m;
  m.dt_s = config_.dt_s;
  m.duration_s = time;
  m.steps = steps;
  m.completed = completed;
  m.min_clearance_m = inf;
  const double steps_d = std::max<double>(1.0, static_cast<double>(steps));
  double samples_total = 0.0;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const Accumulator& a = acc_[i];
    RobotMetrics r;
    r.name = config_.robots[i].name;
    r.role = roles[i];
    r.mean_v = a.sum_v / steps_d;
    r.mean_w = a.sum_w / steps_d;
    r.mean_abs_w = a.sum_abs_w / steps_d;
    r.distance_m = a.distance;
    r.time_to_target_s = robots[i].time_to_target_s;
    if (config_.robots[i].is_follower() && a.fe_count > 0) {
      const double count = static_cast<double>(a.fe_count);
      r.formation_error = FormationErrorStats{a.fe_sum / count, std::sqrt(a.fe_sq / count),
                                              a.fe_max, a.fe_final};
    }
    if (world) {
      r.collisions = world->robot_episodes()[i];
      r.steps_in_contact = world->robot_steps_in_contact()[i];
    }
    r.at_fault = a.at_fault;
    r.passive = a.passive;
    r.stalls = a.stalls;
    r.stalled_s = static_cast<double>(a.stalled_steps) * config_.dt_s;
    r.w_sign_changes_per_min = time > 0.0 ? a.w_sign_changes / (time / 60.0) : 0.0;
    m.at_fault += a.at_fault;
    m.passive += a.passive;
    m.stalls += a.stalls;
    r.min_clearance_m = a.min_clearance;
    r.avoiding_s = static_cast<double>(a.avoiding_steps) * config_.dt_s;
    r.mean_samples_evaluated = a.samples / steps_d;
    r.max_linear_accel_mps2 = a.accel.max_linear_mps2;
    r.max_angular_accel_radps2 = a.accel.max_angular_radps2;
    r.accel_limit_violations = a.accel.steps_over_limit;
    m.accel_limit_violations += a.accel.steps_over_limit;
    samples_total += r.mean_samples_evaluated;
    m.min_clearance_m = std::min(m.min_clearance_m, r.min_clearance_m);
    m.robots.push_back(std::move(r));
  }
  if (world) {
    m.collisions = world->episodes();
    m.steps_in_contact = world->steps_in_contact();
  }
  m.mean_samples_evaluated = samples_total / std::max<double>(1.0, static_cast<double>(robots.size()));
  m.reshapes = reshapes;
  return m;
}

}  // namespace vofleet::detail
