// Private to the simulation (cpp/sim/src): its bookkeeping of a run, the Recorder. The running
// sums of every robot's metrics (kept whether or not the run is recorded, so that they do not
// depend on the recording), its stalls and oscillation, the fault of each contact, and the
// time series. Simulation::Impl (simulation.cpp) calls it at each stage of a step; metrics.cpp
// implements it.
#pragma once

#include <cstddef>
#include <limits>
#include <vector>

#include "vofleet/diff_drive.hpp"
#include "vofleet/reshaping.hpp"
#include "vofleet/sim/collision_world.hpp"
#include "vofleet/sim/human.hpp"
#include "vofleet/sim/simulation.hpp"

namespace vofleet::detail {

class Recorder {
 public:
  /// For the robots, humans and formations of `config`, which must outlive the Recorder and be
  /// valid (WorldConfig::validate).
  explicit Recorder(const WorldConfig& config);

  /// Robot i moved through a step with the command r.command, after `previous` (the command of
  /// the step before): its speeds, distance, samples, avoidance and acceleration.
  void moved(std::size_t i, const Twist& previous, const RobotState& r);
  /// After a step (the robots' formation errors updated): every follower's formation error, and
  /// every robot's stalls and oscillation.
  void stepped(const std::vector<RobotState>& robots);
  /// The collision world's update after a step: each robot's least clearance, and the fault of
  /// each contact that began (a robot faster than moving_threshold_mps is at fault, a robot
  /// standing still passive).
  void contacts(const CollisionStep& step, const std::vector<RobotState>& robots);
  /// Appends the state at `time`, after `steps` steps, to the time series (when config.record).
  void record(double time, std::size_t steps, const std::vector<RobotState>& robots,
              const std::vector<Human>& humans, const std::vector<ReshapingFormation>& formations);

  /// The metrics of the run so far: `steps` steps up to `time` (s), `completed` when every path
  /// follower arrived in time, `reshapes` shape changes; `world` is the collision world (null
  /// when collisions are not checked).
  RunMetrics metrics(double time, std::size_t steps, bool completed, const std::vector<RobotRole>& roles,
                     const std::vector<RobotState>& robots, const CollisionWorld* world, int reshapes) const;
  const Recording& recording() const { return recording_; }

 private:
  /// Running sums of one robot's metrics.
  struct Accumulator {
    double sum_v = 0.0, sum_w = 0.0, sum_abs_w = 0.0, distance = 0.0;
    double fe_sum = 0.0, fe_sq = 0.0, fe_max = 0.0, fe_final = 0.0;
    std::size_t fe_count = 0;
    std::size_t avoiding_steps = 0;
    double samples = 0.0;
    double min_clearance = std::numeric_limits<double>::infinity();
    CollisionCounts at_fault, passive;
    // Stalls: the positions of the last stall window, as a ring.
    std::vector<Vec2> window;
    std::size_t window_next = 0, window_filled = 0;
    bool stalled = false;
    int stalls = 0;
    std::size_t stalled_steps = 0;
    // Oscillation: sign changes of w.
    int last_w_sign = 0;
    int w_sign_changes = 0;
    AccelerationStats accel;  // executed command changes against the drive's limits
  };
  /// Stall and oscillation bookkeeping of robot i after a step.
  void watch_progress(std::size_t i, const RobotState& r);

  const WorldConfig& config_;
  std::vector<Accumulator> acc_;
  Recording recording_;
};

}  // namespace vofleet::detail
