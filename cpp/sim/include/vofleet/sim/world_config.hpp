// What a simulated world is made of: its robots, humans, static obstacles and formations, and
// what follows from it for each robot (its role, its controller's config, its seed).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "vofleet/controller.hpp"
#include "vofleet/detour.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/fields.hpp"
#include "vofleet/formation.hpp"
#include "vofleet/geometry.hpp"
#include "vofleet/pure_pursuit.hpp"
#include "vofleet/reshaping.hpp"
#include "vofleet/sim/human.hpp"
#include "vofleet/sim/sensing.hpp"
#include "vofleet/types.hpp"
#include "vofleet/vo_planner.hpp"

namespace vofleet {

/// A robot that follows its own path (Pure Pursuit) or holds a slot of a named leader: its
/// controller's parameters (RobotParams: footprint, drive, pursuit, tracker, vo, detour,
/// avoidance, leader_slowdown, speed_spread; the seed of its speed_spread comes from
/// WorldConfig::symmetry_seed and the name), where it starts and what it follows.
struct RobotConfig : RobotParams {
  std::string name;
  Pose2 start;
  std::vector<Vec2> path;         ///< waypoints (m): non-empty for a path follower
  std::string leader;             ///< name of the leader: non-empty for a follower
  SlotOffset slot;                ///< the follower's slot in the leader's frame

  bool is_follower() const { return !leader.empty(); }
  void validate(const std::string& prefix = "robot") const;
};

/// A formation that reshapes: a leader, its followers and its shapes (reshaping.hpp). The
/// followers' slots come from the formation's current shape (their RobotConfig::slot is
/// replaced by it at the start); the corridor is measured from the world's static obstacles
/// with the largest radius of the formation's robots as the footprint.
struct FormationConfig {
  std::string leader;                  ///< name of the leader
  /// Names of the followers, each a robot whose `leader` is this leader; at the start
  /// follower k holds slot k of shapes[0].
  std::vector<std::string> followers;
  std::vector<FormationShape> shapes;  ///< preferred first; the last is the last resort
  ReshapeParams reshape;

  /// Checks the shapes and the reshape parameters (names like `formations[0].shapes[1]`);
  /// the names are checked against the robots by WorldConfig::validate.
  void validate(const std::string& prefix = "formation") const;
};

enum class RobotRole { leader, follower, independent };
const char* to_string(RobotRole role);

struct WorldConfig {
  double dt_s = 0.1;            ///< control and integration period; > 0
  double time_limit_s = 120.0;  ///< the run stops here at the latest; > 0
  /// After every path follower has reached its goal the run goes on this long (s), so that
  /// followers settle into their slots; >= 0.
  double linger_s = 0.0;
  /// Moving discs (robots, humans) given to each robot's planner, nearest first; >= 1.
  int max_neighbours = 10;
  bool check_collisions = true;  ///< count contacts with the FCL world every step
  bool record = true;            ///< keep the time series (off for large benchmarks)
  double clearance_range_m = 5.0;  ///< clearance is measured up to this distance; > 0
  /// A robot faster than this (m/s) when a contact begins is at fault; slower, the contact is
  /// passive (something ran into a robot standing still); >= 0.
  double moving_threshold_mps = 0.05;
  /// A robot not yet at its goal that moves less than stall_distance_m in stall_window_s is
  /// stalled (followers: while their slot is farther than stall_distance_m); both > 0.
  double stall_window_s = 5.0;
  double stall_distance_m = 0.1;
  /// Threads that run the robots' controllers in a step: 1 = the calling thread only, 0 = one
  /// per core (std::thread::hardware_concurrency); >= 0. At most one thread per 64 robots.
  /// The results do not depend on it: each controller reads the state at time t and writes
  /// only its own robot's command.
  int threads = 1;
  std::vector<RobotConfig> robots;
  std::vector<HumanConfig> humans;
  std::vector<StaticObstacle> statics;
  std::vector<FormationConfig> formations;
  /// What every robot perceives of the other robots and the humans: noise, range, latency and
  /// the seed (sensing.hpp). The default perceives everything exactly.
  SensingParams sensing;
  /// Seed of the robots' symmetry breaking (RobotConfig::speed_spread): robot `name` draws from
  /// robot_symmetry_seed(symmetry_seed, name).
  std::uint64_t symmetry_seed = 0;

  // The scalar fields; the lists and sensing are the world's parts.
  static constexpr auto fields() {
    using P = WorldConfig;
    return std::make_tuple(
        field("dt_s", &P::dt_s, "s", Check::positive, "control and integration period").with_file_limit(10.0),
        field("time_limit_s", &P::time_limit_s, "s", Check::positive, "the run stops here at the latest"),
        field("linger_s", &P::linger_s, "s", Check::non_negative,
              "the run goes on this long after every path follower arrived"),
        field("max_neighbours", &P::max_neighbours, "-", Check::at_least_1,
              "moving discs given to each planner, nearest first")
            .with_file_limit(1000.0),
        field("check_collisions", &P::check_collisions, "-", Check::none,
              "count contacts with the FCL world every step"),
        field("record", &P::record, "-", Check::none, "keep the time series (off for large benchmarks)"),
        field("clearance_range_m", &P::clearance_range_m, "m", Check::positive,
              "clearance is measured up to this distance"),
        field("moving_threshold_mps", &P::moving_threshold_mps, "m/s", Check::non_negative,
              "a robot faster than this when a contact begins is at fault, slower it is passive"),
        field("stall_window_s", &P::stall_window_s, "s", Check::positive,
              "a robot not at its goal that moves less than stall_distance_m in this time is stalled"),
        field("stall_distance_m", &P::stall_distance_m, "m", Check::positive, "see stall_window_s"),
        field("threads", &P::threads, "-", Check::non_negative,
              "threads for the robots' controllers (0: one per core, at most one per 64 robots); the results "
              "do not depend on it")
            .with_file_limit(256.0),
        field("symmetry_seed", &P::symmetry_seed, "-", Check::non_negative,
              "seed of the robots' symmetry breaking (`speed_spread`): robot `name` draws from SplitMix64 of "
              "the seed and the FNV-1a hash of its name"));
  }

  /// Checks every field (names like `robots[2].drive.v_max_mps`), unique names, that each
  /// leader exists, is not the robot itself, and that leaders form no cycle; that each
  /// formation's followers follow its leader and belong to no other formation; and that every
  /// social-force human's relaxation_time_s is at least dt_s.
  void validate() const;
};

/// The role of each robot of `world`, in order, as Simulation::roles() gives them: a robot with
/// a leader is a follower (also when others follow it in turn), a path follower that another
/// robot names as its leader is a leader, and any other robot is independent. A robot's own
/// node or firmware takes its role from here (the role its controller_state reports).
std::vector<RobotRole> robot_roles(const WorldConfig& world);

/// The seed of a robot's symmetry breaking: SplitMix64 (stream_seed) of `seed` and the
/// 64-bit FNV-1a hash of its name, so that it does not depend on the robot's index.
std::uint64_t robot_symmetry_seed(std::uint64_t seed, const std::string& name);

/// The controller config of robot `robot` of `world`, as the simulation builds it: the robot's
/// parameters, with capacities that never truncate what the world holds (every static
/// obstacle, world.max_neighbours discs). Firmware and ROS nodes use it to run the
/// simulation's controller.
ControllerConfig controller_config(const RobotConfig& robot, const WorldConfig& world);

}  // namespace vofleet
