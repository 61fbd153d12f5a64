// A robot's control loop at 100 Hz, as it would run next to the motor drivers: read odometry
// and the obstacles the robot perceives, call the controller, turn its (v, w) into wheel
// speeds with the inverse kinematics (eq 2). Here the "hardware" is simulated: the wheels
// follow their set points and odometry integrates them (eq 1), a person walks across the
// robot's path and a box stands beside it. Links vofleet::control only (no FCL).
//
// Prints the run and the controller's cost per call; exits 1 if the robot did not arrive or
// came closer to anything than the sum of radii.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include <vofleet/controller.hpp>

int main() {
  using namespace vofleet;
  using Clock = std::chrono::steady_clock;

  ControllerConfig config;  // the defaults: Table I's drive (track 0.5 m, 0.5 m/s, 1 rad/s)
  config.drive.wheel_speed_max_radps = 6.0;      // rad/s at the motor
  config.drive.accel_max_mps2 = 1.0;             // m/s^2
  config.drive.angular_accel_max_radps2 = 2.0;   // rad/s^2
  Controller controller = Controller::path_follower(config, {{0.0, 0.0}, {10.0, 0.0}});

  const double dt = 0.01;  // 100 Hz
  Pose2 odometry{0.0, 0.0, 0.0};
  Twist measured{};  // (v, w) from the wheel encoders
  // What the robot perceives: one person walking across, one box beside the path.
  std::vector<MovingDisc> people{{{6.0, -3.0}, {0.0, 0.5}, 0.3, 1}};
  const std::vector<StaticObstacle> boxes{StaticObstacle::make_box({3.0, 0.9}, 0.8, 0.6, 0.0, "box")};

  double worst_us = 0.0, total_us = 0.0, least_gap = 1e9;
  int cycles = 0;
  for (; cycles < 6000 && !controller.reached(); ++cycles) {
    Perception in;
    in.pose = odometry;
    in.velocity = measured;
    in.neighbours = people.data();
    in.neighbour_count = people.size();
    in.statics = boxes.data();
    in.static_count = boxes.size();
    in.dt_s = dt;

    const auto start = Clock::now();
    const ControlOutput out = controller.update(in);
    const double us = std::chrono::duration<double, std::micro>(Clock::now() - start).count();
    worst_us = std::max(worst_us, us);
    total_us += us;

    // To the motor drivers: wheel speed set points (rad/s), eq (2).
    const WheelSpeeds set_point = inverse_kinematics(out.command, config.drive);
    // The simulated hardware: the wheels reach their set points; odometry integrates eq (1).
    measured = forward_kinematics(set_point, config.drive);
    odometry = integrate(odometry, measured, dt);
    for (MovingDisc& p : people) p.position += p.velocity * dt;

    least_gap = std::min(least_gap, (odometry.position() - people[0].position).norm() - 0.6);
    least_gap = std::min(least_gap, point_obstacle_distance(boxes[0], odometry.position()) - 0.3);
  }
  const bool arrived = controller.reached();
  std::printf("firmware_loop: %s after %.2f s (%d cycles at 100 Hz), least gap %.3f m\n",
              arrived ? "arrived" : "did not arrive", cycles * dt, cycles, least_gap);
  std::printf("controller cost per call: mean %.1f us, worst %.1f us\n", total_us / cycles, worst_us);
  return arrived && least_gap >= 0.0 ? 0 : 1;
}
