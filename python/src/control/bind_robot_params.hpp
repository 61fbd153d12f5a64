// The parts of RobotParams (controller.hpp) that are parameter structs, bound alike on every
// class that holds them (ControllerConfig, RobotConfig): their keywords and attributes.
#pragma once

#include <tuple>

#include "bind_common.hpp"
#include "vofleet/controller.hpp"

namespace vofleet_py {

/// The keywords of the parameter structs of RobotParams, with their defaults as the stubs show
/// them, in the order set_robot_params() takes them.
inline auto robot_params_args() {
  using namespace vofleet;
  return std::make_tuple(py::arg_v("drive", DiffDriveParams{}, "DiffDriveParams()"),
                         py::arg_v("pursuit", PurePursuitParams{}, "PurePursuitParams()"),
                         py::arg_v("tracker", SlotTrackerParams{}, "SlotTrackerParams()"),
                         py::arg_v("vo", VoParams{}, "VoParams()"),
                         py::arg_v("detour", DetourParams{}, "DetourParams()"),
                         py::arg_v("leader_slowdown", LeaderSlowdownParams{}, "LeaderSlowdownParams()"));
}

/// Sets the parameter structs of `p` (the keywords of robot_params_args(), in order).
inline void set_robot_params(vofleet::RobotParams& p, const vofleet::DiffDriveParams& drive,
                             const vofleet::PurePursuitParams& pursuit, const vofleet::SlotTrackerParams& tracker,
                             const vofleet::VoParams& vo, const vofleet::DetourParams& detour,
                             const vofleet::LeaderSlowdownParams& leader_slowdown) {
  p.drive = drive;
  p.pursuit = pursuit;
  p.tracker = tracker;
  p.vo = vo;
  p.detour = detour;
  p.leader_slowdown = leader_slowdown;
}

/// The attributes of the parameter structs of RobotParams.
template <class S, class... Options>
void def_robot_params_parts(py::class_<S, Options...>& cls) {
  using vofleet::RobotParams;
  cls.def_readwrite("drive", &RobotParams::drive, "DiffDriveParams: geometry and limits of the drive")
      .def_readwrite("pursuit", &RobotParams::pursuit, "PurePursuitParams of a path follower")
      .def_readwrite("tracker", &RobotParams::tracker, "SlotTrackerParams of a follower")
      .def_readwrite("vo", &RobotParams::vo, "VoParams of the planner")
      .def_readwrite("detour", &RobotParams::detour, "DetourParams: steering round a blocking obstacle")
      .def_readwrite("leader_slowdown", &RobotParams::leader_slowdown,
                     "A path follower that leads: slow down while its followers lag (off by default)");
}

}  // namespace vofleet_py
