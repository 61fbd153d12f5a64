// The choice: every sample's penalty, the lazy best-first order of the samples by penalty and
// the search for the first admissible one in it.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "vo_internal.hpp"
#include "vofleet/vo_planner.hpp"

namespace vofleet {

using vo_internal::rotate;

void VoPlanner::fill_penalties(const PlannerRobot& robot, const Vec2& target, const Vec2* slot_ahead) {
  const Vec2 p = robot.pose.position();
  const double c = std::cos(robot.pose.theta), sn = std::sin(robot.pose.theta);
  // Penalties: distance to the preferred velocity and consistency with the target direction,
  // for every sample at once.
  const Vec2 to_target = target - p;
  const double target_dist = to_target.norm();
  const double speed_scale = 1.0 / std::max(drive_.v_max_mps, -drive_.v_min_mps);
  const double pvx = extra_.chord_vx[0], pvy = extra_.chord_vy[0], pref_speed = extra_.chord_speed[0];
  // The target direction in the robot frame; with the robot on its target the terms that use
  // it drop out (weight 0: a term that is 0 leaves the sum's bits as they were).
  const Vec2 local = target_dist > 1e-9 ? Vec2(rotate(to_target / target_dist, c, -sn)) : Vec2::Zero();
  const double weight_heading = target_dist > 1e-9 ? params_.weight_heading : 0.0;
  const double weight_keep_right = target_dist > 1e-9 ? params_.weight_keep_right : 0.0;
  // One pass over the samples, the terms summed in this order:
  // - the distance of the chord velocity from the preferred one;
  // - heading: how far the sample's direction turns from the target direction;
  // - keep right: a sample that drives left of the target direction pays for it, so that an
  //   avoiding robot passes others on their left and robots that meet head on pick mirrored
  //   sides instead of dancing;
  // - going round rather than slowing: a sample slower than the preferred command pays for the
  //   speed it loses, so that a robot does not slow down just to push a conflict beyond the
  //   horizon (the truncated cone's way into a standstill).
  // (The terms of samples given as five arrays, written into `into`: chord velocity x and y,
  // direction x and y, chord speed. The lattice's rows, the grid's samples and this call's two
  // pass their own arrays, so that every sample's penalty is the same arithmetic.)
  auto penalties = [&](auto&& chord_vx, auto&& chord_vy, auto&& dir_x, auto&& dir_y, auto&& chord_speed,
                       auto&& into) {
    into = (params_.weight_command * ((chord_vx - pvx).square() + (chord_vy - pvy).square()).sqrt()) * speed_scale +
           weight_heading * (0.5 * (1.0 - (dir_x * local.x() + dir_y * local.y()))) +
           weight_keep_right * (local.x() * dir_y - local.y() * dir_x).max(0.0) +
           (params_.weight_slowdown * speed_scale) * (pref_speed - chord_speed).max(0.0);
  };
  auto of_set = [&](const SampleSet& set, Eigen::Index from, auto&& into) {
    const Eigen::Index count = into.size();
    penalties(set.chord_vx.segment(from, count), set.chord_vy.segment(from, count), set.dir_x.segment(from, count),
              set.dir_y.segment(from, count), set.chord_speed.segment(from, count), into);
  };
  // With acceleration limits the lattice's samples come first, a row at a time: the same terms
  // on their column's unit motion times the row's v (vo_grid.cpp).
  const auto lattice = static_cast<Eigen::Index>(lattice_count_), cols = static_cast<Eigen::Index>(cols_);
  for (std::size_t r = 0; lattice > 0 && r < rows_; ++r) {
    const double v = rect_v_[r], speed = std::abs(v);
    const int d = v > 0.0 ? 0 : v < 0.0 ? 1 : 2;
    penalties(v * rect_cvx_.head(cols), v * rect_cvy_.head(cols), rect_dir_[d][0].head(cols),
              rect_dir_[d][1].head(cols), speed * rect_cs_.head(cols),
              penalty_.segment(static_cast<Eigen::Index>(r) * cols, cols));
  }
  const auto grid_size = static_cast<Eigen::Index>(grid_count_);
  of_set(grid(), lattice, penalty_.segment(lattice, grid_size - lattice));
  of_set(extra_, 0, penalty_.segment(grid_size, 2));
  // Formation-aware avoidance: the distance from where the sample is at slot_lookahead_s to
  // where the slot will be then, in units of the farthest the robot drives in that time.
  if (slot_ahead != nullptr && params_.weight_slot > 0.0) {
    const Vec2 slot = rotate(*slot_ahead - p, c, -sn);  // robot frame
    const double reach_scale = speed_scale / params_.slot_lookahead_s;
    auto slot_term = [&](auto&& ahead_x, auto&& ahead_y, auto&& into) {
      into += (params_.weight_slot * reach_scale) * ((ahead_x - slot.x()).square() + (ahead_y - slot.y()).square()).sqrt();
    };
    auto slot_of_set = [&](const SampleSet& set, Eigen::Index from, auto&& into) {
      const Eigen::Index count = into.size();
      slot_term(set.ahead_x.segment(from, count), set.ahead_y.segment(from, count), into);
    };
    for (std::size_t r = 0; lattice > 0 && r < rows_; ++r) {
      const double v = rect_v_[r];
      slot_term(v * rect_ahx_.head(cols), v * rect_ahy_.head(cols),
                penalty_.segment(static_cast<Eigen::Index>(r) * cols, cols));
    }
    slot_of_set(grid(), lattice, penalty_.segment(lattice, grid_size - lattice));
    slot_of_set(extra_, 0, penalty_.segment(grid_size, 2));
  }
}

void VoPlanner::order_by_penalty() {
  // Best-first over the rest: the first admissible sample in penalty order is the optimum.
  // The samples are scattered into buckets by penalty (monotone, so bucket order never
  // contradicts penalty order), each bucket's in index order; first_admissible() goes through
  // them bucket by bucket and never sorts one.
  // The range over every sample (the preferred and unusable ones too: only monotony matters).
  // The preferred and unusable samples go to one more bucket, past the last, that the search
  // never reaches: the passes below then have no branch.
  // (With acceleration limits this call's samples are fewer than the arrays hold.)
  const auto n = static_cast<Eigen::Index>(sample_count_);
  const double lo = penalty_.head(n).minCoeff(), hi = penalty_.head(n).maxCoeff();
  const int buckets = bucket_count_;
  const double scale = hi > lo ? static_cast<double>(buckets) / (hi - lo) : 0.0;
  // (Raw pointers: the passes over every sample are a large share of a call that avoids.)
  bucket_of_.head(n) = ((penalty_.head(n) - lo) * scale).min(static_cast<double>(buckets - 1)).cast<int>();
  int* bucket_of = bucket_of_.data();
  int* start = bucket_start_.data();
  std::fill(bucket_start_.begin(), bucket_start_.end(), 0);
  const char* grid_usable = grid().usable.data();
  for (std::size_t i = 0; i < grid_count_; ++i) {
    const int b = grid_usable[i] != 0 ? bucket_of[i] : buckets;
    bucket_of[i] = b;
    ++start[b + 1];
  }
  bucket_of[pref_index()] = buckets;
  if (extra_.usable[align_index() - grid_count_] == 0) bucket_of[align_index()] = buckets;
  ++start[buckets + 1];
  ++start[bucket_of[align_index()] + 1];
  for (std::size_t b = 0; b + 1 < bucket_start_.size(); ++b) start[b + 1] += start[b];
  order_.assign(bucket_start_.begin(), bucket_start_.end() - 1);  // fill positions (scratch)
  int* fill = order_.data();
  int* items = bucket_items_.data();
  for (std::size_t i = 0; i < sample_count_; ++i) items[fill[bucket_of[i]]++] = static_cast<int>(i);
  order_.clear();
}

std::size_t VoPlanner::first_admissible(const Pose2& pose, int& samples_evaluated) {
  // A robot whose last search tested many samples (or found none admissible: it tested all)
  // is likely to again: for it the nearest disc's cone first rules out its samples for the
  // whole grid at once (cone_filter), and the search skips those without a test. The answer
  // and samples_evaluated stay the search's. (On the dense Circle, n = 100, thresholds from 30
  // to 403 samples of the default grid's 403 cost the same within 1 %, 4 % less than none.)
  constexpr int filter_from = 100;
  const bool filtered = !near_moving_.empty() && last_evaluated_ >= filter_from;
  if (filtered) cone_filter(0);
  // Bucket after bucket: the first admissible sample in penalty order is the best admissible
  // one of the first bucket that holds any. Most buckets hold a few samples: those are tested
  // in the order they lie in, none that could not beat the best admissible one found in it so
  // far, and never sorted (a call that finds nothing admissible goes through every bucket; the
  // fallback sorts the few samples it needs in order). A bucket of many (penalties crowded
  // together) is sorted first and searched in order, so that it is not tested through.
  // samples_evaluated counts as a search in penalty order would: every sample before the
  // answer, and the answer.
  constexpr int sorted_from = 17;
  const vo_internal::PenaltyOrder before{penalty_.data()};
  int* items = bucket_items_.data();
  const double* hit = hit_.data();
  const auto grid_count = static_cast<int>(grid_count_);
  auto passes = [&](int index) {
    return !(filtered && index < grid_count && hit[index] != 0.0) && admissible(static_cast<std::size_t>(index), pose);
  };
  for (int b = 0; b < bucket_count_; ++b) {
    const int lo = bucket_start_[static_cast<std::size_t>(b)], hi = bucket_start_[static_cast<std::size_t>(b) + 1];
    int best = -1, rank = 0;
    if (hi - lo >= sorted_from) {
      std::sort(items + lo, items + hi, before);
      for (int p = lo; p < hi && best < 0; ++p) {
        if (passes(items[p])) best = items[p], rank = p - lo;
      }
    } else {
      for (int p = lo; p < hi; ++p) {
        if ((best < 0 || before(items[p], best)) && passes(items[p])) best = items[p];
      }
      for (int p = lo; best >= 0 && p < hi; ++p) rank += before(items[p], best) ? 1 : 0;
    }
    if (best >= 0) {
      samples_evaluated += rank + 1;
      return static_cast<std::size_t>(best);
    }
    samples_evaluated += hi - lo;
    order_.insert(order_.end(), items + lo, items + hi);
  }
  return no_sample;
}

}  // namespace vofleet
