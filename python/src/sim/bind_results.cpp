// Binding of what a run gives: the robots' state (simulation.hpp), the time series and reshape
// events (recording.hpp) and the metrics (metrics.hpp).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bind_common.hpp"
#include "vofleet/sim/metrics.hpp"
#include "vofleet/sim/recording.hpp"
#include "vofleet/sim/simulation.hpp"

namespace vofleet_py {

using namespace vofleet;

namespace {

py::dict formation_error_to_dict(const FormationErrorStats& s) {
  py::dict d;
  d["mean"] = s.mean;
  d["rms"] = s.rms;
  d["max"] = s.max;
  d["final"] = s.final;
  return d;
}

py::dict robot_metrics_to_dict(const RobotMetrics& r) {
  py::dict d;
  d["name"] = r.name;
  d["role"] = to_string(r.role);
  d["mean_v"] = r.mean_v;
  d["mean_w"] = r.mean_w;
  d["mean_abs_w"] = r.mean_abs_w;
  d["distance_m"] = r.distance_m;
  d["time_to_target_s"] = r.time_to_target_s ? py::object(py::float_(*r.time_to_target_s))
                                              : py::object(py::none());
  d["formation_error"] = r.formation_error ? py::object(formation_error_to_dict(*r.formation_error))
                                           : py::object(py::none());
  d["collisions"] = counts_to_dict(r.collisions);
  d["at_fault"] = counts_to_dict(r.at_fault);
  d["passive"] = counts_to_dict(r.passive);
  d["steps_in_contact"] = r.steps_in_contact;
  d["stalls"] = r.stalls;
  d["stalled_s"] = r.stalled_s;
  d["w_sign_changes_per_min"] = r.w_sign_changes_per_min;
  d["min_clearance_m"] = r.min_clearance_m;
  d["avoiding_s"] = r.avoiding_s;
  d["mean_samples_evaluated"] = r.mean_samples_evaluated;
  d["max_linear_accel_mps2"] = r.max_linear_accel_mps2;
  d["max_angular_accel_radps2"] = r.max_angular_accel_radps2;
  d["accel_limit_violations"] = r.accel_limit_violations;
  return d;
}

py::dict run_metrics_to_dict(const RunMetrics& m) {
  py::dict d;
  d["dt_s"] = m.dt_s;
  d["duration_s"] = m.duration_s;
  d["steps"] = m.steps;
  d["completed"] = m.completed;
  py::list robots;
  for (const RobotMetrics& r : m.robots) robots.append(robot_metrics_to_dict(r));
  d["robots"] = robots;
  d["collisions"] = counts_to_dict(m.collisions);
  d["at_fault"] = counts_to_dict(m.at_fault);
  d["passive"] = counts_to_dict(m.passive);
  d["steps_in_contact"] = m.steps_in_contact;
  d["stalls"] = m.stalls;
  d["reshapes"] = m.reshapes;
  d["accel_limit_violations"] = m.accel_limit_violations;
  d["min_clearance_m"] = m.min_clearance_m;
  d["mean_samples_evaluated"] = m.mean_samples_evaluated;
  return d;
}

}  // namespace

void init_results(py::module_& m) {
  const RobotState s0{};
  py::class_<RobotState> state(m, "RobotState", "The state of one robot during a run.");
  state
      .def(py::init([](const Pose2& pose, const Twist& command, const Twist& preferred,
                       const Vec2& target, const Vec2& steer_target, PlanStatus status,
                       int samples_evaluated, double formation_error_m, bool reached,
                       std::optional<double> time_to_target_s) {
             RobotState r;
             r.pose = pose;
             r.command = command;
             r.preferred = preferred;
             r.target = target;
             r.steer_target = steer_target;
             r.status = status;
             r.samples_evaluated = samples_evaluated;
             r.formation_error_m = formation_error_m;
             r.reached = reached;
             r.time_to_target_s = time_to_target_s;
             return r;
           }),
           py::arg_v("pose", s0.pose, "Pose2()"), py::arg_v("command", s0.command, "Twist()"),
           py::arg_v("preferred", s0.preferred, "Twist()"), py::arg("target") = s0.target,
           py::arg("steer_target") = s0.steer_target, py::arg("status") = s0.status,
           py::arg("samples_evaluated") = s0.samples_evaluated,
           py::arg("formation_error_m") = s0.formation_error_m, py::arg("reached") = s0.reached,
           py::arg("time_to_target_s") = s0.time_to_target_s)
      .def_readwrite("pose", &RobotState::pose)
      .def_readwrite("command", &RobotState::command, "Executed during the last step")
      .def_readwrite("preferred", &RobotState::preferred,
                     "Pure Pursuit or slot tracker output of the last step")
      .def_readwrite("target", &RobotState::target, "Look-ahead point or slot (m)")
      .def_readwrite("steer_target", &RobotState::steer_target,
                     "The target, or the detour point round a static obstacle (m)")
      .def_readwrite("status", &RobotState::status)
      .def_readwrite("samples_evaluated", &RobotState::samples_evaluated)
      .def_readwrite("formation_error_m", &RobotState::formation_error_m,
                     "Distance to the slot (m) for followers, else NaN")
      .def_readwrite("reached", &RobotState::reached, "Path followers: goal reached (latched)")
      .def_readwrite("time_to_target_s", &RobotState::time_to_target_s,
                     "First time the goal was reached (s), None before");
  add_struct_protocols(state, {"pose", "command", "preferred", "target", "steer_target", "status",
                               "samples_evaluated", "formation_error_m", "reached",
                               "time_to_target_s"});

  py::class_<RobotSeries> series(
      m, "RobotSeries",
      "Time series of one robot, one entry per recorded instant (t = 0 and after each step); "
      "each field is a 1-D numpy array (a copy).");
  series.def(py::init([](const py::handle& x, const py::handle& y, const py::handle& theta,
                         const py::handle& v, const py::handle& w, const py::handle& v_preferred,
                         const py::handle& w_preferred, const py::handle& target_x,
                         const py::handle& target_y, const py::handle& formation_error,
                         const py::handle& status, const py::handle& samples_evaluated) {
               RobotSeries s;
               s.x = vector_from_python<double>(x, "RobotSeries.x");
               s.y = vector_from_python<double>(y, "RobotSeries.y");
               s.theta = vector_from_python<double>(theta, "RobotSeries.theta");
               s.v = vector_from_python<double>(v, "RobotSeries.v");
               s.w = vector_from_python<double>(w, "RobotSeries.w");
               s.v_preferred = vector_from_python<double>(v_preferred, "RobotSeries.v_preferred");
               s.w_preferred = vector_from_python<double>(w_preferred, "RobotSeries.w_preferred");
               s.target_x = vector_from_python<double>(target_x, "RobotSeries.target_x");
               s.target_y = vector_from_python<double>(target_y, "RobotSeries.target_y");
               s.formation_error =
                   vector_from_python<double>(formation_error, "RobotSeries.formation_error");
               s.status = vector_from_python<int>(status, "RobotSeries.status");
               s.samples_evaluated =
                   vector_from_python<int>(samples_evaluated, "RobotSeries.samples_evaluated");
               return s;
             }),
             py::arg_v("x", py::tuple(), "()"), py::arg_v("y", py::tuple(), "()"),
             py::arg_v("theta", py::tuple(), "()"), py::arg_v("v", py::tuple(), "()"),
             py::arg_v("w", py::tuple(), "()"), py::arg_v("v_preferred", py::tuple(), "()"),
             py::arg_v("w_preferred", py::tuple(), "()"), py::arg_v("target_x", py::tuple(), "()"),
             py::arg_v("target_y", py::tuple(), "()"),
             py::arg_v("formation_error", py::tuple(), "()"),
             py::arg_v("status", py::tuple(), "()"),
             py::arg_v("samples_evaluated", py::tuple(), "()"));
  def_series(series, "x", &RobotSeries::x, "m");
  def_series(series, "y", &RobotSeries::y, "m");
  def_series(series, "theta", &RobotSeries::theta, "rad");
  def_series(series, "v", &RobotSeries::v, "Executed linear velocity (m/s); 0 at t = 0");
  def_series(series, "w", &RobotSeries::w, "Executed angular velocity (rad/s); 0 at t = 0");
  def_series(series, "v_preferred", &RobotSeries::v_preferred, "Preferred v (m/s)");
  def_series(series, "w_preferred", &RobotSeries::w_preferred, "Preferred w (rad/s)");
  def_series(series, "target_x", &RobotSeries::target_x,
             "Look-ahead point or slot x (m); NaN at t = 0");
  def_series(series, "target_y", &RobotSeries::target_y,
             "Look-ahead point or slot y (m); NaN at t = 0");
  def_series(series, "formation_error", &RobotSeries::formation_error,
             "Distance to the slot (m), NaN for robots without a slot");
  def_series(series, "status", &RobotSeries::status, "PlanStatus as int (int32)");
  def_series(series, "samples_evaluated", &RobotSeries::samples_evaluated, "int32");
  add_struct_protocols(series, {"x", "y", "theta", "v", "w", "v_preferred", "w_preferred",
                                "target_x", "target_y", "formation_error", "status",
                                "samples_evaluated"});

  py::class_<HumanSeries> human_series(m, "HumanSeries",
                                       "Positions of one human (m), one per recorded instant.");
  human_series.def(py::init([](const py::handle& x, const py::handle& y) {
                     HumanSeries s;
                     s.x = vector_from_python<double>(x, "HumanSeries.x");
                     s.y = vector_from_python<double>(y, "HumanSeries.y");
                     return s;
                   }),
                   py::arg_v("x", py::tuple(), "()"), py::arg_v("y", py::tuple(), "()"));
  def_series(human_series, "x", &HumanSeries::x, "m");
  def_series(human_series, "y", &HumanSeries::y, "m");
  add_struct_protocols(human_series, {"x", "y"});

  py::class_<FormationSeries> formation_series(
      m, "FormationSeries",
      "Time series of one formation: the shape chosen at the start of each step and the corridor "
      "width that decided it (NaN at t = 0).");
  formation_series.def(py::init([](const py::handle& shape, const py::handle& corridor_width_m) {
                         FormationSeries f;
                         f.shape = vector_from_python<int>(shape, "FormationSeries.shape");
                         f.corridor_width_m =
                             vector_from_python<double>(corridor_width_m, "FormationSeries.corridor_width_m");
                         return f;
                       }),
                       py::arg_v("shape", py::tuple(), "()"), py::arg_v("corridor_width_m", py::tuple(), "()"));
  def_series(formation_series, "shape", &FormationSeries::shape, "Index into FormationConfig.shapes (int32)");
  def_series(formation_series, "corridor_width_m", &FormationSeries::corridor_width_m, "m");
  add_struct_protocols(formation_series, {"shape", "corridor_width_m"});

  py::class_<ReshapeEvent> event(m, "ReshapeEvent", "A formation changed its shape at the start of a step.");
  event.def(py::init<>())
      .def_readwrite("time_s", &ReshapeEvent::time_s, "s")
      .def_readwrite("formation", &ReshapeEvent::formation, "Index into WorldConfig.formations")
      .def_readwrite("from_shape", &ReshapeEvent::from_shape)
      .def_readwrite("to_shape", &ReshapeEvent::to_shape)
      .def_readwrite("corridor_width_m", &ReshapeEvent::corridor_width_m, "The corridor that decided it (m)")
      .def_property(
          "from_positions", [](const ReshapeEvent& e) { return points_to_array(e.from_positions); },
          [](ReshapeEvent& e, const py::handle& v) { e.from_positions = points_from_python(v, "from_positions"); },
          "(N, 2) where each follower was (m)")
      .def_property(
          "to_positions", [](const ReshapeEvent& e) { return points_to_array(e.to_positions); },
          [](ReshapeEvent& e, const py::handle& v) { e.to_positions = points_from_python(v, "to_positions"); },
          "(N, 2) the world position of each follower's new slot then (m)")
      .def_property(
          "slots", [](const ReshapeEvent& e) { return e.slots; },
          [](ReshapeEvent& e, std::vector<int> v) { e.slots = std::move(v); },
          "Each follower's slot index in the new shape");
  add_struct_protocols(event, {"time_s", "formation", "from_shape", "to_shape", "corridor_width_m",
                               "from_positions", "to_positions", "slots"});

  py::class_<Recording> recording(m, "Recording", "The time series of a run (copies).");
  recording
      .def(py::init([](const py::handle& t, std::vector<RobotSeries> robots,
                       std::vector<HumanSeries> humans) {
             Recording r;
             r.t = vector_from_python<double>(t, "Recording.t");
             r.robots = std::move(robots);
             r.humans = std::move(humans);
             return r;
           }),
           py::arg_v("t", py::tuple(), "()"), py::arg_v("robots", std::vector<RobotSeries>{}, "[]"),
           py::arg_v("humans", std::vector<HumanSeries>{}, "[]"))
      .def_property(
          "robots", [](const Recording& r) { return r.robots; },
          [](Recording& r, std::vector<RobotSeries> v) { r.robots = std::move(v); },
          "One RobotSeries per robot, in the order of WorldConfig.robots")
      .def_property(
          "humans", [](const Recording& r) { return r.humans; },
          [](Recording& r, std::vector<HumanSeries> v) { r.humans = std::move(v); },
          "One HumanSeries per human")
      .def_property(
          "formations", [](const Recording& r) { return r.formations; },
          [](Recording& r, std::vector<FormationSeries> v) { r.formations = std::move(v); },
          "One FormationSeries per formation, in the order of WorldConfig.formations");
  def_series(recording, "t", &Recording::t, "Time of each recorded instant (s)");
  recording.def("__repr__", [](const Recording& r) {
    return "Recording(instants=" + std::to_string(r.t.size()) +
           ", robots=" + std::to_string(r.robots.size()) +
           ", humans=" + std::to_string(r.humans.size()) + ")";
  });
  // Pickling through the fields; the __repr__ above stays (a full one would print every array).
  recording.def(py::pickle(
      [](const py::object& self) -> py::tuple {
        return py::make_tuple(self.attr("t"), self.attr("robots"), self.attr("humans"),
                              self.attr("formations"));
      },
      [](const py::tuple& s) {
        if (s.size() != 3 && s.size() != 4) throw py::value_error("Recording: bad pickle state");
        Recording r;
        r.t = vector_from_python<double>(s[0], "Recording.t");
        r.robots = s[1].cast<std::vector<RobotSeries>>();
        r.humans = s[2].cast<std::vector<HumanSeries>>();
        if (s.size() == 4) r.formations = s[3].cast<std::vector<FormationSeries>>();
        return r;
      }));

  const FormationErrorStats f0{};
  py::class_<FormationErrorStats> fe(m, "FormationErrorStats",
                                     "Formation error (distance to the slot, m) over a run.");
  fe.def(py::init([](double mean, double rms, double max, double final_) {
           FormationErrorStats f;
           f.mean = mean;
           f.rms = rms;
           f.max = max;
           f.final = final_;
           return f;
         }),
         py::arg("mean") = f0.mean, py::arg("rms") = f0.rms, py::arg("max") = f0.max,
         py::arg("final") = f0.final)
      .def_readwrite("mean", &FormationErrorStats::mean, "m")
      .def_readwrite("rms", &FormationErrorStats::rms, "m")
      .def_readwrite("max", &FormationErrorStats::max, "m")
      .def_readwrite("final", &FormationErrorStats::final, "m, at the end of the run")
      .def("to_dict", &formation_error_to_dict, "{mean, rms, max, final} as plain floats.");
  add_struct_protocols(fe, {"mean", "rms", "max", "final"});

  const RobotMetrics rm0{};
  py::class_<RobotMetrics> robot_metrics(m, "RobotMetrics", "What one robot did over a run.");
  robot_metrics
      .def(py::init([](std::string name, RobotRole role, double mean_v, double mean_w,
                       double mean_abs_w, double distance_m, std::optional<double> time_to_target_s,
                       std::optional<FormationErrorStats> formation_error,
                       const CollisionCounts& collisions, int steps_in_contact,
                       double min_clearance_m, double avoiding_s, double mean_samples_evaluated) {
             RobotMetrics r;
             r.name = std::move(name);
             r.role = role;
             r.mean_v = mean_v;
             r.mean_w = mean_w;
             r.mean_abs_w = mean_abs_w;
             r.distance_m = distance_m;
             r.time_to_target_s = time_to_target_s;
             r.formation_error = formation_error;
             r.collisions = collisions;
             r.steps_in_contact = steps_in_contact;
             r.min_clearance_m = min_clearance_m;
             r.avoiding_s = avoiding_s;
             r.mean_samples_evaluated = mean_samples_evaluated;
             return r;
           }),
           py::arg("name") = rm0.name, py::arg("role") = rm0.role, py::arg("mean_v") = rm0.mean_v,
           py::arg("mean_w") = rm0.mean_w, py::arg("mean_abs_w") = rm0.mean_abs_w,
           py::arg("distance_m") = rm0.distance_m, py::arg("time_to_target_s") = py::none(),
           py::arg("formation_error") = py::none(),
           py::arg_v("collisions", rm0.collisions, "CollisionCounts()"),
           py::arg("steps_in_contact") = rm0.steps_in_contact,
           py::arg("min_clearance_m") = rm0.min_clearance_m,
           py::arg("avoiding_s") = rm0.avoiding_s,
           py::arg("mean_samples_evaluated") = rm0.mean_samples_evaluated)
      .def_readwrite("name", &RobotMetrics::name)
      .def_readwrite("role", &RobotMetrics::role)
      .def_readwrite("mean_v", &RobotMetrics::mean_v,
                     "m/s, over every step of the run (standing still counts)")
      .def_readwrite("mean_w", &RobotMetrics::mean_w, "rad/s")
      .def_readwrite("mean_abs_w", &RobotMetrics::mean_abs_w, "rad/s")
      .def_readwrite("distance_m", &RobotMetrics::distance_m, "Path length driven (m)")
      .def_readwrite("time_to_target_s", &RobotMetrics::time_to_target_s,
                     "Path followers that arrived: when (s); else None")
      .def_property(
          "formation_error", [](const RobotMetrics& r) { return r.formation_error; },
          [](RobotMetrics& r, std::optional<FormationErrorStats> v) { r.formation_error = v; },
          "Followers: FormationErrorStats (a copy); else None")
      .def_readwrite("collisions", &RobotMetrics::collisions, "Contact episodes by class")
      .def_readwrite("steps_in_contact", &RobotMetrics::steps_in_contact)
      .def_readwrite("min_clearance_m", &RobotMetrics::min_clearance_m,
                     "Least clearance over the run (m), negative = overlap, inf = nothing in "
                     "range")
      .def_readwrite("avoiding_s", &RobotMetrics::avoiding_s,
                     "Time the executed command differed from the preferred one (s)")
      .def_readwrite("mean_samples_evaluated", &RobotMetrics::mean_samples_evaluated)
      .def_readwrite("at_fault", &RobotMetrics::at_fault,
                     "Episodes that began while this robot moved (faster than moving_threshold_mps)")
      .def_readwrite("passive", &RobotMetrics::passive, "Episodes that began while it stood still")
      .def_readwrite("stalls", &RobotMetrics::stalls, "Stall episodes")
      .def_readwrite("stalled_s", &RobotMetrics::stalled_s, "Time spent stalled (s)")
      .def_readwrite("w_sign_changes_per_min", &RobotMetrics::w_sign_changes_per_min,
                     "Oscillation: sign changes of w per minute")
      .def_readwrite("max_linear_accel_mps2", &RobotMetrics::max_linear_accel_mps2,
                     "Largest |dv/dt| executed (m/s^2), from rest at t = 0")
      .def_readwrite("max_angular_accel_radps2", &RobotMetrics::max_angular_accel_radps2,
                     "Largest |dw/dt| executed (rad/s^2), from rest at t = 0")
      .def_readwrite("accel_limit_violations", &RobotMetrics::accel_limit_violations,
                     "Steps whose executed change exceeded the drive's acceleration limits "
                     "(0 when the limits are applied)")
      .def("to_dict", &robot_metrics_to_dict,
           "Plain Python types for JSON: role as 'leader' / 'follower' / 'independent', None "
           "for absent values, nested dicts for formation_error and collisions.");
  add_struct_protocols(robot_metrics, {"name", "role", "mean_v", "mean_w", "mean_abs_w",
                                       "distance_m", "time_to_target_s", "formation_error",
                                       "collisions", "steps_in_contact", "min_clearance_m",
                                       "avoiding_s", "mean_samples_evaluated", "at_fault",
                                       "passive", "stalls", "stalled_s",
                                       "w_sign_changes_per_min", "max_linear_accel_mps2",
                                       "max_angular_accel_radps2", "accel_limit_violations"});

  const RunMetrics run0{};
  py::class_<RunMetrics> run_metrics(m, "RunMetrics", "What a run did, per robot and in total.");
  run_metrics
      .def(py::init([](double dt_s, double duration_s, std::size_t steps, bool completed,
                       std::vector<RobotMetrics> robots, const CollisionCounts& collisions,
                       int steps_in_contact, double min_clearance_m,
                       double mean_samples_evaluated) {
             RunMetrics r;
             r.dt_s = dt_s;
             r.duration_s = duration_s;
             r.steps = steps;
             r.completed = completed;
             r.robots = std::move(robots);
             r.collisions = collisions;
             r.steps_in_contact = steps_in_contact;
             r.min_clearance_m = min_clearance_m;
             r.mean_samples_evaluated = mean_samples_evaluated;
             return r;
           }),
           py::arg("dt_s") = run0.dt_s, py::arg("duration_s") = run0.duration_s,
           py::arg("steps") = run0.steps, py::arg("completed") = run0.completed,
           py::arg_v("robots", std::vector<RobotMetrics>{}, "[]"),
           py::arg_v("collisions", run0.collisions, "CollisionCounts()"),
           py::arg("steps_in_contact") = run0.steps_in_contact,
           py::arg("min_clearance_m") = run0.min_clearance_m,
           py::arg("mean_samples_evaluated") = run0.mean_samples_evaluated)
      .def_readwrite("dt_s", &RunMetrics::dt_s, "s")
      .def_readwrite("duration_s", &RunMetrics::duration_s, "s")
      .def_readwrite("steps", &RunMetrics::steps)
      .def_readwrite("completed", &RunMetrics::completed,
                     "Every path follower reached its goal before the time limit")
      .def_property(
          "robots", [](const RunMetrics& r) { return r.robots; },
          [](RunMetrics& r, std::vector<RobotMetrics> v) { r.robots = std::move(v); },
          "One RobotMetrics per robot (a list of copies)")
      .def_readwrite("collisions", &RunMetrics::collisions, "Episodes over all robots")
      .def_readwrite("steps_in_contact", &RunMetrics::steps_in_contact)
      .def_readwrite("min_clearance_m", &RunMetrics::min_clearance_m,
                     "m; inf when nothing was ever in range")
      .def_readwrite("mean_samples_evaluated", &RunMetrics::mean_samples_evaluated,
                     "Per robot per step")
      .def_readwrite("at_fault", &RunMetrics::at_fault,
                     "At-fault episodes summed over robots (a robot-robot one counts for each mover)")
      .def_readwrite("passive", &RunMetrics::passive, "Passive episodes summed over robots")
      .def_readwrite("stalls", &RunMetrics::stalls, "Stall episodes over all robots")
      .def_readwrite("reshapes", &RunMetrics::reshapes, "Shape changes of all formations")
      .def_readwrite("accel_limit_violations", &RunMetrics::accel_limit_violations,
                     "Steps over the acceleration limits, summed over robots")
      .def("to_dict", &run_metrics_to_dict,
           "Plain Python types for JSON, robots as a list of RobotMetrics.to_dict().");
  add_struct_protocols(run_metrics, {"dt_s", "duration_s", "steps", "completed", "robots",
                                     "collisions", "steps_in_contact", "min_clearance_m",
                                     "mean_samples_evaluated", "at_fault", "passive", "stalls",
                                     "reshapes", "accel_limit_violations"});
}

}  // namespace vofleet_py
