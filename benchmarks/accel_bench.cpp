// What acceleration limits cost the controller: Controller::update() on one seeded scene, run
// once without limits and once with them, in the same process, timed call by call.
//
//   vofleet_accel_bench [--seed S] [--cycles N] [--repeats R] [--linear-accel A] [--angular-accel B]
//                       [--margin M]
//
// The scene: one robot (v_max 1 m/s, w_max 2 rad/s, 16 x 25 samples, dt 0.1 s) drives a long
// zigzag path (16 m x 6 m) through a yard that reaches --margin (12 m) beyond it on every side
// (40 m x 30 m), among 15 walkers (0.3 to 1 m/s, bouncing off the yard's
// edges, never reacting to it) and 7 static obstacles (circles and boxes), every one of them
// given to the controller on every call. The walkers and obstacles come from the seed.
// Two measures, each over `repeats` runs: the same calls (at every cycle both controllers get
// the same perception, timed in turns; the limited one's command moves the robot, since only it
// is executable under the limits), and own runs (each drive moves its own robot through the
// yard, the one without limits first). The mean is over every call of every repeat, the worst
// the largest single call; by status, the mean cost and samples tested of a call.
// Timings are measured and printed, never checked.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "vofleet/controller.hpp"

namespace {

using namespace vofleet;
using Clock = std::chrono::steady_clock;

struct Options {
  unsigned seed = 1;
  int cycles = 3000;
  int repeats = 3;
  double linear_accel = 0.8;   // m/s^2
  double angular_accel = 2.0;  // rad/s^2
  double margin = 12.0;        // m of yard beyond the path on every side
};

struct Yard {
  std::vector<MovingDisc> walkers;
  std::vector<StaticObstacle> statics;
};

// The yard round the path (x 0 to 16 m, y 0 to 6 m), `margin` beyond it on every side.
struct Bounds {
  double x_lo, x_hi, y_lo, y_hi;
};
Bounds bounds_of(double margin) { return {-margin, 16.0 + margin, -margin, 6.0 + margin}; }

Yard make_yard(unsigned seed, const Bounds& b) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> x(b.x_lo + 1.0, b.x_hi - 1.0), y(b.y_lo + 1.0, b.y_hi - 1.0), unit(0.0, 1.0);
  Yard yard;
  for (int k = 0; k < 15; ++k) {
    const double heading = 2.0 * M_PI * unit(rng), speed = 0.3 + 0.7 * unit(rng);
    yard.walkers.push_back({{x(rng), y(rng)}, {speed * std::cos(heading), speed * std::sin(heading)}, 0.3, k, false});
  }
  for (int k = 0; k < 7; ++k) {
    Vec2 c(x(rng), y(rng));
    while (c.norm() < 2.0) c = Vec2(x(rng), y(rng));  // not on the robot's start
    if (k % 2 == 0) {
      yard.statics.push_back(StaticObstacle::make_circle(c, 0.2 + 0.3 * unit(rng)));
    } else {
      yard.statics.push_back(StaticObstacle::make_box(c, 0.4 + 0.8 * unit(rng), 0.3 + 0.5 * unit(rng), M_PI * unit(rng)));
    }
  }
  return yard;
}

std::vector<Vec2> zigzag() {
  std::vector<Vec2> path;
  for (int lap = 0; lap < 20; ++lap) {
    path.emplace_back(0.0, 0.0);
    path.emplace_back(16.0, 0.0);
    path.emplace_back(16.0, 6.0);
    path.emplace_back(0.0, 6.0);
  }
  return path;
}

struct Tally {
  long calls = 0;
  double total_us = 0.0, worst_us = 0.0;
  long samples = 0;
  long by_status[5] = {0, 0, 0, 0, 0};
  double us_by_status[5] = {0, 0, 0, 0, 0};
  long samples_by_status[5] = {0, 0, 0, 0, 0};
};

ControllerConfig config_of(const Options& o, bool limited) {
  ControllerConfig config;
  config.drive.v_max_mps = 1.0;
  config.drive.w_max_radps = 2.0;
  if (limited) {
    config.drive.accel_max_mps2 = o.linear_accel;
    config.drive.angular_accel_max_radps2 = o.angular_accel;
  }
  config.vo.linear_samples = 16;
  config.vo.angular_samples = 25;
  config.max_neighbours = 15;
  config.max_statics = 16;
  return config;
}

void add(Tally& tally, double us, const ControlOutput& out) {
  tally.total_us += us;
  tally.worst_us = std::max(tally.worst_us, us);
  ++tally.calls;
  tally.samples += out.samples_evaluated;
  const int status = static_cast<int>(out.plan);
  ++tally.by_status[status];
  tally.us_by_status[status] += us;
  tally.samples_by_status[status] += out.samples_evaluated;
}

double timed_update(Controller& controller, const Perception& in, ControlOutput& out) {
  const auto start = Clock::now();
  out = controller.update(in);
  return std::chrono::duration<double, std::micro>(Clock::now() - start).count();
}

// One run of the yard. With `same_calls`, both controllers are given the same perception at
// every cycle (the limited one drives, since only its commands are executable under the limits)
// and are timed in turns, in alternating order; else the robot of `separate` drives alone.
void run(const Options& o, bool same_calls, bool separate_limited, Tally& unlimited, Tally& limited) {
  const std::vector<Vec2> path = zigzag();
  Controller free_drive = Controller::path_follower(config_of(o, false), path);
  Controller limited_drive = Controller::path_follower(config_of(o, true), path);
  const Bounds b = bounds_of(o.margin);
  Yard yard = make_yard(o.seed, b);
  const double dt = 0.1;
  Pose2 pose{0.0, 0.0, 0.0};
  Twist velocity;
  for (int cycle = 0; cycle < o.cycles; ++cycle) {
    Perception in;
    in.pose = pose;
    in.velocity = velocity;
    in.neighbours = yard.walkers.data();
    in.neighbour_count = yard.walkers.size();
    in.statics = yard.statics.data();
    in.static_count = yard.statics.size();
    in.dt_s = dt;
    ControlOutput free_out, limited_out;
    if (same_calls) {
      if (cycle % 2 == 0) {
        add(unlimited, timed_update(free_drive, in, free_out), free_out);
        add(limited, timed_update(limited_drive, in, limited_out), limited_out);
      } else {
        add(limited, timed_update(limited_drive, in, limited_out), limited_out);
        add(unlimited, timed_update(free_drive, in, free_out), free_out);
      }
      velocity = limited_out.command;
    } else if (separate_limited) {
      add(limited, timed_update(limited_drive, in, limited_out), limited_out);
      velocity = limited_out.command;
    } else {
      add(unlimited, timed_update(free_drive, in, free_out), free_out);
      velocity = free_out.command;
    }
    pose = integrate(pose, velocity, dt);
    for (MovingDisc& w : yard.walkers) {
      w.position += w.velocity * dt;
      if (w.position.x() < b.x_lo || w.position.x() > b.x_hi) w.velocity.x() = -w.velocity.x();
      if (w.position.y() < b.y_lo || w.position.y() > b.y_hi) w.velocity.y() = -w.velocity.y();
    }
  }
}

void print(const char* name, const Tally& t) {
  std::printf("%-22s calls %ld  mean %7.2f us  worst %8.1f us  samples/call %6.1f  free %ld avoiding %ld "
              "no_admissible %ld braking %ld\n",
              name, t.calls, t.total_us / static_cast<double>(t.calls), t.worst_us,
              static_cast<double>(t.samples) / static_cast<double>(t.calls), t.by_status[0], t.by_status[1],
              t.by_status[2], t.by_status[4]);
  // Where it goes: the mean cost and samples tested of a call of each status.
  std::printf("  by status (mean us, samples):");
  const char* names[5] = {"free", "avoiding", "no_admissible", "invalid", "braking"};
  for (int k = 0; k < 5; ++k) {
    if (t.by_status[k] == 0) continue;
    const auto calls = static_cast<double>(t.by_status[k]);
    std::printf("  %s %.2f, %.1f", names[k], t.us_by_status[k] / calls, static_cast<double>(t.samples_by_status[k]) / calls);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--seed" && has_value) {
      o.seed = static_cast<unsigned>(std::strtoul(argv[++i], nullptr, 10));
    } else if (arg == "--cycles" && has_value) {
      o.cycles = std::atoi(argv[++i]);
    } else if (arg == "--repeats" && has_value) {
      o.repeats = std::atoi(argv[++i]);
    } else if (arg == "--linear-accel" && has_value) {
      o.linear_accel = std::atof(argv[++i]);
    } else if (arg == "--angular-accel" && has_value) {
      o.angular_accel = std::atof(argv[++i]);
    } else if (arg == "--margin" && has_value) {
      o.margin = std::atof(argv[++i]);
    } else {
      std::fprintf(stderr,
                   "usage: %s [--seed S] [--cycles N] [--repeats R] [--linear-accel A] [--angular-accel B] [--margin M]\n",
                   argv[0]);
      return 2;
    }
  }
  if (o.cycles < 1 || o.repeats < 1) return 2;
  std::printf("seed %u, %d cycles x %d repeats, 15 walkers, 7 statics, yard margin %.3g m, 16 x 25 samples, dt 0.1 s\n",
              o.seed, o.cycles, o.repeats, o.margin);
  char name[64];
  std::snprintf(name, sizeof name, "with %.2g m/s2, %.2g rad/s2", o.linear_accel, o.angular_accel);
  auto report = [&](const char* what, const Tally& unlimited, const Tally& limited) {
    std::printf("%s\n", what);
    print("without limits", unlimited);
    print(name, limited);
    const double ratio = (limited.total_us / static_cast<double>(limited.calls)) /
                         (unlimited.total_us / static_cast<double>(unlimited.calls));
    std::printf("ratio of the means (with / without): %.2f; of the worst: %.2f\n", ratio,
                limited.worst_us / unlimited.worst_us);
  };
  // The same calls: the cost of the limits on identical inputs.
  Tally same_unlimited, same_limited;
  for (int r = 0; r < o.repeats; ++r) run(o, true, false, same_unlimited, same_limited);
  report("same calls (both controllers given each cycle's perception; the limited one drives):", same_unlimited,
         same_limited);
  // Each drive on its own: the same yard, each robot going its own way.
  Tally own_unlimited, own_limited;
  for (int r = 0; r < o.repeats; ++r) {
    run(o, false, false, own_unlimited, own_limited);
    run(o, false, true, own_unlimited, own_limited);
  }
  report("own runs (each drive moves its robot):", own_unlimited, own_limited);
  return 0;
}
