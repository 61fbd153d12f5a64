// Pure C++ timing of a vofleet world: the whole step and the planner alone, per robot-step.
//
//   vofleet_bench SCENE_FILE [--repeats R] [--max-steps S] [--budget-s B] [--by-status]
//
// SCENE_FILE is the plain-text scene `vofleet bench` writes (python/vofleet/bench/scenes.py,
// write_scene_file): one keyword a line,
//   dt DT | time_limit S | max_neighbours K | check_collisions 0/1
//   vo LINEAR_SAMPLES ANGULAR_SAMPLES HORIZON_S NEIGHBOUR_RANGE_M [RECIPROCITY: vo|rvo|hrvo]
//   pursuit LOOKAHEAD_M TIME_CONSTANT_S
//   symmetry SPEED_SPREAD SYMMETRY_SEED   (RobotConfig::speed_spread of the robots after it)
//   detour STANDING_SPEED_MPS             (DetourParams::standing_speed_mps of the robots after it)
//   robot X Y THETA GOAL_X GOAL_Y RADIUS V_MAX W_MAX
//   human X Y VX VY RADIUS
//   box CENTER_X CENTER_Y LENGTH WIDTH YAW   (a static wall, StaticObstacle::make_box)
// Prints one JSON object on stdout: the medians over the repeats of the cost per robot-step of
// the whole step (Simulation::step in a plain C++ loop, nothing else timed in that run) and of
// the planner alone (a second run, below), and what the run did (steps, completed, each
// robot's arrival step and its distance to its goal when the run ends, overlaps by class and
// min distance from FCL). A run stops at the scene's time limit, after --max-steps, or once it
// has taken --budget-s seconds.
//
// The planner alone is timed by replay: after each step, every robot's planner call of that
// step is made again on a planner of its own, with the same inputs (the state before the step,
// the preferred command and steer target the step chose, the same K nearest discs from
// NeighbourIndex), in one tight timed loop. The replayed commands are compared with the ones
// the step executed; `replay_mismatches` counts those that differ (0 expected).
// `planner_by_status` counts the replayed calls by PlanStatus with their mean samples tested;
// with --by-status each call is made once more, timed alone (outside the timed loop above, so
// that the clock reads cost it nothing), for each status's mean cost per call in us. That call
// goes to a second planner per robot that gets the same calls in the same order: a planner's
// answer depends on its inputs alone, but how fast it finds it on what its last call saw.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "vofleet/sim/neighbours.hpp"
#include "vofleet/sim/simulation.hpp"
#include "vofleet/vo_planner.hpp"

namespace {

struct Options {
  std::string scene;
  int repeats = 3;
  long max_steps = -1;  // -1: run to the end
  double budget_s = 1e300;
  bool by_status = false;
};

/// The replayed planner calls of one PlanStatus.
struct StatusTally {
  long calls = 0;
  long samples = 0;  // PlanResult::samples_evaluated, summed
  double seconds = 0.0;  // --by-status only
};
constexpr int kStatuses = 5;  // PlanStatus free .. braking
static_assert(static_cast<int>(vofleet::PlanStatus::braking) == kStatuses - 1, "a PlanStatus without a tally");

vofleet::WorldConfig read_scene(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    std::cerr << "vofleet_bench: cannot read " << path << "\n";
    std::exit(2);
  }
  vofleet::WorldConfig config;
  config.record = false;
  vofleet::VoParams vo;
  vofleet::PurePursuitParams pursuit;
  double speed_spread = 0.0;
  vofleet::DetourParams detour;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream words(line);
    std::string key;
    if (!(words >> key) || key[0] == '#') continue;
    bool ok = true;
    if (key == "dt") {
      ok = static_cast<bool>(words >> config.dt_s);
    } else if (key == "time_limit") {
      ok = static_cast<bool>(words >> config.time_limit_s);
    } else if (key == "max_neighbours") {
      ok = static_cast<bool>(words >> config.max_neighbours);
    } else if (key == "check_collisions") {
      int on = 1;
      ok = static_cast<bool>(words >> on);
      config.check_collisions = on != 0;
    } else if (key == "vo") {
      ok = static_cast<bool>(words >> vo.linear_samples >> vo.angular_samples >> vo.horizon_s >>
                             vo.neighbour_range_m);
      std::string mode;
      if (ok && words >> mode) {
        if (mode == "vo") vo.reciprocity = vofleet::Reciprocity::vo;
        else if (mode == "rvo") vo.reciprocity = vofleet::Reciprocity::rvo;
        else if (mode == "hrvo") vo.reciprocity = vofleet::Reciprocity::hrvo;
        else ok = false;
      }
    } else if (key == "pursuit") {
      ok = static_cast<bool>(words >> pursuit.lookahead_m >> pursuit.time_constant_s);
    } else if (key == "symmetry") {
      ok = static_cast<bool>(words >> speed_spread >> config.symmetry_seed);
    } else if (key == "detour") {
      ok = static_cast<bool>(words >> detour.standing_speed_mps);
    } else if (key == "robot") {
      vofleet::RobotConfig r;
      double gx = 0.0, gy = 0.0;
      ok = static_cast<bool>(words >> r.start.x >> r.start.y >> r.start.theta >> gx >> gy >> r.radius_m >>
                             r.drive.v_max_mps >> r.drive.w_max_radps);
      r.name = "r" + std::to_string(config.robots.size());
      r.path = {r.start.position(), vofleet::Vec2(gx, gy)};
      r.vo = vo;
      r.pursuit = pursuit;
      r.speed_spread = speed_spread;
      r.detour = detour;
      config.robots.push_back(r);
    } else if (key == "box") {
      double cx = 0.0, cy = 0.0, length = 0.0, width = 0.0, yaw = 0.0;
      ok = static_cast<bool>(words >> cx >> cy >> length >> width >> yaw);
      if (ok) config.statics.push_back(vofleet::StaticObstacle::make_box({cx, cy}, length, width, yaw));
    } else if (key == "human") {
      vofleet::HumanConfig h;
      ok = static_cast<bool>(words >> h.start.x() >> h.start.y() >> h.velocity.x() >> h.velocity.y() >>
                             h.radius_m);
      h.name = "h" + std::to_string(config.humans.size());
      config.humans.push_back(h);
    } else {
      ok = false;
    }
    if (!ok) {
      std::cerr << path << ":" << line_no << ": cannot read '" << line << "'\n";
      std::exit(2);
    }
  }
  return config;
}

/// Replays the planner calls of one step (see the file comment).
class PlannerReplay {
 public:
  explicit PlannerReplay(const vofleet::WorldConfig& config) : config_(config) {
    for (const auto& rc : config.robots) planners_.emplace_back(rc.vo, rc.drive);
    results_.resize(config.robots.size());
    offsets_.resize(config.robots.size() + 1);
  }

  /// The state before a step.
  void snapshot(const vofleet::Simulation& sim) {
    const auto& robots = sim.robots();
    const auto& humans = sim.humans();
    poses_.resize(robots.size());
    commands_.resize(robots.size());
    for (std::size_t i = 0; i < robots.size(); ++i) {
      poses_[i] = robots[i].pose;
      commands_[i] = robots[i].command;
    }
    // Each at its place in the simulation's order (vofleet::neighbour_position), so that ties
    // go as there. Robots that avoid reciprocate, humans never: as Simulation::step gives them.
    const std::size_t n = robots.size(), h = humans.size();
    centers_.resize(h + n);
    radii_.resize(h + n);
    velocities_.resize(h + n);
    reciprocates_.resize(h + n);
    for (std::size_t k = 0; k < h; ++k) {
      const std::size_t at = vofleet::neighbour_position(n + k, n, h);
      centers_[at] = humans[k].position();
      radii_[at] = humans[k].radius_m();
      velocities_[at] = humans[k].velocity();
      reciprocates_[at] = 0;
    }
    for (std::size_t j = 0; j < n; ++j) {
      const std::size_t at = vofleet::neighbour_position(j, n, h);
      centers_[at] = robots[j].pose.position();
      radii_[at] = config_.robots[j].radius_m;
      velocities_[at] = vofleet::velocity_vector(robots[j].pose, robots[j].command);
      reciprocates_[at] = config_.robots[j].avoidance ? 1 : 0;
    }
    humans_ = h;
  }

  /// After the step: gathers every robot's inputs, then times the planner calls alone.
  /// Returns the seconds spent planning; counts commands that differ from the executed ones.
  double replay(const vofleet::Simulation& sim, long& mismatches, bool by_status) {
    const auto& robots = sim.robots();
    if (by_status && timed_.empty()) timed_ = planners_;  // (before any call: both fresh)
    index_.build(centers_, radii_);
    flat_.clear();
    for (std::size_t i = 0; i < robots.size(); ++i) {
      offsets_[i] = flat_.size();
      index_.nearest(poses_[i].position(), config_.robots[i].vo.neighbour_range_m,
                     static_cast<std::size_t>(config_.max_neighbours),
                     vofleet::neighbour_position(i, robots.size(), humans_), hits_);
      for (const auto& hit : hits_) {
        flat_.push_back({centers_[hit.index], velocities_[hit.index], radii_[hit.index], -1,
                         reciprocates_[hit.index] != 0});
      }
    }
    offsets_[robots.size()] = flat_.size();
    const double dt = config_.dt_s;
    const auto t0 = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < robots.size(); ++i) {
      if (!config_.robots[i].avoidance) continue;
      results_[i] = planners_[i].plan({poses_[i], commands_[i], config_.robots[i].radius_m}, robots[i].preferred,
                                      robots[i].steer_target, flat_.data() + offsets_[i],
                                      offsets_[i + 1] - offsets_[i], config_.statics.data(),
                                      config_.statics.size(), dt);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (std::size_t i = 0; i < robots.size(); ++i) {
      if (!config_.robots[i].avoidance) continue;
      StatusTally& tally = tallies_[static_cast<int>(results_[i].status)];
      ++tally.calls;
      tally.samples += results_[i].samples_evaluated;
      if (by_status) {
        // The same call again, on the planner with the same history.
        const auto c0 = std::chrono::steady_clock::now();
        timed_[i].plan({poses_[i], commands_[i], config_.robots[i].radius_m}, robots[i].preferred,
                          robots[i].steer_target, flat_.data() + offsets_[i], offsets_[i + 1] - offsets_[i],
                          config_.statics.data(), config_.statics.size(), dt);
        tally.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
      }
      const vofleet::Twist executed = robots[i].command;
      const vofleet::Twist limited = vofleet::apply_limits(results_[i].command, commands_[i], dt,
                                                           config_.robots[i].drive);
      if (limited.v != executed.v || limited.w != executed.w) ++mismatches;
    }
    return seconds;
  }

  /// {"free": {"calls": .., "samples": .., "us_per_call": ..}, ...} over every replayed step.
  std::string tallies_json(bool by_status) const {
    std::string json = "{";
    for (int k = 0; k < kStatuses; ++k) {
      const StatusTally& t = tallies_[k];
      char item[160];
      const double calls = static_cast<double>(std::max(1L, t.calls));
      std::snprintf(item, sizeof item, "%s\"%s\": {\"calls\": %ld, \"samples\": %.1f", k ? ", " : "",
                    vofleet::to_string(static_cast<vofleet::PlanStatus>(k)), t.calls,
                    static_cast<double>(t.samples) / calls);
      json += item;
      if (by_status) {
        std::snprintf(item, sizeof item, ", \"us_per_call\": %.3f", t.seconds / calls * 1e6);
        json += item;
      }
      json += "}";
    }
    return json + "}";
  }

 private:
  const vofleet::WorldConfig& config_;
  std::vector<vofleet::VoPlanner> planners_;
  std::vector<vofleet::VoPlanner> timed_;  // --by-status: the same calls, each timed alone
  std::vector<vofleet::PlanResult> results_;
  std::vector<vofleet::Pose2> poses_;
  std::vector<vofleet::Twist> commands_;
  std::vector<vofleet::Vec2> centers_, velocities_;
  std::vector<double> radii_;
  std::vector<char> reciprocates_;
  std::size_t humans_ = 0;
  vofleet::NeighbourIndex index_;
  std::vector<vofleet::Neighbour> hits_;
  std::vector<vofleet::MovingDisc> flat_;
  std::vector<std::size_t> offsets_;
  StatusTally tallies_[kStatuses];
};

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeats" && i + 1 < argc) {
      opt.repeats = std::max(1, std::atoi(argv[++i]));
    } else if (a == "--max-steps" && i + 1 < argc) {
      opt.max_steps = std::atol(argv[++i]);
    } else if (a == "--budget-s" && i + 1 < argc) {
      opt.budget_s = std::atof(argv[++i]);
    } else if (a == "--by-status") {
      opt.by_status = true;
    } else if (opt.scene.empty() && a[0] != '-') {
      opt.scene = a;
    } else {
      std::cerr << "usage: vofleet_bench SCENE_FILE [--repeats R] [--max-steps S] [--budget-s B] [--by-status]\n";
      return 2;
    }
  }
  if (opt.scene.empty()) {
    std::cerr << "usage: vofleet_bench SCENE_FILE [--repeats R] [--max-steps S] [--budget-s B] [--by-status]\n";
    return 2;
  }
  vofleet::WorldConfig config;
  try {
    config = read_scene(opt.scene);
    config.validate();
  } catch (const std::exception& e) {
    std::cerr << "vofleet_bench: " << opt.scene << ": " << e.what() << "\n";
    return 2;
  }
  const double n = static_cast<double>(config.robots.size());
  std::vector<double> step_us, plan_us;
  long mismatches = 0;
  vofleet::StepTimes phases;
  vofleet::RunMetrics metrics;
  std::vector<long> arrival(config.robots.size(), -1);
  std::vector<double> end_distance(config.robots.size(), 0.0);  // to the goal when run 0 ends (m)
  using clock = std::chrono::steady_clock;
  const auto budget_over = [&](clock::time_point start) {
    return std::chrono::duration<double>(clock::now() - start).count() > opt.budget_s;
  };
  long steps_run = 0;
  // The whole step, nothing else timed: repeats of the same run (the first gives the outcome).
  for (int rep = 0; rep < opt.repeats; ++rep) {
    vofleet::Simulation sim(config);
    const auto t0 = clock::now();
    long steps = 0;
    while (sim.state() == vofleet::RunState::running && (opt.max_steps < 0 || steps < opt.max_steps) &&
           (rep > 0 ? steps < steps_run : !budget_over(t0))) {
      sim.step();
      ++steps;
    }
    const double seconds = std::chrono::duration<double>(clock::now() - t0).count();
    step_us.push_back(seconds / (n * static_cast<double>(std::max(1L, steps))) * 1e6);
    if (rep == 0) {
      steps_run = steps;
      phases = sim.step_times();
      metrics = sim.metrics();
      for (std::size_t i = 0; i < metrics.robots.size(); ++i) {
        const auto& t = metrics.robots[i].time_to_target_s;
        if (t) arrival[i] = std::lround(*t / config.dt_s);
        const auto& path = config.robots[i].path;
        if (!path.empty()) end_distance[i] = (sim.robots()[i].pose.position() - path.back()).norm();
      }
      if (budget_over(t0) && opt.repeats > 1) break;  // one run took the whole budget
    }
  }
  // The planner alone, by replay (see the file comment), over the same steps.
  std::string by_status;
  {
    vofleet::Simulation sim(config);
    PlannerReplay replay(config);
    double plan_seconds = 0.0;
    long steps = 0;
    while (sim.state() == vofleet::RunState::running && steps < steps_run) {
      replay.snapshot(sim);
      sim.step();
      plan_seconds += replay.replay(sim, mismatches, opt.by_status);
      ++steps;
    }
    plan_us.push_back(plan_seconds / (n * static_cast<double>(std::max(1L, steps))) * 1e6);
    by_status = replay.tallies_json(opt.by_status);
  }
  std::size_t arrived = 0;
  for (long a : arrival) arrived += a >= 0 ? 1 : 0;
  const double sum_radii = 2.0 * config.robots[0].radius_m;
  const double min_distance = metrics.min_clearance_m + sum_radii;
  std::string arrivals = "[";
  for (std::size_t i = 0; i < arrival.size(); ++i) arrivals += (i ? "," : "") + std::to_string(arrival[i]);
  arrivals += "]";
  std::string ends = "[";
  for (std::size_t i = 0; i < end_distance.size(); ++i) {
    char text[32];
    std::snprintf(text, sizeof text, "%s%.4f", i ? "," : "", end_distance[i]);
    ends += text;
  }
  ends += "]";
  const double first_run_robot_steps = n * static_cast<double>(std::max<std::size_t>(1, metrics.steps));
  const auto per = [&](double seconds) { return seconds / first_run_robot_steps * 1e6; };
  std::printf(
      "{\"n\": %zu, \"humans\": %zu, \"repeats\": %zu, \"us_per_agent_step_step\": %.4f, "
      "\"us_per_agent_step_planner\": %.4f, \"steps\": %zu, \"completed\": %s, \"arrived\": %zu, "
      "\"min_distance\": %.6f, \"sum_radii\": %.6f, \"overlaps\": %d, \"overlaps_robot_robot\": %d, "
      "\"overlaps_robot_human\": %d, \"overlaps_at_fault\": %d, \"check_collisions\": %s, "
      "\"replay_mismatches\": %ld, "
      "\"phase_us_per_agent_step\": {\"index\": %.4f, \"control\": %.4f, \"move\": %.4f, "
      "\"collisions\": %.4f, \"record\": %.4f}, \"planner_by_status\": %s, \"arrival_steps\": %s, "
      "\"end_goal_distance_m\": %s}\n",
      config.robots.size(), config.humans.size(), step_us.size(), median(step_us), median(plan_us), metrics.steps,
      metrics.completed ? "true" : "false", arrived, config.check_collisions ? min_distance : -1.0, sum_radii,
      config.check_collisions ? metrics.collisions.total() : -1, metrics.collisions.robot_robot,
      metrics.collisions.robot_human, metrics.at_fault.total(), config.check_collisions ? "true" : "false",
      mismatches, per(phases.index_s),
      per(phases.control_s), per(phases.move_s), per(phases.collisions_s), per(phases.record_s), by_status.c_str(), arrivals.c_str(),
      ends.c_str());
  return 0;
}
