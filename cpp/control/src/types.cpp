#include "vofleet/types.hpp"

namespace vofleet {

double wrap_angle(double angle_rad) {
  constexpr double pi = 3.14159265358979323846;
  if (!std::isfinite(angle_rad)) return angle_rad;
  double a = std::fmod(angle_rad + pi, 2.0 * pi);  // (-2pi, 2pi)
  if (a <= 0.0) a += 2.0 * pi;                     // (0, 2pi]
  return a - pi;                                   // (-pi, pi]
}

}  // namespace vofleet
