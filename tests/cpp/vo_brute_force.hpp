// The VO planner's samples and its model of their motion, written from README.md ("What the
// planner guarantees") and vo_planner.hpp alone, for brute-force checks of what the planner
// answers (test_vo_fallback.cpp): every sample it may return, and for each its time to first
// contact, its clearance to the margins and passive safety's test within the period, evaluated
// over every obstacle the way the documentation states, with none of the planner's code.
//
// The model: the sample's arc held for the horizon, checked as arc_segments chords, each
// inflated by its largest distance from the arc (16 points, 2 % more); a disc already inside the
// margin may come no closer than now; obstacles that no sample could reach within the horizon
// are left out, as the planner leaves them out.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "test_support.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/geometry.hpp"
#include "vofleet/vo_planner.hpp"

namespace vofleet_test {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Everything one call to VoPlanner::plan is given.
struct PlannerCall {
  vofleet::VoParams vo;
  DiffDriveParams drive;
  vofleet::PlannerRobot robot;
  Twist preferred;
  Vec2 target = Vec2::Zero();
  std::vector<vofleet::MovingDisc> moving;
  std::vector<StaticObstacle> statics;
  double dt = 0.1;
};

// ------------------------------------------------------------ the samples, from the header

struct SampleWindow {
  double v_lo, v_hi, w_lo, w_hi;
};

// The commands reachable within one period (the whole box without acceleration limits).
inline SampleWindow window_of(const PlannerCall& s) {
  const DiffDriveParams& d = s.drive;
  SampleWindow w{d.v_min_mps, d.v_max_mps, -d.w_max_radps, d.w_max_radps};
  if (std::isfinite(d.accel_max_mps2)) {
    const double c = std::clamp(s.robot.current.v, d.v_min_mps, d.v_max_mps), dv = d.accel_max_mps2 * s.dt;
    w.v_lo = std::max(w.v_lo, c - dv);
    w.v_hi = std::min(w.v_hi, c + dv);
  }
  if (std::isfinite(d.angular_accel_max_radps2)) {
    const double c = std::clamp(s.robot.current.w, -d.w_max_radps, d.w_max_radps);
    const double dw = d.angular_accel_max_radps2 * s.dt;
    w.w_lo = std::max(w.w_lo, c - dw);
    w.w_hi = std::min(w.w_hi, c + dw);
  }
  return w;
}

inline double fastest_wheel(const Twist& t, const DiffDriveParams& d) {
  double left = 0.0, right = 0.0;
  wheel_speeds(t, d, left, right);
  return std::max(std::abs(left), std::abs(right));
}

// clamp_to_limits' contract: one common factor brings v, w and both wheels within their limits
// (a drive that cannot reverse turns on the spot instead).
inline Twist scaled_into_limits(Twist t, const DiffDriveParams& d) {
  if (t.v < d.v_min_mps && d.v_min_mps == 0.0) t.v = 0.0;
  double k = 1.0;
  if (t.v > d.v_max_mps) k = std::min(k, d.v_max_mps / t.v);
  if (t.v < d.v_min_mps) k = std::min(k, d.v_min_mps / t.v);
  if (std::abs(t.w) > d.w_max_radps) k = std::min(k, d.w_max_radps / std::abs(t.w));
  const double fastest = fastest_wheel(t, d);
  if (fastest > d.wheel_speed_max_radps) k = std::min(k, d.wheel_speed_max_radps / fastest);
  return {t.v * k, t.w * k};
}

inline Twist clamped_to(const Twist& t, const SampleWindow& w) {
  return {std::clamp(t.v, w.v_lo, w.v_hi), std::clamp(t.w, w.w_lo, w.w_hi)};
}

// With acceleration limits, the values of one axis of the lattice (vo_planner.hpp): where the
// window (2 a dt wide) is narrower than the range [lo, hi], the multiples of its own step
// 2 a dt / (samples - 1) inside the range (none within a billionth of a step of its ends) and
// the two ends; else the grid's `samples` values from end to end.
inline std::vector<double> lattice_values(double lo, double hi, double accel, double dt, int samples) {
  std::vector<double> values;
  const double width = 2.0 * accel * dt;
  if (!(width < hi - lo)) {
    for (int i = 0; i < samples; ++i) values.push_back(i + 1 == samples ? hi : std::min(hi, lo + (hi - lo) * i / (samples - 1)));
    return values;
  }
  const double step = width / (samples - 1);
  values.push_back(lo);
  for (long long k = static_cast<long long>(std::floor(lo / step)) - 1; static_cast<double>(k) * step < hi + step; ++k) {
    const double x = static_cast<double>(k) * step;
    if (x > lo + 1e-9 * step && x < hi - 1e-9 * step) values.push_back(x);
  }
  values.push_back(hi);
  return values;
}

// Every sample the planner evaluates and may return (VoParams::linear_samples): the grid over
// the window, its corners scaled back into the wheel limits (those the window then holds no such
// command of are not used), or with acceleration limits the lattice's commands within the window
// and the wheel limits; the stop, the preferred command and the turn on the spot until the robot
// faces its target at mid-horizon.
inline std::vector<Twist> every_sample(const PlannerCall& s) {
  const SampleWindow win = window_of(s);
  const DiffDriveParams& d = s.drive;
  auto usable = [&](const Twist& t) { return fastest_wheel(t, d) <= d.wheel_speed_max_radps * (1.0 + 1e-12); };
  std::vector<Twist> samples;
  const int nv = s.vo.linear_samples, nw = s.vo.angular_samples;
  if (d.has_acceleration_limits()) {
    for (double v : lattice_values(d.v_min_mps, d.v_max_mps, d.accel_max_mps2, s.dt, nv)) {
      for (double w : lattice_values(-d.w_max_radps, d.w_max_radps, d.angular_accel_max_radps2, s.dt, nw)) {
        const Twist t{v, w};
        if (t.v >= win.v_lo && t.v <= win.v_hi && t.w >= win.w_lo && t.w <= win.w_hi && usable(t)) samples.push_back(t);
      }
    }
  }
  for (int i = 0; i < nv && !d.has_acceleration_limits(); ++i) {
    for (int j = 0; j < nw; ++j) {
      const Twist g{win.v_lo + (win.v_hi - win.v_lo) * i / (nv - 1), win.w_lo + (win.w_hi - win.w_lo) * j / (nw - 1)};
      const Twist t = clamped_to(scaled_into_limits(g, d), win);
      if (usable(t)) samples.push_back(t);
    }
  }
  samples.push_back(clamped_to(Twist{0.0, 0.0}, win));
  // The caller makes the preferred command executable and reachable, so that the planner takes
  // it as it is.
  samples.push_back(s.preferred);
  const Vec2 to = s.target - s.robot.pose.position();
  const double bearing = to.squaredNorm() > 1e-18 ? std::atan2(to.y(), to.x()) : s.robot.pose.theta;
  const double turn = angle_diff(bearing, s.robot.pose.theta);
  const Twist align = clamped_to(Twist{0.0, 2.0 * turn / s.vo.horizon_s}, win);
  if (usable(align)) samples.push_back(align);
  return samples;
}

// ------------------------------------------------------------ the model of one sample's motion

// First s in [0, span] at which p(s) = P - U s comes within rho of the origin, or +inf: starting
// within, only a motion that closes in touches (at once); else the smaller root of
// |P - U s| = rho, written as c / (b + sqrt(b^2 - a c)) to avoid the cancellation.
inline double entry_time(const Vec2& P, const Vec2& U, double rho, double span) {
  const double c = P.squaredNorm() - rho * rho, b = P.dot(U);
  if (c < 0.0) return b > 0.0 ? 0.0 : kInfinity;
  const double a = U.squaredNorm();
  if (a <= 0.0 || b <= 0.0) return kInfinity;
  const double disc = b * b - a * c;
  if (disc < 0.0) return kInfinity;
  const double s = c / (b + std::sqrt(disc));
  return s <= span ? s : kInfinity;
}

// Least |P - U s| over s in [0, span].
inline double closest_distance(const Vec2& P, const Vec2& U, double span) {
  const double a = U.squaredNorm(), b = P.dot(U);
  const double s = a > 0.0 && b > 0.0 ? std::min(b / a, span) : 0.0;
  return (P - U * s).norm();
}

/// The model evaluated for any sample of one call, over every obstacle in reach.
class BruteForce {
 public:
  explicit BruteForce(const PlannerCall& s) : s_(s), win_(window_of(s)) {
    const Vec2 p = s.robot.pose.position();
    const double reach = std::max(std::abs(win_.v_lo), std::abs(win_.v_hi));
    const double r = s.robot.radius_m;
    // Only what some sample could reach within its horizon can touch or rank anything: farther
    // discs and obstacles are left out, as the planner leaves them out.
    for (const vofleet::MovingDisc& d : s.moving) {
      const double d0 = (d.position - p).norm(), R = r + d.radius_m + s.vo.safety_margin_m;
      if (d0 > s.vo.neighbour_range_m + d.radius_m) continue;
      if (d0 - R > (2.0 * reach + d.velocity.norm()) * s.vo.horizon_s) continue;
      discs_.push_back({&d, d0, R, r + d.radius_m});
    }
    for (const StaticObstacle& o : s.statics) {
      const double d0 = obstacle_distance(o, p);
      if (d0 > s.vo.neighbour_range_m || d0 > 2.0 * reach * s.vo.static_horizon_s + r + s.vo.safety_margin_m) continue;
      obstacles_.push_back({&o, d0});
    }
  }

  std::size_t obstacles_in_range() const { return discs_.size() + obstacles_.size(); }

  /// Time (s) to the first contact with the margins (or, `with_margin` false, the sum of radii),
  /// capped at the horizon.
  double time_to_contact(const Twist& u, bool with_margin) const {
    const double tau = s_.vo.horizon_s, h = tau / pieces(), inflation = arc_inflation(u, tau);
    double first = tau;
    for (const Disc& d : discs_) {
      // Inside the margin and closer to contact than the arc strays from its chord: it may touch
      // at once, whatever the chord does.
      if (d.d0 < d.R && d.d0 >= d.C && inflation > d.d0 - d.C) return 0.0;
      const double rho = std::min(with_margin ? d.R : d.C, d.d0) + inflation;
      for (int k = 0; k < pieces() && k * h < first; ++k) {
        const double t0 = k * h;
        const Vec2 a = at(u, t0), b = at(u, t0 + h);
        const double s = entry_time(d.disc->position + d.disc->velocity * t0 - a, (b - a) / h - d.disc->velocity, rho, h);
        if (std::isfinite(s)) {
          first = std::min(first, t0 + s);
          break;
        }
      }
    }
    const double hs = s_.vo.static_horizon_s / pieces(), inflation_s = arc_inflation(u, s_.vo.static_horizon_s);
    const double r = s_.robot.radius_m, clearance = r + s_.vo.safety_margin_m;
    for (const Obstacle& o : obstacles_) {
      if (o.d0 < clearance && o.d0 >= r && inflation_s > o.d0 - r) return 0.0;
      // Inside the margin: no closer than now (a nanometre of slack for its rounding).
      const double limit = std::min(with_margin ? clearance : r, o.d0 - 1e-9) + inflation_s;
      for (int k = 0; k < pieces() && k * hs < first; ++k) {
        const double t0 = k * hs;
        const Vec2 a = at(u, t0), b = at(u, t0 + hs);
        auto swept = [&](double s) { return vofleet_test::segment_obstacle_distance(*o.obstacle, a, a + (b - a) * (s / hs)); };
        if (swept(hs) >= limit) continue;
        // The swept chord's distance never grows with s: bisect to the last bit.
        double lo = 0.0, hi = hs;
        if (swept(0.0) < limit) hi = 0.0;
        for (int it = 0; it < 60 && hi > lo; ++it) {
          const double mid = 0.5 * (lo + hi);
          (swept(mid) < limit ? hi : lo) = mid;
        }
        first = std::min(first, t0 + lo);
        break;
      }
    }
    return std::max(0.0, first);
  }

  /// The least distance (m) beyond the margins during [0, until_s] (negative: inside them).
  double clearance(const Twist& u, double until_s) const {
    const double tau = s_.vo.horizon_s, h = tau / pieces(), inflation = arc_inflation(u, tau);
    double least = kInfinity;
    for (const Disc& d : discs_) {
      for (int k = 0; k < pieces() && k * h < until_s; ++k) {
        const double t0 = k * h;
        const Vec2 a = at(u, t0), b = at(u, t0 + h);
        const Vec2 P = d.disc->position + d.disc->velocity * t0 - a, U = (b - a) / h - d.disc->velocity;
        least = std::min(least, closest_distance(P, U, std::min(h, until_s - t0)) - d.R - inflation);
      }
    }
    const double hs = s_.vo.static_horizon_s / pieces(), inflation_s = arc_inflation(u, s_.vo.static_horizon_s);
    const double margin = s_.robot.radius_m + s_.vo.safety_margin_m + inflation_s;
    for (const Obstacle& o : obstacles_) {
      for (int k = 0; k < pieces() && k * hs < until_s; ++k) {
        const double t0 = k * hs, span = std::min(hs, until_s - t0);
        const Vec2 a = at(u, t0), b = at(u, t0 + hs);
        least = std::min(least, vofleet_test::segment_obstacle_distance(*o.obstacle, a, a + (b - a) * (span / hs)) - margin);
      }
    }
    return least;
  }

  /// How passive safety's test within the period ends for sample u, and how close it was:
  /// `hit` when, during the period, its chord (inflated by a bound of the arc's deviation from
  /// it) comes within contact plus `extra` of a disc held where it is now (already closer: gets
  /// any closer), extra being how far the disc moves in the period, or for another robot half the
  /// gap if more. `margin` is the smallest relative distance of any test from its threshold.
  struct PeriodTest {
    bool hit = false;
    double margin = kInfinity;
  };
  PeriodTest within_reach_of_a_disc(const Twist& u) const {
    const double dt = s_.dt;
    const Vec2 p = s_.robot.pose.position();
    const Vec2 U = (at(u, dt) - p) / dt;
    const double length = std::abs(u.v) * dt, turn = std::abs(u.w) * dt;
    // The sagitta's leading term bounds the deviation while the turn is at most a radian.
    const double deviation = turn <= 1.0 ? 0.125 * length * turn : length;
    PeriodTest out;
    for (const Disc& d : discs_) {
      const Vec2 P = d.disc->position - p;
      double extra = d.disc->velocity.norm() * dt;
      if (d.disc->reciprocating) extra = std::max(extra, 0.5 * (d.d0 - d.C));
      const double reach = d.C + deviation + extra;
      const double limit = std::min(P.squaredNorm() - 1e-12, reach * reach);
      const double closest = closest_distance(P, U, dt);
      const double closest_sq = closest * closest;
      out.hit = out.hit || closest_sq < limit;
      out.margin = std::min(out.margin, std::abs(closest_sq - limit) / std::max(1.0, limit));
    }
    return out;
  }

 private:
  struct Disc {
    const vofleet::MovingDisc* disc;
    double d0, R, C;  // distance now, sum of radii plus the margin, sum of radii (m)
  };
  struct Obstacle {
    const StaticObstacle* obstacle;
    double d0;  // distance from the robot's centre now (m)
  };

  int pieces() const { return s_.vo.arc_segments; }
  Vec2 at(const Twist& u, double t) const { return arc_position(s_.robot.pose, u, t); }

  // The largest distance between a piece's sub-arc and the chord point moving with it, sampled
  // at 16 points and enlarged by 2 % (README); 0 for a straight line or a turn on the spot.
  double arc_inflation(const Twist& u, double horizon_s) const {
    const double h = horizon_s / pieces();
    if (!s_.vo.arc_inflation || u.v == 0.0 || std::abs(u.w * h) < 1e-9) return 0.0;
    const Pose2 origin{0.0, 0.0, 0.0};
    const Vec2 chord_velocity = arc_position(origin, u, h) / h;
    double worst = 0.0;
    for (int j = 1; j < 16; ++j) {
      const double s = h * j / 16.0;
      worst = std::max(worst, (arc_position(origin, u, s) - chord_velocity * s).norm());
    }
    return worst * 1.02;
  }

  const PlannerCall& s_;
  SampleWindow win_;
  std::vector<Disc> discs_;
  std::vector<Obstacle> obstacles_;
};

}  // namespace vofleet_test
