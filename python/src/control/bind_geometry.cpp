// Binding of geometry.hpp: static obstacles and the 2-D distance queries.
//
// Convex polygons cross the boundary as (N, 2) arrays: make_convex_polygon returns one
// (counter-clockwise), and the polygon queries accept any (N, 2) array-like, which they run
// through make_convex_polygon first (checked, made counter-clockwise), so that a clockwise or
// non-convex input is an error instead of a wrong answer.
#include <string>
#include <utility>

#include "bind_common.hpp"
#include "vofleet/geometry.hpp"

namespace vofleet_py {

using namespace vofleet;

namespace {

using Kind = StaticObstacle::Kind;

ConvexPolygon checked_polygon(const py::handle& vertices, const std::string& field) {
  return make_convex_polygon(points_from_python(vertices, field), field);
}

/// A box's polygon follows from its parameters; keep it so whenever either changes, so that
/// the planner (which reads the polygon) and the collision world (the box) agree.
void sync_box(StaticObstacle& o) {
  if (o.kind == Kind::box) {
    o.polygon = box_polygon(o.box_center, o.box_length_m, o.box_width_m, o.box_yaw_rad);
  }
}

StaticObstacle make_obstacle(Kind kind, std::string name, const Vec2& circle_center,
                             double circle_radius_m, const Vec2& box_center, double box_length_m,
                             double box_width_m, double box_yaw_rad, const py::handle& vertices) {
  StaticObstacle o;
  o.kind = kind;
  o.name = std::move(name);
  o.circle.center = circle_center;
  o.circle.radius_m = circle_radius_m;
  o.box_center = box_center;
  o.box_length_m = box_length_m;
  o.box_width_m = box_width_m;
  o.box_yaw_rad = box_yaw_rad;
  if (kind == Kind::box) {
    sync_box(o);
  } else {
    o.polygon.vertices = points_from_python(vertices, "StaticObstacle.vertices");
  }
  return o;
}

std::string obstacle_repr(const py::object& self, const StaticObstacle& o) {
  auto r = [&self](const char* attr) { return std::string(py::repr(self.attr(attr))); };
  std::string out = "StaticObstacle(kind=" + r("kind") + ", name=" + r("name");
  switch (o.kind) {
    case Kind::circle:
      out += ", circle_center=" + r("circle_center") + ", circle_radius_m=" + r("circle_radius_m");
      break;
    case Kind::box:
      out += ", box_center=" + r("box_center") + ", box_length_m=" + r("box_length_m") +
             ", box_width_m=" + r("box_width_m") + ", box_yaw_rad=" + r("box_yaw_rad");
      break;
    case Kind::polygon:
      out += ", vertices=" + std::string(py::repr(points_to_array(o.polygon.vertices).attr("tolist")()));
      break;
  }
  return out + ")";
}

}  // namespace

void init_geometry(py::module_& m) {
  const Circle circle0{};
  py::class_<Circle> circle(m, "Circle",
                            "A disc: a static circular obstacle, or the footprint of a robot or "
                            "human.");
  circle
      .def(py::init([](const Vec2& center, double radius_m) {
             Circle c;
             c.center = center;
             c.radius_m = radius_m;
             return c;
           }),
           py::arg("center") = circle0.center, py::arg("radius_m") = circle0.radius_m)
      .def_readwrite("center", &Circle::center, "m")
      .def_readwrite("radius_m", &Circle::radius_m, "m; > 0");
  add_struct_protocols(circle, {"center", "radius_m"});

  py::enum_<Kind>(m, "StaticObstacleKind", "The shape of a StaticObstacle.")
      .value("circle", Kind::circle)
      .value("box", Kind::box)
      .value("polygon", Kind::polygon);

  const StaticObstacle o0{};
  py::class_<StaticObstacle> obstacle(
      m, "StaticObstacle",
      "A static obstacle: a circle, an oriented box or a convex polygon. Build one with "
      "StaticObstacle.circle / .box / .polygon. A box's vertices (its corners) follow from its "
      "box_* fields and are kept in step with them.");
  obstacle
      .def(py::init(&make_obstacle), py::arg("kind") = o0.kind, py::arg("name") = o0.name,
           py::arg("circle_center") = o0.circle.center,
           py::arg("circle_radius_m") = o0.circle.radius_m, py::arg("box_center") = o0.box_center,
           py::arg("box_length_m") = o0.box_length_m, py::arg("box_width_m") = o0.box_width_m,
           py::arg("box_yaw_rad") = o0.box_yaw_rad, py::arg_v("vertices", py::tuple(), "()"),
           "All fields as keywords; prefer the circle / box / polygon factories, which check "
           "their input.")
      .def_static("circle", &StaticObstacle::make_circle, py::arg("center"), py::arg("radius_m"),
                  py::arg("name") = "", "A circle of radius_m (m) at center (m).")
      .def_static("box", &StaticObstacle::make_box, py::arg("center"), py::arg("length_m"),
                  py::arg("width_m"), py::arg("yaw_rad") = 0.0, py::arg("name") = "",
                  "The rectangle of length_m along yaw_rad and width_m across (m), centred at "
                  "center (m).")
      .def_static(
          "polygon",
          [](const py::handle& vertices, std::string name) {
            return StaticObstacle::make_polygon(points_from_python(vertices, "vertices"),
                                                std::move(name));
          },
          py::arg("vertices"), py::arg("name") = "",
          "A convex polygon from (N, 2) vertices (m) in either orientation; raises ConfigError "
          "unless they form a simple strictly convex polygon.")
      // The C++ names, for code that mirrors the C++ API.
      .def_static("make_circle", &StaticObstacle::make_circle, py::arg("center"),
                  py::arg("radius_m"), py::arg("name") = "", "Same as StaticObstacle.circle.")
      .def_static("make_box", &StaticObstacle::make_box, py::arg("center"), py::arg("length_m"),
                  py::arg("width_m"), py::arg("yaw_rad") = 0.0, py::arg("name") = "",
                  "Same as StaticObstacle.box.")
      .def_static(
          "make_polygon",
          [](const py::handle& vertices, std::string name) {
            return StaticObstacle::make_polygon(points_from_python(vertices, "vertices"),
                                                std::move(name));
          },
          py::arg("vertices"), py::arg("name") = "", "Same as StaticObstacle.polygon.")
      .def_property(
          "kind", [](const StaticObstacle& o) { return o.kind; },
          [](StaticObstacle& o, Kind kind) {
            o.kind = kind;
            sync_box(o);
          },
          "StaticObstacleKind")
      .def_readwrite("name", &StaticObstacle::name)
      .def_property(
          "circle_center", [](const StaticObstacle& o) { return o.circle.center; },
          [](StaticObstacle& o, const Vec2& c) { o.circle.center = c; },
          "Centre of a circle (m); the C++ field circle.center")
      .def_property(
          "circle_radius_m", [](const StaticObstacle& o) { return o.circle.radius_m; },
          [](StaticObstacle& o, double r) { o.circle.radius_m = r; },
          "Radius of a circle (m); > 0. The C++ field circle.radius_m")
      .def_property(
          "box_center", [](const StaticObstacle& o) { return o.box_center; },
          [](StaticObstacle& o, const Vec2& c) {
            o.box_center = c;
            sync_box(o);
          },
          "Centre of a box (m)")
      .def_property(
          "box_length_m", [](const StaticObstacle& o) { return o.box_length_m; },
          [](StaticObstacle& o, double v) {
            o.box_length_m = v;
            sync_box(o);
          },
          "Size of a box along box_yaw_rad (m); > 0")
      .def_property(
          "box_width_m", [](const StaticObstacle& o) { return o.box_width_m; },
          [](StaticObstacle& o, double v) {
            o.box_width_m = v;
            sync_box(o);
          },
          "Size of a box across (m); > 0")
      .def_property(
          "box_yaw_rad", [](const StaticObstacle& o) { return o.box_yaw_rad; },
          [](StaticObstacle& o, double v) {
            o.box_yaw_rad = v;
            sync_box(o);
          },
          "Heading of a box's length (rad)")
      .def_property(
          "vertices",
          [](const StaticObstacle& o) { return points_to_array(o.polygon.vertices, false); },
          [](StaticObstacle& o, const py::handle& vertices) {
            if (o.kind == Kind::box) {
              throw py::value_error(
                  "StaticObstacle.vertices: a box's vertices follow from box_center, "
                  "box_length_m, box_width_m and box_yaw_rad");
            }
            o.polygon.vertices = points_from_python(vertices, "StaticObstacle.vertices");
          },
          "(N, 2) vertices (m): the polygon, or a box's corners (read-only copy; assign to "
          "change a polygon's)")
      .def("validate", &StaticObstacle::validate, py::arg("prefix") = "obstacle",
           "Raises ConfigError naming `prefix.field` when a value is out of range.")
      .def("__repr__",
           [](const py::object& self) { return obstacle_repr(self, self.cast<const StaticObstacle&>()); })
      .def(py::pickle(
          [](const StaticObstacle& o) {
            return py::make_tuple(o.kind, o.name, o.circle.center, o.circle.radius_m, o.box_center,
                                  o.box_length_m, o.box_width_m, o.box_yaw_rad,
                                  points_to_array(o.polygon.vertices));
          },
          [](const py::tuple& t) {
            if (t.size() != 9) throw py::value_error("StaticObstacle: bad pickle state");
            return make_obstacle(t[0].cast<Kind>(), t[1].cast<std::string>(), t[2].cast<Vec2>(),
                                 t[3].cast<double>(), t[4].cast<Vec2>(), t[5].cast<double>(),
                                 t[6].cast<double>(), t[7].cast<double>(), t[8]);
          }));

  m.def(
      "make_convex_polygon",
      [](const py::handle& vertices, const std::string& field) {
        return points_to_array(checked_polygon(vertices, field).vertices);
      },
      py::arg("vertices"), py::arg("field") = "polygon",
      "Checks that (N, 2) vertices (at least 3, finite, no repeated point) form a simple, "
      "strictly convex polygon in either orientation and returns them counter-clockwise as an "
      "(N, 2) array; raises ConfigError naming `field` otherwise.");
  m.def(
      "box_polygon",
      [](const Vec2& center, double length_m, double width_m, double yaw_rad) {
        return points_to_array(box_polygon(center, length_m, width_m, yaw_rad).vertices);
      },
      py::arg("center"), py::arg("length_m"), py::arg("width_m"), py::arg("yaw_rad") = 0.0,
      "The (4, 2) corners, counter-clockwise, of the rectangle of length_m along yaw_rad and "
      "width_m across (m), centred at center.");
  m.def("point_segment_distance", &point_segment_distance, py::arg("p"), py::arg("a"),
        py::arg("b"), "Distance (m) from point p to the segment [a, b].");
  m.def("segment_segment_distance", &segment_segment_distance, py::arg("a0"), py::arg("a1"),
        py::arg("b0"), py::arg("b1"),
        "Distance (m) between segments [a0, a1] and [b0, b1] (0 when they cross).");
  m.def(
      "polygon_contains",
      [](const py::handle& polygon, const Vec2& p) {
        return polygon_contains(checked_polygon(polygon, "polygon"), p);
      },
      py::arg("polygon"), py::arg("p"),
      "True when p lies inside or on the boundary of the convex polygon ((N, 2) vertices).");
  m.def(
      "point_polygon_distance",
      [](const py::handle& polygon, const Vec2& p) {
        return point_polygon_distance(checked_polygon(polygon, "polygon"), p);
      },
      py::arg("polygon"), py::arg("p"), "Distance (m) from p to the convex polygon (0 inside).");
  m.def(
      "segment_polygon_distance",
      [](const py::handle& polygon, const Vec2& a, const Vec2& b) {
        return segment_polygon_distance(checked_polygon(polygon, "polygon"), a, b);
      },
      py::arg("polygon"), py::arg("a"), py::arg("b"),
      "Distance (m) from the segment [a, b] to the convex polygon (0 when it touches or enters "
      "it).");
  m.def("point_obstacle_distance", &point_obstacle_distance, py::arg("obstacle"), py::arg("p"),
        "Distance (m) from p to the obstacle (0 inside).");
}

}  // namespace vofleet_py
