// The controller inside the simulation: the simulation derives each robot's ControllerConfig
// (its symmetry seed from the world's and the robot's name), and a loop written here that calls
// each robot's own Controller, as firmware would, gives the simulation's commands step for step.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "vofleet/controller.hpp"
#include "vofleet/error.hpp"
#include "vofleet/sim/human.hpp"
#include "vofleet/sim/simulation.hpp"

namespace {

using namespace vofleet;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// The simulation seeds each robot from WorldConfig::symmetry_seed and its name, not its index.
TEST(ControllerSymmetryBreaking, TheSimulationSeedsEachRobotFromTheWorldAndItsName) {
  EXPECT_EQ(robot_symmetry_seed(3, "r1"), robot_symmetry_seed(3, "r1"));
  EXPECT_NE(robot_symmetry_seed(3, "r1"), robot_symmetry_seed(3, "r2"));
  EXPECT_NE(robot_symmetry_seed(3, "r1"), robot_symmetry_seed(4, "r1"));
  WorldConfig world;
  RobotConfig robot;
  robot.name = "r1";
  robot.path = {{0, 0}, {1, 0}};
  robot.speed_spread = 0.2;
  world.symmetry_seed = 3;
  world.robots = {robot};
  const ControllerConfig built = controller_config(robot, world);
  EXPECT_EQ(built.speed_spread, 0.2);
  EXPECT_EQ(built.symmetry_seed, robot_symmetry_seed(3, "r1"));
  // Out of [0, 0.5]: a ConfigError naming the field, in the robot's configuration too.
  for (double bad : {-0.1, 0.6, kNan}) {
    RobotConfig r = robot;
    r.speed_spread = bad;
    try {
      r.validate();
      ADD_FAILURE() << "speed_spread " << bad << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("speed_spread"), std::string::npos) << e.what();
    }
  }
}

// The paper-like scene run twice: by the Simulation, and by a loop written here that builds
// each robot's perception and calls its own Controller, as firmware would.
WorldConfig formation_scene() {
  WorldConfig w;
  w.dt_s = 0.1;
  w.time_limit_s = 45.0;
  w.linger_s = 2.0;
  RobotConfig lead;
  lead.name = "lead";
  lead.path = {{0, 0}, {14, 0}};
  w.robots.push_back(lead);
  for (FormationSide side : {FormationSide::left, FormationSide::right}) {
    RobotConfig f;
    f.name = side == FormationSide::left ? "left" : "right";
    f.leader = "lead";
    f.slot = v_slot(1.5, 0.5236, side);
    const Vec2 s = slot_position(lead.start, f.slot);
    f.start = {s.x(), s.y(), 0};
    f.drive.v_max_mps = 0.65;
    w.robots.push_back(f);
  }
  HumanConfig h1;
  h1.start = {12, 0.1};
  h1.velocity = {-0.5, 0};
  HumanConfig h2;
  h2.start = {8, -6};
  h2.velocity = {0, 0.5};
  w.humans = {h1, h2};
  w.statics.push_back(StaticObstacle::make_box({4.0, 0.75}, 0.6, 0.6));
  w.statics.push_back(StaticObstacle::make_circle({10.5, -0.75}, 0.35));
  return w;
}


TEST(Controller, SameCommandsAsTheSimulationStepForStep) {
  const WorldConfig world = formation_scene();
  Simulation sim(world);
  const std::size_t n = world.robots.size();
  std::vector<Controller> controllers;
  for (const RobotConfig& rc : world.robots) {
    const ControllerConfig cc = controller_config(rc, world);
    controllers.push_back(rc.is_follower() ? Controller::follower(cc, rc.slot)
                                           : Controller::path_follower(cc, rc.path));
  }
  std::vector<Pose2> pose;
  std::vector<Twist> command(n);
  for (const RobotConfig& rc : world.robots) pose.push_back(rc.start);
  std::vector<Human> humans(world.humans.begin(), world.humans.end());
  int steps = 0, avoiding = 0;
  while (sim.state() == RunState::running && steps < 400) {
    std::vector<Twist> next(n);
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<MovingDisc> discs;
      for (std::size_t j = 0; j < n; ++j) {
        // Another robot that avoids too (reciprocating), as the simulation tells its robots.
        if (j != i) {
          discs.push_back({pose[j].position(), velocity_vector(pose[j], command[j]), 0.3, static_cast<int>(j), true});
        }
      }
      for (std::size_t h = 0; h < humans.size(); ++h) {
        discs.push_back({humans[h].position(), humans[h].velocity(), humans[h].radius_m(), static_cast<int>(n + h)});
      }
      Perception in;
      in.pose = pose[i];
      in.velocity = command[i];
      in.dt_s = world.dt_s;
      in.has_leader = world.robots[i].is_follower();
      in.leader_pose = pose[0];
      in.neighbours = discs.data();
      in.neighbour_count = discs.size();
      in.statics = world.statics.data();
      in.static_count = world.statics.size();
      const ControlOutput out = controllers[i].update(in);
      next[i] = out.command;
      if (out.plan != PlanStatus::free) ++avoiding;
    }
    sim.step();
    ++steps;
    for (std::size_t i = 0; i < n; ++i) {
      SCOPED_TRACE("step " + std::to_string(steps) + " robot " + std::to_string(i));
      ASSERT_EQ(next[i].v, sim.robots()[i].command.v);
      ASSERT_EQ(next[i].w, sim.robots()[i].command.w);
      command[i] = next[i];
      pose[i] = integrate(pose[i], command[i], world.dt_s);
      ASSERT_EQ(pose[i].x, sim.robots()[i].pose.x);
      ASSERT_EQ(pose[i].y, sim.robots()[i].pose.y);
    }
    for (Human& h : humans) h.step(world.dt_s);
  }
  EXPECT_EQ(sim.state(), RunState::completed);
  EXPECT_GT(avoiding, 0) << "the scene made the planners work";
  EXPECT_EQ(sim.metrics().collisions.total(), 0);
}

}  // namespace
