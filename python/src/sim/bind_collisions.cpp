// Binding of collision_world.hpp: the ground-truth contacts and clearances on FCL.
//
// Lifetimes: `Simulation.collisions` is a live view of the simulation's own collision world (it
// keeps the Simulation alive), which Python must not update.
#include <string>
#include <utility>
#include <vector>

#include "bind_common.hpp"
#include "vofleet/sim/collision_world.hpp"

namespace vofleet_py {

using namespace vofleet;

py::dict counts_to_dict(const CollisionCounts& c) {
  py::dict d;
  d["robot_robot"] = c.robot_robot;
  d["robot_human"] = c.robot_human;
  d["robot_static"] = c.robot_static;
  d["total"] = c.total();
  return d;
}

namespace {

/// A CollisionWorld that Python did not create (Simulation.collisions) is the simulation's
/// own: updating it would corrupt the run's contact counts.
bool owned_by_python(const py::handle& self) {
  return reinterpret_cast<py::detail::instance*>(self.ptr())->owned;
}

}  // namespace

void init_collisions(py::module_& m) {
  py::enum_<ContactClass>(m, "ContactClass", "What a contact is between.")
      .value("robot_robot", ContactClass::robot_robot)
      .value("robot_human", ContactClass::robot_human)
      .value("robot_static", ContactClass::robot_static);

  const CollisionCounts c0{};
  py::class_<CollisionCounts> counts(
      m, "CollisionCounts",
      "Contact episodes by class: an episode is counted once, when a contact between a pair "
      "begins.");
  counts
      .def(py::init([](int robot_robot, int robot_human, int robot_static) {
             CollisionCounts c;
             c.robot_robot = robot_robot;
             c.robot_human = robot_human;
             c.robot_static = robot_static;
             return c;
           }),
           py::arg("robot_robot") = c0.robot_robot, py::arg("robot_human") = c0.robot_human,
           py::arg("robot_static") = c0.robot_static)
      .def_readwrite("robot_robot", &CollisionCounts::robot_robot)
      .def_readwrite("robot_human", &CollisionCounts::robot_human)
      .def_readwrite("robot_static", &CollisionCounts::robot_static)
      .def("total", &CollisionCounts::total, "The sum over the classes.")
      .def("to_dict", &counts_to_dict,
           "{robot_robot, robot_human, robot_static, total} as plain ints.");
  add_struct_protocols(counts, {"robot_robot", "robot_human", "robot_static"});

  const Contact k0{};
  py::class_<Contact> contact(m, "Contact",
                              "A pair in contact at this step; `other` indexes robots, humans or "
                              "statics by class.");
  contact
      .def(py::init([](ContactClass kind, int robot, int other, double penetration_m) {
             Contact c;
             c.kind = kind;
             c.robot = robot;
             c.other = other;
             c.penetration_m = penetration_m;
             return c;
           }),
           py::arg("kind") = k0.kind, py::arg("robot") = k0.robot, py::arg("other") = k0.other,
           py::arg("penetration_m") = k0.penetration_m)
      .def_readwrite("kind", &Contact::kind)
      .def_readwrite("robot", &Contact::robot)
      .def_readwrite("other", &Contact::other)
      .def_readwrite("penetration_m", &Contact::penetration_m, "Overlap depth (m), >= 0")
      .def_readwrite("new_episode", &Contact::new_episode,
                     "The pair was not in contact at the previous update");
  add_struct_protocols(contact, {"kind", "robot", "other", "penetration_m", "new_episode"});

  const CollisionStep s0{};
  py::class_<CollisionStep> step(m, "CollisionStep", "Result of one CollisionWorld.update.");
  step.def(py::init([](std::vector<Contact> contacts, int new_episodes,
                       const py::handle& robot_clearance_m) {
             CollisionStep s;
             s.contacts = std::move(contacts);
             s.new_episodes = new_episodes;
             s.robot_clearance_m =
                 vector_from_python<double>(robot_clearance_m, "CollisionStep.robot_clearance_m");
             return s;
           }),
           py::arg_v("contacts", std::vector<Contact>{}, "[]"),
           py::arg("new_episodes") = s0.new_episodes,
           py::arg_v("robot_clearance_m", py::tuple(), "()"))
      .def_property(
          "contacts", [](const CollisionStep& s) { return s.contacts; },
          [](CollisionStep& s, std::vector<Contact> contacts) { s.contacts = std::move(contacts); },
          "Pairs overlapping now (a list of copies)")
      .def_readwrite("new_episodes", &CollisionStep::new_episodes,
                     "Contacts that began at this step");
  def_series(step, "robot_clearance_m", &CollisionStep::robot_clearance_m,
             "Per robot: least clearance (m) to any other body, negative when overlapping; inf "
             "when nothing is within range");
  add_struct_protocols(step, {"contacts", "new_episodes", "robot_clearance_m"});

  py::class_<CollisionWorld>(
      m, "CollisionWorld",
      "Ground-truth contacts and clearances on FCL: robots and humans are discs, static "
      "obstacles fixed.")
      .def(py::init<std::vector<double>, std::vector<double>, const std::vector<StaticObstacle>&,
                    double>(),
           py::arg("robot_radii_m"), py::arg("human_radii_m"),
           py::arg_v("statics", std::vector<StaticObstacle>{}, "[]"),
           py::arg("clearance_range_m") = 5.0,
           "Raises ConfigError on non-positive radii or invalid static obstacles.")
      .def(
          "update",
          [](const py::object& self, const py::handle& robot_positions,
             const py::handle& human_positions) {
            if (!owned_by_python(self)) {
              throw py::value_error(
                  "CollisionWorld.update: this is a Simulation's own collision world; build a "
                  "CollisionWorld to update one");
            }
            auto& world = self.cast<CollisionWorld&>();
            const auto robots = points_from_python(robot_positions, "robot_positions");
            const auto humans = points_from_python(human_positions, "human_positions");
            if (robots.size() != world.robot_count()) {
              throw py::value_error("robot_positions: expected " +
                                    std::to_string(world.robot_count()) + " points, got " +
                                    std::to_string(robots.size()));
            }
            if (humans.size() != world.human_count()) {
              throw py::value_error("human_positions: expected " +
                                    std::to_string(world.human_count()) + " points, got " +
                                    std::to_string(humans.size()));
            }
            CollisionStep result = world.update(robots, humans);
            return result;
          },
          py::arg("robot_positions"), py::arg("human_positions"),
          "Moves the discs to the (N, 2) positions (m) and checks; the counts of points must "
          "match the radii given at construction.")
      .def_property_readonly("last_step", &CollisionWorld::last_step,
                             py::return_value_policy::copy,
                             "Contacts and clearances of the last update (a copy)")
      .def_property_readonly("episodes", &CollisionWorld::episodes,
                             py::return_value_policy::copy, "Episodes so far, in total")
      .def_property_readonly(
          "robot_episodes", [](const CollisionWorld& w) { return w.robot_episodes(); },
          "Episodes so far per robot")
      .def_property_readonly("steps_in_contact", &CollisionWorld::steps_in_contact,
                             "Steps in which at least one contact held")
      .def_property_readonly(
          "robot_steps_in_contact", [](const CollisionWorld& w) { return w.robot_steps_in_contact(); },
          "Per robot: steps in which it was in contact")
      .def_property_readonly("min_clearance_m", &CollisionWorld::min_clearance_m,
                             "The least clearance of any robot over all updates (m)")
      .def_property_readonly("robot_count", &CollisionWorld::robot_count)
      .def_property_readonly("human_count", &CollisionWorld::human_count)
      .def("__repr__", [](const CollisionWorld& w) {
        return "CollisionWorld(robots=" + std::to_string(w.robot_count()) +
               ", humans=" + std::to_string(w.human_count()) +
               ", episodes=" + std::to_string(w.episodes().total()) + ")";
      });
}

}  // namespace vofleet_py
