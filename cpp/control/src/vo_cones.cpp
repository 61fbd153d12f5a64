// The velocity obstacles' geometry: the truncated cone of a disc (eq 12) and the apex a
// reciprocating disc's cone moves to under rvo and hrvo.
#include <cmath>

#include "vofleet/vo_planner.hpp"

namespace vofleet {

Vec2 reciprocal_apex(Reciprocity reciprocity, const Vec2& p, const Vec2& va, const Vec2& vb, double r) {
  if (reciprocity == Reciprocity::vo) return vb;
  const Vec2 rvo = 0.5 * (va + vb);
  if (reciprocity == Reciprocity::rvo) return rvo;
  const double dist = p.norm();
  if (!(dist > r)) return rvo;  // overlapping: no legs (Snape et al. fall back to the RVO too)
  const double opening = std::asin(r / dist);
  const double sin_twice = std::sin(2.0 * opening);  // det(right leg, left leg)
  if (sin_twice < 1e-6) return rvo;                   // legs almost parallel: no intersection
  const double bearing = std::atan2(p.y(), p.x());
  const Vec2 right(std::cos(bearing - opening), std::sin(bearing - opening));
  const Vec2 left(std::cos(bearing + opening), std::sin(bearing + opening));
  const Vec2 dv = va - vb;
  auto det = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
  if (det(p, dv) > 0.0) {
    // v_A left of the centre line: the RVO's left leg (rvo + t left) meets the VO's right leg
    // (vb + s right) where s det(right, left) = det(rvo - vb, left).
    return vb + (0.5 * det(dv, left) / sin_twice) * right;
  }
  // v_A right of (or on) the centre line: the RVO's right leg meets the VO's left leg, where
  // s det(left, right) = det(rvo - vb, right), det(left, right) = -sin_twice.
  return vb - (0.5 * det(dv, right) / sin_twice) * left;
}

bool in_truncated_cone(const Vec2& p, const Vec2& u, double r, double horizon_s) {
  const double pp = p.squaredNorm();
  const double c = pp - r * r;
  const double b = p.dot(u);
  if (c < 0.0) return b > 0.0;  // already overlapping: inside when closing in
  if (b <= 0.0) return false;   // moving apart (or sideways): the closest point is now
  const double a = u.squaredNorm();
  const double t = std::min(b / a, horizon_s);
  // |p - u t|^2 < r^2 at the closest time within the horizon.
  return pp - 2.0 * t * b + t * t * a < r * r;
}

VoCone truncated_cone(const Vec2& p, const Vec2& vb, double r, double horizon_s) {
  VoCone cone;
  cone.apex = vb;
  cone.cap_center = vb + p / horizon_s;
  cone.cap_radius = r / horizon_s;
  const double d = p.norm();
  cone.overlapping = d <= r;
  if (cone.overlapping || d <= 0.0) return cone;
  const double bearing = std::atan2(p.y(), p.x());
  const double half = std::asin(r / d);
  cone.left = Vec2(std::cos(bearing + half), std::sin(bearing + half));
  cone.right = Vec2(std::cos(bearing - half), std::sin(bearing - half));
  return cone;
}

}  // namespace vofleet
