// A world of robots, humans and static obstacles, stepped in C++.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vofleet/sim/collision_world.hpp"
#include "vofleet/controller.hpp"
#include "vofleet/detour.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/formation.hpp"
#include "vofleet/geometry.hpp"
#include "vofleet/sim/human.hpp"
#include "vofleet/pure_pursuit.hpp"
#include "vofleet/reshaping.hpp"
#include "vofleet/sim/sensing.hpp"
#include "vofleet/types.hpp"
#include "vofleet/vo_planner.hpp"

namespace vofleet {

/// A robot that follows its own path (Pure Pursuit) or holds a slot of a named leader.
struct RobotConfig {
  std::string name;
  double radius_m = 0.3;          ///< footprint radius; > 0
  Pose2 start;
  DiffDriveParams drive;
  std::vector<Vec2> path;         ///< waypoints (m): non-empty for a path follower
  std::string leader;             ///< name of the leader: non-empty for a follower
  SlotOffset slot;                ///< the follower's slot in the leader's frame
  PurePursuitParams pursuit;
  SlotTrackerParams tracker;
  VoParams vo;
  DetourParams detour;
  /// false: the preferred command goes to the wheels unfiltered (to show what VO prevents);
  /// detours are off too.
  bool avoidance = true;
  /// A path follower that leads: slow down while its followers lag (formation.hpp); the
  /// simulation gives it the largest formation error of its followers every step. Off by default.
  LeaderSlowdownParams leader_slowdown;
  /// Seeded symmetry breaking: the preferred command is scaled by a factor drawn once from
  /// [1 - speed_spread, 1] (ControllerConfig::speed_spread; the seed comes from
  /// WorldConfig::symmetry_seed and the name). In [0, 0.5]; 0 (the default) scales nothing.
  double speed_spread = 0.0;

  bool is_follower() const { return !leader.empty(); }
  void validate(const std::string& prefix = "robot") const;
};

/// A formation that reshapes: a leader, its followers and its shapes (reshaping.hpp). The
/// followers' slots come from the formation's current shape (their RobotConfig::slot is
/// replaced by it at the start); the corridor is measured from the world's static obstacles
/// with the largest radius of the formation's robots as the footprint.
struct FormationConfig {
  std::string leader;                  ///< name of the leader
  /// Names of the followers, each a robot whose `leader` is this leader; at the start
  /// follower k holds slot k of shapes[0].
  std::vector<std::string> followers;
  std::vector<FormationShape> shapes;  ///< preferred first; the last is the last resort
  ReshapeParams reshape;

  /// Checks the shapes and the reshape parameters (names like `formations[0].shapes[1]`);
  /// the names are checked against the robots by WorldConfig::validate.
  void validate(const std::string& prefix = "formation") const;
};

enum class RobotRole { leader, follower, independent };
const char* to_string(RobotRole role);

struct WorldConfig {
  double dt_s = 0.1;            ///< control and integration period; > 0
  double time_limit_s = 120.0;  ///< the run stops here at the latest; > 0
  /// After every path follower has reached its goal the run goes on this long (s), so that
  /// followers settle into their slots; >= 0.
  double linger_s = 0.0;
  /// Moving discs (robots, humans) given to each robot's planner, nearest first; >= 1.
  int max_neighbours = 10;
  bool check_collisions = true;  ///< count contacts with the FCL world every step
  bool record = true;            ///< keep the time series (off for large benchmarks)
  double clearance_range_m = 5.0;  ///< clearance is measured up to this distance; > 0
  /// A robot faster than this (m/s) when a contact begins is at fault; slower, the contact is
  /// passive (something ran into a robot standing still); >= 0.
  double moving_threshold_mps = 0.05;
  /// A robot not yet at its goal that moves less than stall_distance_m in stall_window_s is
  /// stalled (followers: while their slot is farther than stall_distance_m); both > 0.
  double stall_window_s = 5.0;
  double stall_distance_m = 0.1;
  /// Threads that run the robots' controllers in a step: 1 = the calling thread only, 0 = one
  /// per core (std::thread::hardware_concurrency); >= 0. At most one thread per 64 robots.
  /// The results do not depend on it: each controller reads the state at time t and writes
  /// only its own robot's command.
  int threads = 1;
  std::vector<RobotConfig> robots;
  std::vector<HumanConfig> humans;
  std::vector<StaticObstacle> statics;
  std::vector<FormationConfig> formations;
  /// What every robot perceives of the other robots and the humans: noise, range, latency and
  /// the seed (sensing.hpp). The default perceives everything exactly.
  SensingParams sensing;
  /// Seed of the robots' symmetry breaking (RobotConfig::speed_spread): robot `name` draws from
  /// robot_symmetry_seed(symmetry_seed, name).
  std::uint64_t symmetry_seed = 0;

  /// Checks every field (names like `robots[2].drive.v_max_mps`), unique names, that each
  /// leader exists, is not the robot itself, and that leaders form no cycle; that each
  /// formation's followers follow its leader and belong to no other formation; and that every
  /// social-force human's relaxation_time_s is at least dt_s.
  void validate() const;
};

/// The seed of a robot's symmetry breaking: SplitMix64 (stream_seed) of `seed` and the
/// 64-bit FNV-1a hash of its name, so that it does not depend on the robot's index.
std::uint64_t robot_symmetry_seed(std::uint64_t seed, const std::string& name);

/// The state of one robot during a run.
struct RobotState {
  Pose2 pose;
  Twist command;              ///< executed during the last step
  Twist preferred;            ///< Pure Pursuit or slot tracker output of the last step
  Vec2 target = Vec2::Zero(); ///< look-ahead point or slot
  Vec2 steer_target = Vec2::Zero();  ///< the target, or the detour point round a static obstacle
  PlanStatus status = PlanStatus::free;
  int samples_evaluated = 0;
  double formation_error_m = 0.0;  ///< distance to the slot (followers), else NaN
  bool reached = false;            ///< path followers: goal reached (latched)
  std::optional<double> time_to_target_s;  ///< first time the goal was reached (s)
};

/// Time series of one robot, one entry per recorded instant (t = 0 and after each step).
/// v, w, preferred and status at index k belong to the step that ended at t[k]; at t = 0
/// they are zero.
struct RobotSeries {
  std::vector<double> x, y, theta;          ///< m, m, rad
  std::vector<double> v, w;                 ///< executed command, m/s and rad/s
  std::vector<double> v_preferred, w_preferred;
  std::vector<double> target_x, target_y;   ///< look-ahead point or slot (m)
  std::vector<double> formation_error;      ///< m, NaN for robots without a slot
  std::vector<int> status;                  ///< PlanStatus as int
  std::vector<int> samples_evaluated;
};

struct HumanSeries {
  std::vector<double> x, y;  ///< m
};

/// Time series of one formation (WorldConfig::formations), one entry per recorded instant.
/// The entry at index k is the shape chosen at the start of the step that ended at t[k] (at
/// t = 0 the first shape and a NaN width).
struct FormationSeries {
  std::vector<int> shape;                 ///< index into FormationConfig::shapes
  std::vector<double> corridor_width_m;   ///< m, the corridor measured for that choice
};

struct Recording {
  std::vector<double> t;  ///< s
  std::vector<RobotSeries> robots;
  std::vector<HumanSeries> humans;
  std::vector<FormationSeries> formations;
};

/// A formation changed its shape at the start of the step at time_s.
struct ReshapeEvent {
  double time_s = 0.0;
  std::size_t formation = 0;       ///< index into WorldConfig::formations
  int from_shape = 0, to_shape = 0;
  double corridor_width_m = 0.0;   ///< the corridor that decided it (m)
  /// Per follower (in FormationConfig::followers order): where it was and the world position
  /// of the slot it was given (m), and that slot's index in the new shape.
  std::vector<Vec2> from_positions, to_positions;
  std::vector<int> slots;
};

struct FormationErrorStats {
  double mean = 0.0, rms = 0.0, max = 0.0, final = 0.0;  ///< m
};

struct RobotMetrics {
  std::string name;
  RobotRole role = RobotRole::independent;
  double mean_v = 0.0;       ///< m/s, over every step of the run (standing still counts)
  double mean_w = 0.0;       ///< rad/s
  double mean_abs_w = 0.0;   ///< rad/s
  double distance_m = 0.0;   ///< path length driven
  std::optional<double> time_to_target_s;            ///< path followers that arrived
  std::optional<FormationErrorStats> formation_error; ///< followers
  CollisionCounts collisions;  ///< contact episodes by class
  CollisionCounts at_fault;    ///< episodes that began while this robot moved
  CollisionCounts passive;     ///< episodes that began while it stood still
  int steps_in_contact = 0;
  int stalls = 0;              ///< stall episodes (see WorldConfig::stall_window_s)
  double stalled_s = 0.0;      ///< time spent stalled
  double w_sign_changes_per_min = 0.0;  ///< oscillation: sign changes of w per minute
  double min_clearance_m = 0.0;  ///< least clearance over the run (negative = overlap)
  double avoiding_s = 0.0;       ///< time the executed command differed from the preferred one
  double mean_samples_evaluated = 0.0;
  /// Largest |dv/dt| and |dw/dt| executed over the run (m/s^2, rad/s^2): the command changes
  /// from step to step over dt, from rest at t = 0 (AccelerationStats).
  double max_linear_accel_mps2 = 0.0;
  double max_angular_accel_radps2 = 0.0;
  /// Steps whose executed change exceeded the drive's acceleration limits. The simulation
  /// applies the limits to every command (step and step_external), so this is 0 unless the
  /// limits are broken somewhere: it is the check, not a knob.
  int accel_limit_violations = 0;
};

struct RunMetrics {
  double dt_s = 0.0;
  double duration_s = 0.0;
  std::size_t steps = 0;
  bool completed = false;  ///< every path follower reached its goal before the time limit
  std::vector<RobotMetrics> robots;
  CollisionCounts collisions;  ///< episodes over all robots
  CollisionCounts at_fault;    ///< per robot at fault, summed (a robot-robot episode counts for each mover)
  CollisionCounts passive;
  int steps_in_contact = 0;
  int stalls = 0;
  double min_clearance_m = 0.0;
  double mean_samples_evaluated = 0.0;  ///< per robot per step
  int reshapes = 0;  ///< shape changes of all formations (Simulation::reshape_events)
  int accel_limit_violations = 0;       ///< summed over the robots
};

/// Wall-clock time (s) that step() spent in each of its phases, summed over the steps so far:
/// where the time of a large world goes.
struct StepTimes {
  double index_s = 0.0;       ///< indexing every robot and human for the neighbour search
  double control_s = 0.0;     ///< every robot's controller: neighbours, preferred command, VO planner
  double move_s = 0.0;        ///< integrating robots and humans, metrics
  double collisions_s = 0.0;  ///< the FCL collision world (0 when collisions are not checked)
  double record_s = 0.0;      ///< the time series (0 when nothing is recorded)
  double total_s() const { return index_s + control_s + move_s + collisions_s + record_s; }
};

/// The controller config of robot `robot` of `world`, as the simulation builds it: the robot's
/// parameters, with capacities that never truncate what the world holds (every static
/// obstacle, world.max_neighbours discs). Firmware and ROS nodes use it to run the
/// simulation's controller.
ControllerConfig controller_config(const RobotConfig& robot, const WorldConfig& world);

enum class RunState { running, completed, time_limit };

/// What a robot's own controller did in a step, when the simulation does not run it (ROS
/// nodes, a robot in the loop): see Simulation::step_external.
struct ExternalCommand {
  /// The command it sent. The simulation applies the drive's speed, wheel and acceleration
  /// limits to it (apply_limits from the last executed command), as the robot's own drive
  /// would: a command that jumps is executed as a ramp.
  Twist command;
  Twist preferred;  ///< its preferred command (for avoiding_s)
  PlanStatus status = PlanStatus::free;
  int samples_evaluated = 0;
};
const char* to_string(RunState state);

/// Steps every robot synchronously: preferred commands and plans are computed from the
/// state at time t, then all robots and humans move by dt. Social-force humans react to every
/// human and robot as they were at time t (one snapshot before anything moves), so the order
/// in which they are stepped does not matter.
class Simulation {
 public:
  /// Validates the configuration (throws ConfigError).
  explicit Simulation(WorldConfig config);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  /// One step of dt. Returns the state after it; a finished run does not step further.
  RunState step();
  /// One step of dt with commands from controllers outside the simulation, one per robot in
  /// order: the simulation applies the drive's limits, moves robots and humans, counts
  /// collisions and keeps the metrics, as `step` does, but runs no controller of its own. A
  /// missing or non-finite command is a stop (under acceleration limits, braking as hard as
  /// they allow). Never throws.
  RunState step_external(const std::vector<ExternalCommand>& commands);
  /// Steps until the run is finished and returns the metrics.
  RunMetrics run();

  RunState state() const;
  double time_s() const;
  std::size_t step_count() const;
  const WorldConfig& config() const;
  const std::vector<RobotState>& robots() const;
  const std::vector<Human>& humans() const;
  const std::vector<RobotRole>& roles() const;
  const Recording& recording() const;
  /// Contacts and clearances of the last step; null when collisions are not checked.
  const CollisionWorld* collisions() const;
  RunMetrics metrics() const;
  /// Time spent in each phase of step() so far.
  const StepTimes& step_times() const;
  /// The moving discs robot `robot`'s controller was given at the last step, as it perceived
  /// them (within the sensing range, as they were latency_s ago, with the noise), nearest
  /// first by their edge distance as it was latency_s ago, before the noise; empty before the
  /// first step and after step_external.
  const std::vector<MovingDisc>& perceived(std::size_t robot) const;
  /// Index of the robot called `name`, or -1.
  int robot_index(const std::string& name) const;
  /// Every shape change so far, in time order (kept whether or not the run is recorded).
  const std::vector<ReshapeEvent>& reshape_events() const;
  /// The formations' shape choosers, in WorldConfig::formations order.
  const std::vector<ReshapingFormation>& formations() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vofleet
