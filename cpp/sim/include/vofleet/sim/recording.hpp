// What a simulation records of a run: the time series of its robots, humans and formations,
// and the formations' shape changes.
#pragma once

#include <cstddef>
#include <vector>

#include "vofleet/types.hpp"

namespace vofleet {

/// Time series of one robot, one entry per recorded instant (t = 0 and after each step).
/// v, w, preferred and status at index k belong to the step that ended at t[k]; at t = 0
/// they are zero.
struct RobotSeries {
  std::vector<double> x, y, theta;          ///< m, m, rad
  std::vector<double> v, w;                 ///< executed command, m/s and rad/s
  std::vector<double> v_preferred, w_preferred;
  std::vector<double> target_x, target_y;   ///< look-ahead point or slot (m)
  std::vector<double> formation_error;      ///< m, NaN for robots without a slot
  std::vector<int> status;                  ///< PlanStatus as int
  std::vector<int> samples_evaluated;
};

struct HumanSeries {
  std::vector<double> x, y;  ///< m
};

/// Time series of one formation (WorldConfig::formations), one entry per recorded instant.
/// The entry at index k is the shape chosen at the start of the step that ended at t[k] (at
/// t = 0 the first shape and a NaN width).
struct FormationSeries {
  std::vector<int> shape;                 ///< index into FormationConfig::shapes
  std::vector<double> corridor_width_m;   ///< m, the corridor measured for that choice
};

struct Recording {
  std::vector<double> t;  ///< s
  std::vector<RobotSeries> robots;
  std::vector<HumanSeries> humans;
  std::vector<FormationSeries> formations;
};

/// A formation changed its shape at the start of the step at time_s.
struct ReshapeEvent {
  double time_s = 0.0;
  std::size_t formation = 0;       ///< index into WorldConfig::formations
  int from_shape = 0, to_shape = 0;
  double corridor_width_m = 0.0;   ///< the corridor that decided it (m)
  /// Per follower (in FormationConfig::followers order): where it was and the world position
  /// of the slot it was given (m), and that slot's index in the new shape.
  std::vector<Vec2> from_positions, to_positions;
  std::vector<int> slots;
};

}  // namespace vofleet
