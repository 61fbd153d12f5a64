// The simulation's Perceiver (perceiver.hpp): the discs of every robot and human indexed where
// the robots perceive them (the latency's ring), and each robot's nearest ones with its noise.
#include "perceiver.hpp"

#include <algorithm>

namespace vofleet::detail {

Perceiver::Perceiver(const WorldConfig& config)
    : config_(config), robot_count_(config.robots.size()), human_count_(config.humans.size()) {
  latency_ = config.sensing.latency_steps(config.dt_s);
  const std::size_t discs = human_count_ + robot_count_;
  ids_.resize(discs);
  for (std::size_t id = 0; id < discs; ++id) {
    ids_[neighbour_position(id, robot_count_, human_count_)] = static_cast<int>(id);
  }
  if (latency_ > 0) {
    history_centers_.assign((latency_ + 1) * discs, Vec2::Zero());
    history_velocities_.assign((latency_ + 1) * discs, Vec2::Zero());
  }
  if (config.sensing.noisy()) {
    noise_.reserve(robot_count_);
    for (std::size_t i = 0; i < robot_count_; ++i) noise_.emplace_back(config.sensing.seed, i);
  }
  perceived_.resize(robot_count_);
  for (std::vector<MovingDisc>& p : perceived_) p.reserve(static_cast<std::size_t>(config.max_neighbours));
}

void Perceiver::index(const std::vector<RobotState>& robots, const std::vector<Human>& humans,
                      std::size_t steps) {
  const std::size_t count = human_count_ + robot_count_;
  centers_.resize(count);
  radii_.resize(count);
  velocities_.resize(count);
  reciprocates_.resize(count);
  for (std::size_t h = 0; h < human_count_; ++h) {
    const std::size_t k = neighbour_position(robot_count_ + h, robot_count_, human_count_);
    centers_[k] = humans[h].position();
    radii_[k] = humans[h].radius_m();
    velocities_[k] = humans[h].velocity();
    reciprocates_[k] = 0;  // humans never reciprocate
  }
  for (std::size_t j = 0; j < robot_count_; ++j) {
    const std::size_t k = neighbour_position(j, robot_count_, human_count_);
    centers_[k] = robots[j].pose.position();
    radii_[k] = config_.robots[j].radius_m;
    velocities_[k] = velocity_vector(robots[j].pose, robots[j].command);
    // A robot that avoids runs the same planner: it takes its share under rvo and hrvo.
    reciprocates_[k] = config_.robots[j].avoidance ? 1 : 0;
  }
  seen_centers_ = centers_.data();
  seen_velocities_ = velocities_.data();
  if (latency_ > 0) {
    const std::size_t depth = latency_ + 1;
    std::copy(centers_.begin(), centers_.end(), history_centers_.begin() + (steps % depth) * count);
    std::copy(velocities_.begin(), velocities_.end(), history_velocities_.begin() + (steps % depth) * count);
    const std::size_t seen = steps >= latency_ ? (steps - latency_) % depth : 0;
    seen_centers_ = history_centers_.data() + seen * count;
    seen_velocities_ = history_velocities_.data() + seen * count;
  }
  index_.build(seen_centers_, radii_.data(), count);
}

const std::vector<MovingDisc>& Perceiver::gather(std::size_t i, const Vec2& position,
                                                 std::vector<Neighbour>& hits) {
  const double range = std::min(config_.robots[i].vo.neighbour_range_m, config_.sensing.range_m);
  index_.nearest(position, range, static_cast<std::size_t>(config_.max_neighbours),
                 neighbour_position(i, robot_count_, human_count_), hits);
  std::vector<MovingDisc>& neighbours = perceived_[i];
  neighbours.clear();
  for (const Neighbour& hit : hits) {
    neighbours.push_back({seen_centers_[hit.index], seen_velocities_[hit.index], radii_[hit.index],
                          ids_[hit.index], reciprocates_[hit.index] != 0});
  }
  if (!noise_.empty()) {
    for (MovingDisc& d : neighbours) noise_[i].perturb(d, config_.sensing);
  }
  return neighbours;
}

void Perceiver::clear() {
  for (std::vector<MovingDisc>& p : perceived_) p.clear();
}

}  // namespace vofleet::detail
