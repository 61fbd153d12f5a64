// The per-robot controller (controller.hpp): what firmware and the ROS nodes call each cycle.

#include "bind_common.hpp"
#include "bind_fields.hpp"
#include "control/bind_robot_params.hpp"
#include "vofleet/controller.hpp"
#include "vofleet/seed.hpp"

namespace vofleet_py {

using namespace vofleet;

void init_controller(py::module_& m) {
  m.def("stream_seed", &stream_seed, py::arg("seed"), py::arg("stream"),
        "SplitMix64 of seed + (stream + 1) * golden gamma: the seed of stream `stream` of `seed` "
        "(robot i's sensing noise is stream i).");

  py::class_<ControllerConfig> config(m, "ControllerConfig",
                                      "Everything one robot's controller needs, with its capacities.");
  def_robot_params_parts(config);
  def_fields_with_parts(
      config,
      +[](const DiffDriveParams& drive, const PurePursuitParams& pursuit, const SlotTrackerParams& tracker,
          const VoParams& vo, const DetourParams& detour, const LeaderSlowdownParams& leader_slowdown) {
        ControllerConfig c;
        set_robot_params(c, drive, pursuit, tracker, vo, detour, leader_slowdown);
        return c;
      },
      robot_params_args());
  config
      .def("symmetry_scale", &ControllerConfig::symmetry_scale,
           "1 - speed_spread * u: the factor of the preferred command")
      .def("validate", &ControllerConfig::validate, py::arg("prefix") = "controller",
           "Raises ConfigError naming `prefix.field` when a value is out of range.");

  py::enum_<ControlFlag>(m, "ControlFlag", py::arithmetic(), "Bits of ControlOutput.flags.")
      .value("neighbours_truncated", ControlFlag::neighbours_truncated)
      .value("statics_truncated", ControlFlag::statics_truncated)
      .value("polygon_simplified", ControlFlag::polygon_simplified)
      .value("invalid_input", ControlFlag::invalid_input)
      .value("no_leader", ControlFlag::no_leader)
      .value("reached", ControlFlag::reached);

  py::class_<ControlOutput> output(m, "ControlOutput", "The result of one control cycle.");
  output.def(py::init<>())
      .def_readwrite("command", &ControlOutput::command, "Send this to the drive (within its limits)")
      .def_readwrite("preferred", &ControlOutput::preferred, "Pure Pursuit or slot tracker output")
      .def_readwrite("target", &ControlOutput::target, "Look-ahead point or slot (m)")
      .def_readwrite("steer_target", &ControlOutput::steer_target, "The target, or the detour point (m)")
      .def_readwrite("plan", &ControlOutput::plan, "The planner's status")
      .def_readwrite("flags", &ControlOutput::flags, "ControlFlag bits")
      .def_readwrite("samples_evaluated", &ControlOutput::samples_evaluated)
      .def_readwrite("formation_error_m", &ControlOutput::formation_error_m,
                     "Followers: distance to the slot (m), else NaN")
      .def_readwrite("speed_scale", &ControlOutput::speed_scale,
                     "Path followers: the leader slowdown's scale of the preferred command (1: none)")
      .def("has", &ControlOutput::has, py::arg("flag"));
  add_struct_protocols(output, {"command", "preferred", "target", "steer_target", "plan", "flags",
                                "samples_evaluated", "formation_error_m", "speed_scale"});

  py::class_<Controller>(m, "Controller",
                         "One robot's controller: the preferred command, the detour, the VO planner "
                         "and the drive's limits, as the simulation runs them for each robot.")
      .def_static("path_follower", &Controller::path_follower, py::arg("config"), py::arg("path"),
                  "A robot that follows `path` ((N, 2) waypoints, m) with Pure Pursuit.")
      .def_static("follower", &Controller::follower, py::arg("config"), py::arg("slot"),
                  "A robot that holds `slot` in its leader's frame.")
      .def("set_slot", &Controller::set_slot, py::arg("slot"),
           "A follower's new slot (from a ReshapingFormation); False (and unchanged) when not finite.")
      .def_property_readonly("slot", &Controller::slot, "The follower's slot now")
      .def(
          "update",
          [](Controller& c, const Pose2& pose, const Twist& velocity, double dt_s,
             const std::optional<Pose2>& leader_pose, const std::vector<MovingDisc>& neighbours,
             const std::vector<StaticObstacle>& statics, const Twist& leader_velocity,
             double followers_error_m) {
            Perception in;
            in.pose = pose;
            in.velocity = velocity;
            in.dt_s = dt_s;
            in.has_leader = leader_pose.has_value();
            if (leader_pose) in.leader_pose = *leader_pose;
            in.neighbours = neighbours.data();
            in.neighbour_count = neighbours.size();
            in.statics = statics.data();
            in.static_count = statics.size();
            in.leader_velocity = leader_velocity;
            in.followers_error_m = followers_error_m;
            return c.update(in);
          },
          py::arg("pose"), py::arg("velocity"), py::arg("dt_s"), py::arg("leader_pose") = py::none(),
          py::arg_v("neighbours", std::vector<MovingDisc>{}, "[]"),
          py::arg_v("statics", std::vector<StaticObstacle>{}, "[]"),
          py::arg_v("leader_velocity", Twist{}, "Twist()"),
          py::arg("followers_error_m") = std::numeric_limits<double>::quiet_NaN(),
          "One control cycle: own pose and (v, w), the period dt_s (s), the leader's pose for a "
          "follower (None: brake), other robots and humans, static obstacles, the leader's (v, w) "
          "for a follower (to predict its slot), and for a leader the largest formation error of "
          "its followers (m; NaN: unknown; a finite value marks a leader, which does not keep right of "
          "oncoming robots). Never raises; invalid input gives a stop with "
          "ControlFlag.invalid_input.")
      .def("reset", &Controller::reset)
      .def("reconfigure", &Controller::reconfigure, py::arg("config"),
           "New parameters for the same robot (live tuning): checked first (ConfigError, nothing "
           "changes); the path, the progress along it, the slot and the detour side are kept.")
      .def_property_readonly("is_follower", &Controller::is_follower)
      .def_property_readonly("reached", &Controller::reached)
      .def_property_readonly("config", &Controller::config, py::return_value_policy::copy);
}

}  // namespace vofleet_py
