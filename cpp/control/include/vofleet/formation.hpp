// Formation slots computed from the leader's pose (eq 5, 6) and the follower's slot
// tracker (eq 7-11).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "vofleet/fields.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/types.hpp"

namespace vofleet {

/// A slot's offset in the leader's frame (x forwards, y to the leader's left), in m.
struct SlotOffset {
  double forward_m = 0.0;
  double left_m = 0.0;
};

/// Which arm of the V a slot sits on, seen from the leader looking forwards.
enum class FormationSide { left, right };

/// eq (5), (6): xT = xL - d cos(thetaL ± phi), yT = yL - d sin(thetaL ± phi). The slot sits
/// behind the leader at distance d, at angle phi off its heading: "+phi" puts it on the
/// right, "-phi" on the left. Returned as an offset in the leader's frame.
SlotOffset v_slot(double distance_m, double angle_rad, FormationSide side);

/// A V of `followers` slots: pairs alternate right, left, and the k-th pair sits at k times
/// the distance (follower 0 right at d, follower 1 left at d, follower 2 right at 2 d, ...).
std::vector<SlotOffset> v_formation(std::size_t followers, double distance_m, double angle_rad);

/// The slot's world position: leader position + R(thetaL) * offset.
Vec2 slot_position(const Pose2& leader, const SlotOffset& offset);

struct SlotTrackerParams {
  double time_constant_s = 1.0;
  double arrival_tolerance_m = 0.05;

  static constexpr auto fields() {
    using P = SlotTrackerParams;
    return std::make_tuple(
        field("time_constant_s", &P::time_constant_s, "s", Check::positive, "t in v = min(l / t, v_max)"),
        field("arrival_tolerance_m", &P::arrival_tolerance_m, "m", Check::non_negative,
              "within this distance of its slot a follower stops"));
  }

  void validate(const std::string& prefix = "tracker") const;
};

/// The output of one slot-tracker update.
struct SlotCommand {
  Twist command;            ///< preferred (v, w), within the drive's limits
  double distance_m = 0.0;  ///< eq (9): l, the distance to the slot = formation error
  double heading_error_rad = 0.0;  ///< eq (11), corrected: alpha = wrap(thetaT - thetaF)
};

/// eq (7)-(11): lx = xT - xF, ly = yT - yF, l = hypot(lx, ly), thetaT = atan2(ly, lx),
/// alpha = wrap(thetaT - thetaF); v = min(l / t, v_max) and w from the Pure Pursuit law
/// (steer_towards). Inside arrival_tolerance_m the command is a stop.
SlotCommand track_slot(const Pose2& follower, const Vec2& slot, const SlotTrackerParams& params,
                       const DiffDriveParams& drive);

/// Formation-aware avoidance, the leader's half: a leader slows down while its followers fall
/// behind. Its preferred command (v and w alike, so it keeps its curvature) is scaled by
///   s = max(min_speed_fraction, 1 / (1 + gain_per_m * max(0, e - dead_band_m))),
/// e the largest formation error of its followers (m, Perception::followers_error_m). s is 1
/// within the dead band, falls as e grows, and never goes below the floor, so a leader never
/// waits for ever for a follower that cannot catch up.
struct LeaderSlowdownParams {
  double gain_per_m = 0.0;
  double dead_band_m = 0.5;
  double min_speed_fraction = 0.2;

  static constexpr auto fields() {
    using P = LeaderSlowdownParams;
    return std::make_tuple(
        field("gain_per_m", &P::gain_per_m, "1/m", Check::non_negative,
              "k: how fast the speed falls with the error beyond the dead band; 0 (the default) = off"),
        field("dead_band_m", &P::dead_band_m, "m", Check::non_negative, "e0: errors up to this cost no speed"),
        field("min_speed_fraction", &P::min_speed_fraction, "-", Check::positive,
              "the floor of s: the leader never drives slower than this fraction of its preferred command")
            .with_max(1.0));
  }

  void validate(const std::string& prefix = "leader_slowdown") const;
};

/// The speed scale s of LeaderSlowdownParams for the largest follower error `error_m` (m); 1
/// when the error is unknown (NaN) or the gain is 0. Always in [min_speed_fraction, 1].
double leader_speed_scale(double error_m, const LeaderSlowdownParams& params);

/// What a leader hears of its followers, its Perception::followers_error_m: the largest of
/// their `count` formation errors (m), leaving out the unknown ones (NaN); NaN when none is
/// known or there are none. The simulation gives every leader this of its followers' errors at
/// each step; a leader's firmware or ROS node computes it from the errors its followers report,
/// so that it hears what the simulated leader hears. Allocation-free; `errors_m` may be null
/// when `count` is 0.
double followers_error(const double* errors_m, std::size_t count) noexcept;

}  // namespace vofleet
