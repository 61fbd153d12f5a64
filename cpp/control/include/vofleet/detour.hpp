// Steering around a static obstacle that stands between a robot and its target.
//
// A velocity obstacle only says which commands are safe over its horizon; when a static
// obstacle lies right between the robot and its target, every safe command is worse than
// stopping and the robot waits for ever (a local minimum). The detour turns the target
// direction towards the nearer tangent of the blocking obstacle, so the preferred command
// leads around it; the VO planner keeps the command safe as before.
#pragma once

#include <string>
#include <vector>

#include "vofleet/fields.hpp"
#include "vofleet/geometry.hpp"
#include "vofleet/types.hpp"

namespace vofleet {

struct DetourParams {
  bool enabled = true;
  double extra_clearance_m = 0.2;
  double min_distance_m = 0.5;
  double standing_speed_mps = 0.1;
  bool keep_right_round_groups = true;
  // Keeping right of oncoming traffic near walls (off while oncoming_turn_rad is 0).
  double oncoming_turn_rad = 1.0;
  double oncoming_wall_range_m = 5.0;
  double oncoming_clear_m = 1.0;
  double oncoming_range_m = 6.0;
  double oncoming_width_m = 1.5;
  double oncoming_min_cos = 0.5;

  static constexpr auto fields() {
    using P = DetourParams;
    return std::make_tuple(
        field("enabled", &P::enabled, "-", Check::none, "detour round blocking static obstacles"),
        field("extra_clearance_m", &P::extra_clearance_m, "m", Check::non_negative,
              "the straight line to the target is blocked when it passes closer than the robot's radius plus "
              "the planner's safety margin plus this to a static obstacle")
            .with_file_limit(radius_file_limit_m),
        field("min_distance_m", &P::min_distance_m, "m", Check::positive,
              "the detour point is never closer than this to the robot, so the turn stays smooth"),
        // Two robots that stopped nose to nose (every safe command worse than waiting) then go
        // round each other, and standing robots packed too close to pass between go round as one.
        // Above the lowest speed of the planner's default samples (1/15 of v_max, 0.067 m/s at
        // 1 m/s): robots packed nose to tail in a ring (a Circle in perfect symmetry) creep round
        // it at the speed it formed at, for ever (none may close in on the one ahead). Counted as
        // standing at that speed, they are gone round and the ring turns at the next speed of
        // the samples, fast enough for its robots to leave it in time (README, "Rings in
        // perfect symmetry").
        field("standing_speed_mps", &P::standing_speed_mps, "m/s", Check::non_negative,
              "robots and humans slower than this are gone round like static obstacles"),
        // Robots that all go round a jam the same way stream past each other instead of meeting
        // head on at its edge, and the jam unwinds like a roundabout.
        field("keep_right_round_groups", &P::keep_right_round_groups, "-", Check::none,
              "a group of two or more standing robots and humans (a jam: gaps a robot does not fit "
              "through) is gone round keeping right, whichever side deviates less; off: the side that "
              "deviates less, as for a single obstacle"),
        // Two groups of robots that meet head on in a corridor or a door pass side by side, each
        // on its right, instead of meeting front to front and standing (neither fits through the
        // other's gaps). In the open the velocity obstacles alone let them through each other.
        // A convention works only among those that keep it: a human walking towards a formation
        // turns no robot aside.
        field("oncoming_turn_rad", &P::oncoming_turn_rad, "rad", Check::non_negative,
              "keep right of oncoming traffic near walls, for a robot that drives alone (not a follower, nor "
              "a leader that hears its followers' error): while another robot (a disc flagged "
              "reciprocating; humans keep to no rule) ahead drives towards the robot and a static obstacle "
              "is within oncoming_wall_range_m, the direction to the target (after any detour) is turned "
              "right by this; 0 = off")
            .with_max(1.5707963267948966),
        field("oncoming_wall_range_m", &P::oncoming_wall_range_m, "m", Check::non_negative,
              "keeping right of oncoming traffic applies while a static obstacle is within this distance "
              "of the robot's centre; 0 = everywhere, in the open too"),
        // A robot beside the door's frame is not turned into it: it waits there otherwise.
        field("oncoming_clear_m", &P::oncoming_clear_m, "m", Check::non_negative,
              "the turn is halved (down to 0.05 rad, then none) until the turned direction keeps the "
              "robot's radius plus the planner's safety margin from every static obstacle over this "
              "distance; 0 = always the whole turn"),
        field("oncoming_range_m", &P::oncoming_range_m, "m", Check::positive,
              "oncoming traffic is ahead within this distance along the direction to the target"),
        field("oncoming_width_m", &P::oncoming_width_m, "m", Check::positive,
              "and within this distance either side of that direction (centres)"),
        field("oncoming_min_cos", &P::oncoming_min_cos, "-", Check::unit_interval,
              "and drives towards the robot: faster than standing_speed_mps, and the cosine between its "
              "velocity and the reverse of that direction is at least this (0.5: within 60 degrees)"));
  }

  void validate(const std::string& prefix = "detour") const;
};

/// Which side a robot passes the obstacle it is going round; kept between calls so that it
/// does not change its mind (and oscillate) while it passes.
/// A standing robot or human to go round: a disc with an identity that stays the same from
/// one call to the next.
struct DetourDisc {
  Vec2 center = Vec2::Zero();  ///< m
  double radius_m = 0.3;       ///< m
  int id = 0;
};

struct DetourState {
  int obstacle = -1;  ///< the static's index or the disc's id, -1 when not detouring
  bool disc = false;  ///< `obstacle` names a disc
  int side = 0;       ///< +1 passes with the obstacle on its right (goes left), -1 the other way
};

/// Returns `target` when the segment from `position` to near it (short of it by the detour
/// clearance, clearance_m + extra_clearance_m) keeps `clearance_m` from every static obstacle
/// and every standing disc ahead of the robot (a disc behind or beside it, (centre - position) .
/// (target - position) <= 0, never blocks: the way leads away from it; nor does a static obstacle
/// the robot is already within clearance_m of, unless the segment comes closer to it than the
/// robot is: a robot pressed to a wall may drive along it or away). Otherwise returns a
/// point on the tangent from `position` to the nearest blocking obstacle inflated by
/// `clearance_m + extra`; when that is a standing disc, to the
/// group of standing discs linked to it by gaps narrower than twice that (a robot does not fit
/// through: a jam is gone round as a whole; at most the first 32 discs are grouped), on the side
/// that deviates less from the target direction (the right when the two are within 0.05 rad,
/// and always the right round a group of two or more with keep_right_round_groups; the side
/// chosen before when it is the same obstacle), at the tangent's length but no closer
/// than min_distance_m. A look-ahead point inside an obstacle is gone round like any other
/// target; a caller whose real goal lies inside one (a slot inside a box) should not call it.
/// Never throws.
Vec2 detour_target(const Vec2& position, const Vec2& target,
                   const std::vector<StaticObstacle>& statics,
                   const std::vector<DetourDisc>& discs, double clearance_m,
                   const DetourParams& params, DetourState& state);
/// The same on arrays (pointer and count).
Vec2 detour_target(const Vec2& position, const Vec2& target, const StaticObstacle* statics,
                   std::size_t static_count, const DetourDisc* discs, std::size_t disc_count,
                   double clearance_m, const DetourParams& params, DetourState& state);

}  // namespace vofleet
