// The fallback, when no sample is admissible: the sample that stays clear of the obstacles'
// margins longest, and passive safety's stop when even that one touches sooner than the robot
// can stop.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "vo_internal.hpp"
#include "vofleet/vo_planner.hpp"

namespace vofleet {

using vo_internal::inf;

VoPlanner::Fallback VoPlanner::fallback(const Pose2& pose, double dt_s) {
  // Nothing is admissible: take the sample that stays clear longest (the longest time to
  // contact, best_ttc), or rather, of those that stay clear within 1e-9 s of that long, the
  // one that enters the obstacles' margins least during the next control period (one that stays
  // out of them counts as 0; ties within 1e-12 m), then keeps farthest from them over the
  // horizon, then the least penalty. In a crowd that already presses on the robot
  // every sample "touches" at once (time 0); the clearances then tell backing off from driving
  // on into the press, which least penalty alone would choose.
  //
  // Which samples those are does not depend on the order they are visited in, so the search
  // starts where the last call's fallback was (a robot stuck in a press stays stuck for a
  // while, and its best sample moves little) and so sets a high bar early: a sample is dropped
  // as soon as one disc brings its contact 2e-9 s below the best so far, which puts it out of
  // the running for good. ttc_ then holds the exact time of every sample not dropped and, for
  // those dropped, a value below best_ttc - 1e-9 (-inf for those contact_filter drops).
  double best_ttc = -inf;
  auto visit = [&](std::size_t index) {
    const double ttc = ttc_[index] = time_to_collision(index, pose, best_ttc - 2e-9, true, &last_dropper_);
    best_ttc = std::max(best_ttc, ttc);
  };
  const std::size_t hint = fallback_hint_;
  const bool hinted =
      hint < sample_count_ && hint != pref_index() && bucket_of_[static_cast<Eigen::Index>(hint)] < bucket_count_;
  if (hinted) visit(hint);
  visit(pref_index());
  // With that bar set, the nearest disc rules out at once every grid sample that surely
  // touches it before the bar (contact_filter): those are out of the running.
  const bool bounded = !near_moving_.empty() && best_ttc > 2e-9;
  if (bounded) contact_filter(0, best_ttc - 2e-9);
  for (int index : order_) {
    const auto i = static_cast<std::size_t>(index);
    if (hinted && i == hint) continue;
    if (bounded && i < grid_count_ && hit_[i] != 0.0) {
      ttc_[i] = -inf;
      continue;
    }
    visit(i);
  }
  std::size_t best = pref_index();
  double best_near = -inf, best_clearance = -inf;
  // "During the next control period" is the whole period, even when it spans more than one
  // piece (predicted_clearance takes any time span). Each clearance is worked out only as far
  // as the choice needs it: the near one until it is surely below best_near's tolerance, the
  // one over the horizon, when near ties, until it is surely no better than best_clearance.
  auto consider = [&](std::size_t index) {
    if (ttc_[index] < best_ttc - 1e-9) return;
    const double near_bar = best_near - 1e-12;
    const double near = std::min(0.0, predicted_clearance(index, pose, dt_s, near_bar));
    if (near < near_bar) return;
    const bool better_near = near > best_near + 1e-12;
    const double clearance = predicted_clearance(index, pose, params_.horizon_s,
                                                 better_near ? -inf : std::nextafter(best_clearance, inf));
    if (better_near || clearance > best_clearance) {
      best_near = near;
      best_clearance = clearance;
      best = index;
    }
  };
  // The tie-breaks go to the first: the preferred sample, then the rest in penalty order (of
  // those still in the running only).
  consider(pref_index());
  candidates_.clear();
  for (int index : order_) {
    if (ttc_[static_cast<std::size_t>(index)] >= best_ttc - 1e-9) candidates_.push_back(index);
  }
  std::sort(candidates_.begin(), candidates_.end(), vo_internal::PenaltyOrder{penalty_.data()});
  for (int index : candidates_) consider(static_cast<std::size_t>(index));
  fallback_hint_ = best;
  return {best, best_ttc};
}

// Passive safety: if even the fallback's sample touches (the sum of radii, without the margin)
// sooner than the robot can stop, it stops (the slowest command within reach), so that the
// contact finds it at rest rather than driving.
bool VoPlanner::must_brake(std::size_t index, const PlannerRobot& robot, double dt_s) const {
  double stop_s = dt_s;
  if (std::isfinite(drive_.accel_max_mps2)) stop_s += std::abs(robot.current.v) / drive_.accel_max_mps2;
  // (The time is capped at the horizon: a sample that touches nothing within it gives the
  // horizon, which is no contact, however long stopping takes.)
  const double touch_s = time_to_collision(index, robot.pose, stop_s, false);
  // It also stops when, within the period, the sample would come within reach of a disc that
  // moves on at its speed in any direction (a stopped disc is the least of these), or would
  // take more than half the gap to another robot (keeps_to_half_gap): pressed like this one,
  // the other may pick its own fallback towards this one in the same period, and two halves of
  // a gap never meet.
  bool within_reach = false;
  for (const NearDisc& d : near_moving_) {
    if (!d.stop_check) continue;
    within_reach = within_reach || !clear_within_period(index, d, d.speed_mps * dt_s) || !keeps_to_half_gap(index, d);
  }
  return (touch_s <= stop_s && touch_s < params_.horizon_s) || within_reach;
}

}  // namespace vofleet
