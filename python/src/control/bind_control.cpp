// Binding of pure_pursuit.hpp and formation.hpp: the leader's path tracking, formation slots
// and the followers' slot tracker.
#include <utility>
#include <vector>

#include "bind_common.hpp"
#include "bind_fields.hpp"
#include "vofleet/detour.hpp"
#include "vofleet/formation.hpp"
#include "vofleet/pure_pursuit.hpp"

namespace vofleet_py {

using namespace vofleet;

void init_control(py::module_& m) {
  // ---- Pure Pursuit ----
  py::class_<PurePursuitParams> pp_params(m, "PurePursuitParams", "Pure Pursuit (eq 3, 4).");
  def_fields(pp_params);
  pp_params
      .def("validate", &PurePursuitParams::validate, py::arg("prefix") = "pursuit",
           "Raises ConfigError naming `prefix.field` when a value is out of range.");

  const PursuitCommand pc0{};
  py::class_<PursuitCommand> pursuit_command(m, "PursuitCommand",
                                             "The output of one Pure Pursuit update.");
  pursuit_command
      .def(py::init([](const Twist& command, const Vec2& target, double distance_to_goal_m,
                       bool reached) {
             PursuitCommand c;
             c.command = command;
             c.target = target;
             c.distance_to_goal_m = distance_to_goal_m;
             c.reached = reached;
             return c;
           }),
           py::arg_v("command", pc0.command, "Twist()"), py::arg("target") = pc0.target,
           py::arg("distance_to_goal_m") = pc0.distance_to_goal_m,
           py::arg("reached") = pc0.reached)
      .def_readwrite("command", &PursuitCommand::command,
                     "Preferred (v, w), within the drive's limits")
      .def_readwrite("target", &PursuitCommand::target, "The look-ahead point (m)")
      .def_readwrite("distance_to_goal_m", &PursuitCommand::distance_to_goal_m,
                     "Straight-line distance to the last waypoint (m)")
      .def_readwrite("reached", &PursuitCommand::reached,
                     "The last waypoint is reached (latched)");
  add_struct_protocols(pursuit_command, {"command", "target", "distance_to_goal_m", "reached"});

  py::class_<PurePursuit>(m, "PurePursuit",
                          "Follows a polyline of waypoints; the look-ahead point moves "
                          "monotonically along it.")
      .def(py::init([](const py::handle& path, const PurePursuitParams& params) {
             return PurePursuit(points_from_python(path, "path"), params);
           }),
           py::arg("path"), py::arg_v("params", PurePursuitParams{}, "PurePursuitParams()"),
           "path: (N, 2) waypoints (m), at least one; raises ConfigError otherwise.")
      .def("update", &PurePursuit::update, py::arg("pose"), py::arg("drive"),
           "eq (3), (4): the preferred command towards the look-ahead point, clamped to the "
           "drive's limits; a stop once the goal is within goal_tolerance_m.")
      .def_property_readonly(
          "path", [](const PurePursuit& p) { return points_to_array(p.path(), false); },
          "(N, 2) waypoints (m), a read-only copy")
      .def_property_readonly("params", [](const PurePursuit& p) { return p.params(); })
      .def_property_readonly("reached", &PurePursuit::reached, "The goal is reached (latched)")
      .def_property_readonly("segment", &PurePursuit::segment,
                             "Index of the path segment the robot is projected on")
      .def("reset", &PurePursuit::reset)
      .def("__repr__", [](const PurePursuit& p) {
        return "PurePursuit(" + std::to_string(p.path().size()) + " waypoints, segment=" +
               std::to_string(p.segment()) + ", reached=" + (p.reached() ? "True" : "False") + ")";
      });

  m.def("steer_towards", &steer_towards, py::arg("pose"), py::arg("target"),
        py::arg("time_constant_s"), py::arg("drive"), py::arg("speed_distance_m") = -1.0,
        "The Pure Pursuit law towards a point: v = min(d / t, v_max), w = 2 v sin(alpha) / d, "
        "clamped; a target behind (|alpha| > pi/2) gives a turn on the spot towards it. When "
        "speed_distance_m >= 0 (m) it replaces d in v = min(d / t, v_max).");

  // ---- Detour round a blocking static obstacle ----
  py::class_<DetourParams> detour(m, "DetourParams",
                                  "Steering round a static obstacle that blocks the straight "
                                  "line to the target.");
  def_fields(detour);
  detour
      .def("validate", &DetourParams::validate, py::arg("prefix") = "detour",
           "Raises ConfigError naming `prefix.field` when a value is out of range.");

  const DetourDisc dd0{};
  py::class_<DetourDisc> detour_disc(m, "DetourDisc",
                                     "A standing robot or human to go round, with an id that "
                                     "stays the same from one call to the next.");
  detour_disc
      .def(py::init([](const Vec2& center, double radius_m, int id) {
             return DetourDisc{center, radius_m, id};
           }),
           py::arg("center") = dd0.center, py::arg("radius_m") = dd0.radius_m,
           py::arg("id") = dd0.id)
      .def_readwrite("center", &DetourDisc::center, "m")
      .def_readwrite("radius_m", &DetourDisc::radius_m)
      .def_readwrite("id", &DetourDisc::id);
  add_struct_protocols(detour_disc, {"center", "radius_m", "id"});

  const DetourState ds0{};
  py::class_<DetourState> detour_state(
      m, "DetourState",
      "Which side a robot passes the obstacle it is going round, kept between calls.");
  detour_state
      .def(py::init([](int obstacle, bool disc, int side) {
             DetourState s;
             s.obstacle = obstacle;
             s.disc = disc;
             s.side = side;
             return s;
           }),
           py::arg("obstacle") = ds0.obstacle, py::arg("disc") = ds0.disc,
           py::arg("side") = ds0.side)
      .def_readwrite("obstacle", &DetourState::obstacle,
                     "The static's index or the disc's id, -1 when not detouring")
      .def_readwrite("disc", &DetourState::disc, "`obstacle` names a disc")
      .def_readwrite("side", &DetourState::side,
                     "+1 passes with the obstacle on its right (goes left), -1 the other way");
  add_struct_protocols(detour_state, {"obstacle", "disc", "side"});

  m.def("detour_target",
        py::overload_cast<const Vec2&, const Vec2&, const std::vector<StaticObstacle>&,
                          const std::vector<DetourDisc>&, double, const DetourParams&, DetourState&>(
            &detour_target),
        py::arg("position"), py::arg("target"),
        py::arg("statics"), py::arg("discs"),
        py::arg("clearance_m"), py::arg("params"), py::arg("state"),
        "`target` when the segment from `position` to near it keeps clearance_m (m) from every "
        "standing disc ahead and every static obstacle (from one the robot is already closer to: "
        "gets no closer to it); else a point on the tangent round the nearest blocking one. "
        "Updates `state` in place. Never raises.");

  // ---- Formation ----
  const SlotOffset slot0{};
  py::class_<SlotOffset> slot(m, "SlotOffset",
                              "A slot's offset in the leader's frame (m): forward_m ahead, "
                              "left_m to the leader's left.");
  slot.def(py::init([](double forward_m, double left_m) {
             SlotOffset o;
             o.forward_m = forward_m;
             o.left_m = left_m;
             return o;
           }),
           py::arg("forward_m") = slot0.forward_m, py::arg("left_m") = slot0.left_m)
      .def_readwrite("forward_m", &SlotOffset::forward_m, "m")
      .def_readwrite("left_m", &SlotOffset::left_m, "m");
  add_struct_protocols(slot, {"forward_m", "left_m"});

  py::enum_<FormationSide>(m, "FormationSide",
                           "Which arm of the V a slot sits on, seen from the leader looking "
                           "forwards.")
      .value("left", FormationSide::left)
      .value("right", FormationSide::right);

  m.def("v_slot", &v_slot, py::arg("distance_m"), py::arg("angle_rad"), py::arg("side"),
        "eq (5), (6): the slot at distance_m (m) behind the leader, angle_rad (rad) off its "
        "heading, on `side`, as an offset in the leader's frame.");
  m.def("v_formation", &v_formation, py::arg("followers"), py::arg("distance_m"),
        py::arg("angle_rad"),
        "A V of `followers` slots: pairs alternate right, left, the k-th pair at k times "
        "distance_m.");
  m.def("slot_position", &slot_position, py::arg("leader"), py::arg("offset"),
        "The slot's world position (m): leader position + R(theta_L) * offset.");

  py::class_<SlotTrackerParams> tracker(m, "SlotTrackerParams", "The follower's slot tracker.");
  def_fields(tracker);
  tracker
      .def("validate", &SlotTrackerParams::validate, py::arg("prefix") = "tracker",
           "Raises ConfigError naming `prefix.field` when a value is out of range.");

  py::class_<LeaderSlowdownParams> slowdown(
      m, "LeaderSlowdownParams",
      "A leader slows down while its followers lag: its preferred (v, w) is scaled by "
      "s = max(min_speed_fraction, 1 / (1 + gain_per_m * max(0, e - dead_band_m))), e the largest "
      "formation error of its followers (m).");
  def_fields(slowdown);
  slowdown
      .def("validate", &LeaderSlowdownParams::validate, py::arg("prefix") = "leader_slowdown",
           "Raises ConfigError naming `prefix.field` when a value is out of range.");
  m.def("leader_speed_scale", &leader_speed_scale, py::arg("error_m"), py::arg("params"),
        "The leader's speed scale for the largest follower error `error_m` (m): 1 when NaN or "
        "the gain is 0, always in [min_speed_fraction, 1].");
  m.def(
      "followers_error",
      [](const std::vector<double>& errors_m) { return followers_error(errors_m.data(), errors_m.size()); },
      py::arg("errors_m"),
      "A leader's followers_error_m: the largest of its followers' formation errors (m) that are "
      "known (not NaN), NaN when none is; what the Simulation gives each leader every step.");

  const SlotCommand sc0{};
  py::class_<SlotCommand> slot_command(m, "SlotCommand", "The output of one slot-tracker update.");
  slot_command
      .def(py::init([](const Twist& command, double distance_m, double heading_error_rad) {
             SlotCommand c;
             c.command = command;
             c.distance_m = distance_m;
             c.heading_error_rad = heading_error_rad;
             return c;
           }),
           py::arg_v("command", sc0.command, "Twist()"), py::arg("distance_m") = sc0.distance_m,
           py::arg("heading_error_rad") = sc0.heading_error_rad)
      .def_readwrite("command", &SlotCommand::command, "Preferred (v, w), within the drive's limits")
      .def_readwrite("distance_m", &SlotCommand::distance_m,
                     "eq (9): l, the distance to the slot = formation error (m)")
      .def_readwrite("heading_error_rad", &SlotCommand::heading_error_rad,
                     "eq (11), corrected: alpha = wrap(theta_T - theta_F) (rad)");
  add_struct_protocols(slot_command, {"command", "distance_m", "heading_error_rad"});

  m.def("track_slot", &track_slot, py::arg("follower"), py::arg("slot"), py::arg("params"),
        py::arg("drive"),
        "eq (7)-(11): the preferred command of a follower at pose `follower` towards the slot "
        "position `slot` (m); a stop within arrival_tolerance_m.");
}

}  // namespace vofleet_py
