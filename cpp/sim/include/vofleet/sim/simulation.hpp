// A world of robots, humans and static obstacles, stepped in C++. The world's configuration
// (world_config.hpp), what a run records (recording.hpp) and its metrics (metrics.hpp) are in
// headers of their own, included here.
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
#include "vofleet/sim/metrics.hpp"
#include "vofleet/pure_pursuit.hpp"
#include "vofleet/sim/recording.hpp"
#include "vofleet/reshaping.hpp"
#include "vofleet/sim/sensing.hpp"
#include "vofleet/types.hpp"
#include "vofleet/vo_planner.hpp"
#include "vofleet/sim/world_config.hpp"

namespace vofleet {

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
  /// collisions and keeps the metrics, as `step` does, but runs no controller of its own. Its
  /// formations reshape as in `step` (the shape of each is chosen from the state at time t;
  /// the leaders outside choose the same from the same state). A missing or non-finite
  /// command is a stop (under acceleration limits, braking as hard as they allow). Never throws.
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
