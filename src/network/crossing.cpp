// Pipes of one network that cross (network.hpp, find_crossing): the centreline sampled along every
// chain, the local minima of the distance between two of its stretches found on the samples
// through a grid, refined on the legs.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "inpipe/network/network.hpp"
#include "legs.hpp"

namespace inpipe::network {
namespace {

using namespace detail;

// Sample spacing as a fraction of the network's smallest inner radius. Assumed: a quarter (29 mm
// in 9 in, 70 mm in 22 in): a minimum of the distance lies within one spacing of a sampled pair,
// which is then refined on the legs, so the spacing sets only the cost.
constexpr double kSpacingRadii = 0.25;
// Steps of the refinement: alternating nearest points on the two legs, each never farther.
constexpr int kRefineSteps = 64;

// One leg of the centreline: a segment's (a tee's run), or a tee's branch leg.
struct Part {
  CentrelineLeg leg;
  int order = 0;  // the segment's place in the file, depth first (a tee's branch before what follows it)
  std::string path, id;
  bool branch_leg = false;
  bool tee = false;  // the run or the branch leg of a tee
};

struct Sample {
  Eigen::Vector3d p_W;
  double r_m = 0.0;  // inner radius
  int part = 0;
  double t_m = 0.0;  // along the part's leg
  int chain = 0;
  double s_m = 0.0;  // along the chain (a branch chain starts at its tee's centre)
  std::array<int, 3> next{-1, -1, -1};  // neighbours along the centreline (a tee's centre has three)
};

class Sampler {
 public:
  explicit Sampler(double spacing_m) : h_(spacing_m) {}

  void network(const NetworkSpec& spec) {
    const Eigen::Isometry3d X0 = start_frame(spec);
    samples_.push_back(Sample{X0.translation(), spec.inner_diameter_m / 2.0, 0, 0.0, 0, 0.0});
    chain(spec.segments, "segments", "", X0, spec.inner_diameter_m / 2.0, 0, 0, 0.0);
  }
  const std::vector<Part>& parts() const { return parts_; }
  const std::vector<Sample>& samples() const { return samples_; }

 private:
  void link(int a, int b) {
    for (int* n : {&samples_[a].next[0], &samples_[a].next[1], &samples_[a].next[2]})
      if (*n < 0) {
        *n = b;
        break;
      }
    for (int* n : {&samples_[b].next[0], &samples_[b].next[1], &samples_[b].next[2]})
      if (*n < 0) {
        *n = a;
        break;
      }
  }

  // The samples of a part after its start sample `from` (at t = 0, already there), evenly spaced,
  // an even count when `even` (a tee's centre is one); returns the index of the first.
  int leg(int part, int from, int chain, double s0, bool even) {
    const CentrelineLeg& leg = parts_[part].leg;
    int n = std::max(1, static_cast<int>(std::ceil(leg.length_m / h_)));
    if (even && n % 2) ++n;
    const int first = static_cast<int>(samples_.size());
    for (int k = 1; k <= n; ++k) {
      const double t = k == n ? leg.length_m : leg.length_m * k / n;
      samples_.push_back(Sample{leg.frame_at(t).translation(), leg.radius_at(t), part, t, chain, s0 + t});
      link(k == 1 ? from : first + k - 2, first + k - 1);
    }
    return first;
  }

  void chain(const std::vector<SegmentSpec>& segs, const std::string& path, const std::string& id_prefix,
             Eigen::Isometry3d X, double r, int from, int chain_index, double s) {
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const SegmentSpec& seg = segs[i];
      Part part;
      part.order = order_++;
      part.path = path + "[" + std::to_string(i) + "]";
      part.id = seg.id.empty() ? id_prefix + kind_name(seg.kind) + std::to_string(i) : seg.id;
      part.tee = seg.kind == SegmentKind::tee;
      const SegmentGeometry g = segment_geometry(seg, X, r);
      part.leg = g.leg;
      parts_.push_back(part);
      const int first = leg(static_cast<int>(parts_.size()) - 1, from, chain_index, s, part.tee);
      const int end = static_cast<int>(samples_.size()) - 1;
      if (part.tee) {
        const int centre = first + (end - first + 1) / 2 - 1;
        Part branch = part;
        branch.leg = g.branch_leg;
        branch.branch_leg = true;
        parts_.push_back(branch);
        const int branch_chain = ++chains_;
        leg(static_cast<int>(parts_.size()) - 1, centre, branch_chain, 0.0, false);
        this->chain(seg.branch, part.path + ".branch", part.id + "/", g.branch_leg.X_W_end, g.branch_leg.radius_end_m,
                    static_cast<int>(samples_.size()) - 1, branch_chain, g.branch_leg.length_m);
      }
      from = end;
      s += g.leg.length_m;
      X = g.leg.X_W_end;
      r = g.leg.radius_end_m;
    }
  }

  double h_;
  int order_ = 0, chains_ = 0;
  std::vector<Part> parts_;
  std::vector<Sample> samples_;
};

double needed_m(double r_a, double r_b) {
  return r_a + assumed_wall_thickness_m(r_a) + r_b + assumed_wall_thickness_m(r_b);
}

// The nearest points of two legs from a start on each: alternating nearest points (each step keeps
// or shortens the distance). Returns the distance; t_a, t_b are updated.
double refine(const CentrelineLeg& a, double& t_a, const CentrelineLeg& b, double& t_b) {
  Eigen::Vector3d pa = a.frame_at(t_a).translation(), pb = b.frame_at(t_b).translation();
  double d = (pa - pb).norm();
  for (int k = 0; k < kRefineSteps; ++k) {
    const double tb = b.nearest_t(pa, 0.0, b.length_m);
    const Eigen::Vector3d qb = b.frame_at(tb).translation();
    const double ta = a.nearest_t(qb, 0.0, a.length_m);
    const Eigen::Vector3d qa = a.frame_at(ta).translation();
    const double dn = (qa - qb).norm();
    if (!(dn < d)) break;
    d = dn, t_a = ta, t_b = tb, pa = qa, pb = qb;
  }
  return d;
}

}  // namespace

double assumed_wall_thickness_m(double inner_radius_m) { return inner_radius_m / 8.0; }

std::optional<Crossing> find_crossing(const NetworkSpec& spec) {
  // The smallest and largest radius anywhere: the spacing, the grid, the stretch skipped.
  double r_min = spec.inner_diameter_m / 2.0, r_max = r_min;
  const std::function<void(const std::vector<SegmentSpec>&)> radii = [&](const std::vector<SegmentSpec>& segs) {
    for (const SegmentSpec& s : segs) {
      for (double d : {s.kind == SegmentKind::reducer ? s.to_inner_diameter_m : 0.0,
                       s.kind == SegmentKind::tee ? s.branch_inner_diameter_m : 0.0})
        if (d > 0.0) r_min = std::min(r_min, d / 2.0), r_max = std::max(r_max, d / 2.0);
      radii(s.branch);
    }
  };
  radii(spec.segments);
  const double h = kSpacingRadii * r_min;
  Sampler sampler(h);
  sampler.network(spec);
  const std::vector<Part>& parts = sampler.parts();
  const std::vector<Sample>& samples = sampler.samples();

  // Along one chain, the distance between two points less than half a turn of the tightest
  // possible bend apart (pi r_min: every bend's radius exceeds its inner radius) grows with their
  // distance along it, so it has no minimum there: those pairs are skipped.
  const double same_chain_skip_m = M_PI * r_min;
  // Every pair closer than it needs to be shares a grid cell or a neighbouring one.
  const double cell_m = needed_m(r_max, r_max) + h;
  using Cell = std::array<long, 3>;
  const auto cell_of = [&](const Eigen::Vector3d& p) {
    return Cell{static_cast<long>(std::floor(p.x() / cell_m)), static_cast<long>(std::floor(p.y() / cell_m)),
                static_cast<long>(std::floor(p.z() / cell_m))};
  };
  std::map<Cell, std::vector<int>> grid;
  for (int i = 0; i < static_cast<int>(samples.size()); ++i) grid[cell_of(samples[i].p_W)].push_back(i);

  std::optional<Crossing> best;
  const auto key = [](const Crossing& c, int order_a, int order_b) { return std::make_tuple(order_a, order_b, c.distance_m); };
  std::tuple<int, int, double> best_key;
  const auto dist = [&](int a, int b) { return (samples[a].p_W - samples[b].p_W).norm(); };
  for (int i = 0; i < static_cast<int>(samples.size()); ++i) {
    const Sample& si = samples[i];
    const Cell ci = cell_of(si.p_W);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(Cell{ci[0] + dx, ci[1] + dy, ci[2] + dz});
          if (it == grid.end()) continue;
          for (const int j : it->second) {
            if (j <= i) continue;
            const Sample& sj = samples[j];
            if (sj.chain == si.chain && std::abs(sj.s_m - si.s_m) < same_chain_skip_m) continue;
            const Part &pi = parts[si.part], &pj = parts[sj.part];
            if (pi.tee && pj.tee && pi.order == pj.order) continue;  // a tee's run and its branch leg
            const double d = dist(i, j);
            if (!(d < needed_m(si.r_m, sj.r_m) + h)) continue;
            // A local minimum over both stretches: no neighbour of either is nearer the other.
            bool minimum = true;
            for (const int n : si.next) minimum = minimum && (n < 0 || !(dist(n, j) < d));
            for (const int n : sj.next) minimum = minimum && (n < 0 || !(dist(i, n) < d));
            if (!minimum) continue;
            // a: the later part in the file.
            const bool i_later = pi.order > pj.order;
            const Sample &sa = i_later ? si : sj, &sb = i_later ? sj : si;
            const Part &pa = parts[sa.part], &pb = parts[sb.part];
            double ta = sa.t_m, tb = sb.t_m;
            const double dr = refine(pa.leg, ta, pb.leg, tb);
            Crossing c;
            c.path_a = pa.path, c.id_a = pa.id, c.branch_leg_a = pa.branch_leg;
            c.path_b = pb.path, c.id_b = pb.id, c.branch_leg_b = pb.branch_leg;
            c.point_a_W = pa.leg.frame_at(ta).translation();
            c.point_b_W = pb.leg.frame_at(tb).translation();
            c.radius_a_m = pa.leg.radius_at(ta);
            c.radius_b_m = pb.leg.radius_at(tb);
            c.distance_m = dr;
            c.needed_m = needed_m(c.radius_a_m, c.radius_b_m);
            if (!(c.distance_m < c.needed_m)) continue;
            const auto k = key(c, pa.order, pb.order);
            if (!best || k < best_key) best = c, best_key = k;
          }
        }
  }
  return best;
}

}  // namespace inpipe::network
