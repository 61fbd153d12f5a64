#include "vofleet/sim/sensing.hpp"

#include <cmath>

#include "vofleet/error.hpp"

namespace vofleet {

namespace {
constexpr std::size_t max_latency_steps = 1000;
}

std::size_t SensingParams::latency_steps(double dt_s) const {
  if (!(latency_s > 0.0) || !(dt_s > 0.0)) return 0;
  return static_cast<std::size_t>(std::llround(latency_s / dt_s));
}

void SensingParams::validate(double dt_s, const std::string& prefix) const {
  check_fields(*this, prefix);
  if (latency_steps(dt_s) > max_latency_steps) {
    throw ConfigError(join_field(prefix, "latency_s"), "must be at most 1000 control periods (dt_s)",
                      latency_s);
  }
}

SensingNoise::SensingNoise(std::uint64_t seed, std::size_t robot) : engine_(stream_seed(seed, robot)) {}

Vec2 SensingNoise::normal_pair() noexcept {
  constexpr double two_pi = 6.283185307179586476925286766559;
  // u1 in (0, 1] so that the logarithm is finite, u2 in [0, 1).
  const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * 0x1.0p-53;
  const double u2 = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  const double radius = std::sqrt(-2.0 * std::log(u1));
  return {radius * std::cos(two_pi * u2), radius * std::sin(two_pi * u2)};
}

void SensingNoise::perturb(MovingDisc& disc, const SensingParams& params) noexcept {
  const Vec2 dp = normal_pair();
  const Vec2 dv = normal_pair();
  disc.position += params.position_sigma_m * dp;
  disc.velocity += params.velocity_sigma_mps * dv;
}

}  // namespace vofleet
