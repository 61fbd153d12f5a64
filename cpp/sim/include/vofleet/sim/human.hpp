// Humans: dynamic obstacles with their own motion model.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "vofleet/fields.hpp"
#include "vofleet/geometry.hpp"
#include "vofleet/types.hpp"
#include "vofleet/vo_planner.hpp"

namespace vofleet {

/// How a human moves.
enum class HumanModel {
  constant,      ///< walks at `velocity` for ever, through everything
  waypoints,     ///< walks from `start` through `waypoints` at `speed_mps`, through everything
  social_force,  ///< Helbing & Molnar's social force: heads for its waypoints, avoids others
};
const char* to_string(HumanModel model);

/// The social-force model of Helbing & Molnar (1995), with the circular repulsion of Helbing,
/// Farkas & Vicsek (2000), per unit mass (accelerations in m/s^2):
///
///   dv/dt = (v0 e - v) / tau                                   driving force
///         + sum_j A exp((r_ij - d_ij) / B) n_ij w(phi_ij)        other humans
///         + sum_k A_r exp((r_ik - d_ik) / B_r) n_ik w(phi_ik)    robots (when notices_robots)
///         + sum_o A_o exp((r_i - d_io) / B_o) n_io               static obstacles
///
/// where e is the unit direction to the next waypoint (or of `velocity`), v0 the desired
/// speed, d_ij the distance between centres, r_ij the sum of radii, n_ij the unit vector from
/// j to i, d_io the signed distance to the obstacle's nearest boundary point (negative
/// inside) and n_io the outward direction there. The field of view weighs a repulsion by
/// w(phi) = lambda + (1 - lambda) (1 + cos phi) / 2, phi the angle between e and the direction
/// to the other: 1 ahead, lambda behind. Integration is semi-implicit Euler (v first, then x
/// with the new v) with |v| clamped to max_speed_mps.
struct SocialForceParams {
  double relaxation_time_s = 0.5;
  double max_speed_mps = 1.74;
  double human_strength_mps2 = 5.0;
  double human_range_m = 0.5;
  double robot_strength_mps2 = 5.0;
  double robot_range_m = 0.5;
  double obstacle_strength_mps2 = 10.0;
  double obstacle_range_m = 0.2;
  double anisotropy = 0.5;
  double interaction_range_m = 5.0;
  double waypoint_tolerance_m = 0.3;

  static constexpr auto fields() {
    using P = SocialForceParams;
    return std::make_tuple(
        // >= dt_s (WorldConfig checks it) so that the relaxation towards the desired velocity
        // does not overshoot in one step. Helbing & Molnar: 0.5 s.
        field("relaxation_time_s", &P::relaxation_time_s, "s", Check::positive,
              "tau of the driving force; must be >= dt_s"),
        // 1.3 times Helbing & Molnar's mean desired speed of 1.34 m/s.
        field("max_speed_mps", &P::max_speed_mps, "m/s", Check::positive,
              "largest speed however hard it is pushed; >= speed_mps"),
        // Above max_speed_mps / relaxation_time_s (3.5 m/s^2 by default), so that no walker
        // pressing on to its goal can push into another. Helbing & Molnar's V0 = 2.1 m^2/s^2 and
        // sigma = 0.3 m, read in this circular form (A = 2.1 m/s^2, B = 0.3 m), let two walkers
        // meeting head on at 1.2 m/s overlap by 0.28 m: their ellipse, which shrinks with the
        // other's step, pushes an oncoming walker harder than its distance alone does.
        field("human_strength_mps2", &P::human_strength_mps2, "m/s^2", Check::non_negative,
              "A: another human's push at contact"),
        // About a body width, so that walkers begin to give way a step or two before they meet.
        field("human_range_m", &P::human_range_m, "m", Check::positive,
              "B: the distance over which it falls by a factor e"),
        field("robot_strength_mps2", &P::robot_strength_mps2, "m/s^2", Check::non_negative,
              "A_r: a robot's push at contact (when noticed)"),
        field("robot_range_m", &P::robot_range_m, "m", Check::positive,
              "B_r: the distance over which it falls by a factor e"),
        // Helbing & Molnar's walls, U0 / R exp(-b / R) with U0 = 10 m^2/s^2 and R = 0.2 m, give
        // 11 m/s^2 at the contact of a 0.3 m disc.
        field("obstacle_strength_mps2", &P::obstacle_strength_mps2, "m/s^2", Check::non_negative,
              "A_o: a static obstacle's push at contact"),
        // Helbing & Molnar's R.
        field("obstacle_range_m", &P::obstacle_range_m, "m", Check::positive,
              "B_o: the distance over which it falls by a factor e"),
        // Helbing & Molnar weigh what is outside the field of view by c = 0.5.
        field("anisotropy", &P::anisotropy, "-", Check::unit_interval,
              "lambda: weight of a push from behind (1 = no field of view)"),
        field("interaction_range_m", &P::interaction_range_m, "m", Check::positive,
              "farther than this, surface to surface, nothing pushes"),
        // At the last waypoint (not looping) the desired speed falls to distance /
        // relaxation_time_s, so that the human comes to stand there and walks back when pushed.
        field("waypoint_tolerance_m", &P::waypoint_tolerance_m, "m", Check::positive,
              "an intermediate waypoint is passed within this distance"));
  }

  void validate(const std::string& prefix = "social") const;
};

/// A walking human, a disc, moving by its `model`:
/// - constant: at `velocity` for ever;
/// - waypoints: from `start` through `waypoints` at `speed_mps`, stopping at the last one (or
///   starting over from the first when `loop`);
/// - social_force: towards its waypoints at the desired speed `speed_mps` (or, without
///   waypoints, with the desired velocity `velocity`), pushed away from other humans, static
///   obstacles and, when `notices_robots`, robots (see SocialForceParams). It does not plan:
///   an obstacle squarely across the straight line to its next waypoint can hold it in front
///   (the model's local minimum), so give it waypoints round such obstacles.
struct HumanConfig {
  std::string name;
  double radius_m = 0.3;                 ///< > 0
  Vec2 start = Vec2::Zero();             ///< m
  Vec2 velocity = Vec2::Zero();          ///< m/s: constant, or social_force without waypoints
  std::vector<Vec2> waypoints;           ///< m; non-empty for model waypoints, empty for constant
  double speed_mps = 0.0;                ///< >= 0: waypoints, or the social-force desired speed
  bool loop = false;                     ///< waypoints and social_force with waypoints
  HumanModel model = HumanModel::constant;
  /// social_force: robots push this human away too; false: it walks as if they were not there.
  bool notices_robots = true;
  SocialForceParams social;              ///< used by social_force only

  // The scalar fields; the name, the model, the points and `social` are its parts.
  static constexpr auto fields() {
    using P = HumanConfig;
    return std::make_tuple(
        field("radius_m", &P::radius_m, "m", Check::positive, "disc radius").with_file_limit(radius_file_limit_m),
        field("speed_mps", &P::speed_mps, "m/s", Check::non_negative,
              "walking speed (with heading_deg or waypoints); social_force: the desired speed"),
        field("loop", &P::loop, "-", Check::none, "start over at the first waypoint after the last"),
        field("notices_robots", &P::notices_robots, "-", Check::none,
              "social_force only: robots push this human away too (false: it walks as if they were not "
              "there)"));
  }

  void validate(const std::string& prefix = "human") const;
};

/// What a social-force human perceives at time t: everyone's position and velocity from one
/// snapshot taken before anyone moves, so that all humans step synchronously. Plain pointers
/// into the caller's arrays, which must outlive the call.
struct HumanSurroundings {
  const MovingDisc* humans = nullptr;  ///< every human, this one included (skipped by `self`)
  std::size_t human_count = 0;
  std::size_t self = static_cast<std::size_t>(-1);  ///< index of this human in `humans`
  const MovingDisc* robots = nullptr;
  std::size_t robot_count = 0;
  const StaticObstacle* statics = nullptr;
  std::size_t static_count = 0;
};

/// The state of a human as it walks.
class Human {
 public:
  /// Validates the config (throws ConfigError).
  explicit Human(HumanConfig config);
  /// Advances by dt_s with nothing around; never throws.
  void step(double dt_s);
  /// Advances by dt_s; a social-force human reacts to `around`, the others ignore it. Never
  /// throws.
  void step(double dt_s, const HumanSurroundings& around);
  /// The social force (m/s^2) on this human in its current state: driving force plus
  /// repulsions (see SocialForceParams). Zero for the kinematic models.
  Vec2 social_force(const HumanSurroundings& around) const;
  /// The velocity it would walk at with nothing around (m/s): v0 e for social_force.
  Vec2 desired_velocity() const;
  const Vec2& position() const { return position_; }
  const Vec2& velocity() const { return velocity_; }
  const HumanConfig& config() const { return config_; }
  double radius_m() const { return config_.radius_m; }
  /// Index of the waypoint it walks to next (the last one once it is there).
  std::size_t next_waypoint() const { return next_; }

 private:
  void aim();
  void step_social(double dt_s, const HumanSurroundings& around);
  HumanConfig config_;
  Vec2 position_;
  Vec2 velocity_ = Vec2::Zero();
  std::size_t next_ = 0;
  bool stopped_ = false;
};

}  // namespace vofleet
