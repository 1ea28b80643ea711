#pragma once
// The pipe wall of a compiled network as physics::AnalyticWallSpec pieces (physics/analytic_wall.hpp):
// the same wall network::mesh_network facets, without the facets. Every chain of the network is
// included, not only a route's (as the meshed wall), so a wheel that strays into a tee's branch
// still meets its wall. Piece i is segment i of network.segments(): a straight is a cylinder, a reducer a cone, a bend a torus, a
// tee its run with the opening and its branch's wall up to the branch's end ring.
// A piece's start ring is a ridge (an edge pointing into the bore) where the wall's slope dr/ds
// grows across the join: the end of a narrowing reducer, the start of a widening one. The network's
// first ring and the chains' last rings are open ends.
#include "inpipe/network/network.hpp"
#include "inpipe/physics/analytic_wall.hpp"
#include "inpipe/physics/world.hpp"
#include "inpipe/sim/assets.hpp"

namespace inpipe::sim {

physics::AnalyticWallSpec analytic_wall(const network::CompiledNetwork& network);

// The wall of an assets' scenario as build_assets makes it (the network's mesh with the scenario's
// pipe.* mesh options, Surface::pipe_wall; then each obstacle's mesh and each sediment deposit's
// surface, Surface::obstacle) with the analytic pipe wall of the network added: for building a
// PhysicsWorld with the analytic wheel contact from assets built on the meshed wall (benches,
// tests). A scenario with pipe.wall_model: analytic gets this wall in its assets (build_assets).
physics::WallSpec analytic_wall_spec(const Assets& assets);

// The V stance (sim/stance.hpp) at the scenario's start against the true wall radius, for assets
// built on the meshed wall: their stance and initial_state() are for the facets' inscribed radius,
// a chord sag (0.2 mm in the default pipe) inside the analytic wall, so the wheels would start that
// far off it. The scenario's initial deviation (start.roll/pitch/yaw) is not applied: zero
// deviation only. (With pipe.wall_model: analytic the assets' stance and initial_state() are
// already on the true radius, the deviation included.)
physics::InitialState analytic_initial_state(const Assets& assets);

}  // namespace inpipe::sim
