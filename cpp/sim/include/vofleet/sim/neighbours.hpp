// Nearest-neighbour search among discs in the plane: a static 2-d tree, rebuilt from scratch
// whenever the discs move (O(N log N)), queried for each robot's K nearest (O(log N + K)).
#pragma once

#include <cstddef>
#include <vector>

#include "vofleet/types.hpp"

namespace vofleet {

/// One hit of a query: the disc's index (as given to `build`) and its edge distance (m),
/// |centre - query point| - radius, computed as (centre - point).norm() - radius.
struct Neighbour {
  std::size_t index = 0;
  double distance_m = 0.0;
};

/// Where a world's moving discs stand in the simulation's neighbour index, whose order breaks
/// ties at equal distance (the lower position first): the humans first, the last one first,
/// then the robots by index. `id` is the disc's MovingDisc id as the simulation gives it, robot
/// j is j and human h is robot_count + h; id < robot_count + human_count. Returns a position in
/// [0, robot_count + human_count), a different one for each id. A robot's own node that gives
/// its controller every other disc in this order has its nearest-K selection break ties as the
/// simulation's search does.
std::size_t neighbour_position(std::size_t id, std::size_t robot_count, std::size_t human_count);

/// A k-d tree over disc centres, for "the K discs nearest to a point, edge to edge, within a
/// range". Exact: a query returns what the brute force would, ties at equal distance going to
/// the lower index, nearest first. The tree owns its buffers: after the first `build` of N
/// discs, building again with at most N discs and querying allocate nothing.
class NeighbourIndex {
 public:
  /// Indexes `count` discs (centres in m, radii in m, >= 0). Non-finite centres are left
  /// out (a query never returns them). The arrays are copied; they need not outlive the call.
  void build(const Vec2* centers, const double* radii, std::size_t count);
  void build(const std::vector<Vec2>& centers, const std::vector<double>& radii);

  /// The at most `k` discs whose edge distance from `point` is <= range_m, nearest first
  /// (ties: lower index first), leaving out the disc `exclude` (pass a value >= size() to
  /// exclude none). `out` is cleared first. A non-finite `point` or a NaN range gives nothing;
  /// a range of +inf limits nothing (the k nearest of all). A query changes nothing in the
  /// index: threads may query one index at once (each its own `out`).
  void nearest(const Vec2& point, double range_m, std::size_t k, std::size_t exclude,
               std::vector<Neighbour>& out) const;

  /// Number of discs given to the last `build`.
  std::size_t size() const { return count_; }

 private:
  struct Node {
    double min_x, min_y, max_x, max_y;  ///< bounding box of the centres below (m)
    double max_radius;                  ///< largest radius below (m)
    std::size_t begin, end;             ///< range of order_ for a leaf
    std::size_t left, right;            ///< children (0 = none: a leaf)
  };
  std::size_t build_node(std::size_t begin, std::size_t end);
  /// Keeps the k best of (distance, index) in `heap` (a max-heap on that pair). `box_sq` is
  /// the squared distance from `point` to the node's box.
  void search(std::size_t node, double box_sq, const Vec2& point, double range_m, std::size_t k,
              std::size_t exclude, std::vector<Neighbour>& heap) const;
  double box_squared(const Node& node, const Vec2& point) const;

  std::size_t count_ = 0;
  std::vector<Vec2> centers_;
  std::vector<double> radii_;
  std::vector<std::size_t> order_;  // disc indices, grouped by leaf
  // The discs' centres and radii again in order_'s order, so that a leaf reads them in a row.
  std::vector<double> leaf_x_, leaf_y_, leaf_r_;
  std::vector<Node> nodes_;
};

}  // namespace vofleet
