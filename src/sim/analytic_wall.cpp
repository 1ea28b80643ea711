#include "inpipe/sim/analytic_wall.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "inpipe/network/mesh.hpp"
#include "inpipe/network/network_mesh.hpp"
#include "inpipe/obstacles/sediment.hpp"
#include "inpipe/sim/stance.hpp"

namespace inpipe::sim {

namespace {

// The wall's slope dr/ds along a leg (constant on every kind of piece).
double slope(const network::CentrelineLeg& leg) { return (leg.radius_end_m - leg.radius_begin_m) / leg.length_m; }

physics::WallPiece piece(const network::CompiledSegment& s) {
  physics::WallPiece p;
  const network::CentrelineLeg& leg = s.leg;
  p.X_W_begin = leg.X_W_begin;
  p.length_m = leg.length_m;
  p.radius_begin_m = leg.radius_begin_m;
  p.radius_end_m = leg.radius_end_m;
  switch (s.kind) {
    case network::SegmentKind::straight:
      p.kind = physics::WallPiece::Kind::cylinder;
      break;
    case network::SegmentKind::reducer:
      p.kind = physics::WallPiece::Kind::cone;
      break;
    case network::SegmentKind::bend:
      p.kind = physics::WallPiece::Kind::torus;
      p.bend_radius_m = leg.bend_radius_m;
      p.angle_rad = leg.angle_rad;
      p.toward_centre_P = leg.toward_centre_P;
      break;
    case network::SegmentKind::tee:
      p.kind = physics::WallPiece::Kind::tee;
      p.X_W_branch = s.branch_leg.X_W_begin;
      p.branch_radius_m = s.branch_leg.radius_begin_m;
      p.branch_length_m = s.branch_leg.length_m;
      break;
  }
  return p;
}

}  // namespace

physics::AnalyticWallSpec analytic_wall(const network::CompiledNetwork& net) {
  physics::AnalyticWallSpec spec;
  const auto& segments = net.segments();
  for (const network::CompiledSegment& s : segments) {
    physics::WallPiece p = piece(s);
    // The slope before the segment: its predecessor's in the chain; a tee's branch wall (a
    // cylinder) before a branch chain's first segment; none at the network's open start.
    const network::Chain& chain = net.chains()[static_cast<std::size_t>(s.chain)];
    double before = std::numeric_limits<double>::quiet_NaN();
    if (s.index_in_chain > 0)
      before = slope(segments[static_cast<std::size_t>(chain.segments[s.index_in_chain - 1])].leg);
    else if (chain.parent_tee >= 0)
      before = 0.0;
    p.ridge_at_begin = !std::isnan(before) && slope(s.leg) > before + 1e-12;
    spec.pieces.push_back(p);
  }
  return spec;
}

physics::WallSpec analytic_wall_spec(const Assets& a) {
  const config::Scenario& s = a.scenario;
  network::MeshOptions mesh;
  mesh.segments_around = s.pipe.segments_around;
  mesh.ring_spacing_m = s.pipe.ring_spacing_m;
  mesh.bend_ring_spacing_m = s.pipe.bend_ring_spacing_m;
  mesh.chunk_length_m = s.pipe.chunk_length_m;
  physics::WallSpec wall;
  for (auto& chunk : network::mesh_network(*a.network, mesh))
    wall.chunks.push_back(physics::Mesh{std::move(chunk.vertices_W), std::move(chunk.triangles), physics::Surface::pipe_wall});
  for (const PlacedObstacle& o : a.obstacles)
    wall.chunks.push_back(physics::Mesh{o.mesh_W.vertices_W, o.mesh_W.triangles, physics::Surface::obstacle});
  for (const PlacedSediment& d : a.sediment) {
    const network::TriangleMesh surface = network::transformed(
        obstacles::sediment_surface_mesh(*d.octree, 0.5 * d.recipe.pipe_inner_diameter_m), d.X_WD);
    wall.chunks.push_back(physics::Mesh{surface.vertices_W, surface.triangles, physics::Surface::obstacle});
  }
  wall.friction = s.pipe.wall_friction;
  wall.analytic = analytic_wall(*a.network);
  return wall;
}

physics::InitialState analytic_initial_state(const Assets& a) {
  StanceGeometry g = a.stance_geometry;
  g.pipe_radius_m = a.route.radius_at(a.scenario.start.axial_position_m);
  const Stance st = v_stance(g);
  if (!st.feasible) throw std::logic_error("analytic_initial_state: no V stance at the true radius: " + st.reason);
  Eigen::Isometry3d X_PB = Eigen::Isometry3d::Identity();
  X_PB.translation() = Eigen::Vector3d(0.0, -st.sag_m, 0.0);
  physics::InitialState init;
  init.X_WB = a.route.frame_at(a.scenario.start.axial_position_m) * X_PB;
  init.beta_rad = st.beta_rad;
  return init;
}

}  // namespace inpipe::sim
