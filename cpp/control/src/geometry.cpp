#include "vofleet/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "vofleet/error.hpp"

namespace vofleet {

namespace {
constexpr double two_pi = 6.28318530717958647692;

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

bool segments_intersect(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  const Vec2 r = a1 - a0, s = b1 - b0;
  const double denom = cross(r, s);
  const Vec2 q = b0 - a0;
  if (std::abs(denom) < 1e-15) return false;  // parallel: endpoint distances cover touching
  const double t = cross(q, s) / denom;
  const double u = cross(q, r) / denom;
  return t >= 0.0 && t <= 1.0 && u >= 0.0 && u <= 1.0;
}
}  // namespace

ConvexPolygon make_convex_polygon(std::vector<Vec2> vertices, const std::string& field) {
  const std::size_t n = vertices.size();
  if (n < 3) {
    throw ConfigError(field, "needs at least 3 vertices", std::to_string(n) + " vertices");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!is_finite(vertices[i])) {
      throw ConfigError(field + "[" + std::to_string(i) + "]", "must be finite",
                        "a non-finite coordinate");
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if ((vertices[i] - vertices[j]).norm() < 1e-9) {
        throw ConfigError(field, "must not repeat a vertex",
                          "vertex " + std::to_string(j) + " equal to vertex " + std::to_string(i));
      }
    }
  }
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) area2 += cross(vertices[i], vertices[(i + 1) % n]);
  if (area2 < 0.0) std::reverse(vertices.begin(), vertices.end());
  // Strictly convex and simple: every turn is to the left and the turns add up to one
  // full revolution (a pentagram turns left everywhere but twice around).
  double turning = 0.0;
  double scale = 0.0;
  for (const Vec2& v : vertices) scale = std::max(scale, v.cwiseAbs().maxCoeff());
  const double eps = 1e-12 * std::max(1.0, scale * scale);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 e0 = vertices[(i + 1) % n] - vertices[i];
    const Vec2 e1 = vertices[(i + 2) % n] - vertices[(i + 1) % n];
    const double c = cross(e0, e1);
    if (c <= eps) {
      throw ConfigError(field, "must be a simple strictly convex polygon",
                        "a reflex or straight angle at vertex " + std::to_string((i + 1) % n));
    }
    turning += std::atan2(c, e0.dot(e1));
  }
  if (std::abs(turning - two_pi) > 1e-6) {
    throw ConfigError(field, "must be a simple strictly convex polygon", "a self-intersecting one");
  }
  return ConvexPolygon{std::move(vertices)};
}

ConvexPolygon box_polygon(const Vec2& center, double length_m, double width_m, double yaw_rad) {
  const Vec2 along(std::cos(yaw_rad), std::sin(yaw_rad));
  const Vec2 across(-along.y(), along.x());
  const Vec2 a = 0.5 * length_m * along, b = 0.5 * width_m * across;
  return ConvexPolygon{{center - a - b, center + a - b, center + a + b, center - a + b}};
}

StaticObstacle StaticObstacle::make_circle(const Vec2& center, double radius_m, std::string name) {
  StaticObstacle o;
  o.kind = Kind::circle;
  o.name = std::move(name);
  o.circle = Circle{center, radius_m};
  return o;
}

StaticObstacle StaticObstacle::make_box(const Vec2& center, double length_m, double width_m,
                                        double yaw_rad, std::string name) {
  StaticObstacle o;
  o.kind = Kind::box;
  o.name = std::move(name);
  o.box_center = center;
  o.box_length_m = length_m;
  o.box_width_m = width_m;
  o.box_yaw_rad = yaw_rad;
  o.polygon = box_polygon(center, length_m, width_m, yaw_rad);
  return o;
}

StaticObstacle StaticObstacle::make_polygon(std::vector<Vec2> vertices, std::string name) {
  StaticObstacle o;
  o.kind = Kind::polygon;
  o.name = std::move(name);
  o.polygon = make_convex_polygon(std::move(vertices), o.name.empty() ? "polygon" : o.name);
  return o;
}

void StaticObstacle::validate(const std::string& prefix) const {
  switch (kind) {
    case Kind::circle:
      require_finite(join_field(prefix, "center.x"), circle.center.x());
      require_finite(join_field(prefix, "center.y"), circle.center.y());
      require_positive(join_field(prefix, "radius_m"), circle.radius_m);
      break;
    case Kind::box:
      require_finite(join_field(prefix, "center.x"), box_center.x());
      require_finite(join_field(prefix, "center.y"), box_center.y());
      require_positive(join_field(prefix, "length_m"), box_length_m);
      require_positive(join_field(prefix, "width_m"), box_width_m);
      require_finite(join_field(prefix, "yaw_rad"), box_yaw_rad);
      break;
    case Kind::polygon:
      make_convex_polygon(polygon.vertices, join_field(prefix, "vertices"));
      break;
  }
}

Vec2 closest_point_on_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return a + t * ab;
}

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  return (closest_point_on_segment(p, a, b) - p).norm();
}

double segment_segment_distance(const Vec2& a0, const Vec2& a1, const Vec2& b0, const Vec2& b1) {
  if (segments_intersect(a0, a1, b0, b1)) return 0.0;
  return std::min(std::min(point_segment_distance(a0, b0, b1), point_segment_distance(a1, b0, b1)),
                  std::min(point_segment_distance(b0, a0, a1), point_segment_distance(b1, a0, a1)));
}

bool polygon_contains(const ConvexPolygon& polygon, const Vec2& p) {
  const std::size_t n = polygon.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = polygon.vertices[i];
    const Vec2& b = polygon.vertices[(i + 1) % n];
    if (cross(b - a, p - a) < 0.0) return false;
  }
  return n >= 3;
}

double point_polygon_distance(const ConvexPolygon& polygon, const Vec2& p) {
  if (polygon_contains(polygon, p)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = polygon.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    best = std::min(best, point_segment_distance(p, polygon.vertices[i], polygon.vertices[(i + 1) % n]));
  }
  return best;
}

double segment_polygon_distance(const ConvexPolygon& polygon, const Vec2& a, const Vec2& b) {
  if (polygon_contains(polygon, a) || polygon_contains(polygon, b)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = polygon.vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    best = std::min(best,
                    segment_segment_distance(a, b, polygon.vertices[i], polygon.vertices[(i + 1) % n]));
    if (best == 0.0) break;
  }
  return best;
}

EdgeBound::EdgeBound(const StaticObstacle& obstacle) {
  const std::vector<Vec2>& vertices = obstacle.polygon.vertices;
  const std::size_t n = vertices.size();
  if (obstacle.kind == StaticObstacle::Kind::circle || n > max_edges) return;
  // Counter-clockwise: the outward normal of the edge from e0 along d is (d.y, -d.x) / |d|.
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& e0 = vertices[i];
    const Vec2 d = vertices[(i + 1) % n] - e0;
    const double length = d.norm();
    if (!(length > 0.0)) continue;
    nx[edge_count] = d.y() / length;
    ny[edge_count] = -d.x() / length;
    h[edge_count] = nx[edge_count] * e0.x() + ny[edge_count] * e0.y();
    ++edge_count;
  }
}

double point_obstacle_distance(const StaticObstacle& obstacle, const Vec2& p) {
  if (obstacle.kind == StaticObstacle::Kind::circle) {
    return std::max(0.0, (p - obstacle.circle.center).norm() - obstacle.circle.radius_m);
  }
  return point_polygon_distance(obstacle.polygon, p);
}

double segment_obstacle_distance(const StaticObstacle& obstacle, const Vec2& a, const Vec2& b) {
  if (obstacle.kind == StaticObstacle::Kind::circle) {
    return std::max(0.0, point_segment_distance(obstacle.circle.center, a, b) - obstacle.circle.radius_m);
  }
  return segment_polygon_distance(obstacle.polygon, a, b);
}

double first_time_within(const StaticObstacle& obstacle, const Vec2& a, const Vec2& v, double limit_m,
                         double span_s) {
  constexpr double never = std::numeric_limits<double>::infinity();
  if (!(limit_m > 0.0)) return never;
  if (point_obstacle_distance(obstacle, a) < limit_m) return 0.0;
  if (obstacle.kind == StaticObstacle::Kind::circle) {
    return circle_entry_time(obstacle.circle.center - a, v, obstacle.circle.radius_m + limit_m, span_s);
  }
  // Outside the grown polygon now: it is entered through the boundary of one edge's capsule,
  // either one of its end discs or one of its two long sides (the short sides lie inside the
  // discs).
  double first = never;
  const std::vector<Vec2>& vertices = obstacle.polygon.vertices;
  const std::size_t n = vertices.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& e0 = vertices[i];
    const Vec2 d = vertices[(i + 1) % n] - e0;
    const double length = d.norm();
    first = std::min(first, circle_entry_time(e0 - a, v, limit_m, span_s));
    if (!(length > 0.0)) continue;
    const Vec2 u = d / length, normal(-u.y(), u.x());
    const double f0 = normal.dot(a - e0), fv = normal.dot(v);
    // Towards the edge's line from beyond the side at distance limit_m: crossing that side.
    if (!(std::abs(f0) >= limit_m) || !(f0 * fv < 0.0)) continue;
    const double s = (std::copysign(limit_m, f0) - f0) / fv;
    if (!(s <= span_s) || !(s < first)) continue;
    const double along = u.dot(a - e0) + u.dot(v) * s;
    if (along >= 0.0 && along <= length) first = std::max(0.0, s);
  }
  return first;
}

BoundaryPoint nearest_boundary_point(const StaticObstacle& obstacle, const Vec2& p) {
  BoundaryPoint out;
  if (obstacle.kind == StaticObstacle::Kind::circle) {
    const Vec2 from_center = p - obstacle.circle.center;
    const double d = from_center.norm();
    if (d > 0.0) out.normal = from_center / d;  // at the centre every direction is nearest: +x
    out.point = obstacle.circle.center + obstacle.circle.radius_m * out.normal;
    out.signed_distance_m = d - obstacle.circle.radius_m;
    return out;
  }
  // Boxes keep their corners in `polygon`, counter-clockwise: an edge a -> b has its outside
  // on the right, along (dy, -dx).
  const std::vector<Vec2>& v = obstacle.polygon.vertices;
  const std::size_t n = v.size();
  double best = std::numeric_limits<double>::infinity();
  std::size_t best_edge = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 q = closest_point_on_segment(p, v[i], v[(i + 1) % n]);
    const double d = (q - p).norm();
    if (d < best) {
      best = d;
      best_edge = i;
      out.point = q;
    }
  }
  const bool inside = polygon_contains(obstacle.polygon, p);
  const Vec2 edge = v[(best_edge + 1) % n] - v[best_edge];
  const Vec2 edge_normal = Vec2(edge.y(), -edge.x()).normalized();
  const Vec2 from_boundary = p - out.point;
  // Outside: away from the nearest point (a vertex or an edge). Inside or on the boundary the
  // nearest point lies on an edge, whose outward normal is the way out.
  out.normal = !inside && best > 1e-12 ? Vec2(from_boundary / best) : edge_normal;
  out.signed_distance_m = inside ? -best : best;
  return out;
}

}  // namespace vofleet
