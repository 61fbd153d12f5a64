// Binding of types.hpp and diff_drive.hpp: poses, commands, wheel kinematics and limits.
#include "bind_common.hpp"
#include "bind_fields.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/types.hpp"

namespace vofleet_py {

using namespace vofleet;

void init_kinematics(py::module_& m) {
  const Pose2 pose0{};
  py::class_<Pose2> pose(m, "Pose2",
                         "Pose in the world frame: x, y in m, theta in rad (counter-clockwise from "
                         "+x, REP 103).");
  pose.def(py::init([](double x, double y, double theta) {
             Pose2 p;
             p.x = x;
             p.y = y;
             p.theta = theta;
             return p;
           }),
           py::arg("x") = pose0.x, py::arg("y") = pose0.y, py::arg("theta") = pose0.theta)
      .def_readwrite("x", &Pose2::x, "m")
      .def_readwrite("y", &Pose2::y, "m")
      .def_readwrite("theta", &Pose2::theta, "rad")
      .def("position", &Pose2::position, "(x, y) in m.")
      .def("heading", &Pose2::heading, "Unit vector (cos theta, sin theta).");
  add_struct_protocols(pose, {"x", "y", "theta"});

  const Twist twist0{};
  py::class_<Twist> twist(m, "Twist", "A unicycle command (v, w).");
  twist.def(py::init([](double v, double w) {
              Twist t;
              t.v = v;
              t.w = w;
              return t;
            }), py::arg("v") = twist0.v,
            py::arg("w") = twist0.w)
      .def_readwrite("v", &Twist::v, "m/s, positive forwards")
      .def_readwrite("w", &Twist::w, "rad/s, positive counter-clockwise");
  add_struct_protocols(twist, {"v", "w"});

  const WheelSpeeds wheels0{};
  py::class_<WheelSpeeds> wheels(m, "WheelSpeeds",
                                 "Angular speeds of the two wheels (rad/s), positive driving "
                                 "forwards.");
  wheels
      .def(py::init([](double left, double right) {
             WheelSpeeds s;
             s.left = left;
             s.right = right;
             return s;
           }),
           py::arg("left") = wheels0.left, py::arg("right") = wheels0.right)
      .def_readwrite("left", &WheelSpeeds::left, "rad/s")
      .def_readwrite("right", &WheelSpeeds::right, "rad/s");
  add_struct_protocols(wheels, {"left", "right"});

  py::class_<DiffDriveParams> drive(
      m, "DiffDriveParams",
      "Geometry and limits of a differential-drive robot. Defaults are the paper's Table I "
      "(track width 0.5 m, v_max 0.5 m/s, w_max 1 rad/s).");
  def_fields(drive);
  drive
      .def("validate", &DiffDriveParams::validate, py::arg("prefix") = "drive",
           "Raises ConfigError naming `prefix.field` when a value is out of range.")
      .def("has_acceleration_limits", &DiffDriveParams::has_acceleration_limits);

  const VelocityWindow window0{};
  py::class_<VelocityWindow> window(
      m, "VelocityWindow",
      "Commands reachable within one step: v in [v_lo, v_hi] (m/s), w in [w_lo, w_hi] (rad/s).");
  window
      .def(py::init([](double v_lo, double v_hi, double w_lo, double w_hi) {
             VelocityWindow win;
             win.v_lo = v_lo;
             win.v_hi = v_hi;
             win.w_lo = w_lo;
             win.w_hi = w_hi;
             return win;
           }),
           py::arg("v_lo") = window0.v_lo, py::arg("v_hi") = window0.v_hi,
           py::arg("w_lo") = window0.w_lo, py::arg("w_hi") = window0.w_hi)
      .def_readwrite("v_lo", &VelocityWindow::v_lo, "m/s")
      .def_readwrite("v_hi", &VelocityWindow::v_hi, "m/s")
      .def_readwrite("w_lo", &VelocityWindow::w_lo, "rad/s")
      .def_readwrite("w_hi", &VelocityWindow::w_hi, "rad/s")
      .def("contains", &VelocityWindow::contains, py::arg("twist"), py::arg("eps") = 1e-9,
           "True when the command lies in the window, within eps.");
  add_struct_protocols(window, {"v_lo", "v_hi", "w_lo", "w_hi"});

  py::class_<AccelerationStats> accel(
      m, "AccelerationStats",
      "The accelerations a robot executed, one command change at a time, against its drive's "
      "limits (tolerance 1e-9).");
  accel.def(py::init<>())
      .def_readwrite("max_linear_mps2", &AccelerationStats::max_linear_mps2, "Largest |dv/dt| (m/s^2)")
      .def_readwrite("max_angular_radps2", &AccelerationStats::max_angular_radps2,
                     "Largest |dw/dt| (rad/s^2)")
      .def_readwrite("steps_over_limit", &AccelerationStats::steps_over_limit,
                     "Steps whose change exceeded a limit")
      .def_readwrite("steps", &AccelerationStats::steps, "Steps seen")
      .def("add", &AccelerationStats::add, py::arg("previous"), py::arg("next"), py::arg("dt_s"),
           py::arg("params"), "Adds the step from `previous` to `next` over dt_s (s).");
  add_struct_protocols(accel, {"max_linear_mps2", "max_angular_radps2", "steps_over_limit", "steps"});
  m.def("acceleration_stats", &acceleration_stats, py::arg("v"), py::arg("w"), py::arg("dt_s"),
        py::arg("params"), py::arg_v("initial", Twist{}, "Twist()"),
        "AccelerationStats of a recorded command series (v[k], w[k] executed during step k, "
        "each dt_s long), from `initial` (the command before the first).");

  m.def("wrap_angle", &wrap_angle, py::arg("angle_rad"), "Wraps an angle to (-pi, pi].");
  m.def("velocity_vector", &velocity_vector, py::arg("pose"), py::arg("twist"),
        "The velocity vector (m/s) of a unicycle at `pose` driving with `twist`.");
  m.def("forward_kinematics", &forward_kinematics, py::arg("wheels"), py::arg("params"),
        "eq (1): v = R/2 (wR + wL), w = R/L (wR - wL).");
  m.def("inverse_kinematics", &inverse_kinematics, py::arg("twist"), py::arg("params"),
        "eq (2), corrected: wL = (v - w L/2) / R, wR = (v + w L/2) / R.");
  m.def("clamp_to_limits", &clamp_to_limits, py::arg("command"), py::arg("params"),
        "Scales (v, w) by one common factor until v, w and both wheel speeds are within their "
        "limits (curvature kept). A reverse command on a robot that cannot reverse turns in "
        "place; non-finite input gives a stop.");
  m.def("dynamic_window", &dynamic_window, py::arg("current"), py::arg("dt_s"), py::arg("params"),
        "The window of commands reachable from `current` within dt_s (s) under the "
        "acceleration limits, intersected with the speed limits.");
  m.def("apply_limits", &apply_limits, py::arg("command"), py::arg("current"), py::arg("dt_s"),
        py::arg("params"),
        "clamp_to_limits, then the acceleration window around `current`: what the robot can "
        "execute over the next dt_s (s).");
  m.def("integrate", &integrate, py::arg("pose"), py::arg("twist"), py::arg("dt_s"),
        "Exact unicycle integration over dt_s (s) with a constant command: a circular arc of "
        "radius v / w (a straight line when w is about zero).");
  m.def("arc_displacement", &arc_displacement, py::arg("twist"), py::arg("t_s"),
        "Displacement (m) in the robot's frame after driving `twist` for t_s (s) from the "
        "origin: (v/w sin(w t), v/w (1 - cos(w t))), or (v t, 0) when w = 0.");
}

}  // namespace vofleet_py
