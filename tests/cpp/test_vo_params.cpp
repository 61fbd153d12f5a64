// The planner's parameters (vo_params.hpp): what validate() refuses, and how it names it.
#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "vofleet/diff_drive.hpp"
#include "vofleet/error.hpp"
#include "vofleet/vo_planner.hpp"

namespace {

using vofleet::DiffDriveParams;
using vofleet::VoParams;
using vofleet::VoPlanner;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------- configuration

TEST(VoParamsValidate, RejectsBadValues) {
  EXPECT_NO_THROW(VoParams{}.validate());
  EXPECT_EQ(VoParams{}.grid_samples(), 11 * 21);
  auto expect_bad = [](VoParams p, const std::string& field) {
    try {
      p.validate("robots[0].vo");
      ADD_FAILURE() << "no ConfigError for " << field;
    } catch (const vofleet::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("robots[0].vo." + field), std::string::npos) << e.what();
    }
    EXPECT_THROW(VoPlanner(p, DiffDriveParams{}), vofleet::ConfigError) << field;
  };
  VoParams p;
  p.horizon_s = 0.0;
  expect_bad(p, "horizon_s");
  p = VoParams{};
  p.static_horizon_s = kNaN;
  expect_bad(p, "static_horizon_s");
  p = VoParams{};
  p.safety_margin_m = -0.1;
  expect_bad(p, "safety_margin_m");
  p = VoParams{};
  p.linear_samples = 1;
  expect_bad(p, "linear_samples");
  p = VoParams{};
  p.angular_samples = 0;
  expect_bad(p, "angular_samples");
  p = VoParams{};
  p.weight_command = -1.0;
  expect_bad(p, "weight_command");
  p = VoParams{};
  p.weight_heading = kNaN;
  expect_bad(p, "weight_heading");
  p = VoParams{};
  p.neighbour_range_m = 0.0;
  expect_bad(p, "neighbour_range_m");
  p = VoParams{};
  p.arc_segments = 0;
  expect_bad(p, "arc_segments");
  p = VoParams{};
  p.arc_segments = 17;
  expect_bad(p, "arc_segments");
  p = VoParams{};
  p.weight_slot = -0.5;
  expect_bad(p, "weight_slot");
  p = VoParams{};
  p.slot_lookahead_s = 0.0;
  expect_bad(p, "slot_lookahead_s");
  p = VoParams{};
  p.slot_lookahead_s = p.horizon_s + 0.5;  // beyond what the pieces check
  expect_bad(p, "slot_lookahead_s");
  p = VoParams{};
  p.slot_lookahead_s = p.horizon_s;
  EXPECT_NO_THROW(p.validate());
  EXPECT_EQ(VoParams{}.weight_slot, 0.0);  // off by default: existing results do not change
  p = VoParams{};
  p.arc_segments = 16;
  EXPECT_NO_THROW(p.validate());
  // A bad drive is rejected by the planner too.
  DiffDriveParams bad_drive;
  bad_drive.w_max_radps = 0.0;
  EXPECT_THROW(VoPlanner(VoParams{}, bad_drive), vofleet::ConfigError);
}

}  // namespace
