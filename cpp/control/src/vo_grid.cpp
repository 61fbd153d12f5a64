// The grid of samples over the window of reachable commands, and the cache that shares one
// grid among every planner of the same sampling parameters and drive.
#include <algorithm>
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
  if (grid_) {
    grid_ = shared_grid(window);  // (a window without acceleration limits never moves)
  } else {
    fill_grid(own_grid_, window);
  }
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
  // period changes (the grid below fills it for the samples it rebuilds).
  if (dt_s != period_s_) {
    period_s_ = dt_s;
    for (std::size_t i = 0; i < sample_count_; ++i) fill_period(i);
  }
  // The window of reachable commands; rebuild the grid only when it moved.
  const VelocityWindow window = drive_.has_acceleration_limits()
                                    ? dynamic_window(robot.current, dt_s, drive_)
                                    : dynamic_window({}, 0.0, drive_);
  if (!grid_valid_ || window.v_lo != grid_window_.v_lo || window.v_hi != grid_window_.v_hi ||
      window.w_lo != grid_window_.w_lo || window.w_hi != grid_window_.w_hi) {
    build_grid(window);
  }
  return window;
}

}  // namespace vofleet
