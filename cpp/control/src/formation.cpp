#include "vofleet/formation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vofleet/error.hpp"
#include "vofleet/pure_pursuit.hpp"

namespace vofleet {

SlotOffset v_slot(double distance_m, double angle_rad, FormationSide side) {
  // eq (5), (6): the slot is at -d (cos(thetaL ± phi), sin(thetaL ± phi)) from the leader,
  // which in the leader's frame is (-d cos phi, ∓d sin phi); "+phi" is the right arm.
  const double sign = side == FormationSide::right ? -1.0 : 1.0;
  return {-distance_m * std::cos(angle_rad), sign * distance_m * std::sin(angle_rad)};
}

std::vector<SlotOffset> v_formation(std::size_t followers, double distance_m, double angle_rad) {
  std::vector<SlotOffset> slots;
  slots.reserve(followers);
  for (std::size_t i = 0; i < followers; ++i) {
    const double rank = static_cast<double>(i / 2 + 1);
    const FormationSide side = i % 2 == 0 ? FormationSide::right : FormationSide::left;
    slots.push_back(v_slot(rank * distance_m, angle_rad, side));
  }
  return slots;
}

Vec2 slot_position(const Pose2& leader, const SlotOffset& offset) {
  const double c = std::cos(leader.theta), s = std::sin(leader.theta);
  return {leader.x + c * offset.forward_m - s * offset.left_m,
          leader.y + s * offset.forward_m + c * offset.left_m};
}

void SlotTrackerParams::validate(const std::string& prefix) const { check_fields(*this, prefix); }

SlotCommand track_slot(const Pose2& follower, const Vec2& slot, const SlotTrackerParams& params,
                       const DiffDriveParams& drive) {
  SlotCommand out;
  if (!is_finite(follower) || !is_finite(slot)) return out;  // a stop
  // eq (7)-(9)
  const double lx = slot.x() - follower.x;
  const double ly = slot.y() - follower.y;
  out.distance_m = std::hypot(lx, ly);
  // eq (10), corrected to atan2(ly, lx); eq (11) with the sign of eq (3).
  out.heading_error_rad = wrap_angle(std::atan2(ly, lx) - follower.theta);
  if (out.distance_m <= params.arrival_tolerance_m) return out;
  out.command = steer_towards(follower, slot, params.time_constant_s, drive);
  return out;
}

void LeaderSlowdownParams::validate(const std::string& prefix) const { check_fields(*this, prefix); }

double leader_speed_scale(double error_m, const LeaderSlowdownParams& params) {
  if (std::isnan(error_m) || params.gain_per_m <= 0.0) return 1.0;
  const double excess = std::max(0.0, error_m - params.dead_band_m);
  // An infinite error (or gain * excess overflowing) gives 1 / inf = 0: the floor.
  return std::max(params.min_speed_fraction, 1.0 / (1.0 + params.gain_per_m * excess));
}

double followers_error(const double* errors_m, std::size_t count) noexcept {
  double largest = std::numeric_limits<double>::quiet_NaN();
  for (std::size_t k = 0; k < count; ++k) {
    const double e = errors_m[k];
    if (std::isnan(e)) continue;
    largest = std::isnan(largest) ? e : std::max(largest, e);
  }
  return largest;
}

}  // namespace vofleet
