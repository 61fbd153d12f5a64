// WorldConfig, RobotConfig and FormationConfig: their validation, and what follows from a world
// for each robot (its role, its controller's config, its symmetry-breaking seed).
#include "vofleet/sim/world_config.hpp"

#include <algorithm>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "vofleet/error.hpp"
#include "vofleet/seed.hpp"

namespace vofleet {

namespace {
std::string indexed(const std::string& name, std::size_t i) {
  return name + "[" + std::to_string(i) + "]";
}
}  // namespace

const char* to_string(RobotRole role) {
  switch (role) {
    case RobotRole::leader: return "leader";
    case RobotRole::follower: return "follower";
    case RobotRole::independent: return "independent";
  }
  return "unknown";
}

std::vector<RobotRole> robot_roles(const WorldConfig& world) {
  std::unordered_set<std::string> leaders;
  for (const RobotConfig& r : world.robots) {
    if (r.is_follower()) leaders.insert(r.leader);
  }
  std::vector<RobotRole> roles;
  roles.reserve(world.robots.size());
  for (const RobotConfig& r : world.robots) {
    if (r.is_follower()) {
      roles.push_back(RobotRole::follower);
    } else {
      roles.push_back(leaders.count(r.name) > 0 ? RobotRole::leader : RobotRole::independent);
    }
  }
  return roles;
}

std::uint64_t robot_symmetry_seed(std::uint64_t seed, const std::string& name) {
  std::uint64_t hash = 0xcbf29ce484222325ull;  // FNV-1a, 64 bits
  for (const char ch : name) {
    hash ^= static_cast<unsigned char>(ch);
    hash *= 0x100000001b3ull;
  }
  return stream_seed(seed, static_cast<std::size_t>(hash));
}

ControllerConfig controller_config(const RobotConfig& rc, const WorldConfig& world) {
  ControllerConfig cc;
  static_cast<RobotParams&>(cc) = rc;
  cc.symmetry_seed = robot_symmetry_seed(world.symmetry_seed, rc.name);
  cc.max_neighbours = static_cast<std::size_t>(std::max(1, world.max_neighbours));
  cc.max_statics = std::max<std::size_t>(1, world.statics.size());
  std::size_t vertices = 3;
  for (const StaticObstacle& o : world.statics) vertices = std::max(vertices, o.polygon.vertices.size());
  cc.max_polygon_vertices = vertices;
  return cc;
}

void RobotConfig::validate(const std::string& prefix) const {
  if (name.empty()) throw ConfigError(join_field(prefix, "name"), "must not be empty", "\"\"");
  RobotParams::validate(prefix);
  require_finite(join_field(prefix, "start.x"), start.x);
  require_finite(join_field(prefix, "start.y"), start.y);
  require_finite(join_field(prefix, "start.theta"), start.theta);
  if (path.empty() && leader.empty()) {
    throw ConfigError(prefix, "needs a path or a leader", "neither");
  }
  if (!path.empty() && !leader.empty()) {
    throw ConfigError(prefix, "needs a path or a leader, not both", "both");
  }
  for (std::size_t i = 0; i < path.size(); ++i) {
    require_finite(join_field(prefix, indexed("path", i) + ".x"), path[i].x());
    require_finite(join_field(prefix, indexed("path", i) + ".y"), path[i].y());
  }
  require_finite(join_field(prefix, "slot.forward_m"), slot.forward_m);
  require_finite(join_field(prefix, "slot.left_m"), slot.left_m);
}

void FormationConfig::validate(const std::string& prefix) const {
  if (leader.empty()) throw ConfigError(join_field(prefix, "leader"), "must not be empty", "\"\"");
  if (followers.empty()) throw ConfigError(join_field(prefix, "followers"), "needs at least one follower", "none");
  std::set<std::string> seen;
  for (std::size_t k = 0; k < followers.size(); ++k) {
    const std::string field = join_field(prefix, indexed("followers", k));
    if (followers[k].empty()) throw ConfigError(field, "must not be empty", "\"\"");
    if (!seen.insert(followers[k]).second) {
      throw ConfigError(field, "must be listed once", "\"" + followers[k] + "\" again");
    }
  }
  if (shapes.empty()) throw ConfigError(join_field(prefix, "shapes"), "needs at least one shape", "none");
  for (std::size_t s = 0; s < shapes.size(); ++s) {
    shape_slots(shapes[s], followers.size(), join_field(prefix, indexed("shapes", s)));
  }
  reshape.validate(join_field(prefix, "reshape"));
}

void WorldConfig::validate() const {
  check_fields(*this, "");
  if (robots.empty()) throw ConfigError("robots", "needs at least one robot", "none");
  std::unordered_map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const std::string prefix = indexed("robots", i);
    robots[i].validate(prefix);
    if (!index.emplace(robots[i].name, i).second) {
      throw ConfigError(join_field(prefix, "name"), "must be unique", "\"" + robots[i].name + "\" again");
    }
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const RobotConfig& r = robots[i];
    if (!r.is_follower()) continue;
    const std::string field = join_field(indexed("robots", i), "leader");
    if (r.leader == r.name) throw ConfigError(field, "must name another robot", "\"" + r.leader + "\"");
    if (index.find(r.leader) == index.end()) {
      throw ConfigError(field, "must name a robot of this world", "\"" + r.leader + "\"");
    }
    // Follow the chain of leaders: it must end at a path follower.
    std::set<std::string> seen{r.name};
    const RobotConfig* cur = &r;
    while (cur->is_follower()) {
      if (!seen.insert(cur->leader).second) {
        throw ConfigError(field, "must not form a cycle of leaders", "\"" + r.leader + "\"");
      }
      cur = &robots[index.at(cur->leader)];
    }
  }
  std::set<std::string> human_names;
  for (std::size_t i = 0; i < humans.size(); ++i) {
    humans[i].validate(indexed("humans", i));
    // Explicit relaxation towards the desired velocity overshoots it when dt > tau.
    if (humans[i].model == HumanModel::social_force && humans[i].social.relaxation_time_s < dt_s) {
      throw ConfigError(join_field(indexed("humans", i), "social.relaxation_time_s"),
                        "must be >= dt_s",
                        humans[i].social.relaxation_time_s);
    }
    if (!humans[i].name.empty() && !human_names.insert(humans[i].name).second) {
      throw ConfigError(join_field(indexed("humans", i), "name"), "must be unique",
                        "\"" + humans[i].name + "\" again");
    }
  }
  for (std::size_t i = 0; i < statics.size(); ++i) statics[i].validate(indexed("statics", i));
  sensing.validate(dt_s, "sensing");
  std::set<std::string> in_formation;
  for (std::size_t f = 0; f < formations.size(); ++f) {
    const FormationConfig& fc = formations[f];
    const std::string prefix = indexed("formations", f);
    fc.validate(prefix);
    if (index.find(fc.leader) == index.end()) {
      throw ConfigError(join_field(prefix, "leader"), "must name a robot of this world", "\"" + fc.leader + "\"");
    }
    for (std::size_t k = 0; k < fc.followers.size(); ++k) {
      const std::string field = join_field(prefix, indexed("followers", k));
      const auto it = index.find(fc.followers[k]);
      if (it == index.end()) {
        throw ConfigError(field, "must name a robot of this world", "\"" + fc.followers[k] + "\"");
      }
      const RobotConfig& r = robots[it->second];
      if (r.leader != fc.leader) {
        throw ConfigError(field, "must be a follower of \"" + fc.leader + "\"",
                          "\"" + r.name + "\" with leader \"" + r.leader + "\"");
      }
      if (!in_formation.insert(r.name).second) {
        throw ConfigError(field, "must belong to one formation only", "\"" + r.name + "\" again");
      }
    }
  }
}

}  // namespace vofleet
