// The controllers of vofleet::control in one include: what a robot's firmware links (Eigen and
// the standard library only). The simulation is <vofleet/sim.hpp>.
#pragma once

#include "vofleet/controller.hpp"
#include "vofleet/detour.hpp"
#include "vofleet/diff_drive.hpp"
#include "vofleet/error.hpp"
#include "vofleet/formation.hpp"
#include "vofleet/formation_shapes.hpp"
#include "vofleet/geometry.hpp"
#include "vofleet/pure_pursuit.hpp"
#include "vofleet/reshaping.hpp"
#include "vofleet/seed.hpp"
#include "vofleet/types.hpp"
#include "vofleet/version.hpp"
#include "vofleet/vo_planner.hpp"
