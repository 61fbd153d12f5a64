// Ground-truth collision checking on FCL: robots and humans as discs, static obstacles as
// circles, boxes and convex polygons. FCL stays behind this header (pimpl).
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "vofleet/geometry.hpp"
#include "vofleet/types.hpp"

namespace vofleet {

/// What a contact is between.
enum class ContactClass { robot_robot, robot_human, robot_static };
const char* to_string(ContactClass c);

/// Counts by class. An episode is counted once, when a contact between a pair begins; the
/// steps in contact are counted for every step the pair overlaps.
struct CollisionCounts {
  int robot_robot = 0;
  int robot_human = 0;
  int robot_static = 0;
  int total() const { return robot_robot + robot_human + robot_static; }
};

/// A pair in contact at this step. `other` indexes robots, humans or statics by class; for
/// robot-robot contacts `robot` is the lower index.
struct Contact {
  ContactClass kind = ContactClass::robot_robot;
  int robot = 0;
  int other = 0;
  /// Overlap depth (m), >= 0: exact for two discs, about 1e-6 m against boxes and polygons
  /// (FCL's signed distance; its contact depth is measured along the centre line and is wrong
  /// near corners).
  double penetration_m = 0.0;
  bool new_episode = false;  ///< the pair was not in contact at the previous update
};

/// Result of one `update`.
struct CollisionStep {
  std::vector<Contact> contacts;        ///< pairs overlapping now
  int new_episodes = 0;                 ///< contacts that began at this step
  /// Per robot: the least clearance (m) to any other body, negative when overlapping
  /// (minus the penetration depth); +inf when nothing else is within the query range.
  std::vector<double> robot_clearance_m;
};

/// Robots and humans are discs (their number and radii fixed at construction); static
/// obstacles are fixed. Each `update` moves the discs, finds every contact that involves a
/// robot with FCL's broad and narrow phases, counts new episodes, and measures each robot's
/// clearance with FCL's distance query (its broad phase; between two discs the distance is
/// then the closed form, against static obstacles FCL's GJK).
class CollisionWorld {
 public:
  /// Throws ConfigError on non-positive radii or invalid static obstacles.
  CollisionWorld(std::vector<double> robot_radii_m, std::vector<double> human_radii_m,
                 const std::vector<StaticObstacle>& statics,
                 double clearance_range_m = 5.0);
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;

  /// Moves the discs and checks. Sizes must match the radii given at construction (asserted in
  /// debug builds; in release builds extra positions are ignored). A missing or non-finite
  /// position leaves that disc out of the step, and a robot without one reports NaN clearance.
  /// Clearances beyond `clearance_range_m` (which may be +inf: measure everything) are
  /// reported as +inf. Distances between discs are exact; to static obstacles they come from
  /// FCL's GJK solver at 1e-8 tolerance (about 1e-7 m).
  const CollisionStep& update(const std::vector<Vec2>& robot_positions,
                              const std::vector<Vec2>& human_positions);

  /// The result of the last `update` (empty before the first).
  const CollisionStep& last_step() const;

  /// Episodes so far, in total and per robot (by class).
  const CollisionCounts& episodes() const;
  const std::vector<CollisionCounts>& robot_episodes() const;
  /// Steps in which at least one contact held, in total and per robot.
  int steps_in_contact() const;
  const std::vector<int>& robot_steps_in_contact() const;
  /// The least clearance of any robot over all updates (m).
  double min_clearance_m() const;

  std::size_t robot_count() const;
  std::size_t human_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vofleet
