// What a run did, per robot and in total: the metrics a simulation keeps whether or not it
// records the time series.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "vofleet/sim/collision_world.hpp"
#include "vofleet/sim/world_config.hpp"

namespace vofleet {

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

}  // namespace vofleet
