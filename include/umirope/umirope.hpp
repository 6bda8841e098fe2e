#pragma once
/// @file umirope.hpp
/// Everything in the library: vectors and scalars, metrics, particles, tile maps, ropes, worlds,
/// the other rope models (chain, spring), the checker, paths, caves and the stress run, fixed point
/// and the bend ring (the retro world), snapshots and the file reader.

#include "umirope/bend_ring.hpp"
#include "umirope/cave.hpp"
#include "umirope/chain.hpp"
#include "umirope/check.hpp"
#include "umirope/fixed.hpp"
#include "umirope/metric.hpp"
#include "umirope/path.hpp"
#include "umirope/raycast.hpp"
#include "umirope/read_file.hpp"
#include "umirope/spring.hpp"
#include "umirope/stress.hpp"
#include "umirope/particle.hpp"
#include "umirope/result.hpp"
#include "umirope/rope.hpp"
#include "umirope/scalar.hpp"
#include "umirope/snapshot.hpp"
#include "umirope/tilemap.hpp"
#include "umirope/vec2.hpp"
#include "umirope/world.hpp"
