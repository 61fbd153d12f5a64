// Binding of human.hpp: the humans of a world, their models and the social force.
#include <string>
#include <utility>

#include "bind_common.hpp"
#include "vofleet/sim/human.hpp"

namespace vofleet_py {

using namespace vofleet;

void init_human(py::module_& m) {
  py::enum_<HumanModel>(m, "HumanModel", "How a human moves.")
      .value("constant", HumanModel::constant, "at `velocity` for ever, through everything")
      .value("waypoints", HumanModel::waypoints,
             "through `waypoints` at `speed_mps`, through everything")
      .value("social_force", HumanModel::social_force,
             "Helbing & Molnar's social force: heads for its waypoints, avoids others");

  const SocialForceParams s0{};
  py::class_<SocialForceParams> social(
      m, "SocialForceParams",
      "The social-force model of Helbing & Molnar (1995) with the circular repulsion of Helbing, "
      "Farkas & Vicsek (2000), per unit mass: dv/dt = (v0 e - v) / tau + sum A exp((r - d) / B) "
      "n w(phi) over humans and (when noticed) robots + sum A_o exp((r - d) / B_o) n over static "
      "obstacles, w(phi) = lambda + (1 - lambda)(1 + cos phi) / 2; semi-implicit Euler, |v| "
      "clamped to max_speed_mps.");
  social
      .def(py::init([](double relaxation_time_s, double max_speed_mps, double human_strength_mps2,
                       double human_range_m, double robot_strength_mps2, double robot_range_m,
                       double obstacle_strength_mps2, double obstacle_range_m, double anisotropy,
                       double interaction_range_m, double waypoint_tolerance_m) {
             SocialForceParams p;
             p.relaxation_time_s = relaxation_time_s;
             p.max_speed_mps = max_speed_mps;
             p.human_strength_mps2 = human_strength_mps2;
             p.human_range_m = human_range_m;
             p.robot_strength_mps2 = robot_strength_mps2;
             p.robot_range_m = robot_range_m;
             p.obstacle_strength_mps2 = obstacle_strength_mps2;
             p.obstacle_range_m = obstacle_range_m;
             p.anisotropy = anisotropy;
             p.interaction_range_m = interaction_range_m;
             p.waypoint_tolerance_m = waypoint_tolerance_m;
             return p;
           }),
           py::arg("relaxation_time_s") = s0.relaxation_time_s,
           py::arg("max_speed_mps") = s0.max_speed_mps,
           py::arg("human_strength_mps2") = s0.human_strength_mps2,
           py::arg("human_range_m") = s0.human_range_m,
           py::arg("robot_strength_mps2") = s0.robot_strength_mps2,
           py::arg("robot_range_m") = s0.robot_range_m,
           py::arg("obstacle_strength_mps2") = s0.obstacle_strength_mps2,
           py::arg("obstacle_range_m") = s0.obstacle_range_m,
           py::arg("anisotropy") = s0.anisotropy,
           py::arg("interaction_range_m") = s0.interaction_range_m,
           py::arg("waypoint_tolerance_m") = s0.waypoint_tolerance_m)
      .def_readwrite("relaxation_time_s", &SocialForceParams::relaxation_time_s,
                     "tau of the driving force (s); > 0 and >= the world's dt_s")
      .def_readwrite("max_speed_mps", &SocialForceParams::max_speed_mps,
                     "largest walking speed (m/s); > 0 and >= the desired speed")
      .def_readwrite("human_strength_mps2", &SocialForceParams::human_strength_mps2,
                     "A: another human's repulsion at contact (m/s^2); >= 0")
      .def_readwrite("human_range_m", &SocialForceParams::human_range_m,
                     "B: its decay length (m); > 0")
      .def_readwrite("robot_strength_mps2", &SocialForceParams::robot_strength_mps2,
                     "A_r: a robot's repulsion at contact (m/s^2), when noticed; >= 0")
      .def_readwrite("robot_range_m", &SocialForceParams::robot_range_m,
                     "B_r: its decay length (m); > 0")
      .def_readwrite("obstacle_strength_mps2", &SocialForceParams::obstacle_strength_mps2,
                     "A_o: a static obstacle's repulsion at contact (m/s^2); >= 0")
      .def_readwrite("obstacle_range_m", &SocialForceParams::obstacle_range_m,
                     "B_o: its decay length (m); > 0")
      .def_readwrite("anisotropy", &SocialForceParams::anisotropy,
                     "lambda: weight of a repulsion from behind, in [0, 1]")
      .def_readwrite("interaction_range_m", &SocialForceParams::interaction_range_m,
                     "farther than this, surface to surface, nothing pushes (m); > 0")
      .def_readwrite("waypoint_tolerance_m", &SocialForceParams::waypoint_tolerance_m,
                     "an intermediate waypoint is passed within this distance (m); > 0")
      .def("validate", &SocialForceParams::validate, py::arg("prefix") = "social",
           "Raises ConfigError naming `prefix.field` when a value is out of range.");
  add_struct_protocols(social, {"relaxation_time_s", "max_speed_mps", "human_strength_mps2",
                                "human_range_m", "robot_strength_mps2", "robot_range_m",
                                "obstacle_strength_mps2", "obstacle_range_m", "anisotropy",
                                "interaction_range_m", "waypoint_tolerance_m"});

  const HumanConfig h0{};
  py::class_<HumanConfig> config(
      m, "HumanConfig",
      "A walking human, a disc, moving by its `model`: constant (at `velocity` for ever), "
      "waypoints (from `start` through `waypoints` at speed_mps, stopping at the last one or "
      "starting over when `loop`), or social_force (towards its waypoints at the desired speed "
      "speed_mps, or with the desired velocity `velocity` without waypoints, pushed away from "
      "other humans, static obstacles and, when notices_robots, robots; see SocialForceParams).");
  config
      .def(py::init([](std::string name, double radius_m, const Vec2& start, const Vec2& velocity,
                       const py::handle& waypoints, double speed_mps, bool loop, HumanModel model,
                       bool notices_robots, const SocialForceParams& social) {
             HumanConfig h;
             h.name = std::move(name);
             h.radius_m = radius_m;
             h.start = start;
             h.velocity = velocity;
             h.waypoints = points_from_python(waypoints, "HumanConfig.waypoints");
             h.speed_mps = speed_mps;
             h.loop = loop;
             h.model = model;
             h.notices_robots = notices_robots;
             h.social = social;
             return h;
           }),
           py::arg("name") = h0.name, py::arg("radius_m") = h0.radius_m,
           py::arg("start") = h0.start, py::arg("velocity") = h0.velocity,
           py::arg_v("waypoints", py::tuple(), "()"), py::arg("speed_mps") = h0.speed_mps,
           py::arg("loop") = h0.loop, py::arg("model") = h0.model,
           py::arg("notices_robots") = h0.notices_robots, py::arg("social") = h0.social)
      .def_readwrite("name", &HumanConfig::name)
      .def_readwrite("radius_m", &HumanConfig::radius_m, "m; > 0")
      .def_readwrite("start", &HumanConfig::start, "m")
      .def_readwrite("velocity", &HumanConfig::velocity,
                     "m/s: constant, or social_force without waypoints")
      .def_property(
          "waypoints", [](const HumanConfig& h) { return points_to_array(h.waypoints, false); },
          [](HumanConfig& h, const py::handle& points) {
            h.waypoints = points_from_python(points, "HumanConfig.waypoints");
          },
          "(N, 2) waypoints (m), a read-only copy; assign to change")
      .def_readwrite("speed_mps", &HumanConfig::speed_mps,
                     "m/s; >= 0: waypoints, or the social-force desired speed")
      .def_readwrite("loop", &HumanConfig::loop)
      .def_readwrite("model", &HumanConfig::model)
      .def_readwrite("notices_robots", &HumanConfig::notices_robots,
                     "social_force: robots push this human away too")
      .def_readwrite("social", &HumanConfig::social, "SocialForceParams, used by social_force")
      .def("validate", &HumanConfig::validate, py::arg("prefix") = "human",
           "Raises ConfigError naming `prefix.field` when a value is out of range.");
  add_struct_protocols(config, {"name", "radius_m", "start", "velocity", "waypoints", "speed_mps",
                                "loop", "model", "notices_robots", "social"});

  py::class_<Human>(m, "Human", "The state of a human as it walks.")
      .def(py::init<HumanConfig>(), py::arg("config"), "Raises ConfigError on a bad config.")
      .def("step", py::overload_cast<double>(&Human::step), py::arg("dt_s"),
           "Advances by dt_s (s) with nothing around.")
      .def_property_readonly("position", [](const Human& h) -> Vec2 { return h.position(); }, "m")
      .def_property_readonly("velocity", [](const Human& h) -> Vec2 { return h.velocity(); }, "m/s")
      .def_property_readonly("desired_velocity", &Human::desired_velocity,
                             "m/s: what it would walk at with nothing around")
      .def_property_readonly("next_waypoint", &Human::next_waypoint,
                             "index of the waypoint it walks to next")
      .def_property_readonly("config", [](const Human& h) { return h.config(); })
      .def_property_readonly("radius_m", &Human::radius_m, "m")
      .def("__repr__", [](const py::object& self) {
        return "Human(name=" + std::string(py::repr(self.attr("config").attr("name"))) +
               ", position=" + std::string(py::repr(self.attr("position"))) +
               ", velocity=" + std::string(py::repr(self.attr("velocity"))) + ")";
      });
}

}  // namespace vofleet_py
