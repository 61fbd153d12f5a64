// Reshaping a formation: the free corridor around the leader's course is measured from the
// static obstacles, the formation takes the first of its shapes (in order of preference) that
// fits, and on a switch the followers get the new slots by an assignment whose straight moves
// do not cross.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "vofleet/fields.hpp"
#include "vofleet/formation.hpp"
#include "vofleet/formation_shapes.hpp"
#include "vofleet/geometry.hpp"
#include "vofleet/types.hpp"

namespace vofleet {

/// The free corridor along the leader's heading: measured in the leader's frame over the band
/// from `behind_m` behind it to `ahead_m` ahead of it.
struct Corridor {
  /// Free distance (m) from the leader's line of travel to the nearest static obstacle on its
  /// left / right within the band, at most the measuring range; 0 for both when an obstacle
  /// in the band crosses (or touches) the line of travel.
  double left_m = 0.0;
  double right_m = 0.0;
  double width_m() const { return left_m + right_m; }
};

/// The corridor round the leader's line of travel (the leader's x axis) over x in
/// [-behind_m, ahead_m] of its frame, from the part of each obstacle inside that slab: an
/// obstacle wholly on the left limits `left_m` to its nearest y, one wholly on the right
/// limits `right_m`, one across the line closes the corridor. Both sides are at most
/// `range_m`. Exact for circles, boxes and convex polygons. Never throws; non-finite input
/// gives a closed corridor.
Corridor measure_corridor(const Pose2& leader, double behind_m, double ahead_m, double range_m,
                          const StaticObstacle* statics, std::size_t static_count);

/// The slots for robots at `from` (m, world frame): result[i] is the index into `to` of robot
/// i's new slot, a permutation. It minimises the total Euclidean length of the straight moves
/// (Hungarian method, O(n^3)); two moves that crossed could be swapped for a strictly shorter
/// total (triangle inequality), so no two of these segments properly cross. A last pass swaps
/// any pair that crosses after rounding. Throws ConfigError when the sizes differ.
std::vector<std::size_t> assign_slots(const std::vector<Vec2>& from, const std::vector<Vec2>& to);

/// When and how a formation reshapes.
struct ReshapeParams {
  double lookahead_m = 4.0;
  double margin_m = 0.3;
  double hysteresis_m = 0.4;
  double hold_s = 2.0;
  double range_m = 5.0;

  static constexpr auto fields() {
    using P = ReshapeParams;
    return std::make_tuple(
        field("lookahead_m", &P::lookahead_m, "m", Check::positive,
              "the corridor is measured this far ahead of the leader along its heading"),
        field("margin_m", &P::margin_m, "m", Check::non_negative,
              "free space wanted each side beyond the robots' footprints: a shape fits when the corridor is "
              "at least its width + 2 (footprint radius + margin_m)"),
        // So that a corridor about as wide as a shape does not switch it back and forth.
        field("hysteresis_m", &P::hysteresis_m, "m", Check::non_negative,
              "a wider shape (earlier in the list) comes back only when the corridor exceeds its need by this"),
        // So that the followers reach their new slots before the next switch.
        field("hold_s", &P::hold_s, "s", Check::non_negative, "after a switch the shape is held at least this long"),
        field("range_m", &P::range_m, "m", Check::positive,
              "obstacles farther than this to a side of the line of travel do not narrow the corridor"));
  }

  void validate(const std::string& prefix = "reshape") const;
};

/// The shapes of one formation and the choice between them. Shape 0 is the preferred one
/// (and the one at the start, follower k in slot k); later shapes are fallbacks, usually
/// narrower. Every update measures the corridor over the band from the deepest slot of any
/// shape, or the deepest follower when one lags farther behind (plus the footprint radius),
/// behind the leader to lookahead_m ahead, so that a wider shape comes back only once the
/// whole formation is out of the narrow part. The wanted shape
/// is the first in the list that fits (the earlier ones than the current with the hysteresis
/// added), or the last one when none fits.
///
/// Build it once (this allocates and may throw ConfigError); update() is allocation-free and
/// noexcept, switches included, so that a leader's firmware can run it every cycle and send
/// each follower its slot (Controller::set_slot).
class ReshapingFormation {
 public:
  /// `footprint_radius_m`: the largest robot radius of the formation (m); > 0.
  ReshapingFormation(std::vector<FormationShape> shapes, std::size_t followers,
                     double footprint_radius_m, const ReshapeParams& params = {});

  /// One cycle at time `time_s` (s): the leader's pose, the followers' positions (world frame,
  /// m, `followers()` of them) and the static obstacles. Returns true when the shape changed;
  /// then slot(k) holds follower k's new slot. Non-finite input changes nothing.
  bool update(const Pose2& leader, const Vec2* follower_positions, const StaticObstacle* statics,
              std::size_t static_count, double time_s) noexcept;

  std::size_t followers() const { return followers_; }
  std::size_t shape_count() const { return slots_.size(); }
  std::size_t shape() const { return current_; }
  const FormationShape& shape_config(std::size_t shape) const { return shapes_[shape]; }
  /// The slots of shape `shape`, in the shape's own order.
  const std::vector<SlotOffset>& shape_slots(std::size_t shape) const { return slots_[shape]; }
  /// The corridor width (m) shape `shape` needs: its width plus footprint and margin each side.
  double required_width_m(std::size_t shape) const { return required_[shape]; }
  /// Follower k's slot now (leader's frame) and its index in the current shape.
  const SlotOffset& slot(std::size_t follower) const { return slots_[current_][assigned_[follower]]; }
  std::size_t assigned_slot(std::size_t follower) const { return assigned_[follower]; }
  /// The last corridor measured (NaN width before the first update).
  const Corridor& corridor() const { return corridor_; }
  /// How far behind the leader the corridor is measured at least (m): the deepest slot of any
  /// shape plus the footprint radius (farther when a follower lags behind that).
  double behind_m() const { return behind_m_; }
  const ReshapeParams& params() const { return params_; }
  /// Forgets the switches: shape 0, follower k in slot k.
  void reset();

 private:
  std::vector<FormationShape> shapes_;
  std::vector<std::vector<SlotOffset>> slots_;
  std::vector<double> required_;
  std::size_t followers_ = 0;
  ReshapeParams params_;
  double behind_m_ = 0.0;
  double footprint_m_ = 0.0;
  std::size_t current_ = 0;
  std::vector<std::size_t> assigned_;
  double last_switch_s_ = -std::numeric_limits<double>::infinity();
  Corridor corridor_{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  // Buffers of the assignment, sized at construction.
  std::vector<Vec2> targets_;
  std::vector<double> cost_, u_, v_, minv_;
  std::vector<std::size_t> p_, way_, result_;
  std::vector<char> used_;
};

}  // namespace vofleet
