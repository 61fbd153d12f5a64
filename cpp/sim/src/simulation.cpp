// The simulation's step loop: every robot's controller on the state at time t (on threads in
// blocks of robots), the motion of robots and humans, the formations' reshaping and the
// collisions. What the robots perceive is the Perceiver's (perceiver.cpp), the metrics and
// the time series the Recorder's (metrics.cpp); the world's configuration is world_config.cpp's.
#include "vofleet/sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <system_error>
#include <thread>
#include <unordered_map>
#include <utility>

#include "perceiver.hpp"
#include "recorder.hpp"
#include "vofleet/controller.hpp"
#include "vofleet/sim/neighbours.hpp"

namespace vofleet {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// The configuration, validated (throws ConfigError), so that Impl's members are built from a
/// valid one.
WorldConfig validated(WorldConfig config) {
  config.validate();
  return config;
}
}  // namespace

const char* to_string(RunState state) {
  switch (state) {
    case RunState::running: return "running";
    case RunState::completed: return "completed";
    case RunState::time_limit: return "time_limit";
  }
  return "unknown";
}

struct Simulation::Impl {
  WorldConfig config;
  std::vector<RobotState> robots;
  std::vector<RobotRole> roles;
  std::vector<int> leader;                 // index of the leader, -1 for path followers
  std::vector<std::vector<std::size_t>> followers;  // per robot, the robots it leads, by index
  std::vector<Controller> controllers;     // one per robot: the same code firmware runs
  std::vector<std::optional<PurePursuit>> goals;  // path followers' arrival, for step_external
  std::vector<Human> humans;
  std::optional<CollisionWorld> world;
  detail::Recorder recorder;               // the metrics and the time series
  detail::Perceiver perceiver;             // what the robots perceive of each other and the humans
  std::unordered_map<std::string, int> names;
  double time = 0.0;
  std::size_t steps = 0;
  RunState state = RunState::running;
  double all_reached_at = -1.0;
  // Scratch buffers reused every step; one ControlScratch per thread of the control phase.
  struct ControlScratch {
    std::vector<Neighbour> hits;
  };
  std::vector<ControlScratch> scratch{1};
  std::vector<Vec2> robot_positions, human_positions;
  // Social-force humans: everyone at time t, taken before anything moves.
  bool any_social = false;
  std::vector<MovingDisc> human_snapshot, robot_snapshot;
  StepTimes times;
  // Formations that reshape: the current slot of every robot, the shape choosers, their
  // members (robot indices, in FormationConfig::followers order) and the events.
  std::vector<SlotOffset> slots;
  std::vector<ReshapingFormation> formations;
  std::vector<std::vector<std::size_t>> members;
  std::vector<std::size_t> formation_leader;
  std::vector<Vec2> member_positions;
  std::vector<ReshapeEvent> events;

  explicit Impl(WorldConfig cfg) : config(validated(std::move(cfg))), recorder(config), perceiver(config) {
    const std::size_t n = config.robots.size();
    robots.resize(n);
    roles = robot_roles(config);
    leader.assign(n, -1);
    followers.resize(n);
    for (std::size_t i = 0; i < n; ++i) names[config.robots[i].name] = static_cast<int>(i);
    goals.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const RobotConfig& rc = config.robots[i];
      robots[i].pose = rc.start;
      const ControllerConfig cc = controller_config(rc, config);
      if (rc.is_follower()) {
        leader[i] = names.at(rc.leader);
        followers[static_cast<std::size_t>(leader[i])].push_back(i);
        controllers.push_back(Controller::follower(cc, rc.slot));
      } else {
        controllers.push_back(Controller::path_follower(cc, rc.path));
        goals[i].emplace(rc.path, rc.pursuit);
      }
    }
    slots.resize(n);
    for (std::size_t i = 0; i < n; ++i) slots[i] = config.robots[i].slot;
    for (const FormationConfig& fc : config.formations) {
      const std::size_t l = static_cast<std::size_t>(names.at(fc.leader));
      double footprint = config.robots[l].radius_m;
      std::vector<std::size_t> idx;
      for (const std::string& name : fc.followers) {
        idx.push_back(static_cast<std::size_t>(names.at(name)));
        footprint = std::max(footprint, config.robots[idx.back()].radius_m);
      }
      formations.emplace_back(fc.shapes, idx.size(), footprint, fc.reshape);
      members.push_back(std::move(idx));
      formation_leader.push_back(l);
      apply_slots(formations.size() - 1);
    }
    for (const HumanConfig& h : config.humans) {
      humans.emplace_back(h);
      any_social = any_social || h.model == HumanModel::social_force;
    }
    if (config.check_collisions) {
      std::vector<double> robot_radii, human_radii;
      for (const RobotConfig& rc : config.robots) robot_radii.push_back(rc.radius_m);
      for (const Human& h : humans) human_radii.push_back(h.radius_m());
      world.emplace(robot_radii, human_radii, config.statics, config.clearance_range_m);
    }
    update_formation_errors();
    check_collisions();
    recorder.record(time, steps, robots, humans, formations);
  }

  /// Gives formation f's followers the slots of its current shape.
  void apply_slots(std::size_t f) {
    for (std::size_t k = 0; k < members[f].size(); ++k) {
      const std::size_t i = members[f][k];
      slots[i] = formations[f].slot(k);
      controllers[i].set_slot(slots[i]);
    }
  }

  /// Every formation chooses its shape from the state at time t; a change is an event.
  void reshape() {
    for (std::size_t f = 0; f < formations.size(); ++f) {
      ReshapingFormation& rf = formations[f];
      member_positions.resize(members[f].size());
      for (std::size_t k = 0; k < members[f].size(); ++k) {
        member_positions[k] = robots[members[f][k]].pose.position();
      }
      const int before = static_cast<int>(rf.shape());
      const Pose2& lead = robots[formation_leader[f]].pose;
      if (!rf.update(lead, member_positions.data(), config.statics.data(), config.statics.size(), time)) {
        continue;
      }
      ReshapeEvent e;
      e.time_s = time;
      e.formation = f;
      e.from_shape = before;
      e.to_shape = static_cast<int>(rf.shape());
      e.corridor_width_m = rf.corridor().width_m();
      e.from_positions = member_positions;
      for (std::size_t k = 0; k < members[f].size(); ++k) {
        e.to_positions.push_back(slot_position(lead, rf.slot(k)));
        e.slots.push_back(static_cast<int>(rf.assigned_slot(k)));
      }
      events.push_back(std::move(e));
      apply_slots(f);
    }
  }

  void update_formation_errors() {
    for (std::size_t i = 0; i < robots.size(); ++i) {
      if (leader[i] < 0) {
        robots[i].formation_error_m = nan;
        continue;
      }
      const Vec2 slot = slot_position(robots[static_cast<std::size_t>(leader[i])].pose, slots[i]);
      // As track_slot() measures it, so that the error a follower reports from its own
      // controller (the ROS nodes) is this one to the bit.
      robots[i].formation_error_m = std::hypot(slot.x() - robots[i].pose.x, slot.y() - robots[i].pose.y);
    }
  }

  /// The collision world's contacts and clearances after a step, into the metrics.
  void check_collisions() {
    if (!world) return;
    robot_positions.resize(robots.size());
    human_positions.resize(humans.size());
    for (std::size_t i = 0; i < robots.size(); ++i) robot_positions[i] = robots[i].pose.position();
    for (std::size_t h = 0; h < humans.size(); ++h) human_positions[h] = humans[h].position();
    recorder.contacts(world->update(robot_positions, human_positions), robots);
  }

  /// Every human and robot (position, velocity, radius) at time t, for the social force.
  void take_snapshot() {
    human_snapshot.resize(humans.size());
    for (std::size_t h = 0; h < humans.size(); ++h) {
      human_snapshot[h] = {humans[h].position(), humans[h].velocity(), humans[h].radius_m(), static_cast<int>(h)};
    }
    robot_snapshot.resize(robots.size());
    for (std::size_t j = 0; j < robots.size(); ++j) {
      robot_snapshot[j] = {robots[j].pose.position(), velocity_vector(robots[j].pose, robots[j].command),
                           config.robots[j].radius_m, static_cast<int>(j)};
    }
  }

  using clock = std::chrono::steady_clock;
  static double seconds(clock::time_point a, clock::time_point b) {
    return std::chrono::duration<double>(b - a).count();
  }

  RunState step() {
    if (state != RunState::running) return state;
    const auto t_start = clock::now();
    const double dt = config.dt_s;
    const std::size_t n = robots.size();
    reshape();
    perceiver.index(robots, humans, steps);
    const auto t_indexed = clock::now();
    // 1. Every robot's controller, from the state at time t: the preferred command, the
    //    detour, the VO planner and the drive's limits.
    next_commands.resize(n);
    // What each leader hears from its followers: the largest formation error at time t.
    heard_errors.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      follower_errors.clear();
      for (const std::size_t j : followers[i]) follower_errors.push_back(robots[j].formation_error_m);
      heard_errors[i] = followers_error(follower_errors.data(), follower_errors.size());
    }
    // Each robot's controller reads the state at time t and writes only its own command and
    // state, so the robots can be split across threads in blocks with the same result.
    const std::size_t workers = control_threads(n);
    if (scratch.size() < workers) scratch.resize(workers);
    if (workers <= 1) {
      for (std::size_t i = 0; i < n; ++i) control(i, dt, scratch[0]);
    } else {
      std::vector<std::thread> pool;
      pool.reserve(workers - 1);
      const std::size_t block = (n + workers - 1) / workers;
      auto run_block = [this, dt, block, n](std::size_t w) {
        const std::size_t end = std::min(n, (w + 1) * block);
        for (std::size_t i = w * block; i < end; ++i) control(i, dt, scratch[w]);
      };
      // A block whose thread cannot be started runs here instead (step() does not throw).
      std::size_t started = 1;
      try {
        for (; started < workers; ++started) pool.emplace_back(run_block, started);
      } catch (const std::system_error&) {
      }
      for (std::size_t w = started; w < workers; ++w) run_block(w);
      run_block(0);
      for (std::thread& t : pool) t.join();
    }
    return advance(t_start, t_indexed);
  }

  /// Threads for the control phase of n robots: WorldConfig::threads (0: one per core), but no
  /// more than one per kMinRobotsPerThread robots.
  std::size_t control_threads(std::size_t n) const {
    std::size_t want = config.threads > 0 ? static_cast<std::size_t>(config.threads)
                                          : std::max(1u, std::thread::hardware_concurrency());
    return std::max<std::size_t>(1, std::min(want, n / kMinRobotsPerThread));
  }
  static constexpr std::size_t kMinRobotsPerThread = 64;

  /// Robot i's controller on the state at time t: its preferred command, detour, VO plan and
  /// the drive's limits, into robots[i] and next_commands[i].
  void control(std::size_t i, double dt, ControlScratch& s) {
    RobotState& r = robots[i];
    Perception in;
    in.pose = r.pose;
    in.velocity = r.command;
    in.dt_s = dt;
    if (leader[i] >= 0) {
      in.has_leader = true;
      in.leader_pose = robots[static_cast<std::size_t>(leader[i])].pose;
      in.leader_velocity = robots[static_cast<std::size_t>(leader[i])].command;
    }
    in.followers_error_m = heard_errors[i];
    const std::vector<MovingDisc>& perceived = perceiver.gather(i, r.pose.position(), s.hits);
    in.neighbours = perceived.data();
    in.neighbour_count = perceived.size();
    in.statics = config.statics.data();
    in.static_count = config.statics.size();
    const ControlOutput out = controllers[i].update(in);
    r.preferred = out.preferred;
    r.target = out.target;
    r.steer_target = out.steer_target;
    r.status = out.plan;
    r.samples_evaluated = out.samples_evaluated;
    if (out.has(ControlFlag::reached) && !r.reached) {
      r.reached = true;
      r.time_to_target_s = time;
    }
    next_commands[i] = out.command;
  }

  /// A step with the commands of controllers outside the simulation (ROS nodes, hardware in
  /// the loop): the drive's limits, the motion, the collisions and the metrics are the
  /// simulation's; the controllers are not run. A robot without a command (short vector)
  /// or with a non-finite one is sent a stop.
  RunState step_external(const std::vector<ExternalCommand>& commands) {
    if (state != RunState::running) return state;
    const auto t_start = clock::now();
    const std::size_t n = robots.size();
    // The formations choose their shapes from the state at time t, as in step(): the leaders'
    // controllers outside choose the same from the same state, and the followers' targets and
    // formation errors here are those of the shape they were given.
    reshape();
    // Nothing is perceived here; the latency's ring still takes this step's discs.
    perceiver.clear();
    if (perceiver.delayed()) perceiver.index(robots, humans, steps);
    std::vector<Twist>& next = next_commands;
    next.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      RobotState& r = robots[i];
      const RobotConfig& rc = config.robots[i];
      const ExternalCommand c = i < commands.size() ? commands[i] : ExternalCommand{};
      r.preferred = is_finite(c.preferred) ? c.preferred : Twist{};
      r.status = c.status;
      r.samples_evaluated = c.samples_evaluated;
      if (leader[i] >= 0) {
        r.target = slot_position(robots[static_cast<std::size_t>(leader[i])].pose, slots[i]);
      } else {
        // "Reached" as the robot's own Pure Pursuit decides it, from the same pose.
        const PursuitCommand pc = goals[i]->update(r.pose, rc.drive);
        r.target = pc.target;
        if (pc.reached && !r.reached) {
          r.reached = true;
          r.time_to_target_s = time;
        }
      }
      r.steer_target = r.target;
      next[i] = apply_limits(c.command, r.command, config.dt_s, rc.drive);
    }
    return advance(t_start, t_start);
  }

  /// Moves everything by dt with next_commands, then the bookkeeping of the step.
  RunState advance(clock::time_point t_start, clock::time_point t_indexed) {
    const double dt = config.dt_s;
    const std::size_t n = robots.size();
    const std::vector<Twist>& next = next_commands;
    const auto t_controlled = clock::now();
    // 2. What social-force humans perceive: everyone as they are at time t.
    if (any_social) take_snapshot();
    // 3. Move everything by dt.
    for (std::size_t i = 0; i < n; ++i) {
      RobotState& r = robots[i];
      const Twist previous = r.command;
      r.command = next[i];
      r.pose = integrate(r.pose, r.command, dt);
      recorder.moved(i, previous, r);
    }
    if (any_social) {
      HumanSurroundings around;
      around.humans = human_snapshot.data();
      around.human_count = human_snapshot.size();
      around.robots = robot_snapshot.data();
      around.robot_count = robot_snapshot.size();
      around.statics = config.statics.data();
      around.static_count = config.statics.size();
      for (std::size_t h = 0; h < humans.size(); ++h) {
        around.self = h;
        humans[h].step(dt, around);
      }
    } else {
      for (Human& h : humans) h.step(dt);
    }
    ++steps;
    time = static_cast<double>(steps) * dt;
    update_formation_errors();
    recorder.stepped(robots);
    const auto t_moved = clock::now();
    check_collisions();
    const auto t_checked = clock::now();
    recorder.record(time, steps, robots, humans, formations);
    const auto t_recorded = clock::now();
    times.index_s += seconds(t_start, t_indexed);
    times.control_s += seconds(t_indexed, t_controlled);
    times.move_s += seconds(t_controlled, t_moved);
    times.collisions_s += seconds(t_moved, t_checked);
    times.record_s += seconds(t_checked, t_recorded);
    // 4. Finished? Every path follower has arrived (and the linger time is over), or time is up.
    bool all_reached = true;
    for (std::size_t i = 0; i < n; ++i) {
      if (leader[i] < 0 && !robots[i].reached) all_reached = false;
    }
    if (all_reached && all_reached_at < 0.0) all_reached_at = time;
    if (all_reached && time - all_reached_at >= config.linger_s - 1e-9) {
      state = RunState::completed;
    } else if (time >= config.time_limit_s - 1e-9) {
      state = RunState::time_limit;
    }
    return state;
  }

  RunMetrics metrics() const {
    return recorder.metrics(time, steps, state == RunState::completed, roles, robots, world ? &*world : nullptr,
                            static_cast<int>(events.size()));
  }

  std::vector<Twist> next_commands;
  std::vector<double> heard_errors;     // per robot: followers_error() of its followers (m), NaN
  std::vector<double> follower_errors;  // scratch: one robot's followers' errors
};

Simulation::Simulation(WorldConfig config) : impl_(std::make_unique<Impl>(std::move(config))) {}
Simulation::~Simulation() = default;
Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;

RunState Simulation::step() { return impl_->step(); }
RunState Simulation::step_external(const std::vector<ExternalCommand>& commands) {
  return impl_->step_external(commands);
}

RunMetrics Simulation::run() {
  while (impl_->step() == RunState::running) {
  }
  return impl_->metrics();
}

RunState Simulation::state() const { return impl_->state; }
double Simulation::time_s() const { return impl_->time; }
std::size_t Simulation::step_count() const { return impl_->steps; }
const WorldConfig& Simulation::config() const { return impl_->config; }
const std::vector<RobotState>& Simulation::robots() const { return impl_->robots; }
const std::vector<Human>& Simulation::humans() const { return impl_->humans; }
const std::vector<RobotRole>& Simulation::roles() const { return impl_->roles; }
const Recording& Simulation::recording() const { return impl_->recorder.recording(); }
const CollisionWorld* Simulation::collisions() const {
  return impl_->world ? &*impl_->world : nullptr;
}
RunMetrics Simulation::metrics() const { return impl_->metrics(); }
const StepTimes& Simulation::step_times() const { return impl_->times; }
const std::vector<ReshapeEvent>& Simulation::reshape_events() const { return impl_->events; }
const std::vector<ReshapingFormation>& Simulation::formations() const { return impl_->formations; }
const std::vector<MovingDisc>& Simulation::perceived(std::size_t robot) const {
  return impl_->perceiver.perceived(robot);
}
int Simulation::robot_index(const std::string& name) const {
  const auto it = impl_->names.find(name);
  return it == impl_->names.end() ? -1 : it->second;
}

}  // namespace vofleet
