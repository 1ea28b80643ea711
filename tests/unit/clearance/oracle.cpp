#include "oracle.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace inpipe::clearance::oracle {

namespace {

// Sutherland-Hodgman: keep the part of convex polygon `in` where a . p <= b.
Polygon clip(const Polygon& in, const Eigen::Vector3d& a, double b) {
  Polygon out;
  const size_t n = in.size();
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = in[i];
    const Eigen::Vector3d& q = in[(i + 1) % n];
    const double fp = a.dot(p) - b;
    const double fq = a.dot(q) - b;
    if (fp <= 0.0) out.push_back(p);
    if ((fp < 0.0 && fq > 0.0) || (fp > 0.0 && fq < 0.0)) {
      out.push_back(p + (fp / (fp - fq)) * (q - p));
    }
  }
  return out;
}

Eigen::AlignedBox3d poly_box(const Polygon& p) {
  Eigen::AlignedBox3d b;
  for (const auto& v : p) b.extend(v);
  return b;
}

}  // namespace

void OracleScene::add_octree(const octomap::OcTree& tree, const Eigen::Isometry3d& X_WD) {
  const int frame = static_cast<int>(frames_WD.size());
  frames_WD.push_back(X_WD);
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const double h = 0.5 * it.getSize();  // real leaf size: pruned leaves are larger
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    const Eigen::AlignedBox3d box(c - Eigen::Vector3d::Constant(h), c + Eigen::Vector3d::Constant(h));
    voxels.push_back({box, frame});
    // Six faces, as quads in W.
    for (int axis = 0; axis < 3; ++axis) {
      for (int side = 0; side < 2; ++side) {
        const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
        Polygon q;
        const double s1[4] = {-1, 1, 1, -1}, s2[4] = {-1, -1, 1, 1};
        for (int k = 0; k < 4; ++k) {
          Eigen::Vector3d p = c;
          p[axis] += side ? h : -h;
          p[a1] += s1[k] * h;
          p[a2] += s2[k] * h;
          q.push_back(X_WD * p);
        }
        poly_aabb_W.push_back(poly_box(q));
        polygons_W.push_back(std::move(q));
      }
    }
  }
}

void OracleScene::add_mesh(const network::TriangleMesh& mesh) {
  for (const auto& t : mesh.triangles) {
    Polygon p{mesh.vertices_W[t[0]], mesh.vertices_W[t[1]], mesh.vertices_W[t[2]]};
    poly_aabb_W.push_back(poly_box(p));
    polygons_W.push_back(std::move(p));
  }
}

PrismAnswer query(const OracleScene& scene, const Prism& pr) {
  const Eigen::Vector3d u = pr.R_W.col(0), v = pr.R_W.col(1), n = pr.R_W.col(2);
  const Eigen::Vector3d& o = pr.origin_W;
  // Half-planes of the prism in W: a . p <= b.
  const std::pair<Eigen::Vector3d, double> planes[6] = {
      {u, u.dot(o) + pr.u1},  {-u, -u.dot(o) - pr.u0}, {v, v.dot(o) + pr.w},
      {-v, -v.dot(o) + pr.w}, {n, n.dot(o) + pr.n1},  {-n, -n.dot(o) - pr.n0}};
  Eigen::AlignedBox3d prism_box;
  Polygon corners;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d c = o + (k & 1 ? pr.u1 : pr.u0) * u + (k & 2 ? pr.w : -pr.w) * v +
                              (k & 4 ? pr.n1 : pr.n0) * n;
    corners.push_back(c);
    prism_box.extend(c);
  }
  PrismAnswer ans;
  ans.min_u = std::numeric_limits<double>::infinity();
  ans.max_n = -std::numeric_limits<double>::infinity();
  auto take = [&](const Eigen::Vector3d& p) {
    ans.any = true;
    ans.min_u = std::min(ans.min_u, u.dot(p - o));
    ans.max_n = std::max(ans.max_n, n.dot(p - o));
  };
  for (size_t i = 0; i < scene.polygons_W.size(); ++i) {
    if (!scene.poly_aabb_W[i].intersects(prism_box)) continue;
    Polygon p = scene.polygons_W[i];
    for (const auto& [a, b] : planes) {
      p = clip(p, a, b);
      if (p.empty()) break;
    }
    for (const auto& q : p) take(q);
  }
  // Solid voxels: prism corners inside a voxel are vertices of (voxel ∩ prism) too.
  for (const auto& vx : scene.voxels) {
    const Eigen::Isometry3d X_DW = scene.frames_WD[vx.frame].inverse();
    for (const auto& c : corners) {
      if (vx.box_D.contains(X_DW * c)) take(c);
    }
  }
  return ans;
}

Eigen::Matrix3d frame_of(const Eigen::Vector3d& ahead_W, const Eigen::Vector3d& inward_W) {
  const Eigen::Vector3d u = ahead_W.normalized();
  const Eigen::Vector3d n = (inward_W - inward_W.dot(u) * u).normalized();
  Eigen::Matrix3d R;
  R << u, n.cross(u), n;
  return R;
}

TrackAnswer track(const OracleScene& scene, const TrackProbe& p) {
  Prism pr{p.contact_W, frame_of(p.ahead_W, p.inward_W), 0.0, p.horizon_m,
           p.track_half_width_m, p.height_tolerance_m, p.max_height_m};
  TrackAnswer t;
  t.distance_m = p.horizon_m;
  const PrismAnswer all = query(scene, pr);
  if (!all.any) return t;
  t.obstacle_ahead = true;
  t.height_m = all.max_n;
  // Closed sets: the prefix [0, t_{k+1}] holds the obstacle iff min_u <= t_{k+1}; the first cell is
  // the smallest such k.
  const int cells = static_cast<int>(std::ceil(p.horizon_m / p.station_m - 1e-9));
  int k = static_cast<int>(std::ceil(all.min_u / p.station_m)) - 1;
  k = std::clamp(k, 0, cells - 1);
  t.first_cell = k;
  t.distance_m = k * p.station_m;
  pr.u0 = t.distance_m;
  pr.u1 = std::min(p.horizon_m, (k + 1) * p.station_m);
  const PrismAnswer cell = query(scene, pr);
  t.height_at_first_m = cell.any ? cell.max_n : 0.0;
  return t;
}

}  // namespace inpipe::clearance::oracle
