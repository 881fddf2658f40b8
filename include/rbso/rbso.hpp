#pragma once
/// @file
/// The umbrella header of rbso: everything the library offers to an embedding program.

#include "rbso/collision/collision_world.hpp"
#include "rbso/core/error.hpp"
#include "rbso/core/file_io.hpp"
#include "rbso/core/map_generator.hpp"
#include "rbso/core/map_io.hpp"
#include "rbso/core/params.hpp"
#include "rbso/core/placement.hpp"
#include "rbso/core/scenario.hpp"
#include "rbso/core/geometry.hpp"
#include "rbso/core/rng.hpp"
#include "rbso/core/signal_field.hpp"
#include "rbso/core/svg.hpp"
#include "rbso/core/world.hpp"
