// Binding of world_config.hpp: a world's robots, formations and sensing, and what follows from
// it for each robot.
#include <string>
#include <utility>
#include <vector>

#include "bind_common.hpp"
#include "bind_fields.hpp"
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
  def_fields(sensing);
  sensing
      .def("latency_steps", &SensingParams::latency_steps, py::arg("dt_s"),
           "Whole control periods of latency: round(latency_s / dt_s).")
      .def("validate", &SensingParams::validate, py::arg("dt_s"), py::arg("prefix") = "sensing",
           "Raises ConfigError naming `prefix.field` when a value is out of range.");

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
