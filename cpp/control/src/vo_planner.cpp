// The VO planner: its construction, and plan() as the method's steps.
// Each step is in the file of its concept: the window and grid (vo_grid.cpp), the samples
// (vo_samples.cpp), the cones (vo_cones.cpp), the test of one sample (vo_admissible.cpp), the
// penalty and the choice (vo_choice.cpp), the fallback (vo_fallback.cpp); the vectorised passes
// (vo_filters.cpp) and the times to contact (vo_contact.cpp) serve them.
#include "vofleet/vo_planner.hpp"

#include <algorithm>
#include <cmath>

#include "vo_internal.hpp"

namespace vofleet {

using vo_internal::Range;

namespace {

/// Every input finite, the radii and the control period > 0: what plan() accepts.
bool valid_input(const PlannerRobot& robot, const Twist& preferred, const Vec2& target, const MovingDisc* moving,
                 std::size_t moving_count, double dt_s, const Vec2* slot_ahead) {
  const bool robot_ok = is_finite(robot.pose) && is_finite(robot.current) &&
                        std::isfinite(robot.radius_m) && robot.radius_m > 0.0 &&
                        is_finite(preferred) && is_finite(target) && std::isfinite(dt_s) &&
                        dt_s > 0.0 && (slot_ahead == nullptr || is_finite(*slot_ahead));
  if (!robot_ok) return false;
  for (const MovingDisc& d : Range<MovingDisc>{moving, moving_count}) {
    if (!is_finite(d.position) || !is_finite(d.velocity) || !std::isfinite(d.radius_m) ||
        !(d.radius_m > 0.0)) {
      return false;
    }
  }
  return true;
}

}  // namespace

const char* to_string(PlanStatus status) {
  switch (status) {
    case PlanStatus::free: return "free";
    case PlanStatus::avoiding: return "avoiding";
    case PlanStatus::no_admissible: return "no_admissible";
    case PlanStatus::braking: return "braking";
    case PlanStatus::invalid_input: return "invalid_input";
  }
  return "unknown";
}

VoPlanner::VoPlanner(VoParams params, DiffDriveParams drive)
    : params_(params), drive_(drive) {
  params_.validate();
  drive_.validate();
  pieces_per_sample_ = static_cast<std::size_t>(params_.arc_segments);
  piece_s_ = params_.horizon_s / static_cast<double>(pieces_per_sample_);
  static_piece_s_ = params_.static_horizon_s / static_cast<double>(pieces_per_sample_);
  moving_margin_m_ = params_.safety_margin_m + params_.uncertainty_inflation_m();
  // The grid and the stop command first, then the preferred and align samples of each call.
  grid_count_ = static_cast<std::size_t>(params_.grid_samples()) + 1;
  const std::size_t n = grid_count_ + 2;
  sample_count_ = n;
  const auto size = static_cast<Eigen::Index>(n);
  extra_.resize(2, pieces_per_sample_);
  period_.assign(n, PeriodMotion{});
  bucket_of_ = Eigen::ArrayXi::Zero(size);
  ttc_.assign(n, 0.0);
  limit_.assign(grid_count_, 0.0);
  hit_.assign(grid_count_, 0.0);
  penalty_ = Eigen::ArrayXd::Zero(size);
  order_.reserve(n);
  candidates_.reserve(n);
  bucket_items_.resize(n);
  // About four samples a bucket (see first_admissible()).
  bucket_count_ = static_cast<int>(std::clamp<std::size_t>(n / 4, 1, 1024));
  bucket_start_.resize(static_cast<std::size_t>(bucket_count_) + 2);  // and the one never searched
  // Without acceleration limits the window never moves: planners of the same parameters share
  // one grid (read only), so that a fleet's planners keep one copy in the cache, not one each.
  // With them each call's samples are those of the lattice within its window (vo_grid.cpp):
  // every buffer that takes them is sized here, for the most a window holds, and the lattice's
  // axes are set at the first call, which gives the control period.
  lattice_ = drive_.has_acceleration_limits();
  if (lattice_) {
    const std::size_t m = pieces_per_sample_;
    own_grid_.resize(grid_count_, m);
    own_grid_.lane_n = grid_count_;
    own_grid_.lanes.assign(4 * m * grid_count_, 0.0);
    own_grid_.inflation_lane.assign(grid_count_, 0.0);
    own_grid_.travel_lane.assign(grid_count_, 0.0);
    stop_pieces_.resize(m);
    stop_static_pieces_.resize(m);
    const auto rows = static_cast<std::size_t>(params_.linear_samples);
    const auto cols = static_cast<std::size_t>(params_.angular_samples);
    // Three windows' worth of columns (see vo_grid.cpp).
    columns_.assign(3 * cols, Column{});
    column_pieces_.resize(3 * cols * m);
    column_static_pieces_.resize(3 * cols * m);
    rect_slot_.assign(cols, 0);
    rect_v_.assign(rows, 0.0);
    for (Eigen::ArrayXd* a : {&rect_cvx_, &rect_cvy_, &rect_cs_, &rect_ahx_, &rect_ahy_, &rect_dir_[0][0],
                              &rect_dir_[0][1], &rect_dir_[1][0], &rect_dir_[1][1], &rect_dir_[2][0], &rect_dir_[2][1]}) {
      *a = Eigen::ArrayXd::Zero(static_cast<Eigen::Index>(cols));
    }
    for (std::vector<double>* a : {&rect_w_, &rect_inflation_, &rect_static_inflation_}) a->assign(cols, 0.0);
    rect_pieces_.assign(4 * m * cols, 0.0);
  } else {
    const VelocityWindow window = dynamic_window({}, 0.0, drive_);
    grid_ = shared_grid(window);
    grid_window_ = window;
    grid_valid_ = true;
  }
}

PlanResult VoPlanner::plan(const PlannerRobot& robot, const Twist& preferred, const Vec2& target,
                           const std::vector<MovingDisc>& moving,
                           const std::vector<StaticObstacle>& statics, double dt_s,
                           const Vec2* slot_ahead) {
  return plan(robot, preferred, target, moving.data(), moving.size(), statics.data(), statics.size(),
              dt_s, slot_ahead);
}

void VoPlanner::reserve(std::size_t moving, std::size_t statics) {
  near_moving_.reserve(moving);
  near_piece_x_.reserve(moving * pieces_per_sample_);
  near_piece_y_.reserve(moving * pieces_per_sample_);
  near_statics_.reserve(statics);
}

PlanResult VoPlanner::plan(const PlannerRobot& robot, const Twist& preferred, const Vec2& target,
                           const MovingDisc* moving, std::size_t moving_count,
                           const StaticObstacle* statics, std::size_t static_count, double dt_s,
                           const Vec2* slot_ahead) {
  PlanResult out;
  // Input: anything non-finite or negative is answered with a stop, before any state changes.
  if (!valid_input(robot, preferred, target, moving, moving_count, dt_s, slot_ahead)) {
    out.status = PlanStatus::invalid_input;
    return out;
  }
  // Window: the commands reachable within the period, and the grid of samples over them.
  const VelocityWindow window = update_window(robot, dt_s);
  // Samples: the preferred command, within the window.
  const Twist pref = preferred_sample(robot, preferred, window, dt_s);
  // Cones: the obstacles the robot could reach within the horizon, in its frame; then what the
  // preferred sample's tests against them read.
  const bool period_tests = gather_moving(robot, window, moving, moving_count, dt_s);
  gather_statics(robot, window, statics, static_count);
  complete_extra_sample(pref_index(), period_tests);
  out.obstacles_considered = static_cast<int>(near_moving_.size() + near_statics_.size());
  // Free: the preferred command unchanged when it is admissible (no penalty is needed for that).
  out.samples_evaluated = 1;
  if (admissible(pref_index(), robot.pose)) {
    out.command = pref;
    out.status = PlanStatus::free;
    last_evaluated_ = out.samples_evaluated;
    return out;
  }
  // Samples: with acceleration limits, the lattice's within the window; the preferred one's
  // heading (for the penalty), and the turn on the spot towards the target.
  prepare_grid();
  fill_heading(extra_, 0);
  add_align_sample(robot, target, window, period_tests);
  // Penalty: of every sample at once.
  fill_penalties(robot, target, slot_ahead);
  // Choice: the first admissible sample in penalty order, best first.
  order_by_penalty();
  const std::size_t chosen = first_admissible(robot.pose, out.samples_evaluated);
  last_evaluated_ = out.samples_evaluated;
  if (chosen != no_sample) {
    out.command = sample_twist(chosen);
    out.status = PlanStatus::avoiding;
    return out;
  }
  // Fallback: nothing is admissible. The sample that stays clear longest, or the stop when even
  // that one touches sooner than the robot can stop (passive safety).
  const Fallback fallback_sample = fallback(robot.pose, dt_s);
  out.time_to_collision_s = fallback_sample.time_to_collision_s;
  const bool brake = params_.passive_safety && must_brake(fallback_sample.index, robot, dt_s);
  out.command = sample_twist(brake ? stop_index() : fallback_sample.index);
  out.status = brake ? PlanStatus::braking : PlanStatus::no_admissible;
  return out;
}

}  // namespace vofleet
