// Ground truth for contacts and clearance, on FCL 0.6/0.7.
//
// Every body is a vertical prism of one height centred on z = 0: discs (robots, humans,
// static circles) are fcl::Cylinderd, boxes fcl::Boxd turned by their yaw about z, convex
// polygons fcl::Convexd prisms. Because all prisms span the same z range, the 3-D contacts
// and distances FCL computes are those of the 2-D footprints, as long as moving a body up
// is never the shortest way out of an overlap: the height exceeds every possible sideways
// penetration (see the constructor).
//
// Accuracy (FCL 0.7.0, checked in tests/cpp/test_collision_world.cpp):
// - contacts are found with FCL's default libccd solver (MPR). MPR's penetration depth is
//   the overlap along the line between the shapes' centres: exact (to rounding) for two
//   discs, r1 + r2 - |c1 - c2|, but against a box or polygon it is the depth normal to the
//   face that this line crosses, which near a corner, or with the disc's centre inside, is
//   off by up to the obstacle's size (0.2 m to 1 m in tests with a 0.3 m disc). So for a
//   disc against a box or polygon the depth is computed in closed form (the radius less the
//   signed distance of the centre to the boundary): exact, where libccd's signed distance
//   (EPA) found it to about 1e-6 m and aborted or never ended on bodies of very different
//   sizes (a 1e12 m box or disc beside a 0.3 m one).
// - clearances use FCL's own GJK (GST_INDEP) at a tolerance of 1e-8 m: it agrees with the
//   exact distance to about 1e-7 m; libccd's GJK is off by up to 2e-4 m between cylinders.
// - bodies that exactly touch may or may not be reported in contact.
#include "vofleet/sim/collision_world.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <string>
#include <utility>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include "vofleet/error.hpp"

namespace vofleet {

const char* to_string(ContactClass c) {
  switch (c) {
    case ContactClass::robot_robot:
      return "robot_robot";
    case ContactClass::robot_human:
      return "robot_human";
    case ContactClass::robot_static:
      return "robot_static";
  }
  return "unknown";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// FCL's GJK stops when the distance estimate changes by less than this (m).
constexpr double kDistanceTolerance_m = 1e-8;

/// What an FCL object is, reached through its user data.
enum class BodyClass : std::uint8_t { robot, human, fixed };

struct BodyTag {
  BodyClass body_class = BodyClass::robot;
  int index = 0;  ///< into the robots, humans or statics
};

fcl::Transform3d planar_transform(const Vec2& position, double yaw_rad) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = fcl::Matrix3d(fcl::AngleAxisd(yaw_rad, fcl::Vector3d::UnitZ()));
  tf.translation() = fcl::Vector3d(position.x(), position.y(), 0.0);
  return tf;
}

Vec2 vertex_mean(const ConvexPolygon& polygon) {
  Vec2 mean = Vec2::Zero();
  for (const Vec2& v : polygon.vertices) mean += v;
  return mean / static_cast<double>(polygon.vertices.size());
}

/// Radius (m) of a circle about the obstacle's centre (the vertex mean for a polygon) that
/// holds it.
double enclosing_radius_m(const StaticObstacle& s, const ConvexPolygon& polygon) {
  switch (s.kind) {
    case StaticObstacle::Kind::circle:
      return s.circle.radius_m;
    case StaticObstacle::Kind::box:
      return 0.5 * std::hypot(s.box_length_m, s.box_width_m);
    case StaticObstacle::Kind::polygon: {
      const Vec2 mean = vertex_mean(polygon);
      double r = 0.0;
      for (const Vec2& v : polygon.vertices) r = std::max(r, (v - mean).norm());
      return r;
    }
  }
  return 0.0;
}

/// A prism of height `height_m` over the counter-clockwise convex polygon, in a frame at
/// the vertices' mean (returned in `origin`) so that GJK works on small coordinates.
std::shared_ptr<fcl::Convexd> make_prism(const ConvexPolygon& polygon, double height_m, Vec2& origin) {
  const int n = static_cast<int>(polygon.vertices.size());
  origin = vertex_mean(polygon);
  const double half = 0.5 * height_m;
  // Vertices 0..n-1 at the bottom, n..2n-1 above them at the top.
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>();
  vertices->reserve(2 * static_cast<std::size_t>(n));
  for (const Vec2& v : polygon.vertices) vertices->emplace_back(v.x() - origin.x(), v.y() - origin.y(), -half);
  for (const Vec2& v : polygon.vertices) vertices->emplace_back(v.x() - origin.x(), v.y() - origin.y(), half);
  // Faces as [count, indices...], each counter-clockwise seen from outside.
  auto faces = std::make_shared<std::vector<int>>();
  faces->reserve(2 * static_cast<std::size_t>(n + 1) + 5 * static_cast<std::size_t>(n));
  faces->push_back(n);  // top cap, seen from +z: the polygon's own order
  for (int i = 0; i < n; ++i) faces->push_back(n + i);
  faces->push_back(n);  // bottom cap, seen from -z: reversed
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);
  for (int i = 0; i < n; ++i) {  // one side per edge i -> j; outside is to the edge's right
    const int j = (i + 1) % n;
    faces->insert(faces->end(), {4, i, j, n + j, n + i});
  }
  return std::make_shared<fcl::Convexd>(vertices, n + 2, faces, /*throw_if_invalid=*/true);
}

/// Key of a contact pair, ordered as contacts are sorted: by class, robot, other.
std::uint64_t pair_key(ContactClass kind, int robot, int other) {
  return (static_cast<std::uint64_t>(kind) << 62) | (static_cast<std::uint64_t>(robot) << 31) |
         static_cast<std::uint64_t>(other);
}

std::uint64_t pair_key(const Contact& c) { return pair_key(c.kind, c.robot, c.other); }

void add_episode(CollisionCounts& counts, ContactClass kind) {
  switch (kind) {
    case ContactClass::robot_robot:
      ++counts.robot_robot;
      break;
    case ContactClass::robot_human:
      ++counts.robot_human;
      break;
    case ContactClass::robot_static:
      ++counts.robot_static;
      break;
  }
}

}  // namespace

struct CollisionWorld::Impl {
  std::vector<double> robot_radii_m;
  std::vector<double> human_radii_m;
  /// The static obstacles, polygons counter-clockwise (for the closed-form depths).
  std::vector<StaticObstacle> statics;
  double clearance_range_m = 5.0;

  // One tag and one FCL object a body: robots, then humans, then statics. Both vectors are
  // filled once; the objects' user data point into `tags`, the manager at the objects.
  std::vector<BodyTag> tags;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  std::vector<fcl::CollisionObjectd*> all_objects;  // the same, as the manager takes them
  /// Per disc (robots, then humans): placed at a finite position by the last update.
  std::vector<char> disc_active;
  fcl::DynamicAABBTreeCollisionManagerd manager;

  fcl::CollisionRequestd contact_request;
  fcl::CollisionResultd contact_result;  // reused by every narrow-phase test
  fcl::DistanceRequestd distance_request;  // unsigned distance, for the clearances

  // Scratch reused across updates.
  std::vector<std::uint64_t> previous_pairs;  // sorted keys of the last update's contacts
  std::vector<std::uint64_t> current_pairs;
  std::vector<char> robot_touched;

  CollisionStep step;
  CollisionCounts episodes;
  std::vector<CollisionCounts> robot_episodes;
  int steps_in_contact = 0;
  std::vector<int> robot_steps_in_contact;
  double min_clearance_m = kInf;

  std::size_t robot_count() const { return robot_radii_m.size(); }
  std::size_t disc_count() const { return robot_radii_m.size() + human_radii_m.size(); }

  bool is_active(const BodyTag& tag) const {
    switch (tag.body_class) {
      case BodyClass::robot:
        return disc_active[static_cast<std::size_t>(tag.index)] != 0;
      case BodyClass::human:
        return disc_active[robot_count() + static_cast<std::size_t>(tag.index)] != 0;
      case BodyClass::fixed:
        return true;
    }
    return false;
  }

  /// Radius (m) of a robot's or a human's disc.
  double radius_of(const BodyTag& tag) const {
    const auto i = static_cast<std::size_t>(tag.index);
    return tag.body_class == BodyClass::robot ? robot_radii_m[i] : human_radii_m[i];
  }

  static const BodyTag& tag_of(const fcl::CollisionObjectd* object) {
    return *static_cast<const BodyTag*>(object->getUserData());
  }

  void add_body(BodyClass body_class, int index, std::shared_ptr<fcl::CollisionGeometryd> shape,
                const fcl::Transform3d& tf) {
    tags.push_back(BodyTag{body_class, index});
    objects.push_back(std::make_unique<fcl::CollisionObjectd>(std::move(shape), tf));
  }

  /// Broad-phase callback: a pair whose boxes overlap. Keeps the pairs with a robot.
  static bool on_candidate_pair(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* data) {
    static_cast<Impl*>(data)->test_pair(o1, o2);
    return false;  // never stop: we want every contact
  }

  void test_pair(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2) {
    const BodyTag* a = &tag_of(o1);
    const BodyTag* b = &tag_of(o2);
    // The robot (the lower-indexed one of two) first: FCL's depths can differ in the last
    // digits with the order, and results must not depend on the tree's shape.
    const bool b_first = b->body_class == BodyClass::robot &&
                         (a->body_class != BodyClass::robot || b->index < a->index);
    if (b_first) {
      std::swap(a, b);
      std::swap(o1, o2);
    }
    if (a->body_class != BodyClass::robot) return;  // human-human, human-static, static-static
    if (!is_active(*a) || !is_active(*b)) return;
    Contact contact;
    contact.robot = a->index;
    contact.other = b->index;
    switch (b->body_class) {
      case BodyClass::robot:
        contact.kind = ContactClass::robot_robot;
        break;
      case BodyClass::human:
        contact.kind = ContactClass::robot_human;
        break;
      case BodyClass::fixed:
        contact.kind = ContactClass::robot_static;
        break;
    }
    contact_result.clear();
    fcl::collide(o1, o2, contact_request, contact_result);
    if (!contact_result.isCollision()) return;
    contact.penetration_m = std::max(0.0, contact_result.getContact(0).penetration_depth);
    const fcl::NODE_TYPE shape = o2->collisionGeometry()->getNodeType();
    if (shape == fcl::GEOM_BOX || shape == fcl::GEOM_CONVEX) {
      contact.penetration_m = polytope_depth_m(o1, *a, *b);
    }
    step.contacts.push_back(contact);
  }

  /// The least translation (m) that separates a disc from an overlapping box or polygon, in
  /// closed form: the disc's radius less the signed distance of its centre to the boundary.
  /// Exact, and safe for bodies of any size (libccd's EPA, used here before, aborts or loops
  /// on bodies of very different sizes).
  double polytope_depth_m(const fcl::CollisionObjectd* disc, const BodyTag& disc_tag,
                          const BodyTag& obstacle_tag) const {
    const fcl::Vector3d& c = disc->getTranslation();
    const StaticObstacle& obstacle = statics[static_cast<std::size_t>(obstacle_tag.index)];
    const double signed_m = nearest_boundary_point(obstacle, Vec2(c.x(), c.y())).signed_distance_m;
    return std::max(0.0, radius_of(disc_tag) - signed_m);
  }

  /// State of one robot's clearance query through the manager's distance traversal.
  struct ClearanceQuery {
    const Impl* impl = nullptr;
    double best_m = kInf;
  };

  /// Distance callback: `tree_object` is a body in the manager, `query` the robot. `bound`
  /// is the traversal's pruning distance: subtrees whose boxes are farther are skipped.
  static bool on_distance_candidate(fcl::CollisionObjectd* tree_object, fcl::CollisionObjectd* query,
                                    void* data, double& bound) {
    auto& q = *static_cast<ClearanceQuery*>(data);
    const Impl& impl = *q.impl;
    // Nothing beyond the range is measured: prune there from the first leaf on.
    bound = std::min(bound, impl.clearance_range_m);
    if (tree_object == query || !impl.is_active(tag_of(tree_object))) return false;
    if (tree_object->getAABB().distance(query->getAABB()) >= bound) return false;
    double d;
    const BodyTag& other = tag_of(tree_object);
    if (other.body_class != BodyClass::fixed) {
      // Two discs (upright cylinders of one height): the distance is exact in closed form,
      // where GJK would iterate to its tolerance.
      const BodyTag& self = tag_of(query);
      const double r_self = impl.radius_of(self), r_other = impl.radius_of(other);
      const fcl::Vector3d gap = tree_object->getTranslation() - query->getTranslation();
      d = std::max(0.0, std::hypot(gap.x(), gap.y()) - r_self - r_other);
    } else {
      fcl::DistanceResultd result;
      fcl::distance(query, tree_object, impl.distance_request, result);
      // Unsigned distance: FCL returns -1 for an overlap. An overlap that the contact test
      // missed can only be a touch at the boundary, so it counts as 0.
      d = std::max(0.0, result.min_distance);
    }
    if (d < bound) {
      bound = d;
      q.best_m = d;
    }
    return d <= 0.0;  // nothing can be closer
  }

  double clearance_of(fcl::CollisionObjectd* robot) const {
    ClearanceQuery query;
    query.impl = this;
    manager.distance(robot, &query, &Impl::on_distance_candidate);
    return query.best_m < clearance_range_m ? query.best_m : kInf;
  }

  void place_discs(const std::vector<Vec2>& robot_positions, const std::vector<Vec2>& human_positions) {
    const std::size_t robots = robot_count();
    for (std::size_t k = 0; k < disc_count(); ++k) {
      const bool is_robot = k < robots;
      const std::vector<Vec2>& positions = is_robot ? robot_positions : human_positions;
      const std::size_t i = is_robot ? k : k - robots;
      // A disc without a finite position is left out of this update (see `update`).
      disc_active[k] = i < positions.size() && is_finite(positions[i]) ? 1 : 0;
      if (!disc_active[k]) continue;
      fcl::CollisionObjectd& object = *objects[k];
      object.setTranslation(fcl::Vector3d(positions[i].x(), positions[i].y(), 0.0));
      object.computeAABB();
    }
    // The tree is built anew from every body (tree_init_level 1: sorted by Morton code, then
    // split; O(N log N)). At 10,000 robots the whole update then takes 0.6 of the time it took
    // re-inserting each moved leaf from the root (manager.update), and the tree stays as tight as
    // a fresh one however the bodies mix.
    // (An unplaced disc keeps its stale box: the callbacks skip it, as before.)
    manager.clear();
    manager.registerObjects(all_objects);
  }

  void count_episodes() {
    std::sort(step.contacts.begin(), step.contacts.end(),
              [](const Contact& x, const Contact& y) { return pair_key(x) < pair_key(y); });
    current_pairs.clear();
    std::fill(robot_touched.begin(), robot_touched.end(), 0);
    step.new_episodes = 0;
    for (Contact& c : step.contacts) {
      const std::uint64_t key = pair_key(c);
      c.new_episode = false;
      current_pairs.push_back(key);
      robot_touched[static_cast<std::size_t>(c.robot)] = 1;
      if (c.kind == ContactClass::robot_robot) robot_touched[static_cast<std::size_t>(c.other)] = 1;
      if (std::binary_search(previous_pairs.begin(), previous_pairs.end(), key)) continue;
      // A contact that was not there at the last update: a new episode.
      c.new_episode = true;
      ++step.new_episodes;
      add_episode(episodes, c.kind);
      add_episode(robot_episodes[static_cast<std::size_t>(c.robot)], c.kind);
      if (c.kind == ContactClass::robot_robot) {
        add_episode(robot_episodes[static_cast<std::size_t>(c.other)], c.kind);
      }
    }
    previous_pairs.swap(current_pairs);
    if (!step.contacts.empty()) ++steps_in_contact;
    for (std::size_t i = 0; i < robot_count(); ++i) robot_steps_in_contact[i] += robot_touched[i];
  }

  void measure_clearances() {
    const std::size_t robots = robot_count();
    step.robot_clearance_m.assign(robots, kInf);
    // Overlapping robots: minus the deepest penetration (no distance query needed).
    for (const Contact& c : step.contacts) {
      double& own = step.robot_clearance_m[static_cast<std::size_t>(c.robot)];
      own = std::min(own, -c.penetration_m);
      if (c.kind == ContactClass::robot_robot) {
        double& other = step.robot_clearance_m[static_cast<std::size_t>(c.other)];
        other = std::min(other, -c.penetration_m);
      }
    }
    for (std::size_t i = 0; i < robots; ++i) {
      double& clearance = step.robot_clearance_m[i];
      if (!disc_active[i]) {
        clearance = kNaN;  // not placed: nothing measured
        continue;
      }
      if (!robot_touched[i]) clearance = clearance_of(objects[i].get());
      min_clearance_m = std::min(min_clearance_m, clearance);
    }
  }
};

CollisionWorld::CollisionWorld(std::vector<double> robot_radii_m, std::vector<double> human_radii_m,
                               const std::vector<StaticObstacle>& statics, double clearance_range_m)
    : impl_(std::make_unique<Impl>()) {
  Impl& w = *impl_;
  for (std::size_t i = 0; i < robot_radii_m.size(); ++i) {
    require_positive("robot_radii_m[" + std::to_string(i) + "]", robot_radii_m[i]);
  }
  for (std::size_t i = 0; i < human_radii_m.size(); ++i) {
    require_positive("human_radii_m[" + std::to_string(i) + "]", human_radii_m[i]);
  }
  require_positive_or_inf("clearance_range_m", clearance_range_m);
  // The pair keys hold indices in 31 bits.
  constexpr std::size_t max_count = std::size_t{1} << 31;
  if (robot_radii_m.size() >= max_count || human_radii_m.size() >= max_count ||
      statics.size() >= max_count) {
    throw ConfigError("CollisionWorld", "must hold fewer than 2^31 bodies of a class",
                      "too many bodies");
  }
  std::vector<ConvexPolygon> polygons(statics.size());
  for (std::size_t i = 0; i < statics.size(); ++i) {
    const std::string field = "statics[" + std::to_string(i) + "]";
    statics[i].validate(field);
    if (statics[i].kind == StaticObstacle::Kind::polygon) {
      // validate() accepts either orientation; the prism needs counter-clockwise.
      polygons[i] = make_convex_polygon(statics[i].polygon.vertices, join_field(field, "vertices"));
    }
  }

  w.statics = statics;
  for (std::size_t i = 0; i < statics.size(); ++i) {
    if (statics[i].kind == StaticObstacle::Kind::polygon) w.statics[i].polygon = polygons[i];
  }
  w.robot_radii_m = std::move(robot_radii_m);
  w.human_radii_m = std::move(human_radii_m);
  w.clearance_range_m = clearance_range_m;

  // Height of every prism: more than any sideways penetration, which is at most a disc's
  // radius plus an obstacle's enclosing radius (or two disc radii), so that EPA's least
  // translation is always sideways.
  double largest_m = 0.0;
  for (double r : w.robot_radii_m) largest_m = std::max(largest_m, r);
  for (double r : w.human_radii_m) largest_m = std::max(largest_m, r);
  double largest_static_m = 0.0;
  for (std::size_t i = 0; i < statics.size(); ++i) {
    largest_static_m = std::max(largest_static_m, enclosing_radius_m(statics[i], polygons[i]));
  }
  const double height_m = std::max(1.0, 2.0 * (largest_m + std::max(largest_m, largest_static_m)));

  const std::size_t robots = w.robot_radii_m.size();
  const std::size_t discs = w.disc_count();
  const std::size_t bodies = discs + statics.size();
  w.tags.reserve(bodies);  // no reallocation: the objects' user data point into it
  w.objects.reserve(bodies);
  const fcl::Transform3d origin = fcl::Transform3d::Identity();
  for (std::size_t i = 0; i < robots; ++i) {
    w.add_body(BodyClass::robot, static_cast<int>(i),
               std::make_shared<fcl::Cylinderd>(w.robot_radii_m[i], height_m), origin);
  }
  for (std::size_t i = 0; i < w.human_radii_m.size(); ++i) {
    w.add_body(BodyClass::human, static_cast<int>(i),
               std::make_shared<fcl::Cylinderd>(w.human_radii_m[i], height_m), origin);
  }
  for (std::size_t i = 0; i < statics.size(); ++i) {
    const StaticObstacle& s = statics[i];
    const int index = static_cast<int>(i);
    switch (s.kind) {
      case StaticObstacle::Kind::circle:
        w.add_body(BodyClass::fixed, index,
                   std::make_shared<fcl::Cylinderd>(s.circle.radius_m, height_m),
                   planar_transform(s.circle.center, 0.0));
        break;
      case StaticObstacle::Kind::box:
        w.add_body(BodyClass::fixed, index,
                   std::make_shared<fcl::Boxd>(s.box_length_m, s.box_width_m, height_m),
                   planar_transform(s.box_center, s.box_yaw_rad));
        break;
      case StaticObstacle::Kind::polygon: {
        Vec2 center;
        auto prism = make_prism(polygons[i], height_m, center);
        w.add_body(BodyClass::fixed, index, std::move(prism), planar_transform(center, 0.0));
        break;
      }
    }
  }
  w.all_objects.reserve(bodies);
  for (std::size_t k = 0; k < bodies; ++k) {
    w.objects[k]->setUserData(&w.tags[k]);
    w.objects[k]->computeAABB();
    w.all_objects.push_back(w.objects[k].get());
  }
  w.manager.tree_init_level = 1;
  w.manager.registerObjects(w.all_objects);  // into the empty manager: one build, set up

  // Discs take part once an update has placed them.
  w.disc_active.assign(discs, 0);
  w.contact_request.num_max_contacts = 1;
  w.contact_request.enable_contact = true;  // for the penetration depth
  w.distance_request.gjk_solver_type = fcl::GST_INDEP;
  w.distance_request.distance_tolerance = kDistanceTolerance_m;

  w.robot_touched.assign(robots, 0);
  w.robot_episodes.assign(robots, CollisionCounts{});
  w.robot_steps_in_contact.assign(robots, 0);
  w.step.robot_clearance_m.assign(robots, kInf);
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

// Sizes must match the radii given at construction (asserted in debug builds). Per-step
// functions do not throw, so in release a missing position, or a non-finite one, leaves
// that disc out of this update: it takes part in no contact, and a robot left out reports
// a NaN clearance. Extra positions are ignored.
const CollisionStep& CollisionWorld::update(const std::vector<Vec2>& robot_positions,
                                            const std::vector<Vec2>& human_positions) {
  Impl& w = *impl_;
  assert(robot_positions.size() == w.robot_radii_m.size());
  assert(human_positions.size() == w.human_radii_m.size());
  w.step.contacts.clear();  // keeps its capacity
  w.place_discs(robot_positions, human_positions);
  w.manager.collide(&w, &Impl::on_candidate_pair);
  w.count_episodes();
  w.measure_clearances();
  return w.step;
}

const CollisionStep& CollisionWorld::last_step() const { return impl_->step; }
const CollisionCounts& CollisionWorld::episodes() const { return impl_->episodes; }
const std::vector<CollisionCounts>& CollisionWorld::robot_episodes() const {
  return impl_->robot_episodes;
}
int CollisionWorld::steps_in_contact() const { return impl_->steps_in_contact; }
const std::vector<int>& CollisionWorld::robot_steps_in_contact() const {
  return impl_->robot_steps_in_contact;
}
double CollisionWorld::min_clearance_m() const { return impl_->min_clearance_m; }
std::size_t CollisionWorld::robot_count() const { return impl_->robot_radii_m.size(); }
std::size_t CollisionWorld::human_count() const { return impl_->human_radii_m.size(); }

}  // namespace vofleet
