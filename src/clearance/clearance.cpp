#include "inpipe/clearance/clearance.hpp"

#include <fcl/config.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/octree/octree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

static_assert(FCL_HAVE_OCTOMAP, "FCL must be built with OctoMap (Debian's libfcl-dev 0.7 is)");

namespace inpipe::clearance {

namespace {

// One collidable thing: FCL geometry, its pose in W, and its world bounding box for culling.
struct Object {
  std::shared_ptr<const fcl::CollisionGeometryd> geometry;
  fcl::Transform3d X_W_geometry = fcl::Transform3d::Identity();
  Eigen::AlignedBox3d aabb_W;
};

// Pitfall 2: FCL treats an inner node with log-odds <= 0 as free space and never looks below it.
// OctoMap keeps inner nodes at the max of their children (updateNode with lazy_eval = false, or
// updateInnerOccupancy()); a lazily updated tree has stale inner nodes. Returns false if any inner
// node's log-odds is below the largest of its children's.
bool inner_occupancy_is_current(const octomap::OcTree& tree, const octomap::OcTreeNode* node) {
  if (!tree.nodeHasChildren(node)) return true;
  for (unsigned int i = 0; i < 8; ++i) {
    if (!tree.nodeChildExists(node, i)) continue;
    const octomap::OcTreeNode* child = tree.getNodeChild(node, i);
    if (child->getLogOdds() > node->getLogOdds()) return false;
    if (!inner_occupancy_is_current(tree, child)) return false;
  }
  return true;
}

Eigen::AlignedBox3d transformed_box(const Eigen::AlignedBox3d& box, const Eigen::Isometry3d& X) {
  Eigen::AlignedBox3d out;
  for (int c = 0; c < 8; ++c) {
    out.extend(X * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
  }
  return out;
}

std::shared_ptr<const fcl::CollisionGeometryd> make_bvh(const network::TriangleMesh& mesh,
                                                        const char* what) {
  if (mesh.triangles.empty()) {
    throw std::invalid_argument(std::string("ClearanceScene: ") + what + " has no triangles");
  }
  const int n = static_cast<int>(mesh.vertices_W.size());
  std::vector<fcl::Vector3d> points(mesh.vertices_W.begin(), mesh.vertices_W.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      if (t[k] < 0 || t[k] >= n) {
        throw std::invalid_argument(std::string("ClearanceScene: ") + what +
                                    " has a triangle index out of range");
      }
    }
    triangles.emplace_back(t[0], t[1], t[2]);
  }
  // OBBRSS, not AABB: pitfall 5 (non-oriented BVs copy the model on every collide call).
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  bvh->beginModel(static_cast<int>(triangles.size()), n);
  bvh->addSubModel(points, triangles);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

Eigen::AlignedBox3d mesh_aabb(const network::TriangleMesh& mesh) {
  Eigen::AlignedBox3d box;
  for (const auto& v : mesh.vertices_W) box.extend(v);
  return box;
}

// An oriented box in W: frame R = [u, v, n] (columns, right-handed) at origin o; extents
// u in [u0, u1], v in [-v_half, v_half], n in [n0, n1].
struct QueryFrame {
  Eigen::Vector3d origin_W;
  Eigen::Matrix3d R_W;  // columns: along-track u, lateral v, height n
};

struct Extent {
  double u0, u1, v_half, n0, n1;
};

// Holds the per-query scratch state (on the caller's stack): the frame and the call counter.
class Prober {
 public:
  Prober(const std::vector<Object>& objects, const QueryFrame& frame)
      : objects_(objects), frame_(frame) {}

  Eigen::AlignedBox3d aabb_W(const Extent& e) const {
    const Eigen::Vector3d centre_F(0.5 * (e.u0 + e.u1), 0.0, 0.5 * (e.n0 + e.n1));
    const Eigen::Vector3d half_F(0.5 * (e.u1 - e.u0), e.v_half, 0.5 * (e.n1 - e.n0));
    const Eigen::Vector3d centre_W = frame_.origin_W + frame_.R_W * centre_F;
    const Eigen::Vector3d half_W = frame_.R_W.cwiseAbs() * half_F;
    return Eigen::AlignedBox3d(centre_W - half_W, centre_W + half_W);
  }

  // Objects whose world bounding box meets the bounding box of extent e.
  std::vector<int> candidates(const Extent& e) const {
    const Eigen::AlignedBox3d box = aabb_W(e);
    std::vector<int> ids;
    for (int i = 0; i < static_cast<int>(objects_.size()); ++i) {
      if (objects_[i].aabb_W.intersects(box)) ids.push_back(i);
    }
    return ids;
  }

  bool hits(int object, const Extent& e) {
    // Pitfall 6: full side lengths.
    const fcl::Boxd box(e.u1 - e.u0, 2.0 * e.v_half, e.n1 - e.n0);
    fcl::Transform3d X_W_box = fcl::Transform3d::Identity();
    X_W_box.linear() = frame_.R_W;
    X_W_box.translation() =
        frame_.origin_W + frame_.R_W * Eigen::Vector3d(0.5 * (e.u0 + e.u1), 0.0, 0.5 * (e.n0 + e.n1));
    // Boolean query, first contact only (num_max_contacts = 1, no contact points, no cost).
    const fcl::CollisionRequestd request;
    fcl::CollisionResultd result;
    ++calls_;
    const Object& o = objects_[object];
    // Pitfall 3: argument order changes which object the contact names; we only read the flag.
    fcl::collide(o.geometry.get(), o.X_W_geometry, &box, X_W_box, request, result);
    return result.isCollision();
  }

  // Tests every id on e; returns the ids that hit (empty: none did).
  std::vector<int> hitting(const std::vector<int>& ids, const Extent& e) {
    std::vector<int> out;
    for (int id : ids) {
      if (hits(id, e)) out.push_back(id);
    }
    return out;
  }

  // The tallest obstacle point in the column [u0, u1] x [-v_half, v_half], given that every id in
  // `live` may reach n_lo and at least one does (a box [n_lo, n_max] hits). Bisection on the
  // box's bottom; returns the upper end of the final bracket (within `step` above the truth),
  // n_max if the obstacle reaches it. Objects that miss at some height are dropped: a box that
  // starts higher is a subset, it misses too.
  //
  // With a guess of the answer (a previous query's; NaN: none) the bracket (guess - step, guess]
  // is tried first, the side that fails is widened by doubling steps, and the bracket found is
  // bisected: two calls when the guess holds. Without one, the bisection starts from [n_lo, n_max].
  double tallest(std::vector<int> live, Extent e, double n_lo, double n_max, double step,
                 double guess = std::numeric_limits<double>::quiet_NaN()) {
    double lo = n_lo, hi = n_max;  // a box from lo hits; from hi it misses (or hi is n_max)
    const auto above = [&](double n) {  // true: hit (lo = n, live narrowed); false: hi = n
      e.n0 = n;
      e.n1 = n_max;
      std::vector<int> h = hitting(live, e);
      if (h.empty()) {
        hi = n;
        return false;
      }
      lo = n;
      live.swap(h);
      return true;
    };
    if (!std::isnan(guess)) {
      const double g = std::clamp(guess, n_lo, n_max);
      const double first = std::max(n_lo, g - step);
      if (first > n_lo && !above(first)) {
        for (double d = 2.0 * step;; d *= 2.0) {  // widen downward until a box hits
          const double c = hi - d;
          if (c <= n_lo) break;  // lo stays n_lo, which is known to hit
          if (above(c)) break;
        }
      } else if (g < n_max && g > lo && above(g)) {
        for (double d = 2.0 * step;; d *= 2.0) {  // widen upward until a box misses
          const double c = lo + d;
          if (c >= n_max) break;  // hi stays n_max
          if (!above(c)) break;
        }
      }
    }
    while (hi - lo > step) above(0.5 * (lo + hi));
    return hi;
  }

  int calls() const { return calls_; }

 private:
  const std::vector<Object>& objects_;
  QueryFrame frame_;
  int calls_ = 0;
};

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("clearance: ") + what);
}

// |n| within 1e-6 of 1: callers normalise; a larger error means a bug upstream.
constexpr double kUnitTolerance = 1e-6;

bool is_unit(const Eigen::Vector3d& v) { return std::abs(v.norm() - 1.0) <= kUnitTolerance; }

// [u, v, n] with u = along (exact), n = inward made perpendicular to u, v = n x u.
Eigen::Matrix3d track_rotation(const Eigen::Vector3d& along_W, const Eigen::Vector3d& inward_W) {
  const Eigen::Vector3d u = along_W.normalized();
  const Eigen::Vector3d n_raw = inward_W - inward_W.dot(u) * u;
  require(n_raw.norm() > kUnitTolerance, "inward_W is parallel to the along-track direction");
  const Eigen::Vector3d n = n_raw.normalized();
  Eigen::Matrix3d R;
  R.col(0) = u;
  R.col(1) = n.cross(u);
  R.col(2) = n;
  return R;
}

}  // namespace

struct ClearanceScene::Impl {
  std::vector<Object> objects;
};

const ClearanceScene::Impl& scene_impl(const ClearanceScene& scene) { return *scene.impl_; }

ClearanceScene::ClearanceScene(const ClearanceSceneInputs& inputs) : impl_(std::make_unique<Impl>()) {
  for (const Deposit& d : inputs.deposits) {
    if (!d.tree_D) throw std::invalid_argument("ClearanceScene: deposit with a null octree");
    const octomap::OcTree& tree = *d.tree_D;
    if (tree.getRoot() == nullptr) continue;  // empty tree: nothing to hit
    if (!inner_occupancy_is_current(tree, tree.getRoot())) {
      throw std::invalid_argument(
          "ClearanceScene: deposit octree has stale inner nodes; call updateInnerOccupancy() "
          "(FCL skips inner nodes that look free)");
    }
    Eigen::AlignedBox3d box_D;
    for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
      if (!tree.isNodeOccupied(*it)) continue;
      const double half = 0.5 * it.getSize();
      const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
      box_D.extend(c - Eigen::Vector3d::Constant(half));
      box_D.extend(c + Eigen::Vector3d::Constant(half));
    }
    if (box_D.isEmpty()) continue;  // nothing occupied
    Object o;
    o.geometry = std::make_shared<fcl::OcTreed>(d.tree_D);
    o.X_W_geometry = d.X_WD;
    o.aabb_W = transformed_box(box_D, d.X_WD);
    impl_->objects.push_back(std::move(o));
  }
  for (const auto& mesh : inputs.obstacle_meshes_W) {
    Object o;
    o.geometry = make_bvh(mesh, "obstacle mesh");
    o.aabb_W = mesh_aabb(mesh);
    impl_->objects.push_back(std::move(o));
  }
  for (const auto& mesh : inputs.wall_chunks_W) {
    Object o;
    o.geometry = make_bvh(mesh, "wall chunk");
    o.aabb_W = mesh_aabb(mesh);
    impl_->objects.push_back(std::move(o));
  }
}

ClearanceScene::~ClearanceScene() = default;
ClearanceScene::ClearanceScene(ClearanceScene&&) noexcept = default;
ClearanceScene& ClearanceScene::operator=(ClearanceScene&&) noexcept = default;

int ClearanceScene::object_count() const { return static_cast<int>(impl_->objects.size()); }

namespace {

// What a hinted query starts from: the first cell and the two heights of the previous answer.
struct Guess {
  int first_cell = 0;
  double height_at_first_m = 0.0;
  double height_m = 0.0;
};

TrackClearance look_ahead_impl(const ClearanceScene& scene, const TrackProbe& p, const Guess* guess) {
  require(is_unit(p.ahead_W), "ahead_W must be a unit vector");
  require(is_unit(p.inward_W), "inward_W must be a unit vector");
  require(p.horizon_m > 0.0, "horizon_m must be > 0");
  require(p.station_m > 0.0, "station_m must be > 0");
  require(p.track_half_width_m > 0.0, "track_half_width_m must be > 0");
  require(p.height_tolerance_m >= 0.0, "height_tolerance_m must be >= 0");
  require(p.max_height_m > p.height_tolerance_m, "max_height_m must exceed height_tolerance_m");
  require(p.height_step_m > 0.0, "height_step_m must be > 0");

  const QueryFrame frame{p.contact_W, track_rotation(p.ahead_W, p.inward_W)};
  Prober prober(scene_impl(scene).objects, frame);

  TrackClearance out;
  out.distance_m = p.horizon_m;
  const Extent column{0.0, p.horizon_m, p.track_half_width_m, p.height_tolerance_m, p.max_height_m};
  const std::vector<int> candidates = prober.candidates(column);
  out.objects_tested = static_cast<int>(candidates.size());
  // The cheap test: one call per object whose bounding box meets the column's.
  const std::vector<int> in_column = prober.hitting(candidates, column);
  if (in_column.empty()) {
    out.fcl_calls = prober.calls();
    return out;
  }

  // First cell: smallest k with a hit in [0, t_{k+1}] (monotone in k). Cell k = [t_k, t_{k+1}),
  // t_k = k station (the last cell ends at the horizon).
  const int cells = static_cast<int>(std::ceil(p.horizon_m / p.station_m - 1e-9));
  auto cell_end = [&](int k) { return std::min(p.horizon_m, (k + 1) * p.station_m); };
  int lo = -1;         // [0, t_{lo+1}] is clear (lo = -1: the empty prefix)
  int hi = cells - 1;  // [0, t_{hi+1}] holds something
  std::vector<int> live = in_column;  // objects that hit [0, t_{hi+1}]
  const auto prefix_hits = [&](int k) {  // true: hi = k (live narrowed); false: lo = k
    Extent e = column;
    e.u1 = cell_end(k);
    std::vector<int> h = prober.hitting(live, e);
    if (h.empty()) {
      lo = k;
      return false;
    }
    hi = k;
    live.swap(h);
    return true;
  };
  if (guess) {
    // Start at the guessed cell and widen by doubling toward the side that failed; the answer is
    // unique (the smallest k whose prefix hits), so the search order does not change it.
    const int k = std::clamp(guess->first_cell, 0, cells - 1);
    const bool down = k >= hi || prefix_hits(k);
    for (int d = 1; hi - lo > 1; d *= 2) {
      const int c = down ? std::max(lo + 1, hi - d) : std::min(hi - 1, lo + d);
      if (prefix_hits(c) != down) break;
    }
  }
  while (hi - lo > 1) prefix_hits(lo + (hi - lo) / 2);
  const int first = hi;
  out.obstacle_ahead = true;
  out.distance_m = first * p.station_m;

  constexpr double kNoGuess = std::numeric_limits<double>::quiet_NaN();
  if (!p.want_height_at_first) {
    out.height_m = prober.tallest(in_column, column, p.height_tolerance_m, p.max_height_m, p.height_step_m,
                                  guess ? guess->height_m : kNoGuess);
    out.fcl_calls = prober.calls();
    return out;
  }
  // Height over the first cell. If the hit found for [0, t_{first+1}] only touches t_first
  // (a face exactly on the cell boundary), the cell box may miss: fall back to the prefix.
  Extent cell = column;
  cell.u0 = out.distance_m;
  cell.u1 = cell_end(first);
  std::vector<int> cell_live = prober.hitting(live, cell);
  if (cell_live.empty()) {
    cell.u0 = 0.0;
    cell_live = live;
  }
  out.height_at_first_m = prober.tallest(cell_live, cell, p.height_tolerance_m, p.max_height_m, p.height_step_m,
                                         guess ? guess->height_at_first_m : kNoGuess);
  // Tallest over the whole column: at least the first cell's lower bracket end.
  const double known_lo = std::max(p.height_tolerance_m, out.height_at_first_m - p.height_step_m);
  out.height_m = prober.tallest(in_column, column, known_lo, p.max_height_m, p.height_step_m,
                                guess ? std::max(guess->height_m, known_lo) : kNoGuess);
  out.height_m = std::max(out.height_m, out.height_at_first_m);
  out.fcl_calls = prober.calls();
  return out;
}

}  // namespace

TrackClearance look_ahead(const ClearanceScene& scene, const TrackProbe& probe) {
  return look_ahead_impl(scene, probe, nullptr);
}

TrackClearance look_ahead(const ClearanceScene& scene, const TrackProbe& probe, const TrackClearance& previous,
                          double travelled_m) {
  if (!previous.obstacle_ahead) return look_ahead_impl(scene, probe, nullptr);
  require(std::isfinite(travelled_m), "travelled_m must be finite");
  require(probe.station_m > 0.0, "station_m must be > 0");
  Guess g;
  const double d = (previous.distance_m - travelled_m) / probe.station_m;
  g.first_cell = d <= 0.0 ? 0 : d >= 1e9 ? 1000000000 : static_cast<int>(std::floor(d + 1e-9));
  g.height_at_first_m = previous.height_at_first_m;
  g.height_m = previous.height_m;
  return look_ahead_impl(scene, probe, &g);
}

double height_above_wall_m(const ClearanceScene& scene, const Eigen::Vector3d& wall_point_W,
                           const Eigen::Vector3d& inward_W, const Eigen::Vector3d& along_W,
                           double footprint_half_m, double max_height_m, double tol_m) {
  require(is_unit(inward_W), "inward_W must be a unit vector");
  require(along_W.norm() > kUnitTolerance, "along_W must not be zero");
  require(footprint_half_m > 0.0, "footprint_half_m must be > 0");
  require(tol_m > 0.0, "tol_m must be > 0");
  require(max_height_m > tol_m, "max_height_m must exceed tol_m");
  const QueryFrame frame{wall_point_W, track_rotation(along_W, inward_W)};
  Prober prober(scene_impl(scene).objects, frame);
  const Extent spot{-footprint_half_m, footprint_half_m, footprint_half_m, tol_m, max_height_m};
  const std::vector<int> live = prober.hitting(prober.candidates(spot), spot);
  if (live.empty()) return 0.0;
  return prober.tallest(live, spot, tol_m, max_height_m, tol_m);
}

double height_above_wall_m(const ClearanceScene& scene, const Eigen::Vector3d& wall_point_W,
                           const Eigen::Vector3d& inward_W, double footprint_half_m,
                           double max_height_m, double tol_m) {
  return height_above_wall_m(scene, wall_point_W, inward_W, inward_W.unitOrthogonal(),
                             footprint_half_m, max_height_m, tol_m);
}

}  // namespace inpipe::clearance
