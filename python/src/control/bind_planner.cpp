// Binding of vo_planner.hpp: the sampling Velocity Obstacle planner in (v, w).
#include <optional>
#include <vector>

#include "bind_common.hpp"
#include "vofleet/vo_planner.hpp"

namespace vofleet_py {

using namespace vofleet;

void init_planner(py::module_& m) {
  py::enum_<Reciprocity>(m, "Reciprocity",
                         "How the planner treats other robots (discs flagged reciprocating); "
                         "humans are always plain velocity obstacles.")
      .value("vo", Reciprocity::vo, "They do not react: the velocity obstacle (eq 12)")
      .value("rvo", Reciprocity::rvo, "Each takes half of the avoidance: apex at (v_A + v_B) / 2")
      .value("hrvo", Reciprocity::hrvo,
             "Hybrid (Snape et al. 2011): the RVO on the side already passed on, the VO on the other");

  const VoParams vo0{};
  py::class_<VoParams> vo(m, "VoParams", "Every knob of the VO planner, with its unit and default.");
  vo.def(py::init([](double horizon_s, double static_horizon_s, double safety_margin_m,
                     int linear_samples, int angular_samples, double weight_command,
                     double weight_heading, int arc_segments, bool arc_inflation,
                     double neighbour_range_m, double weight_keep_right, double weight_slowdown,
                     bool passive_safety, Reciprocity reciprocity, double weight_slot,
                     double slot_lookahead_s, double position_sigma_m, double velocity_sigma_mps,
                     double uncertainty_k, bool neighbours_may_stop) {
           VoParams p;
           p.horizon_s = horizon_s;
           p.static_horizon_s = static_horizon_s;
           p.safety_margin_m = safety_margin_m;
           p.linear_samples = linear_samples;
           p.angular_samples = angular_samples;
           p.weight_command = weight_command;
           p.weight_heading = weight_heading;
           p.arc_segments = arc_segments;
           p.arc_inflation = arc_inflation;
           p.neighbour_range_m = neighbour_range_m;
           p.weight_keep_right = weight_keep_right;
           p.weight_slowdown = weight_slowdown;
           p.passive_safety = passive_safety;
           p.reciprocity = reciprocity;
           p.weight_slot = weight_slot;
           p.slot_lookahead_s = slot_lookahead_s;
           p.position_sigma_m = position_sigma_m;
           p.velocity_sigma_mps = velocity_sigma_mps;
           p.uncertainty_k = uncertainty_k;
           p.neighbours_may_stop = neighbours_may_stop;
           return p;
         }),
         py::arg("horizon_s") = vo0.horizon_s, py::arg("static_horizon_s") = vo0.static_horizon_s,
         py::arg("safety_margin_m") = vo0.safety_margin_m,
         py::arg("linear_samples") = vo0.linear_samples,
         py::arg("angular_samples") = vo0.angular_samples,
         py::arg("weight_command") = vo0.weight_command,
         py::arg("weight_heading") = vo0.weight_heading,
         py::arg("arc_segments") = vo0.arc_segments,
         py::arg("arc_inflation") = vo0.arc_inflation,
         py::arg("neighbour_range_m") = vo0.neighbour_range_m,
         py::arg("weight_keep_right") = vo0.weight_keep_right,
         py::arg("weight_slowdown") = vo0.weight_slowdown,
         py::arg("passive_safety") = vo0.passive_safety,
         py::arg("reciprocity") = vo0.reciprocity, py::arg("weight_slot") = vo0.weight_slot,
         py::arg("slot_lookahead_s") = vo0.slot_lookahead_s,
         py::arg("position_sigma_m") = vo0.position_sigma_m,
         py::arg("velocity_sigma_mps") = vo0.velocity_sigma_mps,
         py::arg("uncertainty_k") = vo0.uncertainty_k,
         py::arg("neighbours_may_stop") = vo0.neighbours_may_stop)
      .def_readwrite("horizon_s", &VoParams::horizon_s,
                     "tau: cones of moving discs are truncated at this time (s); > 0")
      .def_readwrite("static_horizon_s", &VoParams::static_horizon_s,
                     "Truncation time for static obstacles (s); > 0")
      .def_readwrite("safety_margin_m", &VoParams::safety_margin_m,
                     "Added to the sum of radii of the robot and each obstacle (m); >= 0")
      .def_readwrite("linear_samples", &VoParams::linear_samples,
                     "Values of v sampled from v_min to v_max (or across the dynamic window); >= 2")
      .def_readwrite("angular_samples", &VoParams::angular_samples,
                     "Values of w sampled from -w_max to w_max; >= 2")
      .def_readwrite("weight_command", &VoParams::weight_command,
                     "Weight of |(dv / v_span, dw / w_span)| in the penalty; >= 0")
      .def_readwrite("weight_heading", &VoParams::weight_heading,
                     "Weight of (1 - cos e) / 2, e the angle between a sample's chord and the "
                     "target direction; >= 0")
      .def_readwrite("arc_segments", &VoParams::arc_segments,
                     "A sample's arc is checked as this many chords in sequence (1 = the classic "
                     "VO of one chord over the horizon); >= 1, <= 16")
      .def_readwrite("arc_inflation", &VoParams::arc_inflation,
                     "Inflate each piece's cone by the largest distance between its sub-arc and "
                     "the chord point, so an admissible rollout keeps the margin")
      .def_readwrite("neighbour_range_m", &VoParams::neighbour_range_m,
                     "Obstacles farther than this are ignored (m); > 0")
      .def_readwrite("weight_keep_right", &VoParams::weight_keep_right,
                     "Weight of max(0, sin e): a sample driving left of the target direction pays, "
                     "so robots meeting head on pass left to left; >= 0")
      .def_readwrite("weight_slowdown", &VoParams::weight_slowdown,
                     "Weight of max(0, |u_pref| - |u|) / v_max: going round beats creeping to a "
                     "standstill; >= 0")
      .def_readwrite("passive_safety", &VoParams::passive_safety,
                     "When the no-admissible fallback's sample touches (no margin) sooner than the "
                     "robot can stop, command the stop (status braking): at rest when contact comes")
      .def_readwrite("neighbours_may_stop", &VoParams::neighbours_may_stop,
                     "A command must also keep out of contact during the control period with every "
                     "moving disc held where it is now, as if it stopped at once")
      .def_readwrite("reciprocity", &VoParams::reciprocity,
                     "How other robots (discs flagged reciprocating) are avoided: vo, rvo or hrvo; "
                     "humans are always plain velocity obstacles")
      .def_readwrite("weight_slot", &VoParams::weight_slot,
                     "Weight of |x(slot_lookahead_s) - slot| / (v_max * slot_lookahead_s): of the "
                     "avoiding samples a follower prefers those that stay near its slot; >= 0, 0 = off")
      .def_readwrite("slot_lookahead_s", &VoParams::slot_lookahead_s,
                     "Look-ahead time of the slot term (s); > 0, <= horizon_s")
      .def_readwrite("position_sigma_m", &VoParams::position_sigma_m,
                     "Told sigma of each coordinate of a moving disc's perceived position (m); >= 0")
      .def_readwrite("velocity_sigma_mps", &VoParams::velocity_sigma_mps,
                     "Told sigma of each coordinate of its perceived velocity (m/s); >= 0")
      .def_readwrite("uncertainty_k", &VoParams::uncertainty_k,
                     "Every moving disc's margin grows by k (position_sigma_m + velocity_sigma_mps "
                     "horizon_s / 2); >= 0")
      .def("uncertainty_inflation_m", &VoParams::uncertainty_inflation_m,
           "k * (position_sigma_m + velocity_sigma_mps * horizon_s / 2) (m).")
      .def("validate", &VoParams::validate, py::arg("prefix") = "vo",
           "Raises ConfigError naming `prefix.field` when a value is out of range.")
      .def("grid_samples", &VoParams::grid_samples, "linear_samples * angular_samples.");
  add_struct_protocols(vo, {"horizon_s", "static_horizon_s", "safety_margin_m", "linear_samples",
                            "angular_samples", "weight_command", "weight_heading",
                            "arc_segments", "arc_inflation", "neighbour_range_m",
                            "weight_keep_right", "weight_slowdown", "passive_safety",
                            "reciprocity", "weight_slot", "slot_lookahead_s", "position_sigma_m",
                            "velocity_sigma_mps", "uncertainty_k", "neighbours_may_stop"});

  const MovingDisc disc0{};
  py::class_<MovingDisc> disc(m, "MovingDisc",
                              "A disc moving at constant velocity over the horizon: another robot "
                              "or a human.");
  disc.def(py::init([](const Vec2& position, const Vec2& velocity, double radius_m, int id,
                       bool reciprocating) {
             MovingDisc d;
             d.position = position;
             d.velocity = velocity;
             d.radius_m = radius_m;
             d.id = id;
             d.reciprocating = reciprocating;
             return d;
           }),
           py::arg("position") = disc0.position, py::arg("velocity") = disc0.velocity,
           py::arg("radius_m") = disc0.radius_m, py::arg("id") = disc0.id,
           py::arg("reciprocating") = disc0.reciprocating)
      .def_readwrite("position", &MovingDisc::position, "m")
      .def_readwrite("velocity", &MovingDisc::velocity, "m/s")
      .def_readwrite("radius_m", &MovingDisc::radius_m, "m; > 0")
      .def_readwrite("id", &MovingDisc::id, "The caller's identity for it, stable across calls (-1: unknown)")
      .def_readwrite("reciprocating", &MovingDisc::reciprocating,
                     "Another robot running this planner (takes its share under rvo, hrvo); false "
                     "for humans");
  add_struct_protocols(disc, {"position", "velocity", "radius_m", "id", "reciprocating"});

  const PlannerRobot robot0{};
  py::class_<PlannerRobot> robot(m, "PlannerRobot", "What the planner knows of the robot it plans for.");
  robot
      .def(py::init([](const Pose2& pose, const Twist& current, double radius_m) {
             PlannerRobot r;
             r.pose = pose;
             r.current = current;
             r.radius_m = radius_m;
             return r;
           }),
           py::arg_v("pose", robot0.pose, "Pose2()"), py::arg_v("current", robot0.current, "Twist()"),
           py::arg("radius_m") = robot0.radius_m)
      .def_readwrite("pose", &PlannerRobot::pose)
      .def_readwrite("current", &PlannerRobot::current,
                     "The command being executed (for the dynamic window)")
      .def_readwrite("radius_m", &PlannerRobot::radius_m, "Footprint radius (m)");
  add_struct_protocols(robot, {"pose", "current", "radius_m"});

  py::enum_<PlanStatus>(m, "PlanStatus", "What the planner did with the preferred command.")
      .value("free", PlanStatus::free, "The preferred command is admissible and returned unchanged")
      .value("avoiding", PlanStatus::avoiding,
             "The preferred command is in a cone; the best admissible sample is returned")
      .value("no_admissible", PlanStatus::no_admissible,
             "Every sample is in a cone: the one with the longest time to collision")
      .value("invalid_input", PlanStatus::invalid_input,
             "Non-finite or negative input: the command is a stop")
      .value("braking", PlanStatus::braking,
             "The fallback's sample touches sooner than stopping takes: the stop (passive_safety)");

  const PlanResult result0{};
  py::class_<PlanResult> result(m, "PlanResult", "The output of VoPlanner.plan.");
  result
      .def(py::init([](const Twist& command, PlanStatus status, int samples_evaluated,
                       int obstacles_considered, double time_to_collision_s) {
             PlanResult r;
             r.command = command;
             r.status = status;
             r.samples_evaluated = samples_evaluated;
             r.obstacles_considered = obstacles_considered;
             r.time_to_collision_s = time_to_collision_s;
             return r;
           }),
           py::arg_v("command", result0.command, "Twist()"), py::arg("status") = result0.status,
           py::arg("samples_evaluated") = result0.samples_evaluated,
           py::arg("obstacles_considered") = result0.obstacles_considered,
           py::arg("time_to_collision_s") = result0.time_to_collision_s)
      .def_readwrite("command", &PlanResult::command, "The safe (v, w)")
      .def_readwrite("status", &PlanResult::status)
      .def_readwrite("samples_evaluated", &PlanResult::samples_evaluated,
                     "Samples whose cones were tested")
      .def_readwrite("obstacles_considered", &PlanResult::obstacles_considered,
                     "Moving discs and static obstacles within range")
      .def_readwrite("time_to_collision_s", &PlanResult::time_to_collision_s,
                     "With no_admissible and braking: the longest time to first contact with the "
                     "margins of any sample (s), capped at the horizon");
  add_struct_protocols(result, {"command", "status", "samples_evaluated", "obstacles_considered",
                                "time_to_collision_s"});

  m.def("in_truncated_cone", &in_truncated_cone, py::arg("rel_position"), py::arg("rel_velocity"),
        py::arg("radius_m"), py::arg("horizon_s"),
        "eq (12): true when p(t) = rel_position - rel_velocity * t, t in [0, horizon_s], comes "
        "within radius_m (m) of the origin. When already overlapping, true when closing in.");

  m.def("reciprocal_apex", &reciprocal_apex, py::arg("reciprocity"), py::arg("rel_position"),
        py::arg("own_velocity"), py::arg("other_velocity"), py::arg("radius_m"),
        "The apex (m/s) of a reciprocating disc's cone: other_velocity for vo, the mean of both "
        "velocities for rvo, the hybrid apex of Snape et al. (2011) for hrvo.");

  py::class_<VoCone> cone(m, "VoCone",
                          "The shape of a truncated velocity obstacle in velocity space (m/s), "
                          "for drawing: apex at the obstacle's velocity, legs tangent to the cap "
                          "(radius r / tau, centred at v_B + p / tau).");
  cone.def(py::init<>())
      .def_readwrite("apex", &VoCone::apex)
      .def_readwrite("left", &VoCone::left, "Unit direction of the left leg")
      .def_readwrite("right", &VoCone::right, "Unit direction of the right leg")
      .def_readwrite("cap_center", &VoCone::cap_center)
      .def_readwrite("cap_radius", &VoCone::cap_radius)
      .def_readwrite("overlapping", &VoCone::overlapping,
                     "The discs overlap already: the legs are meaningless");
  add_struct_protocols(cone, {"apex", "left", "right", "cap_center", "cap_radius", "overlapping"});
  m.def("truncated_cone", &truncated_cone, py::arg("rel_position"), py::arg("obstacle_velocity"),
        py::arg("radius_m"), py::arg("horizon_s"),
        "The truncated VO of a disc at rel_position (m) moving at obstacle_velocity (m/s), "
        "combined radius radius_m (m), horizon horizon_s (s), for drawing.");

  py::class_<VoPlanner>(m, "VoPlanner",
                        "Samples (v, w), rejects those in a truncated velocity obstacle (eq 12) "
                        "of any moving disc or static obstacle, and returns the admissible sample "
                        "of least penalty.")
      .def(py::init<VoParams, DiffDriveParams>(),
           py::arg_v("params", VoParams{}, "VoParams()"),
           py::arg_v("drive", DiffDriveParams{}, "DiffDriveParams()"),
           "Raises ConfigError when a parameter is out of range.")
      .def(
          "plan",
          [](VoPlanner& planner, const PlannerRobot& self, const Twist& preferred, const Vec2& target,
             const std::vector<MovingDisc>& moving, const std::vector<StaticObstacle>& statics, double dt_s,
             const std::optional<Vec2>& slot_ahead) {
            return planner.plan(self, preferred, target, moving, statics, dt_s,
                                slot_ahead ? &*slot_ahead : nullptr);
          },
          py::arg("robot"), py::arg("preferred"), py::arg("target"),
          py::arg_v("moving", std::vector<MovingDisc>{}, "[]"),
          py::arg_v("statics", std::vector<StaticObstacle>{}, "[]"), py::arg("dt_s") = 0.1,
          py::arg("slot_ahead") = py::none(),
          "The safe command for `robot` given its preferred command, the point it heads for "
          "(`target`, m), moving discs and static obstacles; dt_s (s) is the control period "
          "(for the dynamic window). `slot_ahead` (m): where the robot's slot will be "
          "slot_lookahead_s from now, for the slot term (None: no slot term).")
      .def_property_readonly("params", [](const VoPlanner& p) { return p.params(); })
      .def_property_readonly("drive", [](const VoPlanner& p) { return p.drive(); })
      .def("__repr__", [](const py::object& self) {
        return "VoPlanner(params=" + std::string(py::repr(self.attr("params"))) +
               ", drive=" + std::string(py::repr(self.attr("drive"))) + ")";
      });
}

}  // namespace vofleet_py
