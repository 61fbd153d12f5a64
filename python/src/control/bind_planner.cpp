// Binding of vo_planner.hpp: the sampling Velocity Obstacle planner in (v, w).
#include <optional>
#include <vector>

#include "bind_common.hpp"
#include "bind_fields.hpp"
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

  py::class_<VoParams> vo(m, "VoParams", "Every knob of the VO planner, with its unit and default.");
  def_fields(vo);
  vo.def("uncertainty_inflation_m", &VoParams::uncertainty_inflation_m,
         "k * (position_sigma_m + velocity_sigma_mps * horizon_s / 2) (m).")
      .def("validate", &VoParams::validate, py::arg("prefix") = "vo",
           "Raises ConfigError naming `prefix.field` when a value is out of range.")
      .def("grid_samples", &VoParams::grid_samples, "linear_samples * angular_samples.");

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
                     "Another robot running this planner (takes its share under rvo, hrvo, and at most half "
                     "the gap within a control period in every mode); false for humans");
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
