// Binding of formation_shapes.hpp and reshaping.hpp: the shapes of a formation, the corridor
// measurement, the crossing-free slot assignment and the shape chooser.
#include <string>
#include <utility>
#include <vector>

#include "bind_common.hpp"
#include "bind_fields.hpp"
#include "vofleet/formation_shapes.hpp"
#include "vofleet/reshaping.hpp"

namespace vofleet_py {

using namespace vofleet;

void init_formation(py::module_& m) {
  py::enum_<ShapeKind>(m, "ShapeKind", "The kind of a formation shape.")
      .value("v", ShapeKind::v, "eq (5), (6): pairs behind the leader, right then left")
      .value("line", ShapeKind::line, "abreast: beside the leader, right then left")
      .value("column", ShapeKind::column, "file: straight behind the leader")
      .value("wedge", ShapeKind::wedge, "a filled triangle behind the leader")
      .value("diamond", ShapeKind::diamond, "diamonds of four chained behind the leader")
      .value("offsets", ShapeKind::offsets, "explicit offsets, one per follower");

  py::class_<FormationShape> shape(m, "FormationShape", "One shape of a formation (leader's frame, m).");
  shape.def_readwrite("kind", &FormationShape::kind)
      .def_property(
          "offsets", [](const FormationShape& s) { return s.offsets; },
          [](FormationShape& s, std::vector<SlotOffset> v) { s.offsets = std::move(v); },
          "`offsets` only: one SlotOffset per follower (a list of copies)");
  def_fields_with_parts(
      shape,
      +[](ShapeKind kind, std::vector<SlotOffset> offsets) {
        FormationShape s;
        s.kind = kind;
        s.offsets = std::move(offsets);
        return s;
      },
      std::make_tuple(py::arg("kind") = FormationShape{}.kind, py::arg_v("offsets", std::vector<SlotOffset>{}, "[]")));
  shape.def("validate", &FormationShape::validate, py::arg("prefix") = "shape");

  m.def("line_formation", &line_formation, py::arg("followers"), py::arg("spacing_m"),
        "Line abreast: follower k beside the leader, right for even k, left for odd k, "
        "(k // 2 + 1) spacings out.");
  m.def("column_formation", &column_formation, py::arg("followers"), py::arg("spacing_m"),
        "Column: follower k (k + 1) spacings straight behind the leader.");
  m.def("wedge_formation", &wedge_formation, py::arg("followers"), py::arg("spacing_m"),
        "Wedge: a triangular lattice of side spacing_m behind the leader, rows front to back, "
        "each row from the outside in.");
  m.def("diamond_formation", &diamond_formation, py::arg("followers"), py::arg("spacing_m"),
        "Diamond: squares of side spacing_m turned 45 deg chained behind the leader (right, "
        "left, tail per diamond).");
  m.def(
      "shape_slots",
      [](const FormationShape& of, std::size_t followers, const std::string& prefix) {
        return shape_slots(of, followers, prefix);
      },
      py::arg("shape"), py::arg("followers"), py::arg("prefix") = "shape",
      "The slots of `shape` for `followers` followers; raises ConfigError naming `prefix`.");
  m.def("shape_width_m", &shape_width_m, py::arg("slots"),
        "Lateral extent (m) of the slots with the leader at left 0.");

  py::class_<Corridor> corridor(m, "Corridor", "The free corridor round the leader's line of travel (m).");
  corridor
      .def(py::init([](double left_m, double right_m) { return Corridor{left_m, right_m}; }),
           py::arg("left_m") = 0.0, py::arg("right_m") = 0.0)
      .def_readwrite("left_m", &Corridor::left_m, "Free distance to the left (m)")
      .def_readwrite("right_m", &Corridor::right_m, "Free distance to the right (m)")
      .def_property_readonly("width_m", &Corridor::width_m, "left_m + right_m (m)");
  add_struct_protocols(corridor, {"left_m", "right_m"});
  m.def(
      "measure_corridor",
      [](const Pose2& leader, double behind_m, double ahead_m, double range_m,
         const std::vector<StaticObstacle>& statics) {
        return measure_corridor(leader, behind_m, ahead_m, range_m, statics.data(), statics.size());
      },
      py::arg("leader"), py::arg("behind_m"), py::arg("ahead_m"), py::arg("range_m"), py::arg("statics"),
      "The corridor round the leader's x axis over [-behind_m, ahead_m] of its frame, each side at "
      "most range_m (m); closed (0, 0) when an obstacle crosses the line of travel.");
  m.def(
      "assign_slots",
      [](const py::handle& from, const py::handle& to) {
        return assign_slots(points_from_python(from, "from"), points_from_python(to, "to"));
      },
      py::arg("from_"), py::arg("to"),
      "result[i]: the index into `to` of robot i's slot; the minimum total Euclidean distance "
      "assignment, whose straight moves do not cross.");

  const ReshapeParams r0{};
  py::class_<ReshapeParams> params(m, "ReshapeParams", "When and how a formation reshapes.");
  def_fields(params);
  params
      .def("validate", &ReshapeParams::validate, py::arg("prefix") = "reshape");

  py::class_<ReshapingFormation>(
      m, "ReshapingFormation",
      "The shapes of one formation and the choice between them (shape 0 preferred, the last the "
      "last resort); update() measures the corridor and reshapes.")
      .def(py::init<std::vector<FormationShape>, std::size_t, double, const ReshapeParams&>(),
           py::arg("shapes"), py::arg("followers"), py::arg("footprint_radius_m"),
           py::arg_v("params", r0, "ReshapeParams()"))
      .def(
          "update",
          [](ReshapingFormation& f, const Pose2& leader, const py::handle& positions,
             const std::vector<StaticObstacle>& statics, double time_s) {
            const std::vector<Vec2> p = points_from_python(positions, "follower_positions");
            if (p.size() != f.followers()) {
              throw py::value_error("follower_positions: expected " + std::to_string(f.followers()) +
                                    " points, got " + std::to_string(p.size()));
            }
            return f.update(leader, p.data(), statics.data(), statics.size(), time_s);
          },
          py::arg("leader"), py::arg("follower_positions"), py::arg("statics"), py::arg("time_s"),
          "One cycle; True when the shape changed.")
      .def_property_readonly("followers", &ReshapingFormation::followers)
      .def_property_readonly("shape_count", &ReshapingFormation::shape_count)
      .def_property_readonly("shape", &ReshapingFormation::shape, "Index of the current shape")
      .def("shape_slots", &ReshapingFormation::shape_slots, py::arg("shape"))
      .def("required_width_m", &ReshapingFormation::required_width_m, py::arg("shape"))
      .def("slot", &ReshapingFormation::slot, py::arg("follower"), "Follower k's slot now")
      .def("assigned_slot", &ReshapingFormation::assigned_slot, py::arg("follower"))
      .def_property_readonly("corridor", &ReshapingFormation::corridor, "The last corridor measured")
      .def_property_readonly("behind_m", &ReshapingFormation::behind_m)
      .def("reset", &ReshapingFormation::reset);
}

}  // namespace vofleet_py
