// Meshing cost of a ~100 m pipe network: prints the median wall time of mesh_network over 7 runs,
// the triangle, vertex and chunk counts, and the cost of a hinted nearest_s query. It asserts
// nothing about time (the machine decides that); it only refuses to run on a bad network.
//
// The network (14 in, then 12 in after the reducer): straights, 90 deg bends at 1.5 D, 45 deg bends
// at 3 D, a tee with a 10 in branch (and 5 m of branch chain, which is meshed too) and a reducer.
// Mesh options are the defaults: 64 around, 0.25 m rings on straights, 0.05 m on bends and
// reducers, 1 m chunks.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "inpipe/network/network.hpp"
#include "inpipe/network/network_mesh.hpp"

namespace net = inpipe::network;

namespace {

constexpr double kIn = 0.0254;
constexpr double kDeg = M_PI / 180.0;

net::SegmentSpec straight(double length_m) {
  net::SegmentSpec s;
  s.length_m = length_m;
  return s;
}

net::SegmentSpec bend(double angle_deg, double radius_m, double toward_rad) {
  net::SegmentSpec s;
  s.kind = net::SegmentKind::bend;
  s.bend_angle_rad = angle_deg * kDeg;
  s.bend_radius_m = radius_m;
  s.turn_toward_rad = toward_rad;
  return s;
}

net::NetworkSpec hundred_metres() {
  const double D14 = 14 * kIn, D12 = 12 * kIn;
  net::SegmentSpec tee;
  tee.kind = net::SegmentKind::tee;
  tee.id = "tee";
  tee.length_m = 1.0;
  tee.branch_inner_diameter_m = 10 * kIn;
  tee.branch_angle_rad = 90 * kDeg;
  tee.branch_toward_rad = M_PI / 2;  // to the right
  tee.branch_length_m = 0.5;
  tee.branch = {straight(5.0)};
  net::SegmentSpec reducer;
  reducer.kind = net::SegmentKind::reducer;
  reducer.length_m = 0.3;
  reducer.to_inner_diameter_m = D12;

  net::NetworkSpec spec;
  spec.name = "bench_100m";
  spec.inner_diameter_m = D14;
  spec.segments = {straight(20.0), bend(90, 1.5 * D14, -M_PI / 2),
                   straight(15.0), bend(45, 3 * D14, 0.0),
                   straight(10.0), bend(45, 3 * D14, M_PI),
                   straight(10.0), tee,
                   straight(10.0), reducer,
                   straight(15.0), bend(90, 1.5 * D12, M_PI / 2),
                   straight(15.0)};
  return spec;
}

}  // namespace

int main(int argc, char** argv) {
  // --help: the usage on stdout, exit 0 (a request, not a mistake).
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("%s\n", "usage: bench_mesh (no arguments)");
    return 0;
  }
  if (argc > 1) {
    std::fprintf(stderr, "bench_mesh: error: unexpected argument '%s'; usage: bench_mesh (no arguments)\n", argv[1]);
    return 2;
  }
  const net::NetworkSpec spec = hundred_metres();
  net::validate(spec, "<bench>", "network");
  const net::CompiledNetwork network(spec);
  net::RouteSpec route_spec;
  route_spec.choices["tee"] = net::TeeChoice::run;
  net::validate(network, route_spec, "<bench>", "route");
  const net::Route route = network.route(route_spec);
  const net::MeshOptions options;
  net::validate(options, network, "<bench>", "mesh");

  constexpr int kRuns = 7;
  std::vector<double> ms;
  std::vector<net::TriangleMesh> meshes;
  for (int run = 0; run < kRuns; ++run) {
    const auto t0 = std::chrono::steady_clock::now();
    meshes = net::mesh_network(network, options);
    const auto t1 = std::chrono::steady_clock::now();
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  std::sort(ms.begin(), ms.end());
  size_t triangles = 0, vertices = 0;
  for (const auto& m : meshes) {
    triangles += m.triangles.size();
    vertices += m.vertices_W.size();
  }

  // Hinted nearest_s along the route, as a controller would call it every tick.
  constexpr int kQueries = 100000;
  double checksum = 0.0;
  const auto q0 = std::chrono::steady_clock::now();
  for (int i = 0; i < kQueries; ++i) {
    const double s = route.length_m() * (i + 0.5) / kQueries;
    const Eigen::Isometry3d X = route.frame_at(s);
    const Eigen::Vector3d p = X * Eigen::Vector3d(0.0, 0.05, -0.03);
    checksum += route.nearest_s(p, s, 0.5) - s;
  }
  const auto q1 = std::chrono::steady_clock::now();

  std::printf("network %s: route length %.3f m (%zu pieces), %zu segments, %zu chains\n", spec.name.c_str(),
              route.length_m(), route.pieces().size(), network.segments().size(), network.chains().size());
  std::printf("mesh_network: median %.3f ms over %d runs (min %.3f, max %.3f)\n", ms[kRuns / 2], kRuns, ms.front(),
              ms.back());
  std::printf("  %zu chunks, %zu triangles, %zu vertices (64 around, 0.25 m / 0.05 m rings, 1 m chunks)\n",
              meshes.size(), triangles, vertices);
  std::printf("frame_at + hinted nearest_s (0.5 m window): %.3f us per query (sum of s errors %.3g m)\n",
              std::chrono::duration<double, std::micro>(q1 - q0).count() / kQueries, checksum);
  return 0;
}
