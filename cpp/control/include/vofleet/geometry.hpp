// Static obstacle shapes and the 2-D distance queries the planner needs.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "vofleet/types.hpp"

namespace vofleet {

/// A disc: a static circular obstacle, or the footprint of a robot or human.
struct Circle {
  Vec2 center = Vec2::Zero();  ///< m
  double radius_m = 0.5;       ///< > 0
};

/// A convex polygon with its vertices in counter-clockwise order (m). Build it with
/// `make_convex_polygon`, which checks and normalises the order.
struct ConvexPolygon {
  std::vector<Vec2> vertices;
};

/// Checks that `vertices` (at least 3, finite, no repeated point) form a simple, strictly
/// convex polygon in either orientation, and returns it counter-clockwise. Throws
/// ConfigError naming `field` otherwise.
ConvexPolygon make_convex_polygon(std::vector<Vec2> vertices, const std::string& field = "polygon");

/// The rectangle of size (length along its yaw, width across) centred at `center`.
ConvexPolygon box_polygon(const Vec2& center, double length_m, double width_m, double yaw_rad);

/// A static obstacle: a circle, an oriented box or a convex polygon. The box keeps its
/// parameters (so that the collision world can use an exact box) and its polygon (which the
/// planner uses): build it with make_box, and again after changing a box_* field.
struct StaticObstacle {
  enum class Kind { circle, box, polygon };
  Kind kind = Kind::circle;
  std::string name;
  Circle circle;             ///< used when kind == circle
  Vec2 box_center = Vec2::Zero();
  double box_length_m = 0.0;  ///< along box_yaw_rad
  double box_width_m = 0.0;
  double box_yaw_rad = 0.0;
  ConvexPolygon polygon;     ///< kind == polygon, or the box's corners when kind == box

  static StaticObstacle make_circle(const Vec2& center, double radius_m, std::string name = "");
  static StaticObstacle make_box(const Vec2& center, double length_m, double width_m,
                                 double yaw_rad = 0.0, std::string name = "");
  static StaticObstacle make_polygon(std::vector<Vec2> vertices, std::string name = "");

  void validate(const std::string& prefix = "obstacle") const;
};

/// A convex obstacle's edges as half-planes, for a lower bound on distances to it that costs a
/// few products: for each edge the nearer end's height above its line (the segment and the
/// polygon lie on either side of it). The bound equals the distance whenever the closest points
/// are an end of the segment and an edge's interior, as for a robot beside a wall. A circle, or
/// a polygon of more than max_edges edges, has no edges here: its bound is -inf.
struct EdgeBound {
  static constexpr std::size_t max_edges = 8;
  std::size_t edge_count = 0;
  /// Outward unit normal (nx, ny) and offset h of each edge: n.x <= h within the polygon.
  double nx[max_edges] = {}, ny[max_edges] = {}, h[max_edges] = {};

  EdgeBound() = default;
  explicit EdgeBound(const StaticObstacle& obstacle);
  /// A lower bound (m) on the distance from the segment [a, b] to the obstacle; <= 0 when the
  /// segment may touch it, -inf without edges.
  double segment_distance_bound(const Vec2& a, const Vec2& b) const {
    double bound = -std::numeric_limits<double>::infinity();
    for (std::size_t e = 0; e < edge_count; ++e) {
      const double ha = nx[e] * a.x() + ny[e] * a.y(), hb = nx[e] * b.x() + ny[e] * b.y();
      bound = std::max(bound, std::min(ha, hb) - h[e]);
    }
    return bound;
  }
};

/// The point of the segment [a, b] nearest to p.
Vec2 closest_point_on_segment(const Vec2& p, const Vec2& a, const Vec2& b);
/// Distance (m) from point p to the segment [a, b].
double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b);
/// Distance (m) between segments [a0, a1] and [b0, b1] (0 when they cross).
double segment_segment_distance(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1);
/// True when p lies inside or on the boundary of the counter-clockwise convex polygon.
bool polygon_contains(const ConvexPolygon& polygon, const Vec2& p);
/// Distance (m) from p to the polygon (0 inside).
double point_polygon_distance(const ConvexPolygon& polygon, const Vec2& p);
/// Distance (m) from the segment [a, b] to the polygon (0 when it touches or enters it).
double segment_polygon_distance(const ConvexPolygon& polygon, const Vec2& a, const Vec2& b);
/// Distance (m) from p to the boundary-or-interior of the obstacle (0 inside).
double point_obstacle_distance(const StaticObstacle& obstacle, const Vec2& p);
/// Distance (m) from the segment [a, b] to the obstacle (0 when it touches or enters it).
double segment_obstacle_distance(const StaticObstacle& obstacle, const Vec2& a, const Vec2& b);
/// The first t in [0, span_s] at which |p - u t| falls below r (p - u t: a point relative to a
/// circle's centre, or a disc relative to a point moving at u relative to it): 0 when it is
/// below r already and shrinking, else the time it enters the circle of radius r; +inf when it
/// does not within span_s (grazing is not entering, nor is starting inside and not approaching).
inline double circle_entry_time(const Vec2& p, const Vec2& u, double r, double span_s) {
  constexpr double never = std::numeric_limits<double>::infinity();
  const double c = p.squaredNorm() - r * r;
  const double b = p.dot(u);
  if (c < 0.0) return b > 0.0 ? 0.0 : never;
  const double a = u.squaredNorm();
  const double disc = b * b - a * c;
  if (!(b > 0.0) || !(a > 0.0) || !(disc > 0.0)) return never;
  const double t = (b - std::sqrt(disc)) / a;
  return t <= span_s ? std::max(0.0, t) : never;
}
/// The first s in [0, span_s] at which the point a + v s comes closer than limit_m to the
/// obstacle (point_obstacle_distance < limit_m), or +inf when it never does in that span: 0 when
/// a already is; else the first time it enters the obstacle grown by limit_m (for a polygon the
/// first entry into any of its edges' capsules, for a circle into the grown circle); a path that
/// only grazes the grown shape does not enter it. Also the first s at which the swept segment
/// [a, a + v s] comes that close, since its distance never grows with s. limit_m <= 0: +inf.
double first_time_within(const StaticObstacle& obstacle, const Vec2& a, const Vec2& v, double limit_m,
                         double span_s);

/// The nearest point of an obstacle's boundary to a point p.
struct BoundaryPoint {
  Vec2 point = Vec2::Zero();   ///< on the boundary (m)
  Vec2 normal = Vec2::UnitX(); ///< unit, pointing out of the obstacle at `point`
  double signed_distance_m = 0.0;  ///< from p to the boundary, negative when p is inside
};
/// The boundary point of the obstacle nearest to p. On the boundary (or at a circle's
/// centre) the normal is the outward normal of the edge (or +x).
BoundaryPoint nearest_boundary_point(const StaticObstacle& obstacle, const Vec2& p);

}  // namespace vofleet
