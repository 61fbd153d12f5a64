// Private to the simulation (cpp/sim/src): what its robots perceive of each other and of the
// humans, the Perceiver. Every robot and human indexed for the neighbour search where the
// robots perceive it (WorldConfig::sensing: with latency, as it was latency steps ago, from a
// ring of the last latency + 1 steps), and each robot's nearest discs as it perceives them
// (within the sensing range, with its own noise). Simulation::Impl (simulation.cpp) indexes once
// a step and gathers for each robot on whichever thread runs its controller; perceiver.cpp
// implements it.
#pragma once

#include <cstddef>
#include <vector>

#include "vofleet/sim/human.hpp"
#include "vofleet/sim/neighbours.hpp"
#include "vofleet/sim/sensing.hpp"
#include "vofleet/sim/simulation.hpp"
#include "vofleet/vo_planner.hpp"

namespace vofleet::detail {

class Perceiver {
 public:
  /// For the robots and humans of `config`, which must outlive the Perceiver and be valid
  /// (WorldConfig::validate).
  explicit Perceiver(const WorldConfig& config);

  /// Indexes every robot and human where the robots perceive it after `steps` steps: where it
  /// is now or, with latency, where it was latency steps ago (at t = 0 before that). The discs
  /// are at their neighbour_position(), so that the search breaks ties as it says.
  void index(const std::vector<RobotState>& robots, const std::vector<Human>& humans, std::size_t steps);
  /// The nearest moving discs (other robots, humans) within range of robot i at `position`,
  /// edge to edge, at most max_neighbours, nearest first (ties to humans, then to the lower
  /// index), as robot i perceives them: where index() put them, within the sensing range, with
  /// its noise; into perceived(i), which is returned (read from the index's compact arrays, not
  /// from each disc's state). Touches only robot i's noise and discs, and `hits` (one per
  /// thread): threads may gather for different robots at once.
  const std::vector<MovingDisc>& gather(std::size_t i, const Vec2& position, std::vector<Neighbour>& hits);
  /// Nothing perceived: every robot's discs cleared (a step whose controllers are outside).
  void clear();
  /// Whether the robots perceive the past (latency_steps > 0): then the ring must take every
  /// step's discs, whether or not anything is gathered.
  bool delayed() const { return latency_ > 0; }
  /// The discs robot i was given at the last gather; throws std::out_of_range for a robot
  /// out of range.
  const std::vector<MovingDisc>& perceived(std::size_t i) const { return perceived_.at(i); }

 private:
  const WorldConfig& config_;
  std::size_t robot_count_ = 0, human_count_ = 0;
  NeighbourIndex index_;
  // Every robot and human at time t, each at its neighbour_position(); ids_[k] is the
  // MovingDisc id of the disc at position k (robot j is j, human h is robot_count + h).
  std::vector<int> ids_;
  std::vector<Vec2> centers_;
  std::vector<double> radii_;
  std::vector<Vec2> velocities_;
  std::vector<char> reciprocates_;  // a robot that avoids (runs the same planner)
  // With latency, the discs of the last latency + 1 steps as a ring (allocated once): step s
  // in slot s % (latency + 1). seen_centers_ and seen_velocities_ point at what the robots
  // perceive this step (the current discs without latency).
  std::size_t latency_ = 0;
  std::vector<Vec2> history_centers_, history_velocities_;
  const Vec2* seen_centers_ = nullptr;
  const Vec2* seen_velocities_ = nullptr;
  // One stream per robot, when the sensing is noisy, and per robot the last step's discs: only
  // robot i's gather touches noise_[i] and perceived_[i].
  std::vector<SensingNoise> noise_;
  std::vector<std::vector<MovingDisc>> perceived_;
};

}  // namespace vofleet::detail
