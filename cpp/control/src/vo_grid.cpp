// The grid of samples over the window of reachable commands, and the cache that shares one
// grid among every planner of the same sampling parameters and drive; with acceleration limits,
// the lattice whose samples within the window are the grid of each call.
#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "vofleet/vo_planner.hpp"

namespace vofleet {

// One grid for every planner whose grid would come out the same. The key holds everything the
// grid could depend on: every field of the planner's and the drive's parameters (their field
// tables, so that a field added there is in the key too) and the window. Planners that differ
// in a field the grid does not read (a weight) keep a grid each: wasteful, never wrong. Entries
// are weak: a grid lives as long as a planner uses it.
std::shared_ptr<const VoPlanner::SampleSet> VoPlanner::shared_grid(const VelocityWindow& window) const {
  static std::mutex mutex;
  static std::map<std::vector<double>, std::weak_ptr<const SampleSet>> grids;
  std::vector<double> key;
  append_field_values(params_, key);
  append_field_values(drive_, key);
  key.insert(key.end(), {window.v_lo, window.v_hi, window.w_lo, window.w_hi});
  const std::lock_guard<std::mutex> lock(mutex);
  if (auto found = grids.find(key); found != grids.end()) {
    if (std::shared_ptr<const SampleSet> grid = found->second.lock()) return grid;
  }
  auto grid = std::make_shared<SampleSet>();
  grid->resize(grid_count_, pieces_per_sample_);
  fill_grid(*grid, window);
  for (auto it = grids.begin(); it != grids.end();) it = it->second.expired() ? grids.erase(it) : std::next(it);
  grids[key] = grid;
  return grid;
}

void VoPlanner::build_grid(const VelocityWindow& window) {
  grid_ = shared_grid(window);  // (a window without acceleration limits never moves)
  for (std::size_t i = 0; i < grid_count_; ++i) fill_period(i);
  grid_window_ = window;
  grid_valid_ = true;
}

void VoPlanner::fill_grid(SampleSet& set, const VelocityWindow& window) const {
  const int nv = params_.linear_samples, nw = params_.angular_samples;
  for (int i = 0; i < nv; ++i) {
    const double v = window.v_lo + (window.v_hi - window.v_lo) * i / (nv - 1);
    for (int j = 0; j < nw; ++j) {
      const double w = window.w_lo + (window.w_hi - window.w_lo) * j / (nw - 1);
      // Corners of the (v, w) box may exceed the wheel-speed limit: scale them back. If the
      // window then still holds no such command along that ray, the sample is not usable.
      Twist t = clamp_to_limits({v, w}, drive_);
      t.v = std::clamp(t.v, window.v_lo, window.v_hi);
      t.w = std::clamp(t.w, window.w_lo, window.w_hi);
      fill_sample(set, static_cast<std::size_t>(i * nw + j), t, true);
    }
  }
  // The stop command depends on the window only.
  fill_sample(set, grid_count_ - 1,
              {std::clamp(0.0, window.v_lo, window.v_hi), std::clamp(0.0, window.w_lo, window.w_hi)}, true);
  // The same pieces as structure of arrays, for cone_filter.
  const std::size_t n = grid_count_, m = pieces_per_sample_;
  set.lanes.resize(4 * m * n);
  set.lane_n = n;
  set.inflation_lane.resize(n);
  set.travel_lane.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < m; ++k) {
      const Piece& pc = set.pieces[i * m + k];
      set.lanes[(4 * k + 0) * n + i] = pc.start_x;
      set.lanes[(4 * k + 1) * n + i] = pc.start_y;
      set.lanes[(4 * k + 2) * n + i] = pc.vel_x;
      set.lanes[(4 * k + 3) * n + i] = pc.vel_y;
    }
    set.inflation_lane[i] = set.motion[i].inflation_m;
    set.travel_lane[i] = set.motion[i].travel_m;
  }
}

VelocityWindow VoPlanner::update_window(const PlannerRobot& robot, double dt_s) {
  // The samples' motion over the control period, for the stop test: recomputed only when the
  // period changes (the lattice's columns hold theirs: a new period empties the cache).
  if (dt_s != period_s_) {
    period_s_ = dt_s;
    if (lattice_) {
      set_lattice_axes(dt_s);
    } else {
      for (std::size_t i = 0; i < sample_count_; ++i) fill_period(i);
    }
  }
  if (lattice_) {
    // The lattice's rows and columns within the window. Selected, never moved: the arc tested
    // is the arc commanded, and every command returned lies within the window.
    const VelocityWindow window = dynamic_window(robot.current, dt_s, drive_);
    long long rows = 0, cols = 0;
    v_axis_.select(window.v_lo, window.v_hi, row0_, rows);
    w_axis_.select(window.w_lo, window.w_hi, col0_, cols);
    // A window holds at most `samples` values of an axis (see LatticeAxis); only rounding of
    // its ends could add one, and that one is left out.
    rows_ = static_cast<std::size_t>(std::min<long long>(rows, params_.linear_samples));
    cols_ = static_cast<std::size_t>(std::min<long long>(cols, params_.angular_samples));
    lattice_count_ = rows_ * cols_;
    grid_count_ = lattice_count_ + 1;
    sample_count_ = grid_count_ + 2;
    grid_window_ = window;
    grid_prepared_ = false;
    return window;
  }
  // The window of reachable commands; rebuild the grid only when it moved.
  const VelocityWindow window = dynamic_window({}, 0.0, drive_);
  if (!grid_valid_ || window.v_lo != grid_window_.v_lo || window.v_hi != grid_window_.v_hi ||
      window.w_lo != grid_window_.w_lo || window.w_hi != grid_window_.w_hi) {
    build_grid(window);
  }
  return window;
}

// ------------------------------------------------------------------------- the lattice
//
// With acceleration limits the window [current -/+ a dt] moves at every call. Rebuilding a
// grid over it cost ~20 sines a sample at every call (in benchmarks/accel_bench.cpp the limited
// controller took 30 to 100 times the unlimited one's time per call). Instead the samples are a
// fixed lattice over the whole command range whose steps are the window's own,
// 2 a dt / (samples - 1) on each axis, anchored at 0 (so that stopping, driving straight and turning on the spot are on it, and
// w is mirror-symmetric) and closed by the range's ends (full speed, the sharpest turn). The
// call's samples are the lattice's rows and columns within its window: at most `samples` of
// each (a closed interval 2 a dt wide holds at most `samples` multiples of the step, and one
// cut by an end of the range holds that end and fewer multiples), so the bound on the samples a
// call tests is the grid's. Those beyond a wheel-speed limit are left out (not scaled back into
// it: the arc tested is the arc commanded). An axis whose window spans its range (no limit, or
// 2 a dt at least the range) keeps the grid's values instead.
//
// Every lattice sample is its column's motion at v = 1 scaled by its row's v: an arc's pieces,
// chord, position ahead and period chord are v times those at unit speed, and its deviations
// from them |v| times. So a planner keeps, per column (one w), that unit motion, 336 bytes at
// three pieces (Column, its pieces and static pieces), and nothing per lattice point: its
// cache of 3 * angular_samples columns, filled as the window first reaches them, holds the
// columns of three windows side by side, and a turn rate that wanders within them costs no
// sine. A call that avoids then makes its samples from their columns, one product each and no
// sine: the tests of one sample scale their pieces as they test them, and a vectorised pass has
// the same products written into its lanes first, so both see the same bits.

double VoPlanner::LatticeAxis::value(long long j) const {
  if (step == 0.0) {
    if (j + 1 >= samples) return hi;
    return std::min(hi, lo + (hi - lo) * static_cast<double>(j) / static_cast<double>(samples - 1));
  }
  if (j <= 0) return lo;
  if (j > last - first + 1) return hi;
  return static_cast<double>(first + j - 1) * step;
}

void VoPlanner::LatticeAxis::select(double a, double b, long long& j0, long long& count) const {
  // value() increases with j: two binary searches, for the first value >= a and > b.
  long long lo_j = 0, hi_j = size();
  while (lo_j < hi_j) {
    const long long mid = lo_j + (hi_j - lo_j) / 2;
    if (value(mid) < a) lo_j = mid + 1; else hi_j = mid;
  }
  j0 = lo_j;
  hi_j = size();
  while (lo_j < hi_j) {
    const long long mid = lo_j + (hi_j - lo_j) / 2;
    if (value(mid) <= b) lo_j = mid + 1; else hi_j = mid;
  }
  count = lo_j - j0;
}

void VoPlanner::set_lattice_axes(double dt_s) {
  v_axis_ = LatticeAxis::over(drive_.v_min_mps, drive_.v_max_mps, drive_.accel_max_mps2 * dt_s,
                              params_.linear_samples);
  w_axis_ = LatticeAxis::over(-drive_.w_max_radps, drive_.w_max_radps, drive_.angular_accel_max_radps2 * dt_s,
                              params_.angular_samples);
  // The columns' values and period motion depend on the period: all are made again.
  for (Column& column : columns_) column.key = -1;
  stop_valid_ = false;
}

std::size_t VoPlanner::cached_column(long long j) {
  const auto slot = static_cast<std::size_t>(j % static_cast<long long>(columns_.size()));
  Column& column = columns_[slot];
  if (column.key != j) {
    const std::size_t m = pieces_per_sample_;
    fill_column(column, &column_pieces_[slot * m], &column_static_pieces_[slot * m], w_axis_.value(j));
    column.key = j;
  }
  return slot;
}

void VoPlanner::prepare_grid() {
  if (!lattice_ || grid_prepared_) return;
  grid_prepared_ = true;
  const std::size_t m = pieces_per_sample_, cols = cols_, rows = rows_;
  SampleSet& g = own_grid_;
  // This call's columns (from the cache) and rows, as arrays.
  for (std::size_t c = 0; c < cols; ++c) {
    const std::size_t slot = cached_column(col0_ + static_cast<long long>(c));
    rect_slot_[c] = slot;
    const Column& col = columns_[slot];
    const auto e = static_cast<Eigen::Index>(c);
    rect_cvx_[e] = col.chord_vx;
    rect_cvy_[e] = col.chord_vy;
    rect_cs_[e] = col.chord_speed;
    rect_ahx_[e] = col.ahead_x;
    rect_ahy_[e] = col.ahead_y;
    for (int d = 0; d < 3; ++d) {
      rect_dir_[d][0][e] = col.dir[d][0];
      rect_dir_[d][1][e] = col.dir[d][1];
    }
    rect_w_[c] = col.w;
    rect_inflation_[c] = col.inflation_m;
    rect_static_inflation_[c] = col.static_inflation_m;
    for (std::size_t k = 0; k < m; ++k) {
      const Piece& pc = column_pieces_[slot * m + k];
      rect_pieces_[(4 * k + 0) * cols + c] = pc.start_x;
      rect_pieces_[(4 * k + 1) * cols + c] = pc.start_y;
      rect_pieces_[(4 * k + 2) * cols + c] = pc.vel_x;
      rect_pieces_[(4 * k + 3) * cols + c] = pc.vel_y;
    }
  }
  for (std::size_t r = 0; r < rows; ++r) rect_v_[r] = v_axis_.value(row0_ + static_cast<long long>(r));
  // The samples, row after row: what the search reads. (Raw pointers and one array a loop:
  // with the stores of a char among them GCC reloaded every vector's data pointer for every
  // sample.) Their pieces go into the lanes only for a vectorised pass (lattice_lanes()).
  const bool wheel_limited = std::isfinite(drive_.wheel_speed_max_radps);
  Twist* twist = g.twist.data();
  SampleMotion* motion = g.motion.data();
  double* static_inflation = g.static_inflation.data();
  const double* w_of = rect_w_.data();
  const double* inflation_of = rect_inflation_.data();
  const double* static_inflation_of = rect_static_inflation_.data();
  for (std::size_t r = 0; r < rows; ++r) {
    const double v = rect_v_[r], speed = std::abs(v), travel = speed * params_.horizon_s;
    const std::size_t at = r * cols;
    for (std::size_t c = 0; c < cols; ++c) twist[at + c] = Twist{v, w_of[c]};
    for (std::size_t c = 0; c < cols; ++c) motion[at + c] = SampleMotion{speed * inflation_of[c], travel};
    for (std::size_t c = 0; c < cols; ++c) static_inflation[at + c] = speed * static_inflation_of[c];
  }
  char* usable = g.usable.data();
  if (wheel_limited) {
    for (std::size_t i = 0; i < lattice_count_; ++i) usable[i] = within_wheel_limits(twist[i]);
  } else {
    std::fill(usable, usable + lattice_count_, char{1});
  }
  // The stop command after them: like a lattice sample, its column's motion (made again only
  // when its w moved: it is 0 unless the robot turns faster than the window reaches) times v.
  const VelocityWindow& w = grid_window_;
  const Twist stop{std::clamp(0.0, w.v_lo, w.v_hi), std::clamp(0.0, w.w_lo, w.w_hi)};
  if (!stop_valid_ || stop.w != stop_column_.w) {
    fill_column(stop_column_, stop_pieces_.data(), stop_static_pieces_.data(), stop.w);
    stop_valid_ = true;
  }
  const Column& col = stop_column_;
  const std::size_t s = lattice_count_;
  const double v = stop.v, speed = std::abs(v);
  g.twist[s] = stop;
  g.usable[s] = !wheel_limited || within_wheel_limits(stop);
  const auto e = static_cast<Eigen::Index>(s);
  const int d = v > 0.0 ? 0 : v < 0.0 ? 1 : 2;
  g.dir_x[e] = col.dir[d][0];
  g.dir_y[e] = col.dir[d][1];
  g.chord_vx[e] = v * col.chord_vx;
  g.chord_vy[e] = v * col.chord_vy;
  g.chord_speed[e] = speed * col.chord_speed;
  g.ahead_x[e] = v * col.ahead_x;
  g.ahead_y[e] = v * col.ahead_y;
  g.motion[s] = SampleMotion{speed * col.inflation_m, speed * params_.horizon_s};
  g.static_inflation[s] = speed * col.static_inflation_m;
  auto scaled = [v](const Piece& p) { return Piece{v * p.start_x, v * p.start_y, v * p.vel_x, v * p.vel_y}; };
  for (std::size_t k = 0; k < m; ++k) {
    g.pieces[s * m + k] = scaled(stop_pieces_[k]);
    g.static_pieces[s * m + k] = scaled(stop_static_pieces_[k]);
  }
  period_[s] = PeriodMotion{v * col.period.vx, v * col.period.vy, speed * col.period.inflation_m};
  lanes_ready_ = false;
}

// The lanes of this call's samples, for a vectorised pass (cone_filter, contact_filter): the
// same products as lattice_pieces() and SampleMotion, so the pass and the tests of one sample see
// the same bits. Made only when a pass runs: writing them took half of prepare_grid()'s time,
// and most calls that avoid need no pass.
void VoPlanner::lattice_lanes() {
  if (!lattice_ || lanes_ready_) return;
  lanes_ready_ = true;
  SampleSet& g = own_grid_;
  const std::size_t m = pieces_per_sample_, n = g.lane_n, cols = cols_, s = lattice_count_;
  double* lanes = g.lanes.data();
  const double* pieces_of = rect_pieces_.data();
  for (std::size_t r = 0; r < rows_; ++r) {
    const double v = rect_v_[r];
    const std::size_t at = r * cols;
    for (std::size_t f = 0; f < 4 * m; ++f) {
      const double* from = pieces_of + f * cols;
      double* to = lanes + f * n + at;
      for (std::size_t c = 0; c < cols; ++c) to[c] = v * from[c];
    }
  }
  for (std::size_t i = 0; i <= s; ++i) {
    g.inflation_lane[i] = g.motion[i].inflation_m;
    g.travel_lane[i] = g.motion[i].travel_m;
  }
  for (std::size_t k = 0; k < m; ++k) {
    const Piece& pc = g.pieces[s * m + k];
    lanes[(4 * k + 0) * n + s] = pc.start_x;
    lanes[(4 * k + 1) * n + s] = pc.start_y;
    lanes[(4 * k + 2) * n + s] = pc.vel_x;
    lanes[(4 * k + 3) * n + s] = pc.vel_y;
  }
}

bool VoPlanner::within_wheel_limits(const Twist& t) const {
  // fill_motion's test, the same tolerance.
  const WheelSpeeds wheels = inverse_kinematics(t, drive_);
  const double wheel_limit = drive_.wheel_speed_max_radps * (1.0 + 1e-12);
  return std::abs(wheels.left) <= wheel_limit && std::abs(wheels.right) <= wheel_limit;
}

VoPlanner::LatticeAxis VoPlanner::LatticeAxis::over(double lo, double hi, double half_width, int samples) {
  LatticeAxis axis;
  axis.lo = lo;
  axis.hi = hi;
  axis.samples = samples;
  if (!(2.0 * half_width < hi - lo)) return axis;  // the window spans the range: the grid's values
  // No finer than 2^40 steps across the range (a control period of picoseconds): beyond that
  // the window holds no multiple and the call has the stop, the preferred command and the turn
  // towards the target alone.
  axis.step = std::max(2.0 * half_width / (samples - 1), (hi - lo) * 0x1p-40);
  // The multiples of the step strictly inside the range, and none within a billionth of a step
  // of its ends (the ends are values of their own).
  const double step = axis.step, tol = 1e-9 * step;
  auto at = [step](long long k) { return static_cast<double>(k) * step; };
  long long k = static_cast<long long>(std::floor(lo / step));
  while (at(k) <= lo + tol) ++k;
  while (at(k - 1) > lo + tol) --k;
  axis.first = k;
  k = static_cast<long long>(std::ceil(hi / step));
  while (at(k) >= hi - tol) --k;
  while (at(k + 1) < hi - tol) ++k;
  axis.last = k;
  return axis;
}

}  // namespace vofleet
