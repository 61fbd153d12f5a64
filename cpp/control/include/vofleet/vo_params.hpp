// The parameters of the VO planner (vo_planner.hpp): every knob, with its unit, default and
// range, declared once in the field table (fields.hpp).
#pragma once

#include <string>

#include "vofleet/fields.hpp"

namespace vofleet {

/// How the planner treats the moving discs flagged `MovingDisc::reciprocating` (other robots
/// that run this planner too). Discs without the flag (humans) are always plain velocity
/// obstacles: they are not assumed to react.
enum class Reciprocity {
  vo,    ///< they do not react either: the velocity obstacle of eq (12)
  rvo,   ///< each takes half of the avoidance: the reciprocal velocity obstacle (van den Berg
         ///< et al. 2008), the cone's apex at (v_A + v_B) / 2
  hrvo,  ///< the hybrid reciprocal velocity obstacle (Snape et al. 2011): the RVO on the side
         ///< the robot already passes on, the VO on the other, so that both pick the same side
};
const char* to_string(Reciprocity reciprocity);

/// Every knob of the planner, with its unit and default.
struct VoParams {
  /// tau: the velocity obstacles of moving discs are truncated at this time (s); > 0. Longer
  /// sees conflicts sooner but blocks more of a crowd: on the bench's scene families 2.25 s
  /// brought more robots home in time than 2.5 or 3 s and within 3 % of 1.5 or 2 s, without a
  /// contact (with 1.5 s robots touched in the Circle and the crowd; with 2 s a Circle of 30 in
  /// perfect symmetry took 10x its free flight); README, "The horizon".
  double horizon_s = 2.25;
  /// Truncation time for static obstacles (s); > 0. A robot that can stop at once needs
  /// only to see as far as it can drive in this time.
  double static_horizon_s = 2.0;
  /// Added to the sum of radii of the robot and each obstacle (m); >= 0.
  double safety_margin_m = 0.1;
  /// Grid of samples: linear_samples values of v from v_min to v_max times angular_samples
  /// values of w from -w_max to w_max; with acceleration limits, the commands within the
  /// dynamic window of a lattice whose steps are the window's width / (samples - 1) (at most
  /// as many: vo_planner.hpp). Both >= 2. The preferred command, the stop command and a turn
  /// on the spot towards the target are always evaluated too.
  int linear_samples = 11;
  int angular_samples = 21;
  /// Penalty = weight_command * |u - u_pref| / v_max + weight_heading * (1 - cos e) / 2
  ///         + weight_keep_right * max(0, sin e) + weight_slowdown * max(0, |u_pref| - |u|) / v_max,
  /// where u is the velocity a sample produces over the horizon (its chord divided by the
  /// horizon), u_pref that of the preferred command, and e the angle (positive to the left)
  /// from the direction to the target to the direction the sample drives over the horizon.
  /// The penalty only orders the samples: it never makes one admissible. All weights >= 0.
  double weight_command = 1.0;
  double weight_heading = 0.5;
  /// Keep right: samples that drive left of the target direction pay this much per unit of
  /// sin e, so that robots meeting head on pass each other on the same side (left to left)
  /// instead of mirroring each other's dodges.
  double weight_keep_right = 0.3;
  /// Go round rather than slow down: samples slower than the preferred command pay this much
  /// per unit of (normalised) speed lost. Without it, slowing until the conflict lies beyond
  /// the horizon is always cheapest, and robots that meet in a crowd creep to a standstill.
  double weight_slowdown = 1.0;
  /// A sample's arc is checked as `arc_segments` chords in sequence, each a straight piece of
  /// the relative motion (1 = the classic VO of the chord over the whole horizon); >= 1, <= 16.
  int arc_segments = 3;
  /// A chord is not its arc: with this on, each piece's cone is inflated by the largest
  /// distance between the sub-arc and the chord point moving with it (m), so that an admissible
  /// command's actual rollout keeps the sum of radii plus the margin.
  bool arc_inflation = true;
  /// Obstacles farther than this from the robot are ignored (m); > 0.
  double neighbour_range_m = 10.0;
  /// Passive safety: when no sample is admissible and the one the fallback picks (it stays
  /// clear of the margins longest) would touch (the sum of radii, without the margin) sooner
  /// than the robot can stop (one control period, plus |v| / accel_max_mps2 under an
  /// acceleration limit), the command is the stop (the slowest command within reach), so that
  /// a contact the robot cannot avoid finds it at rest: it cannot outrun someone who walks into
  /// it faster than it drives, but it must not drive into anyone. It also stops when, within the
  /// period, that sample would come within contact of anywhere a disc can reach moving on at its
  /// current speed in any direction, or, for another robot (`reciprocating`), would take more
  /// than half of the gap to it along the line between them: a robot pressed like this one may
  /// pick a fallback towards it in the same period, and two halves never meet. Off: it drives the fallback's sample (status
  /// no_admissible) in every case.
  bool passive_safety = true;
  /// Neighbours may stop: a command must also keep out of contact (the sum of radii, without
  /// the margin) during the coming control period with every moving disc held where it is now,
  /// as if it stopped at once (and, when already closer than that, get no closer). The cones
  /// assume each disc keeps its velocity; a robot ahead that brakes (passive safety) or a
  /// person who stops breaks that promise for one period before the robot sees it, and a robot
  /// that followed it closely would run into it. Off: the cones alone.
  bool neighbours_may_stop = true;
  /// How other robots (discs flagged `reciprocating`) are avoided: vo (default: they are
  /// obstacles that keep their velocity), rvo or hrvo (they take their share of the
  /// avoidance). Humans and discs without the flag stay plain velocity obstacles in every
  /// mode. One of vo, rvo, hrvo.
  Reciprocity reciprocity = Reciprocity::vo;
  /// Formation-aware avoidance (followers): when the planner is given where the follower's slot
  /// will be `slot_lookahead_s` from now (`plan`'s `slot_ahead`), every sample also pays
  ///   weight_slot * |x(slot_lookahead_s) - s| / (v_max * slot_lookahead_s),
  /// x(t) the position the sample's arc reaches at time t and s the predicted slot: the
  /// distance between the two in units of the farthest the robot can drive in that time, so
  /// that weight_slot is dimensionless like the other weights. Of the samples that avoid, the
  /// one that stays nearer its slot is preferred; like every term it only orders the samples.
  /// >= 0; 0 (the default) turns it off.
  double weight_slot = 0.0;
  /// The look-ahead time of the slot term (s); > 0 and <= horizon_s.
  double slot_lookahead_s = 1.0;
  /// Sensing uncertainty the planner is told (SensingParams in sensing.hpp): the standard
  /// deviation of each coordinate of a moving disc's perceived position (m) and velocity (m/s),
  /// both >= 0, and the factor uncertainty_k (-) >= 0. Every moving disc's margin grows by
  /// uncertainty_inflation_m() = k * (position_sigma_m + velocity_sigma_mps * horizon_s / 2):
  /// the position error k sigmas out at the middle of the horizon, where the error of a disc
  /// extrapolated at a velocity off by sigma_v grows linearly from sigma_p (now) to
  /// sigma_p + sigma_v tau (at the horizon). It is one constant per call, not one per piece, so
  /// that it enters exactly like safety_margin_m: every piece's cone, the inside-the-margin
  /// rule and the time to contact with the margins, but not the contact (sum of radii) that
  /// passive safety brakes for. Static obstacles are not inflated (they are perceived exactly).
  /// The defaults (sigmas 0) inflate nothing.
  double position_sigma_m = 0.0;
  double velocity_sigma_mps = 0.0;
  double uncertainty_k = 2.0;

  static constexpr auto fields() {
    using P = VoParams;
    return std::make_tuple(
        field("horizon_s", &P::horizon_s, "s", Check::positive, "truncation time tau of the cones of moving discs"),
        field("static_horizon_s", &P::static_horizon_s, "s", Check::positive,
              "truncation time of the cones of static obstacles"),
        field("safety_margin_m", &P::safety_margin_m, "m", Check::non_negative,
              "added to the sum of radii of robot and obstacle")
            .with_file_limit(radius_file_limit_m),
        // linear_samples * angular_samples <= 1e6 is checked by validate().
        field("linear_samples", &P::linear_samples, "-", Check::at_least_2,
              "number of v values sampled across the window")
            .with_file_limit(200.0),
        field("angular_samples", &P::angular_samples, "-", Check::at_least_2,
              "number of w values sampled across the window")
            .with_file_limit(200.0),
        field("weight_command", &P::weight_command, "-", Check::non_negative,
              "penalty weight of the distance to the preferred (v, w)"),
        field("weight_heading", &P::weight_heading, "-", Check::non_negative,
              "penalty weight of the deviation from the target direction"),
        field("weight_keep_right", &P::weight_keep_right, "-", Check::non_negative,
              "penalty weight of driving left of the target direction (robots meeting head on pass left to "
              "left)"),
        field("weight_slowdown", &P::weight_slowdown, "-", Check::non_negative,
              "penalty weight of the speed lost against the preferred command (going round beats creeping to "
              "a standstill)"),
        field("arc_segments", &P::arc_segments, "-", Check::at_least_1,
              "straight pieces a sample's arc is checked as (1 = classic VO)")
            .with_max(16.0),
        field("arc_inflation", &P::arc_inflation, "-", Check::none,
              "inflate each piece's cone by its arc-to-chord deviation"),
        field("neighbour_range_m", &P::neighbour_range_m, "m", Check::positive,
              "obstacles farther than this are ignored"),
        field("passive_safety", &P::passive_safety, "-", Check::none,
              "stop when the no-admissible fallback would touch sooner than stopping takes"),
        field("neighbours_may_stop", &P::neighbours_may_stop, "-", Check::none,
              "a command must also keep out of contact during the control period with every moving disc "
              "held where it is now, as if it stopped at once (a robot braking ahead, a person stopping)"),
        field("reciprocity", &P::reciprocity, "-", Check::none,
              "other robots are avoided as velocity obstacles that do not react (vo), as reciprocal ones "
              "taking half of the avoidance (rvo), or as hybrid reciprocal ones (hrvo, Snape et al. 2011); "
              "humans are always vo"),
        field("weight_slot", &P::weight_slot, "-", Check::non_negative,
              "followers: penalty weight of the distance between where a sample is at slot_lookahead_s and "
              "where the slot will be then (predicted from the leader's (v, w)), per v_max * "
              "slot_lookahead_s metres; 0 = off"),
        // slot_lookahead_s <= horizon_s is checked by validate().
        field("slot_lookahead_s", &P::slot_lookahead_s, "s", Check::positive,
              "look-ahead time of weight_slot's term; <= horizon_s"),
        field("position_sigma_m", &P::position_sigma_m, "m", Check::non_negative,
              "sensing uncertainty the planner is told: sigma of each coordinate of a moving disc's "
              "perceived position (see `sensing`)"),
        field("velocity_sigma_mps", &P::velocity_sigma_mps, "m/s", Check::non_negative,
              "the same for its perceived velocity"),
        field("uncertainty_k", &P::uncertainty_k, "-", Check::non_negative,
              "every moving disc's margin grows by uncertainty_k * (position_sigma_m + velocity_sigma_mps * "
              "horizon_s / 2): k sigmas of the position error at the middle of the horizon; static "
              "obstacles are not inflated")
            .with_file_limit(100.0));
  }

  /// Throws ConfigError naming `prefix.field` when a value is out of range: the table's checks,
  /// then linear_samples * angular_samples <= 1e6, slot_lookahead_s <= horizon_s and a known
  /// reciprocity.
  void validate(const std::string& prefix = "vo") const;
  int grid_samples() const { return linear_samples * angular_samples; }
  /// k * (position_sigma_m + velocity_sigma_mps * horizon_s / 2) (m): see position_sigma_m.
  double uncertainty_inflation_m() const {
    return uncertainty_k * (position_sigma_m + velocity_sigma_mps * horizon_s / 2.0);
  }
};

}  // namespace vofleet
