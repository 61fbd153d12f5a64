// Binding of human.hpp, collision_world.hpp and simulation.hpp: the world, its run and what
// a run records.
//
// Lifetimes: everything a Simulation hands out is a copy (robots, humans, config, recording,
// metrics), so it stays valid after the Simulation is gone and does not change as it steps;
// only `Simulation.collisions` is a live view of the simulation's own collision world, and it
// keeps the Simulation alive.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "bind_common.hpp"
#include "vofleet/sim/collision_world.hpp"
#include "vofleet/sim/human.hpp"
#include "vofleet/sim/simulation.hpp"

namespace vofleet_py {

using namespace vofleet;

namespace {

/// A read-write property over a std::vector<T> member, seen from Python as a 1-D array copy.
template <class C, class T>
void def_series(py::class_<C>& cls, const char* name, std::vector<T> C::*member, const char* doc) {
  const std::string field = cls.attr("__name__").template cast<std::string>() + "." + name;
  cls.def_property(
      name, [member](const C& c) { return vector_to_array(c.*member); },
      [member, field](C& c, const py::handle& values) {
        c.*member = vector_from_python<T>(values, field);
      },
      doc);
}

py::dict counts_to_dict(const CollisionCounts& c) {
  py::dict d;
  d["robot_robot"] = c.robot_robot;
  d["robot_human"] = c.robot_human;
  d["robot_static"] = c.robot_static;
  d["total"] = c.total();
  return d;
}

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

/// A CollisionWorld that Python did not create (Simulation.collisions) is the simulation's
/// own: updating it would corrupt the run's contact counts.
bool owned_by_python(const py::handle& self) {
  return reinterpret_cast<py::detail::instance*>(self.ptr())->owned;
}

void bind_social_force(py::module_& m) {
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
}

void bind_human(py::module_& m) {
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

void bind_collisions(py::module_& m) {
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

void bind_configs(py::module_& m) {
  py::class_<FormationConfig> formation(
      m, "FormationConfig",
      "A formation that reshapes: a leader, its followers (names, in slot order) and its shapes "
      "(preferred first).");
  formation
      .def(py::init([](std::string leader, std::vector<std::string> followers,
                       std::vector<FormationShape> shapes, const ReshapeParams& reshape) {
             FormationConfig f;
             f.leader = std::move(leader);
             f.followers = std::move(followers);
             f.shapes = std::move(shapes);
             f.reshape = reshape;
             return f;
           }),
           py::arg("leader") = "", py::arg_v("followers", std::vector<std::string>{}, "[]"),
           py::arg_v("shapes", std::vector<FormationShape>{}, "[]"),
           py::arg_v("reshape", ReshapeParams{}, "ReshapeParams()"))
      .def_readwrite("leader", &FormationConfig::leader, "Name of the leader")
      .def_property(
          "followers", [](const FormationConfig& f) { return f.followers; },
          [](FormationConfig& f, std::vector<std::string> v) { f.followers = std::move(v); },
          "Names of the followers (a list of copies)")
      .def_property(
          "shapes", [](const FormationConfig& f) { return f.shapes; },
          [](FormationConfig& f, std::vector<FormationShape> v) { f.shapes = std::move(v); },
          "The shapes, preferred first (a list of copies)")
      .def_readwrite("reshape", &FormationConfig::reshape)
      .def("validate", &FormationConfig::validate, py::arg("prefix") = "formation");
  add_struct_protocols(formation, {"leader", "followers", "shapes", "reshape"});

  const RobotConfig r0{};
  py::class_<RobotConfig> robot(
      m, "RobotConfig",
      "A robot that follows its own path (Pure Pursuit) or holds a slot of a named leader.");
  robot
      .def(py::init([](std::string name, double radius_m, const Pose2& start,
                       const DiffDriveParams& drive, const py::handle& path, std::string leader,
                       const SlotOffset& slot, const PurePursuitParams& pursuit,
                       const SlotTrackerParams& tracker, const VoParams& vo,
                       const DetourParams& detour, bool avoidance,
                       const LeaderSlowdownParams& leader_slowdown, double speed_spread) {
             RobotConfig r;
             r.name = std::move(name);
             r.radius_m = radius_m;
             r.start = start;
             r.drive = drive;
             r.path = points_from_python(path, "RobotConfig.path");
             r.leader = std::move(leader);
             r.slot = slot;
             r.pursuit = pursuit;
             r.tracker = tracker;
             r.vo = vo;
             r.detour = detour;
             r.avoidance = avoidance;
             r.leader_slowdown = leader_slowdown;
             r.speed_spread = speed_spread;
             return r;
           }),
           py::arg("name") = r0.name, py::arg("radius_m") = r0.radius_m,
           py::arg_v("start", r0.start, "Pose2()"),
           py::arg_v("drive", r0.drive, "DiffDriveParams()"), py::arg_v("path", py::tuple(), "()"),
           py::arg("leader") = r0.leader, py::arg_v("slot", r0.slot, "SlotOffset()"),
           py::arg_v("pursuit", r0.pursuit, "PurePursuitParams()"),
           py::arg_v("tracker", r0.tracker, "SlotTrackerParams()"),
           py::arg_v("vo", r0.vo, "VoParams()"), py::arg_v("detour", r0.detour, "DetourParams()"),
           py::arg("avoidance") = r0.avoidance,
           py::arg_v("leader_slowdown", r0.leader_slowdown, "LeaderSlowdownParams()"),
           py::arg("speed_spread") = r0.speed_spread)
      .def_readwrite("name", &RobotConfig::name)
      .def_readwrite("radius_m", &RobotConfig::radius_m, "Footprint radius (m); > 0")
      .def_readwrite("start", &RobotConfig::start)
      .def_readwrite("drive", &RobotConfig::drive)
      .def_property(
          "path", [](const RobotConfig& r) { return points_to_array(r.path, false); },
          [](RobotConfig& r, const py::handle& points) {
            r.path = points_from_python(points, "RobotConfig.path");
          },
          "(N, 2) waypoints (m), non-empty for a path follower; a read-only copy, assign to "
          "change")
      .def_readwrite("leader", &RobotConfig::leader, "Name of the leader: non-empty for a follower")
      .def_readwrite("slot", &RobotConfig::slot, "The follower's slot in the leader's frame")
      .def_readwrite("pursuit", &RobotConfig::pursuit)
      .def_readwrite("tracker", &RobotConfig::tracker)
      .def_readwrite("vo", &RobotConfig::vo)
      .def_readwrite("detour", &RobotConfig::detour)
      .def_readwrite("avoidance", &RobotConfig::avoidance,
                     "False: the preferred command goes to the wheels unfiltered, and detours "
                     "are off too")
      .def_readwrite("leader_slowdown", &RobotConfig::leader_slowdown,
                     "A path follower that leads: slow down while its followers lag (off by default)")
      .def_readwrite("speed_spread", &RobotConfig::speed_spread,
                     "Seeded symmetry breaking: the preferred command is scaled by a factor drawn "
                     "once from [1 - speed_spread, 1] (seed: WorldConfig.symmetry_seed and the "
                     "name); in [0, 0.5], 0 = off")
      .def("is_follower", &RobotConfig::is_follower)
      .def("validate", &RobotConfig::validate, py::arg("prefix") = "robot",
           "Raises ConfigError naming `prefix.field` when a value is out of range.");
  add_struct_protocols(robot, {"name", "radius_m", "start", "drive", "path", "leader", "slot",
                               "pursuit", "tracker", "vo", "detour", "avoidance", "leader_slowdown",
                               "speed_spread"});

  py::enum_<RobotRole>(m, "RobotRole")
      .value("leader", RobotRole::leader)
      .value("follower", RobotRole::follower)
      .value("independent", RobotRole::independent);

  py::class_<SensingParams> sensing(
      m, "SensingParams",
      "How every robot perceives the other robots and the humans: seeded Gaussian noise, a range "
      "and a latency (static obstacles and the leader pose stay exact). The defaults perceive "
      "everything exactly.");
  sensing.def(py::init<>())
      .def_readwrite("position_sigma_m", &SensingParams::position_sigma_m,
                     "Standard deviation of each coordinate of the noise on a perceived position "
                     "(m), drawn every step; >= 0")
      .def_readwrite("velocity_sigma_mps", &SensingParams::velocity_sigma_mps,
                     "The same for the perceived velocity (m/s); >= 0")
      .def_readwrite("range_m", &SensingParams::range_m,
                     "Discs whose edge is farther than this are not perceived (m); > 0, inf = no limit")
      .def_readwrite("latency_s", &SensingParams::latency_s,
                     "The others are seen as they were this long ago (s), rounded to whole control "
                     "periods; >= 0, at most 1000 periods")
      .def_readwrite("seed", &SensingParams::seed,
                     "Seed of the noise; robot i draws from mt19937_64(stream_seed(seed, i))")
      .def("latency_steps", &SensingParams::latency_steps, py::arg("dt_s"),
           "Whole control periods of latency: round(latency_s / dt_s).")
      .def("validate", &SensingParams::validate, py::arg("dt_s"), py::arg("prefix") = "sensing",
           "Raises ConfigError naming `prefix.field` when a value is out of range.");
  add_struct_protocols(sensing, {"position_sigma_m", "velocity_sigma_mps", "range_m", "latency_s", "seed"});

  const WorldConfig w0{};
  py::class_<WorldConfig> world(m, "WorldConfig",
                                "A world of robots, humans and static obstacles. The lists are "
                                "copies: assign a whole list to change one.");
  world
      .def(py::init([](double dt_s, double time_limit_s, double linger_s, int max_neighbours,
                       bool check_collisions, bool record, double clearance_range_m,
                       std::vector<RobotConfig> robots, std::vector<HumanConfig> humans,
                       std::vector<StaticObstacle> statics) {
             WorldConfig w;
             w.dt_s = dt_s;
             w.time_limit_s = time_limit_s;
             w.linger_s = linger_s;
             w.max_neighbours = max_neighbours;
             w.check_collisions = check_collisions;
             w.record = record;
             w.clearance_range_m = clearance_range_m;
             w.robots = std::move(robots);
             w.humans = std::move(humans);
             w.statics = std::move(statics);
             return w;
           }),
           py::arg("dt_s") = w0.dt_s, py::arg("time_limit_s") = w0.time_limit_s,
           py::arg("linger_s") = w0.linger_s, py::arg("max_neighbours") = w0.max_neighbours,
           py::arg("check_collisions") = w0.check_collisions, py::arg("record") = w0.record,
           py::arg("clearance_range_m") = w0.clearance_range_m,
           py::arg_v("robots", std::vector<RobotConfig>{}, "[]"),
           py::arg_v("humans", std::vector<HumanConfig>{}, "[]"),
           py::arg_v("statics", std::vector<StaticObstacle>{}, "[]"))
      .def_readwrite("dt_s", &WorldConfig::dt_s, "Control and integration period (s); > 0")
      .def_readwrite("time_limit_s", &WorldConfig::time_limit_s,
                     "The run stops here at the latest (s); > 0")
      .def_readwrite("linger_s", &WorldConfig::linger_s,
                     "After every path follower has reached its goal the run goes on this long "
                     "(s); >= 0")
      .def_readwrite("max_neighbours", &WorldConfig::max_neighbours,
                     "Moving discs given to each robot's planner, nearest first; >= 1")
      .def_readwrite("check_collisions", &WorldConfig::check_collisions,
                     "Count contacts with the FCL world every step")
      .def_readwrite("record", &WorldConfig::record, "Keep the time series")
      .def_readwrite("clearance_range_m", &WorldConfig::clearance_range_m,
                     "Clearance is measured up to this distance (m); > 0")
      .def_readwrite("moving_threshold_mps", &WorldConfig::moving_threshold_mps,
                     "A robot faster than this (m/s) when a contact begins is at fault, slower it "
                     "is passive; >= 0")
      .def_readwrite("stall_window_s", &WorldConfig::stall_window_s,
                     "A robot not at its goal that moves less than stall_distance_m in this "
                     "time (s) is stalled; > 0")
      .def_readwrite("stall_distance_m", &WorldConfig::stall_distance_m, "m; > 0")
      .def_readwrite("threads", &WorldConfig::threads,
                     "Threads for the robots' controllers in a step (1: the caller only, 0: one "
                     "per core; at most one per 64 robots); the results do not depend on it")
      .def_property(
          "robots", [](const WorldConfig& w) { return w.robots; },
          [](WorldConfig& w, std::vector<RobotConfig> v) { w.robots = std::move(v); },
          "A list of copies")
      .def_property(
          "humans", [](const WorldConfig& w) { return w.humans; },
          [](WorldConfig& w, std::vector<HumanConfig> v) { w.humans = std::move(v); },
          "A list of copies")
      .def_property(
          "statics", [](const WorldConfig& w) { return w.statics; },
          [](WorldConfig& w, std::vector<StaticObstacle> v) { w.statics = std::move(v); },
          "A list of copies")
      .def_property(
          "formations", [](const WorldConfig& w) { return w.formations; },
          [](WorldConfig& w, std::vector<FormationConfig> v) { w.formations = std::move(v); },
          "FormationConfig of each formation that reshapes (a list of copies)")
      .def_readwrite("sensing", &WorldConfig::sensing,
                     "SensingParams: what the robots perceive of each other and the humans")
      .def_readwrite("symmetry_seed", &WorldConfig::symmetry_seed,
                     "Seed of the robots' symmetry breaking (RobotConfig.speed_spread)")
      .def("validate", &WorldConfig::validate,
           "Checks every field (names like robots[2].drive.v_max_mps), unique names, that each "
           "leader exists and is not the robot itself, and that leaders form no cycle; raises "
           "ConfigError.");
  add_struct_protocols(world, {"dt_s", "time_limit_s", "linger_s", "max_neighbours",
                               "check_collisions", "record", "clearance_range_m",
                               "moving_threshold_mps", "stall_window_s", "stall_distance_m",
                               "threads", "robots", "humans", "statics", "formations", "sensing",
                               "symmetry_seed"});
}

void bind_results(py::module_& m) {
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
      [](const py::object& self) {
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

  m.def("robot_symmetry_seed", &robot_symmetry_seed, py::arg("seed"), py::arg("name"),
        "The seed of a robot's symmetry breaking: SplitMix64 of `seed` and the FNV-1a hash of its name.");
  m.def("controller_config", &controller_config, py::arg("robot"), py::arg("world"),
        "The ControllerConfig of `robot` in `world`, as the Simulation builds it (capacities "
        "that never truncate what the world holds).");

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
}

void bind_sim(py::module_& m) {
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

}  // namespace

void init_simulation(py::module_& m) {
  bind_social_force(m);
  bind_human(m);
  bind_collisions(m);
  bind_configs(m);
  bind_results(m);
  bind_sim(m);
}

}  // namespace vofleet_py
