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
#include "vofleet/fields.hpp"
#include "vofleet/seed.hpp"
#include "vofleet/vo_planner.hpp"

namespace vofleet {

/// How every robot of a world perceives the other robots and the humans (WorldConfig::sensing):
/// the same for every robot, each with its own noise stream. The defaults perceive everything
/// exactly, at once, at any distance (a run is then bit for bit the one without sensing).
struct SensingParams {
  double position_sigma_m = 0.0;
  double velocity_sigma_mps = 0.0;
  double range_m = std::numeric_limits<double>::infinity();
  double latency_s = 0.0;
  std::uint64_t seed = 0;

  static constexpr auto fields() {
    using P = SensingParams;
    return std::make_tuple(
        field("position_sigma_m", &P::position_sigma_m, "m", Check::non_negative,
              "sigma of the Gaussian noise on each coordinate (x, y independent) of a perceived disc's "
              "position, drawn every step"),
        field("velocity_sigma_mps", &P::velocity_sigma_mps, "m/s", Check::non_negative,
              "the same for a perceived velocity"),
        // Edge distance, as for VoParams::neighbour_range_m, measured to where the disc was
        // latency_s ago. The planner uses min(range_m, neighbour_range_m).
        field("range_m", &P::range_m, "m", Check::positive_or_inf,
              "discs whose edge is farther than this from the robot are not perceived"),
        // latency_steps() = round(latency_s / dt_s); the robot's own pose is current (odometry).
        field("latency_s", &P::latency_s, "s", Check::non_negative,
              "the others are seen as they were this long ago, rounded to whole dt_s (at most 1000); "
              "before that, as at t = 0"),
        // The same seed gives bit-identical runs, and robots draw independently of each other.
        field("seed", &P::seed, "-", Check::non_negative,
              "seed of the noise: robot i draws from mt19937_64 seeded with stream_seed(seed, i), "
              "SplitMix64(seed + (i + 1) * 0x9E3779B97F4A7C15)"));
  }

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
