// vofleet._core: the pybind11 module, assembled from one file per area.
#include <pybind11/gil_safe_call_once.h>

#include <exception>

#include "bind_common.hpp"
#include "vofleet/error.hpp"
#include "vofleet/fields.hpp"

#ifndef VOFLEET_VERSION_STRING
#error "VOFLEET_VERSION_STRING must be defined by the build (CMakeLists.txt)"
#endif

namespace py = pybind11;

PYBIND11_MODULE(_core, m) {
  m.doc() =
      "vofleet core: leader-follower formation control of differential-drive robots with a "
      "sampling Velocity Obstacle planner in (v, w). SI units throughout (m, s, rad).";
  m.attr("__version__") = VOFLEET_VERSION_STRING;
  m.attr("radius_file_limit_m") = vofleet::radius_file_limit_m;

  // ConfigError is a ValueError whose message names the field and the value, e.g.
  // "robots[1].leader: must name a robot of this world, got \"ghost\""; the field alone is
  // also kept as the exception's `field` attribute.
  PYBIND11_CONSTINIT static py::gil_safe_call_once_and_store<py::object> config_error;
  config_error.call_once_and_store_result([&m]() -> py::object {
    return py::exception<vofleet::ConfigError>(m, "ConfigError", PyExc_ValueError);
  });
  m.attr("ConfigError").attr("__doc__") =
      "A configuration value is out of range. A ValueError; the message names the field, "
      "what is expected and the value, and `field` holds the field's name.";
  py::register_exception_translator([](std::exception_ptr error) {
    try {
      if (error) std::rethrow_exception(error);
    } catch (const vofleet::ConfigError& e) {
      const py::object& type = config_error.get_stored();
      py::object instance = type(e.what());
      instance.attr("field") = e.field();
      PyErr_SetObject(type.ptr(), instance.ptr());
    }
  });

  vofleet_py::init_kinematics(m);
  vofleet_py::init_geometry(m);
  vofleet_py::init_control(m);
  vofleet_py::init_planner(m);
  vofleet_py::init_formation(m);
  vofleet_py::init_controller(m);
  vofleet_py::init_human(m);
  vofleet_py::init_collisions(m);
  vofleet_py::init_world(m);
  vofleet_py::init_results(m);
  vofleet_py::init_simulation(m);
  vofleet_py::init_neighbours(m);
}
