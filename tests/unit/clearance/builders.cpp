#include "builders.hpp"

#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>

#include "inpipe/core/rng.hpp"

namespace inpipe::clearance::testing {

std::shared_ptr<octomap::OcTree> build_deposit(
    double res_m, double R_m, double x0_m, double x1_m,
    const std::function<bool(double, double, double)>& occupied) {
  auto tree = std::make_shared<octomap::OcTree>(res_m);
  // OctoMap cell centres lie at (i + 0.5) res for integer i.
  const int i0 = static_cast<int>(std::floor(x0_m / res_m));
  const int i1 = static_cast<int>(std::ceil(x1_m / res_m));
  const int jr = static_cast<int>(std::ceil(R_m / res_m));
  for (int i = i0; i <= i1; ++i) {
    const double x = (i + 0.5) * res_m;
    if (x < x0_m || x > x1_m) continue;
    for (int j = -jr - 1; j <= jr; ++j) {
      const double y = (j + 0.5) * res_m;
      for (int k = -jr - 1; k <= jr; ++k) {
        const double z = (k + 0.5) * res_m;
        if (y * y + z * z >= R_m * R_m) continue;
        if (occupied(x, y, z)) tree->updateNode(octomap::point3d(x, y, z), true);
      }
    }
  }
  tree->updateInnerOccupancy();
  return tree;
}

std::shared_ptr<octomap::OcTree> mound(double res_m, double R_m, double H_m, double L_m, double W_m) {
  return build_deposit(res_m, R_m, 0.0, L_m, [=](double x, double y, double z) {
    if (std::abs(z) >= 0.5 * W_m) return false;
    const double cx = std::cos(kPi * (x - 0.5 * L_m) / L_m), cz = std::cos(kPi * z / W_m);
    return y <= -R_m + H_m * cx * cx * cz * cz;
  });
}

std::shared_ptr<octomap::OcTree> bed(double res_m, double R_m, double H_m, double L_m, double ramp_m) {
  return build_deposit(res_m, R_m, 0.0, L_m, [=](double x, double y, double) {
    const double f = std::clamp(std::min(x, L_m - x) / ramp_m, 0.0, 1.0);
    return y <= -R_m + H_m * f;
  });
}

std::shared_ptr<octomap::OcTree> blobs(double res_m, double R_m, double L_m, int count,
                                       std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Eigen::Vector4d> balls;  // centre, radius
  for (int i = 0; i < count; ++i) {
    const double x = L_m * rng.uniform01();
    const double a = 2.0 * kPi * rng.uniform01();
    const double depth = 0.04 * rng.uniform01();  // centre within 40 mm of the wall
    const double r = 0.008 + 0.017 * rng.uniform01();
    const double rc = R_m - depth;
    balls.emplace_back(x, -rc * std::cos(a), rc * std::sin(a), r);
  }
  return build_deposit(res_m, R_m, 0.0, L_m, [balls](double x, double y, double z) {
    for (const auto& b : balls) {
      if ((Eigen::Vector3d(x, y, z) - b.head<3>()).norm() <= b[3]) return true;
    }
    return false;
  });
}

namespace {
int add_vertex(network::TriangleMesh& m, const Eigen::Vector3d& p) {
  m.vertices_W.push_back(p);
  return static_cast<int>(m.vertices_W.size()) - 1;
}
void quad(network::TriangleMesh& m, int a, int b, int c, int d) {
  m.triangles.push_back({a, b, c});
  m.triangles.push_back({a, c, d});
}
}  // namespace

network::TriangleMesh ring_mesh(double R_m, double h_m, double embed_m, double x0_m, double len_m,
                                int segments) {
  network::TriangleMesh m;
  const double radii[2] = {R_m - h_m, R_m + embed_m};
  const double xs[2] = {x0_m, x0_m + len_m};
  // index: ((ix * 2 + ir) * segments + j)
  for (int ix = 0; ix < 2; ++ix)
    for (int ir = 0; ir < 2; ++ir)
      for (int j = 0; j < segments; ++j) {
        const double a = 2.0 * kPi * j / segments;
        add_vertex(m, Eigen::Vector3d(xs[ix], radii[ir] * std::cos(a), radii[ir] * std::sin(a)));
      }
  auto id = [&](int ix, int ir, int j) { return (ix * 2 + ir) * segments + (j % segments); };
  for (int j = 0; j < segments; ++j) {
    quad(m, id(0, 0, j), id(1, 0, j), id(1, 0, j + 1), id(0, 0, j + 1));  // inner
    quad(m, id(0, 1, j), id(0, 1, j + 1), id(1, 1, j + 1), id(1, 1, j));  // outer
    quad(m, id(0, 0, j), id(0, 0, j + 1), id(0, 1, j + 1), id(0, 1, j));  // front annulus
    quad(m, id(1, 0, j), id(1, 1, j), id(1, 1, j + 1), id(1, 0, j + 1));  // back annulus
  }
  return m;
}

network::TriangleMesh box_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  network::TriangleMesh m;
  for (int k = 0; k < 8; ++k) {
    add_vertex(m, Eigen::Vector3d(k & 1 ? hi.x() : lo.x(), k & 2 ? hi.y() : lo.y(),
                                  k & 4 ? hi.z() : lo.z()));
  }
  quad(m, 0, 2, 3, 1);  // z lo
  quad(m, 4, 5, 7, 6);  // z hi
  quad(m, 0, 1, 5, 4);  // y lo
  quad(m, 2, 6, 7, 3);  // y hi
  quad(m, 0, 4, 6, 2);  // x lo
  quad(m, 1, 3, 7, 5);  // x hi
  return m;
}

network::TriangleMesh half_sphere_mesh(const Eigen::Vector3d& c, const Eigen::Vector3d& axis_up,
                                       double r_m, int slices, int stacks) {
  network::TriangleMesh m;
  const Eigen::Vector3d n = axis_up.normalized();
  const Eigen::Vector3d e1 = n.unitOrthogonal(), e2 = n.cross(e1);
  // rings k = 0 (base) .. stacks - 1, then the pole.
  for (int k = 0; k < stacks; ++k) {
    const double el = 0.5 * kPi * k / stacks;
    for (int j = 0; j < slices; ++j) {
      const double az = 2.0 * kPi * j / slices;
      add_vertex(m, c + r_m * (std::cos(el) * (std::cos(az) * e1 + std::sin(az) * e2) +
                               std::sin(el) * n));
    }
  }
  const int pole = add_vertex(m, c + r_m * n);
  const int centre = add_vertex(m, c);
  auto id = [&](int k, int j) { return k * slices + (j % slices); };
  for (int j = 0; j < slices; ++j) {
    for (int k = 0; k + 1 < stacks; ++k) quad(m, id(k, j), id(k, j + 1), id(k + 1, j + 1), id(k + 1, j));
    m.triangles.push_back({id(stacks - 1, j), id(stacks - 1, j + 1), pole});
    m.triangles.push_back({centre, id(0, j + 1), id(0, j)});  // base disc
  }
  return m;
}

network::TriangleMesh reducer_wall(double R0_m, double R1_m, double xa_m, double xb_m, double L_m,
                                   int segments, double ds_m) {
  std::vector<double> xs;
  for (double x = 0.0; x < L_m; x += ds_m) xs.push_back(x);
  xs.push_back(L_m);
  xs.push_back(xa_m);
  xs.push_back(xb_m);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }),
           xs.end());
  network::TriangleMesh m;
  for (double x : xs) {
    const double f = std::clamp((x - xa_m) / (xb_m - xa_m), 0.0, 1.0);
    const double R = R0_m + f * (R1_m - R0_m);
    for (int j = 0; j < segments; ++j) {
      const double a = 2.0 * kPi * j / segments;
      add_vertex(m, Eigen::Vector3d(x, -R * std::cos(a), R * std::sin(a)));
    }
  }
  for (int k = 0; k + 1 < static_cast<int>(xs.size()); ++k)
    for (int j = 0; j < segments; ++j)
      quad(m, k * segments + j, (k + 1) * segments + j, (k + 1) * segments + (j + 1) % segments,
           k * segments + (j + 1) % segments);
  return m;
}

}  // namespace inpipe::clearance::testing
