#include "inpipe/network/mesh.hpp"

#include <algorithm>
#include <climits>
#include <cmath>

#include "inpipe/core/error.hpp"

namespace inpipe::network {

double chord_sag_m(double radius_m, int segments) {
  return radius_m * (1.0 - std::cos(M_PI / segments));
}

std::vector<TriangleMesh> mesh_straight_pipe(const CompiledStraightPipe& pipe, double chunk_length_m) {
  check(chunk_length_m > 0.0, "mesh_straight_pipe: chunk length must be > 0");
  const double L = pipe.length_m();
  const int N = pipe.spec().segments_around;
  const double R = pipe.radius_at(0.0);
  const Eigen::Isometry3d X_WP0 = pipe.frame_at(0.0);
  const Eigen::Vector3d x_P = X_WP0.linear().col(0);
  const Eigen::Vector3d y_P = X_WP0.linear().col(1);
  const Eigen::Vector3d z_P = X_WP0.linear().col(2);

  // The small subtraction keeps a length that is a whole number of spacings (up to rounding of
  // L / spacing) from getting an extra ring interval.
  const double intervals = std::max(1.0, std::ceil(L / pipe.spec().ring_spacing_m - 1e-9));
  const double chunks = std::clamp(std::round(L / chunk_length_m), 1.0, intervals);
  check((intervals / chunks + 2.0) * N < INT_MAX, "mesh_straight_pipe: too many vertices per chunk");
  const long long n = static_cast<long long>(intervals);
  const long long n_chunks = static_cast<long long>(chunks);

  // The only place a vertex position is computed, so shared rings are bitwise identical.
  auto vertex = [&](long long ring, int j) -> Eigen::Vector3d {
    const double s = L * (static_cast<double>(ring) / static_cast<double>(n));  // exactly L at ring n
    const double phi = 2.0 * M_PI * j / N;
    return pipe.spec().origin_W + s * x_P + R * (std::cos(phi) * y_P + std::sin(phi) * z_P);
  };

  std::vector<TriangleMesh> meshes(n_chunks);
  for (long long chunk = 0; chunk < n_chunks; ++chunk) {
    const long long first_ring = chunk * n / n_chunks;
    const long long last_ring = (chunk + 1) * n / n_chunks;
    TriangleMesh& mesh = meshes[chunk];
    for (long long k = first_ring; k <= last_ring; ++k) {
      for (int j = 0; j < N; ++j) mesh.vertices_W.push_back(vertex(k, j));
    }
    for (int k = 0; k < static_cast<int>(last_ring - first_ring); ++k) {
      for (int j = 0; j < N; ++j) {
        const int a = k * N + j;                  // this ring, angle j
        const int b = k * N + (j + 1) % N;        // this ring, angle j+1
        const int c = (k + 1) * N + j;            // next ring, angle j
        const int d = (k + 1) * N + (j + 1) % N;  // next ring, angle j+1
        // (c - a) is along x_P, (b - a) along the angle direction; x_P x that = toward the axis.
        mesh.triangles.push_back({a, c, b});
        mesh.triangles.push_back({b, c, d});
      }
    }
  }
  return meshes;
}

Eigen::Vector3d triangle_normal(const TriangleMesh& mesh, int i) {
  const auto& t = mesh.triangles.at(i);
  const Eigen::Vector3d& v0 = mesh.vertices_W.at(t[0]);
  return (mesh.vertices_W.at(t[1]) - v0).cross(mesh.vertices_W.at(t[2]) - v0).normalized();
}

TriangleMesh transformed(const TriangleMesh& mesh_D, const Eigen::Isometry3d& X_WD) {
  TriangleMesh w;
  w.triangles = mesh_D.triangles;
  w.vertices_W.reserve(mesh_D.vertices_W.size());
  for (const Eigen::Vector3d& v : mesh_D.vertices_W) w.vertices_W.push_back(X_WD * v);
  return w;
}

}  // namespace inpipe::network
