// The per-robot controller: what a robot's own computer calls once per control cycle.
//
// It runs, for one robot, exactly what the simulation runs for each of its robots: the
// preferred command (Pure Pursuit on a path, or the slot tracker behind a leader), the detour
// round a blocking static obstacle or standing disc, the VO planner, and the drive's limits.
// The simulation calls it for every robot, so a scene gives the same commands in both.
//
// Real-time contract: after construction `update` performs no heap allocation and throws no
// exception. Its buffers are sized by the capacities in ControllerConfig; input beyond them is
// handled as documented on each field and reported in the output's flags. Worst-case cost per
// call: (linear_samples * angular_samples + 3) samples, each tested against at most
// max_neighbours discs and max_statics obstacles in `arc_segments` pieces (polygons cost one
// segment distance per edge), plus a sort of the samples.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "vofleet/detour.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/fields.hpp"
#include "vofleet/formation.hpp"
#include "vofleet/geometry.hpp"
#include "vofleet/pure_pursuit.hpp"
#include "vofleet/types.hpp"
#include "vofleet/vo_planner.hpp"

namespace vofleet {

/// What a robot's controller is made of, in the simulation's robots (RobotConfig) as in a
/// robot's own controller (ControllerConfig): the footprint, the drive, the preferred command's
/// parameters, the planner, the detour, and the switches round them.
struct RobotParams {
  double radius_m = 0.3;  ///< footprint radius (m); > 0
  DiffDriveParams drive;
  PurePursuitParams pursuit;
  SlotTrackerParams tracker;
  VoParams vo;
  DetourParams detour;
  /// false: the preferred command goes to the wheels unfiltered (no VO, no detour).
  bool avoidance = true;
  /// Path followers that lead a formation: slow down while the followers lag (formation.hpp);
  /// off by default.
  LeaderSlowdownParams leader_slowdown;
  /// Seeded symmetry breaking (-): the preferred command (v and w, so the curvature is kept) is
  /// scaled by 1 - speed_spread * u, u in [0, 1) drawn once from the robot's seed
  /// (ControllerConfig::symmetry_seed). Robots that start in perfect symmetry (a Circle swap)
  /// then arrive where they meet at different times instead of freezing in a ring where each
  /// waits for the others. In [0, 0.5]; 0 (the default) scales nothing.
  double speed_spread = 0.0;

  // The scalar fields; the parameter structs declare their own.
  static constexpr auto fields() {
    using P = RobotParams;
    return std::make_tuple(
        field("radius_m", &P::radius_m, "m", Check::positive, "footprint radius").with_file_limit(radius_file_limit_m),
        field("avoidance", &P::avoidance, "-", Check::none,
              "false: preferred commands go straight to the wheels (no VO, no detour)"),
        field("speed_spread", &P::speed_spread, "-", Check::non_negative,
              "seeded symmetry breaking: the preferred command (v and w) is scaled by a factor drawn once "
              "from [1 - speed_spread, 1] (seed: the world's symmetry_seed and the robot's name), so that "
              "robots started in perfect symmetry (a Circle swap) do not all meet at once and freeze; 0 = off")
            .with_max(0.5));
  }

  /// Throws ConfigError naming `prefix.field` when a value is out of range: the fields above,
  /// then drive, pursuit, tracker, vo, detour and leader_slowdown.
  void validate(const std::string& prefix) const;
};

/// Everything one robot's controller needs (RobotParams), with its capacities and its seed.
struct ControllerConfig : RobotParams {
  /// Moving discs used per call: of those within vo.neighbour_range_m, the nearest ones (by
  /// distance to the disc's edge) are kept and, when there were more, `neighbours_truncated`
  /// is set; >= 1.
  std::size_t max_neighbours = 10;
  /// Static obstacles used per call; beyond it the nearest ones are kept and
  /// `statics_truncated` is set; >= 1.
  std::size_t max_statics = 16;
  /// When statics are truncated they are copied into buffers: a polygon with more vertices
  /// than this is replaced by its enclosing circle (conservative) and `polygon_simplified` is
  /// set; >= 3.
  std::size_t max_polygon_vertices = 16;
  /// Seed of the speed_spread draw; give every robot its own (the simulation derives it from
  /// WorldConfig::symmetry_seed and the robot's name).
  std::uint64_t symmetry_seed = 0;

  /// The fields of its own (RobotParams declares the others).
  static constexpr auto capacity_fields() {
    using P = ControllerConfig;
    return std::make_tuple(
        field("max_neighbours", &P::max_neighbours, "-", Check::at_least_1,
              "moving discs used per call; beyond it the nearest are kept"),
        field("max_statics", &P::max_statics, "-", Check::at_least_1,
              "static obstacles used per call; beyond it the nearest are kept"),
        field("max_polygon_vertices", &P::max_polygon_vertices, "-", Check::at_least_3,
              "larger polygons become their enclosing circle when statics are truncated"),
        field("symmetry_seed", &P::symmetry_seed, "-", Check::non_negative,
              "seed of the speed_spread draw: give every robot its own"));
  }
  static constexpr auto fields() { return std::tuple_cat(RobotParams::fields(), capacity_fields()); }

  void validate(const std::string& prefix = "controller") const;
  /// 1 - speed_spread * u, the factor of the preferred command (see speed_spread).
  double symmetry_scale() const;
};

/// What the robot perceives at one cycle: world (odometry) frame, SI units, REP 103.
struct Perception {
  Pose2 pose;      ///< own pose
  Twist velocity;  ///< own current (v, w): odometry, or the command being executed
  /// Followers: the leader's pose, when a fresh one is known. Without it a follower brakes.
  bool has_leader = false;
  Pose2 leader_pose;
  /// Other robots and humans: positions (m), velocities (m/s), radii (m).
  const MovingDisc* neighbours = nullptr;
  std::size_t neighbour_count = 0;
  /// Static obstacles; the array must outlive the call.
  const StaticObstacle* statics = nullptr;
  std::size_t static_count = 0;
  double dt_s = 0.1;  ///< control period (s); > 0
  /// Followers: the leader's current (v, w), to predict where the slot will be for the slot
  /// term of the planner (VoParams::weight_slot); must be finite. Zero (the default) predicts
  /// the slot standing where it is now.
  Twist leader_velocity;
  /// Path followers that lead: the largest formation error of their followers (m), as the
  /// followers report it (a radio message, or the simulation), for
  /// ControllerConfig::leader_slowdown. NaN (the default): unknown, no slowdown. A finite
  /// value also marks the robot as a leader, which does not keep right of oncoming robots
  /// (DetourParams::oncoming_turn_rad): its own followers would count as oncoming.
  double followers_error_m = std::numeric_limits<double>::quiet_NaN();
};

/// Bit flags of ControlOutput::flags.
enum class ControlFlag : std::uint32_t {
  neighbours_truncated = 1u << 0,  ///< more moving discs than max_neighbours: nearest kept
  statics_truncated = 1u << 1,     ///< more statics than max_statics: nearest kept
  polygon_simplified = 1u << 2,    ///< a polygon was replaced by its enclosing circle
  invalid_input = 1u << 3,         ///< non-finite or negative input: the command is a stop
  no_leader = 1u << 4,             ///< a follower without a leader pose: braking
  reached = 1u << 5,               ///< a path follower at its goal (station keeping: PurePursuitParams)
};

struct ControlOutput {
  Twist command;                 ///< send this to the drive (within its limits)
  Twist preferred;               ///< Pure Pursuit or slot tracker output
  Vec2 target = Vec2::Zero();    ///< look-ahead point or slot (m)
  Vec2 steer_target = Vec2::Zero();  ///< the target, or the detour point (m)
  PlanStatus plan = PlanStatus::free;  ///< the planner's status (free when not planned)
  std::uint32_t flags = 0;       ///< ControlFlag bits
  int samples_evaluated = 0;
  /// Followers: distance to the slot (m); NaN for path followers and without a leader.
  double formation_error_m = std::numeric_limits<double>::quiet_NaN();
  /// Path followers: the leader slowdown's scale of the preferred command (1: none).
  double speed_scale = 1.0;

  bool has(ControlFlag f) const { return (flags & static_cast<std::uint32_t>(f)) != 0; }
  void raise(ControlFlag f) { flags |= static_cast<std::uint32_t>(f); }
};

/// One robot's controller. Build it once (this allocates), then call `update` every cycle.
class Controller {
 public:
  /// A robot that follows `path` (at least one finite waypoint) with Pure Pursuit.
  static Controller path_follower(const ControllerConfig& config, std::vector<Vec2> path);
  /// A robot that holds `slot` in its leader's frame.
  static Controller follower(const ControllerConfig& config, const SlotOffset& slot);

  /// One control cycle; allocation-free and noexcept. Invalid input gives a stop with the
  /// `invalid_input` flag.
  ControlOutput update(const Perception& in) noexcept;

  /// Forgets the progress along the path and the detour side.
  void reset();

  /// A follower's new slot, for example from the leader's ReshapingFormation (reshaping.hpp);
  /// allocation-free. A non-finite offset is ignored (the slot stays) and false is returned.
  bool set_slot(const SlotOffset& slot) noexcept;
  const SlotOffset& slot() const { return slot_; }

  /// New parameters for the same robot (live tuning): checked first (ConfigError, and nothing
  /// changes), then the planner and the buffers are rebuilt for them. The path and the progress
  /// along it, the slot, the goal latch and the detour side are kept, so a robot under way goes
  /// on from where it is. Allocates: call it between cycles, not in a real-time loop.
  void reconfigure(const ControllerConfig& config);

  bool is_follower() const { return follower_; }
  bool reached() const;
  const ControllerConfig& config() const { return config_; }

 private:
  Controller(const ControllerConfig& config, std::vector<Vec2> path, bool follower,
             const SlotOffset& slot);
  void reserve_buffers();
  const MovingDisc* select_neighbours(const Perception& in, std::size_t& count, ControlOutput& out);
  const StaticObstacle* select_statics(const Perception& in, std::size_t& count, ControlOutput& out);

  ControllerConfig config_;
  bool follower_ = false;
  SlotOffset slot_;
  std::optional<PurePursuit> pursuit_;  // path followers
  VoPlanner planner_;
  double symmetry_scale_ = 1.0;  // ControllerConfig::symmetry_scale(), drawn once
  DetourState detour_state_;
  // Buffers sized at construction.
  std::vector<MovingDisc> neighbours_;
  std::vector<std::pair<double, std::size_t>> heap_;  // nearest-k selection
  std::vector<DetourDisc> standing_;
  std::vector<StaticObstacle> statics_;
};

}  // namespace vofleet
