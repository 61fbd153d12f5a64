// Formation shapes: the slots of a V, a line abreast, a column, a wedge, a diamond or explicit
// offsets, for any number of followers, in the leader's frame (see formation.hpp).
//
// Conventions, shared by every shape: x forwards, y to the leader's left (SlotOffset); the
// leader sits at (0, 0) and is not a slot; "spacing" is the distance between neighbouring
// robots of the shape. The order of the slots is the order in which the followers of a
// formation take them at the start; after a reshape the assignment decides (reshaping.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "vofleet/fields.hpp"
#include "vofleet/formation.hpp"

namespace vofleet {

enum class ShapeKind {
  v,        ///< eq (5), (6): pairs behind the leader, right then left, the k-th pair at k d
  line,     ///< abreast: beside the leader, right then left, the k-th pair k spacings out
  column,   ///< file: straight behind the leader, one spacing apart
  wedge,    ///< a filled triangle behind the leader (see wedge_formation)
  diamond,  ///< diamonds of four chained behind the leader (see diamond_formation)
  offsets,  ///< explicit offsets, one per follower
};
const char* to_string(ShapeKind kind);

/// One shape of a formation.
struct FormationShape {
  ShapeKind kind = ShapeKind::v;
  /// Distance between neighbouring robots (m); for the V the distance d of eq (5), (6) of the
  /// first pair; > 0. Not used by `offsets`.
  double spacing_m = 1.5;
  /// The V only: the angle phi of eq (5), (6) off the leader's heading (rad); finite.
  double angle_rad = 0.5235987755982988;  // 30 deg
  /// `offsets` only: one slot per follower in the leader's frame (m), no two at one point.
  std::vector<SlotOffset> offsets;

  // The numbers of the lattice shapes; `kind` and `offsets` are its parts.
  static constexpr auto fields() {
    using P = FormationShape;
    return std::make_tuple(
        field("spacing_m", &P::spacing_m, "m", Check::positive,
              "distance between neighbouring robots; the V: d of eq (5), (6)"),
        field("angle_rad", &P::angle_rad, "rad", Check::finite, "the V only: phi of eq (5), (6)"));
  }

  /// The table's fields for every kind but `offsets`, whose offsets must be finite, none at the
  /// leader, no two at one point.
  void validate(const std::string& prefix = "shape") const;
};

/// Line abreast: follower k at forward 0, left -(k/2 + 1) spacing for even k (right), +(k/2 + 1)
/// spacing for odd k (left), as the V alternates.
std::vector<SlotOffset> line_formation(std::size_t followers, double spacing_m);
/// Column (file): follower k at forward -(k + 1) spacing, left 0.
std::vector<SlotOffset> column_formation(std::size_t followers, double spacing_m);
/// Wedge: a triangular lattice of side `spacing_m` behind the leader. Row r = 1, 2, ... sits at
/// forward -r spacing sqrt(3)/2 and holds r + 1 slots at left (j - r/2) spacing, j = 0..r.
/// Rows fill front to back; within a row from the outside in (right-most, left-most, then the
/// next ones inwards), so that a partly filled last row keeps the outline of the wedge.
std::vector<SlotOffset> wedge_formation(std::size_t followers, double spacing_m);
/// Diamond: squares of side `spacing_m` turned 45 deg, chained behind the leader, which is the
/// front corner of the first. With h = spacing / sqrt(2), diamond u = 0, 1, ... adds right at
/// (-(2u + 1) h, -h), left at (-(2u + 1) h, +h) and tail at (-(2u + 2) h, 0), in that order:
/// three followers make the classic diamond of four robots.
std::vector<SlotOffset> diamond_formation(std::size_t followers, double spacing_m);

/// The slots of `shape` for `followers` followers. Validates the shape and, for `offsets`,
/// that it holds exactly `followers` offsets; throws ConfigError naming `prefix` otherwise.
std::vector<SlotOffset> shape_slots(const FormationShape& shape, std::size_t followers,
                                    const std::string& prefix = "shape");

/// The lateral extent of the formation (m): from the right-most to the left-most robot centre,
/// the leader (at left 0) included. A corridor must be this wide plus a footprint and a margin
/// on each side (ReshapeParams).
double shape_width_m(const std::vector<SlotOffset>& slots);

}  // namespace vofleet
