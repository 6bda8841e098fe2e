#pragma once
/// @file umirope.hpp
/// Everything a game needs of the library: vectors and scalars, metrics, particles, tile maps,
/// ropes, worlds, ray casts, paths, fixed point and the bend ring (the retro world), snapshots
/// and the file reader. The tools (the checker, caves, the stress run, the compare experiment,
/// counted scalars, the chain and spring models and the state hash) are a separate target,
/// umirope_tools, under umirope_tools/.

#include "umirope/belt.hpp"
#include "umirope/bend_ring.hpp"
#include "umirope/box.hpp"
#include "umirope/debug_draw.hpp"
#include "umirope/drive.hpp"
#include "umirope/events.hpp"
#include "umirope/fixed.hpp"
#include "umirope/ids.hpp"
#include "umirope/limits.hpp"
#include "umirope/metric.hpp"
#include "umirope/particle.hpp"
#include "umirope/path.hpp"
#include "umirope/pull.hpp"
#include "umirope/raycast.hpp"
#include "umirope/reciprocal.hpp"
#include "umirope/result.hpp"
#include "umirope/rope.hpp"
#include "umirope/scalar.hpp"
#include "umirope/snapshot.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"
#include "umirope/world.hpp"
