#pragma once
/// @file
/// The umbrella header of rbso: everything the library offers to an embedding program.

#include "rbso/collision/collision_world.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/geometry.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/core/signal_field.hpp"
#include "rbso/core/world.hpp"
