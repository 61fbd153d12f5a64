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
#include "vofleet/formation.hpp"
#include "vofleet/geometry.hpp"
#include "vofleet/pure_pursuit.hpp"
#include "vofleet/reshaping.hpp"
#include "vofleet/sim/human.hpp"
#include "vofleet/sim/sensing.hpp"
#include "vofleet/types.hpp"
#include "vofleet/vo_planner.hpp"

namespace vofleet {

/// A robot that follows its own path (Pure Pursuit) or holds a slot of a named leader.
struct RobotConfig {
  std::string name;
  double radius_m = 0.3;          ///< footprint radius; > 0
  Pose2 start;
  DiffDriveParams drive;
  std::vector<Vec2> path;         ///< waypoints (m): non-empty for a path follower
  std::string leader;             ///< name of the leader: non-empty for a follower
  SlotOffset slot;                ///< the follower's slot in the leader's frame
  PurePursuitParams pursuit;
  SlotTrackerParams tracker;
  VoParams vo;
  DetourParams detour;
  /// false: the preferred command goes to the wheels unfiltered (to show what VO prevents);
  /// detours are off too.
  bool avoidance = true;
  /// A path follower that leads: slow down while its followers lag (formation.hpp); the
  /// simulation gives it the largest formation error of its followers every step. Off by default.
  LeaderSlowdownParams leader_slowdown;
  /// Seeded symmetry breaking: the preferred command is scaled by a factor drawn once from
  /// [1 - speed_spread, 1] (ControllerConfig::speed_spread; the seed comes from
  /// WorldConfig::symmetry_seed and the name). In [0, 0.5]; 0 (the default) scales nothing.
  double speed_spread = 0.0;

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
