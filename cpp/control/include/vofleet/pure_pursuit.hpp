// Pure Pursuit path tracking for the leader (eq 3, 4).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "vofleet/fields.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/types.hpp"

namespace vofleet {

struct PurePursuitParams {
  double lookahead_m = 1.0;
  double time_constant_s = 1.0;
  double goal_tolerance_m = 0.1;
  double station_keeping_m = 0.3;

  static constexpr auto fields() {
    using P = PurePursuitParams;
    return std::make_tuple(
        field("lookahead_m", &P::lookahead_m, "m", Check::positive,
              "look-ahead distance Ld of eq (4): the target point is this far ahead on the path"),
        field("time_constant_s", &P::time_constant_s, "s", Check::positive, "t in v = min(d / t, v_max), eq (4)"),
        field("goal_tolerance_m", &P::goal_tolerance_m, "m", Check::positive,
              "the last waypoint counts as reached within this distance"),
        field("station_keeping_m", &P::station_keeping_m, "m", Check::non_negative,
              "once at its goal, a robot pushed farther than this from it (by its own avoidance) drives back "
              "to within goal_tolerance_m; 0 = off: it stays where it was pushed"));
  }

  void validate(const std::string& prefix = "pursuit") const;
};

/// The output of one Pure Pursuit update.
struct PursuitCommand {
  Twist command;                   ///< preferred (v, w), within the drive's limits
  Vec2 target = Vec2::Zero();      ///< the look-ahead point (m)
  double distance_to_goal_m = 0.0; ///< straight-line distance to the last waypoint
  bool reached = false;            ///< the last waypoint is reached (latched)
};

/// Follows a polyline of waypoints. The look-ahead point moves monotonically along the
/// path, so a path that doubles back is followed in order.
class PurePursuit {
 public:
  /// `path` needs at least one finite waypoint; throws ConfigError otherwise.
  PurePursuit(std::vector<Vec2> path, PurePursuitParams params = {});

  /// eq (3): alpha = atan2(yT - y, xT - x) - theta, wrapped; eq (4): v = min(d / t, v_max),
  /// w = 2 v sin(alpha) / Ld, where d is the distance to the look-ahead point and Ld that
  /// distance too (it equals lookahead_m except near the end of the path, where the target
  /// is the goal). The result is clamped with clamp_to_limits (curvature kept). A target
  /// behind the robot (|alpha| > pi/2) gives a turn on the spot at w_max: eq (4) would drive
  /// away from it. Once the goal is within goal_tolerance_m the command is a stop, and stays
  /// one (the goal is latched) unless station_keeping_m brings the robot back to it.
  PursuitCommand update(const Pose2& pose, const DiffDriveParams& drive);

  const std::vector<Vec2>& path() const { return path_; }
  const PurePursuitParams& params() const { return params_; }
  /// New parameters (checked: ConfigError, nothing changed); the path and the progress stay.
  void set_params(const PurePursuitParams& params);
  bool reached() const { return reached_; }
  /// Index of the path segment the robot is projected on.
  std::size_t segment() const { return segment_; }
  void reset();

 private:
  Vec2 lookahead_point(const Vec2& position);

  std::vector<Vec2> path_;
  PurePursuitParams params_;
  std::size_t segment_ = 0;
  bool returning_ = false;  // at the goal, driving back to it (station_keeping_m)
  bool reached_ = false;
};

/// Steering toward a point with the Pure Pursuit law, shared by the leader and the slot
/// tracker: alpha = wrap(atan2(target - position) - theta), v = min(d / t, v_max),
/// w = 2 v sin(alpha) / d, then clamp_to_limits; a target behind (|alpha| > pi/2) gives a
/// turn on the spot towards it. When `speed_distance_m` >= 0 it replaces d in v = min(d / t,
/// v_max): a detour point sets the direction, the real target the speed.
Twist steer_towards(const Pose2& pose, const Vec2& target, double time_constant_s,
                    const DiffDriveParams& drive, double speed_distance_m = -1.0);

}  // namespace vofleet
