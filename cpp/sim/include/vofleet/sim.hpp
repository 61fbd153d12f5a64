// Everything of vofleet in one include: the controllers (<vofleet/vofleet.hpp>) and the
// simulation of vofleet::vofleet (humans, sensing, the neighbour index, the FCL collision world,
// the world's configuration, the simulation, what it records and its metrics).
#pragma once

#include "vofleet/sim/collision_world.hpp"
#include "vofleet/sim/human.hpp"
#include "vofleet/sim/metrics.hpp"
#include "vofleet/sim/neighbours.hpp"
#include "vofleet/sim/recording.hpp"
#include "vofleet/sim/sensing.hpp"
#include "vofleet/sim/simulation.hpp"
#include "vofleet/sim/world_config.hpp"
#include "vofleet/vofleet.hpp"
