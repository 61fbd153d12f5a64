// Sensing uncertainty: what a robot perceives of the other robots and the humans. Seeded
// Gaussian noise on their positions and velocities, a sensing range and a latency, so that
// the planner can be run on a world it does not see exactly.
//
// Static obstacles stay exact and are always known (they are the map), and so is a follower's
// leader pose (it is communicated, as over the ROS topic, not sensed): sensing changes only
// the moving discs given to the planner.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "vofleet/types.hpp"
#include "vofleet/seed.hpp"
#include "vofleet/vo_planner.hpp"

namespace vofleet {

/// How every robot of a world perceives the other robots and the humans (WorldConfig::sensing):
/// the same for every robot, each with its own noise stream. The defaults perceive everything
/// exactly, at once, at any distance (a run is then bit for bit the one without sensing).
struct SensingParams {
  /// Standard deviation of each coordinate (x and y, independent) of the noise added to a
  /// perceived disc's position (m); >= 0. Drawn afresh every step for every perceived disc.
  double position_sigma_m = 0.0;
  /// The same for its velocity (m/s); >= 0.
  double velocity_sigma_mps = 0.0;
  /// Discs whose edge is farther than this from the robot's centre (edge distance, as for
  /// VoParams::neighbour_range_m, measured to where the disc was `latency_s` ago) are not
  /// perceived (m); > 0, .inf = no limit. The planner uses min(range_m, neighbour_range_m).
  double range_m = std::numeric_limits<double>::infinity();
  /// The robot sees the other robots and the humans as they were this long ago (s), rounded
  /// to whole control periods: latency_steps() = round(latency_s / dt_s). Before that much
  /// time has passed it sees them as they were at t = 0. Its own pose is current (odometry);
  /// >= 0, at most 1000 control periods.
  double latency_s = 0.0;
  /// Seed of the noise. Robot i draws from std::mt19937_64 seeded with
  /// stream_seed(seed, i) (a SplitMix64 of the two), so the same seed gives
  /// bit-identical runs and robots draw independently of each other.
  std::uint64_t seed = 0;

  /// Whole control periods of latency for a period of dt_s.
  std::size_t latency_steps(double dt_s) const;
  bool noisy() const { return position_sigma_m > 0.0 || velocity_sigma_mps > 0.0; }
  /// The field names are `prefix.position_sigma_m` and so on; `dt_s` bounds the latency.
  void validate(double dt_s, const std::string& prefix = "sensing") const;
};

/// One robot's noise stream: standard normal pairs by the Box-Muller transform of two 53-bit
/// uniforms, so that the numbers are the same with every standard library.
class SensingNoise {
 public:
  SensingNoise(std::uint64_t seed, std::size_t robot);
  /// Two independent standard normal numbers.
  Vec2 normal_pair() noexcept;
  /// Adds noise to a perceived disc: position_sigma_m times a normal pair to its position,
  /// then velocity_sigma_mps times another to its velocity (both pairs are drawn, whatever
  /// the sigmas, so the stream does not depend on which is zero). Allocation-free.
  void perturb(MovingDisc& disc, const SensingParams& params) noexcept;

 private:
  std::mt19937_64 engine_;
};

}  // namespace vofleet
