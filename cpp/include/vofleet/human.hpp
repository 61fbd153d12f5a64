// Humans: dynamic obstacles with their own motion model.
#pragma once

#include <string>
#include <vector>

#include "vofleet/types.hpp"

namespace vofleet {

/// A walking human, a disc. With no waypoints it walks at constant `velocity` for ever;
/// with waypoints it walks from `start` through them at `speed_mps`, and at the last one
/// stops (or starts over from the first when `loop`).
struct HumanConfig {
  std::string name;
  double radius_m = 0.3;                 ///< > 0
  Vec2 start = Vec2::Zero();             ///< m
  Vec2 velocity = Vec2::Zero();          ///< m/s, used when waypoints is empty
  std::vector<Vec2> waypoints;           ///< m
  double speed_mps = 0.0;                ///< >= 0, used with waypoints
  bool loop = false;

  void validate(const std::string& prefix = "human") const;
};

/// The state of a human as it walks.
class Human {
 public:
  explicit Human(HumanConfig config);
  /// Advances by dt_s; never throws.
  void step(double dt_s);
  const Vec2& position() const { return position_; }
  const Vec2& velocity() const { return velocity_; }
  const HumanConfig& config() const { return config_; }
  double radius_m() const { return config_.radius_m; }

 private:
  void aim();
  HumanConfig config_;
  Vec2 position_;
  Vec2 velocity_ = Vec2::Zero();
  std::size_t next_ = 0;
  bool stopped_ = false;
};

}  // namespace vofleet
