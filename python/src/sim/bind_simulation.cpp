// Binding of simulation.hpp: the Simulation, its run and its steps with external commands.
//
// Lifetimes: everything a Simulation hands out is a copy (robots, humans, config, recording,
// metrics), so it stays valid after the Simulation is gone and does not change as it steps;
// only `Simulation.collisions` is a live view of the simulation's own collision world, and it
// keeps the Simulation alive.
#include <cstdint>
#include <string>
#include <vector>

#include "bind_common.hpp"
#include "vofleet/sim/simulation.hpp"

namespace vofleet_py {

using namespace vofleet;

void init_simulation(py::module_& m) {
  const ExternalCommand e0{};
  py::class_<ExternalCommand> external(m, "ExternalCommand",
                                       "What a robot's own controller did in a step (for "
                                       "Simulation.step_external).");
  external
      .def(py::init([](const Twist& command, const Twist& preferred, PlanStatus status,
                       int samples_evaluated) {
             return ExternalCommand{command, preferred, status, samples_evaluated};
           }),
           py::arg_v("command", e0.command, "Twist()"), py::arg_v("preferred", e0.preferred, "Twist()"),
           py::arg("status") = e0.status, py::arg("samples_evaluated") = e0.samples_evaluated)
      .def_readwrite("command", &ExternalCommand::command, "The command sent (limits applied by the simulation)")
      .def_readwrite("preferred", &ExternalCommand::preferred, "Its preferred command (for avoiding_s)")
      .def_readwrite("status", &ExternalCommand::status)
      .def_readwrite("samples_evaluated", &ExternalCommand::samples_evaluated);
  add_struct_protocols(external, {"command", "preferred", "status", "samples_evaluated"});

  py::enum_<RunState>(m, "RunState")
      .value("running", RunState::running)
      .value("completed", RunState::completed)
      .value("time_limit", RunState::time_limit);

  py::class_<Simulation>(
      m, "Simulation",
      "Steps every robot synchronously: preferred commands and plans from the state at time t, "
      "then all robots and humans move by dt_s. step() and run() release the GIL; a Simulation "
      "must not be used from two threads at once.")
      .def(py::init<WorldConfig>(), py::arg("config"),
           "Copies and validates the configuration (raises ConfigError).")
      .def(
          "step",
          [](Simulation& sim, std::int64_t steps) {
            if (steps < 0) throw py::value_error("steps: must be >= 0");
            RunState state = sim.state();
            for (std::int64_t k = 0; k < steps && state == RunState::running; ++k) {
              state = sim.step();
            }
            return state;
          },
          py::arg("steps") = 1, py::call_guard<py::gil_scoped_release>(),
          "Advances `steps` steps of dt_s (fewer if the run finishes) and returns the state.")
      .def("step_external", &Simulation::step_external, py::arg("commands"),
           py::call_guard<py::gil_scoped_release>(),
           "One step of dt_s with commands from controllers outside the simulation (ROS nodes), "
           "one ExternalCommand per robot in order: the drive's limits, the motion, collisions "
           "and metrics are the simulation's; its own controllers are not run. A missing or "
           "non-finite command is a stop.")
      .def("run", &Simulation::run, py::call_guard<py::gil_scoped_release>(),
           "Steps until the run is finished and returns the metrics.")
      .def_property_readonly("state", &Simulation::state)
      .def_property_readonly("time_s", &Simulation::time_s, "s")
      .def_property_readonly("step_count", &Simulation::step_count)
      .def_property_readonly(
          "config", [](const Simulation& s) { return s.config(); }, "A copy of the configuration")
      .def_property_readonly(
          "robots", [](const Simulation& s) { return s.robots(); },
          "RobotState of each robot now (copies)")
      .def_property_readonly(
          "humans", [](const Simulation& s) { return s.humans(); }, "Human of each human now (copies)")
      .def_property_readonly(
          "roles", [](const Simulation& s) { return s.roles(); }, "RobotRole of each robot")
      .def_property_readonly(
          "recording", [](const Simulation& s) { return s.recording(); },
          "The time series so far (a copy); empty when config.record is False")
      .def_property_readonly("collisions", &Simulation::collisions,
                             py::return_value_policy::reference_internal,
                             "The simulation's collision world (a live view), None when "
                             "collisions are not checked")
      .def("metrics", &Simulation::metrics, "The metrics so far.")
      .def_property_readonly(
          "reshape_events", [](const Simulation& s) { return s.reshape_events(); },
          "Every shape change so far, in time order (ReshapeEvent copies)")
      .def_property_readonly(
          "formations", [](const Simulation& s) { return s.formations(); },
          "The ReshapingFormation of each formation now (copies)")
      .def(
          "perceived", [](const Simulation& s, std::size_t robot) { return s.perceived(robot); },
          py::arg("robot"),
          "The MovingDisc copies robot `robot`'s controller was given at the last step, as it "
          "perceived them (range, latency, noise); raises IndexError for a robot out of range.")
      .def("robot_index", &Simulation::robot_index, py::arg("name"),
           "Index of the robot called `name`, or -1.")
      .def("__repr__", [](const Simulation& s) {
        return "Simulation(robots=" + std::to_string(s.robots().size()) +
               ", humans=" + std::to_string(s.humans().size()) +
               ", step_count=" + std::to_string(s.step_count()) +
               ", time_s=" + std::string(py::repr(py::float_(s.time_s()))) +
               ", state=" + to_string(s.state()) + ")";
      });
}

}  // namespace vofleet_py
