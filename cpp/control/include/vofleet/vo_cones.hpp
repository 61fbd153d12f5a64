// The geometry of one truncated velocity obstacle (eq 12), exposed so that tests and tools can
// check commands independently of the planner, and draw the cones.
#pragma once

#include "vofleet/types.hpp"
#include "vofleet/vo_params.hpp"

namespace vofleet {

/// One velocity obstacle test, exposed so tests and tools can check commands independently
/// of the planner: true when the relative motion p(t) = rel_position - rel_velocity * t,
/// t in [0, horizon_s], comes within `radius_m` of the origin (the truncated cone of eq 12).
/// When the two already overlap, a velocity is inside when it brings them closer.
bool in_truncated_cone(const Vec2& rel_position, const Vec2& rel_velocity, double radius_m,
                       double horizon_s);

/// The shape of a truncated velocity obstacle in velocity space (m/s), for drawing: velocities
/// of the robot whose relative motion reaches the disc within the horizon. The apex sits at
/// the obstacle's velocity; the legs are tangent to the cap, the disc of radius r / tau centred
/// at v_B + p / tau. When the two already overlap the legs are meaningless (`overlapping`).
struct VoCone {
  Vec2 apex = Vec2::Zero();
  Vec2 left = Vec2::UnitX();   ///< unit direction of the left leg
  Vec2 right = Vec2::UnitX();  ///< unit direction of the right leg
  Vec2 cap_center = Vec2::Zero();
  double cap_radius = 0.0;
  bool overlapping = false;
};
VoCone truncated_cone(const Vec2& rel_position, const Vec2& obstacle_velocity, double radius_m,
                      double horizon_s);

/// The velocity (m/s) that a reciprocating disc is taken to move at, in place of its own, when
/// it is tested in the robot's frame of half-distances (see VoPlanner's reciprocal virtual disc):
/// (v_A + v_B) / 2 for rvo, the hybrid apex of Snape et al. (2011) for hrvo, v_B for vo.
/// `rel_position` is B - A (m), `radius_m` the sum of radii plus the margin. The hybrid apex is
/// the intersection of the RVO's leg on the side of the centre line where v_A lies with the
/// VO's opposite leg (v_A exactly on the centre line counts as right of it); when the two
/// overlap, or the legs are almost parallel (opening angle within 1e-6 of 90 degrees), it is the
/// RVO's apex. Exposed for tests and drawings.
Vec2 reciprocal_apex(Reciprocity reciprocity, const Vec2& rel_position, const Vec2& own_velocity,
                     const Vec2& other_velocity, double radius_m);

}  // namespace vofleet
