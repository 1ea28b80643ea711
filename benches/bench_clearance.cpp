// Cost of the clearance look-ahead (src/clearance): microseconds per look_ahead() call, median of
// many, for the clear case and with a 30 mm sediment mound ahead (5 mm voxels) in a 14 in pipe,
// the FCL calls each made, and the share of a physics tick the controller's query rate costs: the
// tick is timed here (the default scenario's run, per tick) and the rate is the scenario default's
// rescue.clearance_every_ticks. Also a wheel approaching and crossing the mound: unhinted queries
// ("full"), each hinted by the previous one ("hinted"), and hinted without the first-cell height
// ("loop": what the run loop asks, src/sim/self_rescue.cpp).
// Prints figures only; no assertions on time.
#include <octomap/OcTree.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "inpipe/clearance/clearance.hpp"
#include "inpipe/config/load.hpp"
#include "inpipe/network/mesh.hpp"
#include "inpipe/network/straight_pipe.hpp"
#include "inpipe/sim/assets.hpp"
#include "inpipe/sim/run.hpp"

namespace {

using inpipe::clearance::ClearanceScene;
using inpipe::clearance::ClearanceSceneInputs;
using inpipe::clearance::TrackClearance;
using inpipe::clearance::TrackProbe;

constexpr double kPi = 3.14159265358979323846;
constexpr double kR_m = 0.5 * 0.3556;  // 14 in pipe, inner diameter 0.3556 m
// Filled in main(): the measured cost of one tick of the default run, the default query rate, and
// the distance the default drive covers between two queries.
double g_tick_us = 0.0;
int g_ticks_per_query = 0;
double g_travel_per_query_m = 0.0;

// The mound of obstacle_spec.hpp in frame D: h = H cos^2(pi (x - L/2)/L) cos^2(pi z / W).
std::shared_ptr<octomap::OcTree> mound(double res_m, double H_m, double L_m, double W_m) {
  auto tree = std::make_shared<octomap::OcTree>(res_m);
  const int n = static_cast<int>(std::ceil(kR_m / res_m));
  for (int i = 0; (i + 0.5) * res_m <= L_m; ++i) {
    const double x = (i + 0.5) * res_m;
    for (int j = -n - 1; j <= n; ++j) {
      const double y = (j + 0.5) * res_m;
      for (int k = -n - 1; k <= n; ++k) {
        const double z = (k + 0.5) * res_m;
        if (y * y + z * z >= kR_m * kR_m || std::abs(z) >= 0.5 * W_m) continue;
        const double cx = std::cos(kPi * (x - 0.5 * L_m) / L_m), cz = std::cos(kPi * z / W_m);
        if (y <= -kR_m + H_m * cx * cx * cz * cz) tree->updateNode(octomap::point3d(x, y, z), true);
      }
    }
  }
  tree->updateInnerOccupancy();
  return tree;
}

// A wheel on the wall at angle a around (0 = floor), at axial position x, moving along +x.
TrackProbe wheel(double x, double a) {
  TrackProbe p;
  p.contact_W = Eigen::Vector3d(x, -kR_m * std::cos(a), kR_m * std::sin(a));
  p.ahead_W = Eigen::Vector3d::UnitX();
  p.inward_W = Eigen::Vector3d(0.0, std::cos(a), -std::sin(a));
  p.horizon_m = 0.5;            // assumed look-ahead: about 1.7 s at 0.3 m/s
  p.station_m = 0.005;          // the voxel size
  p.track_half_width_m = 0.015;  // a 30 mm wide wheel (assumed)
  p.max_height_m = kR_m;
  p.height_tolerance_m = 0.0023;  // above the wall's own rise under the wheel (~0.84 mm)
  p.height_step_m = 0.001;
  return p;
}

struct Figure {
  double median_us;
  TrackClearance last;
};

Figure time_query(const ClearanceScene& scene, const TrackProbe& p) {
  constexpr int kSamples = 2001, kBatch = 10;  // batches amortise the clock's own ~25 ns
  std::vector<double> us;
  us.reserve(kSamples);
  TrackClearance c{};
  for (int s = 0; s < kSamples; ++s) {
    const auto t0 = std::chrono::steady_clock::now();
    for (int b = 0; b < kBatch; ++b) c = inpipe::clearance::look_ahead(scene, p);
    const auto t1 = std::chrono::steady_clock::now();
    us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / kBatch);
  }
  std::nth_element(us.begin(), us.begin() + kSamples / 2, us.end());
  return {us[kSamples / 2], c};
}

void report(const char* name, const ClearanceScene& scene, const std::vector<TrackProbe>& wheels) {
  double sum_us = 0.0;
  std::printf("%s\n", name);
  for (size_t i = 0; i < wheels.size(); ++i) {
    const Figure f = time_query(scene, wheels[i]);
    sum_us += f.median_us;
    std::printf("  wheel %zu: %8.2f us/call  fcl_calls %2d  objects_tested %d  ahead %d",
                i, f.median_us, f.last.fcl_calls, f.last.objects_tested, f.last.obstacle_ahead);
    if (f.last.obstacle_ahead) {
      std::printf("  distance %.3f m  height %.1f mm  height_at_first %.1f mm",
                  f.last.distance_m, 1e3 * f.last.height_m, 1e3 * f.last.height_at_first_m);
    }
    std::printf("\n");
  }
  // Per tick on average: the 3 wheels' queries once every g_ticks_per_query ticks.
  const double per_tick_us = sum_us / g_ticks_per_query;
  std::printf("  3 wheels: %.2f us per query round -> %.3f us per tick on average = %.2f %% of a "
              "%.1f us tick (budget 5 %%)\n",
              sum_us, per_tick_us, 100.0 * per_tick_us / g_tick_us, g_tick_us);
}

// A floor wheel from x = 0.5 to 1.4 (the mound spans 1.0-1.3), one query per step_m of travel,
// each either unhinted or hinted by the one before; the whole sequence timed, 5 repeats, median.
void approach(const ClearanceScene& scene, double step_m) {
  const int n = static_cast<int>(std::floor(0.9 / step_m)) + 1;
  for (int variant = 0; variant < 3; ++variant) {
    const bool hinted = variant > 0, lean = variant == 2;  // lean: no first-cell height, as the loop asks
    std::vector<double> us;
    long calls = 0;
    int ahead = 0;
    for (int rep = 0; rep < 5; ++rep) {
      calls = 0;
      ahead = 0;
      TrackClearance prev{};
      const auto t0 = std::chrono::steady_clock::now();
      for (int k = 0; k < n; ++k) {
        TrackProbe p = wheel(0.5 + k * step_m, 0.0);
        p.want_height_at_first = !lean;
        prev = hinted ? inpipe::clearance::look_ahead(scene, p, prev, step_m) : inpipe::clearance::look_ahead(scene, p);
        calls += prev.fcl_calls;
        ahead += prev.obstacle_ahead;
      }
      const auto t1 = std::chrono::steady_clock::now();
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / n);
    }
    std::nth_element(us.begin(), us.begin() + 2, us.end());
    const double per_query = us[2];
    std::printf("  %-8s %d queries (%d with the mound ahead): %7.2f us/query, %5.2f FCL calls/query -> one "
                "wheel %.3f us per tick = %.2f %% of the tick\n",
                lean ? "loop:" : hinted ? "hinted:" : "full:", n, ahead, per_query, static_cast<double>(calls) / n,
                per_query / g_ticks_per_query, 100.0 * per_query / g_ticks_per_query / g_tick_us);
  }
}

}  // namespace

int main(int argc, char** argv) {
  // --help: the usage on stdout, exit 0 (a request, not a mistake).
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf("%s\n", "usage: bench_clearance (no arguments)");
    return 0;
  }
  if (argc > 1) {
    std::fprintf(stderr, "bench_clearance: error: unexpected argument '%s'; usage: bench_clearance (no arguments)\n", argv[1]);
    return 2;
  }
  {  // The tick: the default scenario's run (3 m at 0.2 m/s), timed whole, per tick; median of 3.
    const inpipe::config::Scenario sc = inpipe::config::default_scenario();
    g_ticks_per_query = sc.rescue.clearance_every_ticks;
    g_travel_per_query_m = sc.goal.speed_mps * g_ticks_per_query / sc.sim.tick_hz;
    const inpipe::sim::Assets assets = inpipe::sim::build_assets(sc);
    std::vector<double> us;
    for (int rep = 0; rep < 3; ++rep) {
      const auto t0 = std::chrono::steady_clock::now();
      const inpipe::sim::RunResult r = inpipe::sim::run(assets);
      const auto t1 = std::chrono::steady_clock::now();
      us.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count() / static_cast<double>(r.ticks));
    }
    std::sort(us.begin(), us.end());
    g_tick_us = us[1];
    std::printf("tick: %.1f us (default scenario, median of 3 runs); queries every %d ticks (rescue.clearance_every_ticks)\n",
                g_tick_us, g_ticks_per_query);
  }
  const auto b0 = std::chrono::steady_clock::now();
  const auto tree = mound(0.005, 0.030, 0.30, 0.20);
  const auto b1 = std::chrono::steady_clock::now();
  Eigen::Isometry3d X_WD = Eigen::Isometry3d::Identity();
  X_WD.translate(Eigen::Vector3d(1.0, 0.0, 0.0));  // mound over x in [1.0, 1.3]
  ClearanceSceneInputs in;
  in.deposits.push_back({tree, X_WD});
  const ClearanceScene scene(in);
  const auto b2 = std::chrono::steady_clock::now();
  std::printf("14 in pipe (R = %.4f m), mound 30 mm x 0.3 m x 0.2 m at 5 mm: %zu leaves, octree %.1f ms, "
              "scene %.2f ms\n",
              kR_m, tree->getNumLeafNodes(),
              std::chrono::duration<double, std::milli>(b1 - b0).count(),
              std::chrono::duration<double, std::milli>(b2 - b1).count());

  const double a[3] = {0.0, 2.0 * kPi / 3.0, 4.0 * kPi / 3.0};  // wheels 120 deg apart
  report("clear: robot at x = 0, mound beyond the 0.5 m horizon (culled by bounding box)", scene,
         {wheel(0.0, a[0]), wheel(0.0, a[1]), wheel(0.0, a[2])});
  report("clear: robot at x = 0.8, rolled by 60 deg so no wheel runs over the mound", scene,
         {wheel(0.8, a[0] + kPi / 3), wheel(0.8, a[1] + kPi / 3), wheel(0.8, a[2] + kPi / 3)});
  report("clear, worst: wheels at 33 deg passing beside the mound (boxes meet, 1 FCL call each)",
         scene, {wheel(0.8, 0.58), wheel(0.8, -0.58), wheel(0.8, 0.58)});
  report("mound ahead: robot at x = 0.8, wheel 0 on the floor, front of the mound 0.2 m ahead",
         scene, {wheel(0.8, a[0]), wheel(0.8, a[1]), wheel(0.8, a[2])});
  report("on the mound: wheel 0 at x = 1.1 (contact point on the wall line under the sediment)",
         scene, {wheel(1.1, a[0]), wheel(1.1, a[1]), wheel(1.1, a[2])});

  std::printf("approach and cross: floor wheel x = 0.5 -> 1.4 m, a query every %.1f mm (the default drive)\n",
              1e3 * g_travel_per_query_m);
  approach(scene, g_travel_per_query_m);

  // The optional wall: the same clear case with the 14 in wall mesh (64 around, 50 mm rings,
  // 1 m chunks) in the scene as well.
  inpipe::network::StraightPipeSpec spec;
  spec.inner_diameter_m = 2.0 * kR_m;
  spec.length_m = 3.0;
  ClearanceSceneInputs with_wall = in;
  with_wall.wall_chunks_W =
      inpipe::network::mesh_straight_pipe(inpipe::network::CompiledStraightPipe(spec), 1.0);
  const ClearanceScene scene_wall(with_wall);
  report("clear with the wall mesh in the scene: robot at x = 0", scene_wall,
         {wheel(0.0, a[0]), wheel(0.0, a[1]), wheel(0.0, a[2])});
  report("mound ahead with the wall mesh in the scene: robot at x = 0.8", scene_wall,
         {wheel(0.8, a[0]), wheel(0.8, a[1]), wheel(0.8, a[2])});
  return 0;
}
