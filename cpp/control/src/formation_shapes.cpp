#include "vofleet/formation_shapes.hpp"

#include <algorithm>
#include <cmath>

#include "vofleet/error.hpp"

namespace vofleet {

const char* to_string(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::v: return "v";
    case ShapeKind::line: return "line";
    case ShapeKind::column: return "column";
    case ShapeKind::wedge: return "wedge";
    case ShapeKind::diamond: return "diamond";
    case ShapeKind::offsets: return "offsets";
  }
  return "unknown";
}

void FormationShape::validate(const std::string& prefix) const {
  if (kind == ShapeKind::offsets) {
    for (std::size_t i = 0; i < offsets.size(); ++i) {
      const std::string at = join_field(prefix, "offsets[" + std::to_string(i) + "]");
      require_finite(at + ".forward_m", offsets[i].forward_m);
      require_finite(at + ".left_m", offsets[i].left_m);
      // A slot on the leader or on another slot can not be held.
      if (offsets[i].forward_m == 0.0 && offsets[i].left_m == 0.0) {
        throw ConfigError(at, "must not be the leader's own position", "(0, 0)");
      }
      for (std::size_t j = 0; j < i; ++j) {
        if (offsets[i].forward_m == offsets[j].forward_m && offsets[i].left_m == offsets[j].left_m) {
          throw ConfigError(at, "must differ from offsets[" + std::to_string(j) + "]", "the same point");
        }
      }
    }
    return;
  }
  check_fields(*this, prefix);
}

std::vector<SlotOffset> line_formation(std::size_t followers, double spacing_m) {
  std::vector<SlotOffset> slots;
  slots.reserve(followers);
  for (std::size_t k = 0; k < followers; ++k) {
    const double rank = static_cast<double>(k / 2 + 1);
    slots.push_back({0.0, (k % 2 == 0 ? -rank : rank) * spacing_m});
  }
  return slots;
}

std::vector<SlotOffset> column_formation(std::size_t followers, double spacing_m) {
  std::vector<SlotOffset> slots;
  slots.reserve(followers);
  for (std::size_t k = 0; k < followers; ++k) {
    slots.push_back({-static_cast<double>(k + 1) * spacing_m, 0.0});
  }
  return slots;
}

std::vector<SlotOffset> wedge_formation(std::size_t followers, double spacing_m) {
  std::vector<SlotOffset> slots;
  slots.reserve(followers);
  const double row_depth = spacing_m * std::sqrt(3.0) / 2.0;
  for (std::size_t row = 1; slots.size() < followers; ++row) {
    const double r = static_cast<double>(row);
    // Outside in: j = 0 (right-most), row, 1, row - 1, ...
    for (std::size_t n = 0; n <= row && slots.size() < followers; ++n) {
      const std::size_t j = n % 2 == 0 ? n / 2 : row - n / 2;
      slots.push_back({-r * row_depth, (static_cast<double>(j) - r / 2.0) * spacing_m});
    }
  }
  return slots;
}

std::vector<SlotOffset> diamond_formation(std::size_t followers, double spacing_m) {
  std::vector<SlotOffset> slots;
  slots.reserve(followers);
  const double h = spacing_m / std::sqrt(2.0);
  for (std::size_t k = 0; k < followers; ++k) {
    const double u = static_cast<double>(k / 3);
    switch (k % 3) {
      case 0: slots.push_back({-(2.0 * u + 1.0) * h, -h}); break;  // right corner
      case 1: slots.push_back({-(2.0 * u + 1.0) * h, h}); break;   // left corner
      default: slots.push_back({-(2.0 * u + 2.0) * h, 0.0}); break;  // tail
    }
  }
  return slots;
}

std::vector<SlotOffset> shape_slots(const FormationShape& shape, std::size_t followers,
                                    const std::string& prefix) {
  shape.validate(prefix);
  switch (shape.kind) {
    case ShapeKind::v: return v_formation(followers, shape.spacing_m, shape.angle_rad);
    case ShapeKind::line: return line_formation(followers, shape.spacing_m);
    case ShapeKind::column: return column_formation(followers, shape.spacing_m);
    case ShapeKind::wedge: return wedge_formation(followers, shape.spacing_m);
    case ShapeKind::diamond: return diamond_formation(followers, shape.spacing_m);
    case ShapeKind::offsets:
      if (shape.offsets.size() != followers) {
        throw ConfigError(join_field(prefix, "offsets"),
                          "must hold one offset per follower (" + std::to_string(followers) + ")",
                          std::to_string(shape.offsets.size()) + " offsets");
      }
      return shape.offsets;
  }
  return {};
}

double shape_width_m(const std::vector<SlotOffset>& slots) {
  double left = 0.0, right = 0.0;  // the leader at left 0
  for (const SlotOffset& s : slots) {
    left = std::max(left, s.left_m);
    right = std::min(right, s.left_m);
  }
  return left - right;
}

}  // namespace vofleet
