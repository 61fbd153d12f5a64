// The samples: what each (v, w) command does over the horizon (its pieces and their
// inflation, the direction and chord velocity the penalty reads) and over one control period.
#include <algorithm>
#include <cmath>

#include "vofleet/vo_planner.hpp"

namespace vofleet {

namespace {

constexpr int deviation_points = 16;  // time samples per piece for the arc-to-chord deviation

}  // namespace

void VoPlanner::SampleSet::resize(std::size_t n, std::size_t pieces_per_sample) {
  const auto size = static_cast<Eigen::Index>(n);
  twist.assign(n, Twist{});
  usable.assign(n, 1);
  for (Eigen::ArrayXd* a : {&dir_x, &dir_y, &chord_vx, &chord_vy, &chord_speed, &ahead_x, &ahead_y}) {
    *a = Eigen::ArrayXd::Zero(size);
  }
  motion.assign(n, SampleMotion{});
  static_inflation.assign(n, 0.0);
  pieces.resize(n * pieces_per_sample);
  static_pieces.resize(n * pieces_per_sample);
}

// The pieces of one arc: piece k runs from arc(k h) to arc((k + 1) h), h = horizon / m. Its
// inflation is the largest distance between the sub-arc and the chord point moving with it,
// sampled at 16 points and enlarged by 2%; every piece of a circle is the same sub-arc turned,
// so piece 0's serves all. The sub-arc's points come from a rotation recurrence on
// (sin, 1 - cos) of the turn, so that this costs one sin/cos pair instead of 15 pairs.
void VoPlanner::fill_pieces(Piece* pieces, double& inflation_m, const Twist& twist,
                            double horizon_s) const {
  const std::size_t m = pieces_per_sample_;
  const double piece_s = horizon_s / static_cast<double>(m);
  Vec2 start = Vec2::Zero();
  for (std::size_t k = 0; k < m; ++k) {
    const Vec2 end = arc_displacement(twist, piece_s * static_cast<double>(k + 1));
    const Vec2 velocity = (end - start) / piece_s;
    pieces[k] = Piece{start.x(), start.y(), velocity.x(), velocity.y()};
    start = end;
  }
  inflation_m = 0.0;
  const double turn = twist.w * piece_s;
  if (!params_.arc_inflation || twist.v == 0.0 || std::abs(turn) < 1e-9) return;
  // arc(j h / 16) = (v / w) (sin(j d), 1 - cos(j d)), d = w h / 16.
  const double step = turn / deviation_points;
  const double c1 = std::cos(step), s1 = std::sin(step);
  const double half = std::sin(0.5 * step);
  const double vers1 = 2.0 * half * half;  // 1 - cos(d) without cancellation
  const double radius = twist.v / twist.w;
  const double vx = pieces[0].vel_x, vy = pieces[0].vel_y;
  double sin_j = 0.0, vers_j = 0.0, worst = 0.0;
  for (int j = 1; j < deviation_points; ++j) {
    const double sin_next = sin_j * c1 + s1 * (1.0 - vers_j);
    vers_j = vers1 + c1 * vers_j + s1 * sin_j;
    sin_j = sin_next;
    const double s = piece_s * j / deviation_points;
    const double dx = radius * sin_j - vx * s, dy = radius * vers_j - vy * s;
    worst = std::max(worst, dx * dx + dy * dy);  // (squared: the root of the largest is the largest root)
  }
  // The sampled maximum of this smooth function falls short of the true one by O(h^2):
  // 2% more covers it for any turn up to a full circle within one piece.
  inflation_m = std::sqrt(worst) * 1.02;
}

void VoPlanner::fill_sample(SampleSet& set, std::size_t index, const Twist& twist,
                            bool with_static_pieces) const {
  fill_motion(set, index, twist, with_static_pieces);
  fill_heading(set, index);
}

void VoPlanner::fill_motion(SampleSet& set, std::size_t index, const Twist& twist,
                            bool with_static_pieces) const {
  set.twist[index] = twist;
  const WheelSpeeds wheels = inverse_kinematics(twist, drive_);
  const double wheel_limit = drive_.wheel_speed_max_radps * (1.0 + 1e-12);
  set.usable[index] = std::abs(wheels.left) <= wheel_limit && std::abs(wheels.right) <= wheel_limit;
  fill_pieces(&set.pieces[index * pieces_per_sample_], set.motion[index].inflation_m, twist, params_.horizon_s);
  set.motion[index].travel_m = std::abs(twist.v) * params_.horizon_s;
  if (with_static_pieces) {
    fill_pieces(&set.static_pieces[index * pieces_per_sample_], set.static_inflation[index], twist,
                params_.static_horizon_s);
  }
}

void VoPlanner::fill_heading(SampleSet& set, std::size_t index) const {
  const Twist& twist = set.twist[index];
  // The direction it drives over the horizon: its chord, or its heading at mid-horizon when
  // it turns on the spot.
  const Vec2 chord = arc_displacement(twist, params_.horizon_s);
  const double len = chord.norm();
  const double mid = 0.5 * twist.w * params_.horizon_s;
  const Vec2 direction = len > 1e-12 ? Vec2(chord / len) : Vec2(std::cos(mid), std::sin(mid));
  const auto i = static_cast<Eigen::Index>(index);
  set.dir_x[i] = direction.x();
  set.dir_y[i] = direction.y();
  set.chord_vx[i] = chord.x() / params_.horizon_s;
  set.chord_vy[i] = chord.y() / params_.horizon_s;
  set.chord_speed[i] = len / params_.horizon_s;
  const Vec2 ahead = arc_displacement(twist, params_.slot_lookahead_s);
  set.ahead_x[i] = ahead.x();
  set.ahead_y[i] = ahead.y();
}

// Over a control period h the arc deviates from the chord point moving with it by at most
// |v| h |w h| / 8 while |w h| <= 1 rad (the sagitta's leading term, which bounds it there), and
// never by more than |v| h (both points stay within |v| min(s, h - s) of the chord's ends).
void VoPlanner::fill_period(std::size_t index) { period_[index] = period_of(sample_twist(index)); }

VoPlanner::PeriodMotion VoPlanner::period_of(const Twist& twist) const {
  PeriodMotion period;
  if (!(period_s_ > 0.0)) return period;
  const Vec2 chord = arc_displacement(twist, period_s_);
  period.vx = chord.x() / period_s_;
  period.vy = chord.y() / period_s_;
  const double length = std::abs(twist.v) * period_s_, turn = std::abs(twist.w) * period_s_;
  period.inflation_m = turn <= 1.0 ? 0.125 * length * turn : length;
  return period;
}

// A lattice column: the motion of (1, w). Every quantity of an arc of (v, w) is v times this
// one's (its pieces, chords, the position ahead: the arc is v t (sin(w t), 1 - cos(w t)) /
// (w t)) or |v| times it (the deviations from the chords, the distance travelled), so that a
// lattice sample costs its column's sines once and then products only (vo_grid.cpp).
void VoPlanner::fill_column(Column& column, Piece* pieces, Piece* static_pieces, double w) const {
  const Twist unit{1.0, w};
  column.w = w;
  fill_pieces(pieces, column.inflation_m, unit, params_.horizon_s);
  fill_pieces(static_pieces, column.static_inflation_m, unit, params_.static_horizon_s);
  // As fill_heading(): the direction it drives is its chord's, or on the spot (v = 0, or a chord
  // of no length) its heading at mid-horizon; driving backwards the chord turns round.
  const Vec2 chord = arc_displacement(unit, params_.horizon_s);
  const double len = chord.norm();
  const double mid = 0.5 * w * params_.horizon_s;
  const Vec2 on_spot(std::cos(mid), std::sin(mid));
  const Vec2 forward = len > 1e-12 ? Vec2(chord / len) : on_spot;
  const Vec2 backward = len > 1e-12 ? Vec2(-chord / len) : on_spot;
  for (int d = 0; d < 3; ++d) {
    const Vec2& dir = d == 0 ? forward : d == 1 ? backward : on_spot;
    column.dir[d][0] = dir.x();
    column.dir[d][1] = dir.y();
  }
  column.chord_vx = chord.x() / params_.horizon_s;
  column.chord_vy = chord.y() / params_.horizon_s;
  column.chord_speed = len / params_.horizon_s;
  // The slot term is the only reader of the position ahead.
  const Vec2 ahead = params_.weight_slot > 0.0 ? arc_displacement(unit, params_.slot_lookahead_s) : Vec2(0.0, 0.0);
  column.ahead_x = ahead.x();
  column.ahead_y = ahead.y();
  column.period = period_of(unit);
}

// Lattice sample i of this call (row i / cols_, column i % cols_): its pieces and static pieces,
// its column's unit-speed ones (`unit_pieces`, pieces_per_sample_ a column) times its row's v.
// Not inlined: its products reach the tests through memory, as the lanes' reach the vectorised
// passes (lattice_lanes()), so that a compiler that contracts a product and a sum into one
// rounding (FMA) cannot part the two by a bit.
__attribute__((noinline)) const VoPlanner::Piece* VoPlanner::scaled_pieces(const std::vector<Piece>& unit_pieces,
                                                                           std::size_t i, Piece* scratch) const {
  const std::size_t m = pieces_per_sample_;
  const double v = rect_v_[i / cols_];
  const Piece* unit = &unit_pieces[rect_slot_[i % cols_] * m];
  for (std::size_t k = 0; k < m; ++k) {
    scratch[k] = Piece{v * unit[k].start_x, v * unit[k].start_y, v * unit[k].vel_x, v * unit[k].vel_y};
  }
  return scratch;
}

const VoPlanner::Piece* VoPlanner::lattice_pieces(std::size_t i, Piece* scratch) const {
  return scaled_pieces(column_pieces_, i, scratch);
}

const VoPlanner::Piece* VoPlanner::lattice_static_pieces(std::size_t i, Piece* scratch) const {
  return scaled_pieces(column_static_pieces_, i, scratch);
}

VoPlanner::PeriodMotion VoPlanner::lattice_period(std::size_t i) const {
  const double v = rect_v_[i / cols_];
  const PeriodMotion& unit = columns_[rect_slot_[i % cols_]].period;
  return PeriodMotion{v * unit.vx, v * unit.vy, std::abs(v) * unit.inflation_m};
}

Twist VoPlanner::preferred_sample(const PlannerRobot& robot, const Twist& preferred, const VelocityWindow& window,
                                  double dt_s) {
  Twist pref = apply_limits(preferred, robot.current, dt_s, drive_);
  pref.v = std::clamp(pref.v, window.v_lo, window.v_hi);
  pref.w = std::clamp(pref.w, window.w_lo, window.w_hi);
  // Its static pieces are made once the statics in range are known (complete_extra_sample), its
  // heading only if it is not free.
  fill_motion(extra_, 0, pref, false);
  return pref;
}

// The period tests (clear_within_period) read this call's samples' period motion only for a
// disc with stop_check: without one it is not made (two sines and a store fewer).
void VoPlanner::complete_extra_sample(std::size_t index, bool period_tests) {
  if (period_tests) fill_period(index);
  if (near_statics_.empty()) return;
  const std::size_t m = pieces_per_sample_;
  const std::size_t e = index - grid_count_;
  fill_pieces(&extra_.static_pieces[e * m], extra_.static_inflation[e], extra_.twist[e], params_.static_horizon_s);
}

// Turning on the spot until the robot faces its target at mid-horizon: the grid's turn rates
// rarely hit that heading, and without it a robot whose way ahead is blocked weighs "stop"
// against turns that overshoot, stops, and waits for ever.
void VoPlanner::add_align_sample(const PlannerRobot& robot, const Vec2& target, const VelocityWindow& window,
                                 bool period_tests) {
  const Vec2 to = target - robot.pose.position();
  const double bearing = to.squaredNorm() > 1e-18 ? std::atan2(to.y(), to.x()) : robot.pose.theta;
  const double turn = wrap_angle(bearing - robot.pose.theta);
  fill_sample(extra_, 1,
              {std::clamp(0.0, window.v_lo, window.v_hi),
               std::clamp(2.0 * turn / params_.horizon_s, window.w_lo, window.w_hi)},
              false);
  complete_extra_sample(align_index(), period_tests);
}

}  // namespace vofleet
