// A leader and two followers in a V drive 12 m along +x past a box while a human walks
// across their path. Prints the metrics; exits 1 if the run did not complete or any robot
// touched anything. Its Python twin is formation_demo.py.
#include <cstdio>

#include <vofleet/sim.hpp>

int main() {
  using namespace vofleet;
  WorldConfig world;
  world.dt_s = 0.1;
  world.time_limit_s = 60.0;
  world.linger_s = 3.0;

  RobotConfig leader;
  leader.name = "leader";
  leader.start = {0.0, 0.0, 0.0};
  leader.path = {{0.0, 0.0}, {12.0, 0.0}};
  world.robots.push_back(leader);

  const std::vector<SlotOffset> slots = v_formation(2, 1.5, 0.6);
  for (int k = 0; k < 2; ++k) {
    RobotConfig follower;
    follower.name = "follower" + std::to_string(k + 1);
    follower.leader = "leader";
    follower.slot = slots[static_cast<std::size_t>(k)];
    const Vec2 start = slot_position(leader.start, follower.slot);
    follower.start = {start.x(), start.y(), 0.0};
    follower.drive.v_max_mps = 0.65;
    world.robots.push_back(follower);
  }

  HumanConfig human;
  human.name = "walker";
  human.start = {7.0, 5.0};
  human.velocity = {0.0, -0.4};
  world.humans.push_back(human);
  world.statics.push_back(StaticObstacle::make_box({4.0, 0.3}, 0.6, 0.6, 0.0, "crate"));

  Simulation sim(world);
  const RunMetrics m = sim.run();
  std::printf("vofleet %s: %s after %.1f s, %d collisions, min clearance %.3f m\n", version,
              to_string(sim.state()), m.duration_s, m.collisions.total(), m.min_clearance_m);
  for (const RobotMetrics& r : m.robots) {
    std::printf("  %-10s %-9s mean v %.3f m/s  distance %.2f m", r.name.c_str(), to_string(r.role),
                r.mean_v, r.distance_m);
    if (r.time_to_target_s) std::printf("  time to target %.1f s", *r.time_to_target_s);
    if (r.formation_error) std::printf("  formation error mean %.3f m", r.formation_error->mean);
    std::printf("\n");
  }
  return m.completed && m.collisions.total() == 0 ? 0 : 1;
}
