// Binding of world_config.hpp: a world's robots, formations and sensing, and what follows from
// it for each robot.
#include <string>
#include <utility>
#include <vector>

#include "bind_common.hpp"
#include "bind_fields.hpp"
#include "control/bind_robot_params.hpp"
#include "vofleet/sim/world_config.hpp"

namespace vofleet_py {

using namespace vofleet;

void init_world(py::module_& m) {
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

  py::class_<RobotConfig> robot(
      m, "RobotConfig",
      "A robot that follows its own path (Pure Pursuit) or holds a slot of a named leader.");
  robot.def_readwrite("name", &RobotConfig::name)
      .def_readwrite("start", &RobotConfig::start)
      .def_property(
          "path", [](const RobotConfig& r) { return points_to_array(r.path, false); },
          [](RobotConfig& r, const py::handle& points) {
            r.path = points_from_python(points, "RobotConfig.path");
          },
          "(N, 2) waypoints (m), non-empty for a path follower; a read-only copy, assign to "
          "change")
      .def_readwrite("leader", &RobotConfig::leader, "Name of the leader: non-empty for a follower")
      .def_readwrite("slot", &RobotConfig::slot, "The follower's slot in the leader's frame");
  def_robot_params_parts(robot);
  def_fields_with_parts(
      robot,
      +[](std::string name, const Pose2& start, const py::handle& path, std::string leader, const SlotOffset& slot,
          const DiffDriveParams& drive, const PurePursuitParams& pursuit, const SlotTrackerParams& tracker,
          const VoParams& vo, const DetourParams& detour, const LeaderSlowdownParams& leader_slowdown) {
        RobotConfig r;
        r.name = std::move(name);
        r.start = start;
        r.path = points_from_python(path, "RobotConfig.path");
        r.leader = std::move(leader);
        r.slot = slot;
        set_robot_params(r, drive, pursuit, tracker, vo, detour, leader_slowdown);
        return r;
      },
      std::tuple_cat(std::make_tuple(py::arg("name") = "", py::arg_v("start", Pose2{}, "Pose2()"),
                                     py::arg_v("path", py::tuple(), "()"), py::arg("leader") = "",
                                     py::arg_v("slot", SlotOffset{}, "SlotOffset()")),
                     robot_params_args()));
  robot.def("is_follower", &RobotConfig::is_follower)
      .def("validate", &RobotConfig::validate, py::arg("prefix") = "robot",
           "Raises ConfigError naming `prefix.field` when a value is out of range.");

  py::enum_<RobotRole>(m, "RobotRole")
      .value("leader", RobotRole::leader)
      .value("follower", RobotRole::follower)
      .value("independent", RobotRole::independent);

  py::class_<SensingParams> sensing(
      m, "SensingParams",
      "How every robot perceives the other robots and the humans: seeded Gaussian noise, a range "
      "and a latency (static obstacles and the leader pose stay exact). The defaults perceive "
      "everything exactly.");
  def_fields(sensing);
  sensing
      .def("latency_steps", &SensingParams::latency_steps, py::arg("dt_s"),
           "Whole control periods of latency: round(latency_s / dt_s).")
      .def("validate", &SensingParams::validate, py::arg("dt_s"), py::arg("prefix") = "sensing",
           "Raises ConfigError naming `prefix.field` when a value is out of range.");

  py::class_<WorldConfig> world(m, "WorldConfig",
                                "A world of robots, humans and static obstacles. The lists are "
                                "copies: assign a whole list to change one.");
  world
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
                     "SensingParams: what the robots perceive of each other and the humans");
  def_fields_with_parts(
      world,
      +[](std::vector<RobotConfig> robots, std::vector<HumanConfig> humans, std::vector<StaticObstacle> statics,
          std::vector<FormationConfig> formations, const SensingParams& sensing) {
        WorldConfig w;
        w.robots = std::move(robots);
        w.humans = std::move(humans);
        w.statics = std::move(statics);
        w.formations = std::move(formations);
        w.sensing = sensing;
        return w;
      },
      std::make_tuple(py::arg_v("robots", std::vector<RobotConfig>{}, "[]"),
                      py::arg_v("humans", std::vector<HumanConfig>{}, "[]"),
                      py::arg_v("statics", std::vector<StaticObstacle>{}, "[]"),
                      py::arg_v("formations", std::vector<FormationConfig>{}, "[]"),
                      py::arg_v("sensing", SensingParams{}, "SensingParams()")));
  world.def("validate", &WorldConfig::validate,
            "Checks every field (names like robots[2].drive.v_max_mps), unique names, that each "
            "leader exists and is not the robot itself, and that leaders form no cycle; raises "
            "ConfigError.");

  m.def("robot_symmetry_seed", &robot_symmetry_seed, py::arg("seed"), py::arg("name"),
        "The seed of a robot's symmetry breaking: SplitMix64 of `seed` and the FNV-1a hash of its name.");
  m.def("controller_config", &controller_config, py::arg("robot"), py::arg("world"),
        "The ControllerConfig of `robot` in `world`, as the Simulation builds it (capacities "
        "that never truncate what the world holds).");
  m.def("robot_roles", &robot_roles, py::arg("world"),
        "The RobotRole of each robot of `world`, in order, as Simulation.roles gives them: a robot "
        "with a leader is a follower, a path follower that another robot names as its leader is a "
        "leader, any other is independent.");
}

}  // namespace vofleet_py
