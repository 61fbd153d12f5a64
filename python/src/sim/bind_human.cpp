// Binding of human.hpp: the humans of a world, their models and the social force.
#include <string>
#include <utility>

#include "bind_common.hpp"
#include "bind_fields.hpp"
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

  py::class_<SocialForceParams> social_force(
      m, "SocialForceParams",
      "The social-force model of Helbing & Molnar (1995) with the circular repulsion of Helbing, "
      "Farkas & Vicsek (2000), per unit mass: dv/dt = (v0 e - v) / tau + sum A exp((r - d) / B) "
      "n w(phi) over humans and (when noticed) robots + sum A_o exp((r - d) / B_o) n over static "
      "obstacles, w(phi) = lambda + (1 - lambda)(1 + cos phi) / 2; semi-implicit Euler, |v| "
      "clamped to max_speed_mps.");
  def_fields(social_force);
  social_force
      .def("validate", &SocialForceParams::validate, py::arg("prefix") = "social",
           "Raises ConfigError naming `prefix.field` when a value is out of range.");

  py::class_<HumanConfig> config(
      m, "HumanConfig",
      "A walking human, a disc, moving by its `model`: constant (at `velocity` for ever), "
      "waypoints (from `start` through `waypoints` at speed_mps, stopping at the last one or "
      "starting over when `loop`), or social_force (towards its waypoints at the desired speed "
      "speed_mps, or with the desired velocity `velocity` without waypoints, pushed away from "
      "other humans, static obstacles and, when notices_robots, robots; see SocialForceParams).");
  config.def_readwrite("name", &HumanConfig::name)
      .def_readwrite("start", &HumanConfig::start, "m")
      .def_readwrite("velocity", &HumanConfig::velocity, "m/s: constant, or social_force without waypoints")
      .def_property(
          "waypoints", [](const HumanConfig& h) { return points_to_array(h.waypoints, false); },
          [](HumanConfig& h, const py::handle& points) {
            h.waypoints = points_from_python(points, "HumanConfig.waypoints");
          },
          "(N, 2) waypoints (m), a read-only copy; assign to change")
      .def_readwrite("model", &HumanConfig::model)
      .def_readwrite("social", &HumanConfig::social, "SocialForceParams, used by social_force");
  const HumanConfig h0{};
  def_fields_with_parts(
      config,
      +[](std::string name, const Vec2& start, const Vec2& velocity, const py::handle& waypoints, HumanModel model,
          const SocialForceParams& social) {
        HumanConfig h;
        h.name = std::move(name);
        h.start = start;
        h.velocity = velocity;
        h.waypoints = points_from_python(waypoints, "HumanConfig.waypoints");
        h.model = model;
        h.social = social;
        return h;
      },
      std::make_tuple(py::arg("name") = h0.name, py::arg("start") = h0.start, py::arg("velocity") = h0.velocity,
                      py::arg_v("waypoints", py::tuple(), "()"), py::arg("model") = h0.model,
                      py::arg_v("social", h0.social, "SocialForceParams()")));
  config.def("validate", &HumanConfig::validate, py::arg("prefix") = "human",
             "Raises ConfigError naming `prefix.field` when a value is out of range.");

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
