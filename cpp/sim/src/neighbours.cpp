#include "vofleet/sim/neighbours.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vofleet {

namespace {

constexpr std::size_t leaf_size = 8;

/// Order of the max-heap: the worst hit (farthest, then higher index) on top.
struct Better {
  bool operator()(const Neighbour& a, const Neighbour& b) const {
    return a.distance_m < b.distance_m || (a.distance_m == b.distance_m && a.index < b.index);
  }
};
constexpr Better better{};

/// True when a point at distance sqrt(d_sq) from the query surely lies beyond `reach_m` of it
/// (sqrt(d_sq) > reach_m + 1e-9), told without the root. The 1e-9 m keeps every rounding of the
/// squares on the safe side: this only prunes, the exact test decides.
bool surely_beyond(double d_sq, double reach_m) {
  const double r = reach_m + 1e-9;
  return r < 0.0 || d_sq > r * r;
}

}  // namespace

std::size_t neighbour_position(std::size_t id, std::size_t robot_count, std::size_t human_count) {
  return id < robot_count ? human_count + id : robot_count + human_count - 1 - id;
}

void NeighbourIndex::build(const std::vector<Vec2>& centers, const std::vector<double>& radii) {
  build(centers.data(), radii.data(), std::min(centers.size(), radii.size()));
}

void NeighbourIndex::build(const Vec2* centers, const double* radii, std::size_t count) {
  count_ = count;
  centers_.assign(centers, centers + count);
  radii_.assign(radii, radii + count);
  order_.clear();
  for (std::size_t i = 0; i < count; ++i) {
    if (is_finite(centers_[i]) && std::isfinite(radii_[i])) order_.push_back(i);
  }
  nodes_.clear();
  // Node 0 is the root, so 0 also serves as "no child".
  if (!order_.empty()) build_node(0, order_.size());
  leaf_x_.resize(order_.size());
  leaf_y_.resize(order_.size());
  leaf_r_.resize(order_.size());
  for (std::size_t i = 0; i < order_.size(); ++i) {
    leaf_x_[i] = centers_[order_[i]].x();
    leaf_y_[i] = centers_[order_[i]].y();
    leaf_r_[i] = radii_[order_[i]];
  }
}

std::size_t NeighbourIndex::build_node(std::size_t begin, std::size_t end) {
  const std::size_t id = nodes_.size();
  nodes_.push_back({});
  Node node{};
  node.min_x = node.min_y = std::numeric_limits<double>::infinity();
  node.max_x = node.max_y = -node.min_x;
  node.max_radius = 0.0;
  for (std::size_t i = begin; i < end; ++i) {
    const Vec2& c = centers_[order_[i]];
    node.min_x = std::min(node.min_x, c.x());
    node.max_x = std::max(node.max_x, c.x());
    node.min_y = std::min(node.min_y, c.y());
    node.max_y = std::max(node.max_y, c.y());
    node.max_radius = std::max(node.max_radius, radii_[order_[i]]);
  }
  node.begin = begin;
  node.end = end;
  node.left = node.right = 0;
  if (end - begin > leaf_size) {
    // Split at the median of the wider side.
    const bool by_x = node.max_x - node.min_x >= node.max_y - node.min_y;
    const std::size_t mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + static_cast<std::ptrdiff_t>(begin),
                     order_.begin() + static_cast<std::ptrdiff_t>(mid),
                     order_.begin() + static_cast<std::ptrdiff_t>(end), [&](std::size_t a, std::size_t b) {
                       const double ka = by_x ? centers_[a].x() : centers_[a].y();
                       const double kb = by_x ? centers_[b].x() : centers_[b].y();
                       return ka < kb || (ka == kb && a < b);
                     });
    node.left = build_node(begin, mid);
    node.right = build_node(mid, end);
  }
  nodes_[id] = node;
  return id;
}

void NeighbourIndex::nearest(const Vec2& point, double range_m, std::size_t k, std::size_t exclude,
                             std::vector<Neighbour>& out) const {
  // `out` is the heap of the search: no state of the index changes, so that threads may query
  // one index at once, each with its own `out`.
  out.clear();
  if (k == 0 || nodes_.empty() || !is_finite(point) || std::isnan(range_m)) return;
  search(0, box_squared(nodes_[0], point), point, range_m, k, exclude, out);
  std::sort_heap(out.begin(), out.end(), better);
}

double NeighbourIndex::box_squared(const Node& n, const Vec2& point) const {
  const double ex = std::max({n.min_x - point.x(), 0.0, point.x() - n.max_x});
  const double ey = std::max({n.min_y - point.y(), 0.0, point.y() - n.max_y});
  return ex * ex + ey * ey;
}

void NeighbourIndex::search(std::size_t id, double box_sq, const Vec2& point, double range_m, std::size_t k,
                            std::size_t exclude, std::vector<Neighbour>& heap) const {
  const Node& node = nodes_[id];
  // No disc below is within range, or nearer than the worst of k already found: every one is
  // farther from the point than the box, less its radius.
  if (surely_beyond(box_sq, range_m + node.max_radius)) return;
  if (heap.size() == k && surely_beyond(box_sq, heap.front().distance_m + node.max_radius)) return;
  if (node.left == 0) {
    const double px = point.x(), py = point.y();
    for (std::size_t i = node.begin; i < node.end; ++i) {
      const double dx = leaf_x_[i] - px, dy = leaf_y_[i] - py;
      const double d_sq = dx * dx + dy * dy;
      if (surely_beyond(d_sq, range_m + leaf_r_[i])) continue;
      if (heap.size() == k && surely_beyond(d_sq, heap.front().distance_m + leaf_r_[i])) continue;
      const std::size_t j = order_[i];
      if (j == exclude) continue;
      // The same arithmetic as (centre - point).norm() - radius.
      const Neighbour hit{j, (centers_[j] - point).norm() - radii_[j]};
      if (!(hit.distance_m <= range_m)) continue;
      if (heap.size() < k) {
        heap.push_back(hit);
        std::push_heap(heap.begin(), heap.end(), better);
      } else if (better(hit, heap.front())) {
        std::pop_heap(heap.begin(), heap.end(), better);
        heap.back() = hit;
        std::push_heap(heap.begin(), heap.end(), better);
      }
    }
    return;
  }
  // The nearer child first, so that the farther one is pruned more often.
  const double left_sq = box_squared(nodes_[node.left], point);
  const double right_sq = box_squared(nodes_[node.right], point);
  if (left_sq <= right_sq) {
    search(node.left, left_sq, point, range_m, k, exclude, heap);
    search(node.right, right_sq, point, range_m, k, exclude, heap);
  } else {
    search(node.right, right_sq, point, range_m, k, exclude, heap);
    search(node.left, left_sq, point, range_m, k, exclude, heap);
  }
}

}  // namespace vofleet
