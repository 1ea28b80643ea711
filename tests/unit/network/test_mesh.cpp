#include "inpipe/network/mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include "inpipe/core/error.hpp"

namespace inpipe::network {
namespace {

// --- small hand-checkable cases ---

TEST(Mesh, ChordSagOf14InchWith64Segments) {
  // R (1 - cos(pi/64)), R = 0.1778: pi/64 = 0.0490873852, 1 - cos = 0.00120454 -> 0.214 mm
  EXPECT_NEAR(chord_sag_m(0.1778, 64), 2.14168e-4, 1e-9);
  EXPECT_NEAR(chord_sag_m(1.0, 4), 1.0 - std::sqrt(0.5), 1e-15);  // square in the unit circle
}

TEST(Mesh, SpacingIsAdjustedToDivideTheLengthAndLastRingIsAtL) {
  StraightPipeSpec spec;
  spec.inner_diameter_m = 0.3556;  // R = 0.1778
  spec.length_m = 1.0;
  spec.inclination_rad = 0.0;
  spec.segments_around = 16;
  spec.ring_spacing_m = 0.15;  // 1.0 / 0.15 = 6.67 -> 7 intervals of 1/7 m
  const auto meshes = mesh_straight_pipe(CompiledStraightPipe(spec), 100.0);  // one chunk
  ASSERT_EQ(meshes.size(), 1u);
  ASSERT_EQ(meshes[0].vertices_W.size(), 8u * 16u);    // 8 rings of 16
  EXPECT_EQ(meshes[0].triangles.size(), 7u * 16u * 2u);  // 2 per quad
  for (int k = 0; k < 8; ++k) {
    for (int j = 0; j < 16; ++j) {
      EXPECT_NEAR(meshes[0].vertices_W[k * 16 + j].x(), k / 7.0, 1e-15) << k << " " << j;
    }
  }
  EXPECT_EQ(meshes[0].vertices_W.back().x(), 1.0);  // horizontal, origin 0: x is s, exactly L
}

TEST(Mesh, FirstTriangleOfAHorizontalPipeByHand) {
  StraightPipeSpec spec;
  spec.inner_diameter_m = 0.3556;
  spec.length_m = 1.0;
  spec.inclination_rad = 0.0;
  const auto meshes = mesh_straight_pipe(CompiledStraightPipe(spec), 1.0);
  const TriangleMesh& m = meshes[0];
  // Ring 0 vertex 0 is at the top (y_P = world y): (0, R, 0); vertex 1 at angle 2 pi/64 toward +z.
  EXPECT_EQ(m.vertices_W[0], Eigen::Vector3d(0.0, 0.1778, 0.0));
  EXPECT_NEAR(m.vertices_W[1].y(), 0.1778 * std::cos(2 * M_PI / 64), 1e-16);
  EXPECT_NEAR(m.vertices_W[1].z(), 0.1778 * std::sin(2 * M_PI / 64), 1e-16);
  // Triangle 0 spans angles 0..2pi/64 at the top; its inward normal points down, tilted toward +z
  // by half a segment: -(0, cos(pi/64), sin(pi/64)) = (0, -0.99879546, -0.04906767).
  const Eigen::Vector3d n = triangle_normal(m, 0);
  EXPECT_NEAR(n.x(), 0.0, 1e-12);
  EXPECT_NEAR(n.y(), -0.9987954562051724, 1e-12);
  EXPECT_NEAR(n.z(), -0.049067674327418015, 1e-12);
  // The middle of the ring edge 0-1 lies inside the circle by the chord sag.
  const Eigen::Vector3d mid = 0.5 * (m.vertices_W[0] + m.vertices_W[1]);
  EXPECT_NEAR(0.1778 - std::hypot(mid.y(), mid.z()), chord_sag_m(0.1778, 64), 1e-15);
}

TEST(Mesh, BadChunkLengthIsABug) {
  StraightPipeSpec spec;
  spec.inner_diameter_m = 0.3556;
  spec.length_m = 1.0;
  spec.inclination_rad = 0.0;
  EXPECT_THROW(mesh_straight_pipe(CompiledStraightPipe(spec), 0.0), std::logic_error);
}

// --- 9, 14 and 22 inch pipes at 0, 30 and 90 deg ---
// L = 2.3 m, requested spacing 0.05 m -> 46 intervals (47 rings); chunk 0.5 m -> round(4.6) = 5
// chunks, whose ring intervals split 46 as 0-9-18-27-36-46: 9, 9, 9, 9, 10 intervals.
// N = 64: vertices per chunk 10*64 = 640 (last: 11*64 = 704),
//         triangles per chunk 2*64*9 = 1152 (last: 2*64*10 = 1280).

struct Case {
  double diameter_in;
  double inclination_deg;
};
void PrintTo(const Case& c, std::ostream* os) {
  *os << c.diameter_in << " in, " << c.inclination_deg << " deg";
}

class PipeMesh : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    spec_.inner_diameter_m = GetParam().diameter_in * 0.0254;
    spec_.length_m = 2.3;
    spec_.inclination_rad = GetParam().inclination_deg * M_PI / 180.0;
    spec_.origin_W = Eigen::Vector3d(1.5, -0.7, 2.0);
    validate(spec_, "test", "pipe");
    R_ = spec_.inner_diameter_m / 2.0;
    // Hand axis, independent of the code under test.
    axis_ = Eigen::Vector3d(std::cos(spec_.inclination_rad), std::sin(spec_.inclination_rad), 0.0);
    meshes_ = mesh_straight_pipe(CompiledStraightPipe(spec_), 0.5);
  }
  double s_of(const Eigen::Vector3d& p) const { return axis_.dot(p - spec_.origin_W); }
  Eigen::Vector3d foot_on_axis(const Eigen::Vector3d& p) const {
    return spec_.origin_W + s_of(p) * axis_;
  }

  static constexpr int N = 64;
  StraightPipeSpec spec_;
  double R_ = 0.0;
  Eigen::Vector3d axis_;
  std::vector<TriangleMesh> meshes_;
};

TEST_P(PipeMesh, CountsPerChunkMatchHandNumbers) {
  ASSERT_EQ(meshes_.size(), 5u);
  const int intervals[] = {9, 9, 9, 9, 10};
  for (int c = 0; c < 5; ++c) {
    EXPECT_EQ(meshes_[c].vertices_W.size(), size_t((intervals[c] + 1) * N)) << c;
    EXPECT_EQ(meshes_[c].triangles.size(), size_t(2 * N * intervals[c])) << c;
    // Vertex count = rings * N, where rings are counted from the vertices' own s values.
    std::map<long long, int> per_ring;  // s in nanometres -> vertices
    for (const auto& v : meshes_[c].vertices_W) ++per_ring[std::llround(s_of(v) * 1e9)];
    EXPECT_EQ(per_ring.size(), size_t(intervals[c] + 1)) << c;
    for (const auto& [s_nm, count] : per_ring) EXPECT_EQ(count, N) << c << " s_nm " << s_nm;
  }
  EXPECT_NEAR(s_of(meshes_.front().vertices_W.front()), 0.0, 1e-12);
  EXPECT_NEAR(s_of(meshes_.back().vertices_W.back()), 2.3, 1e-12);
}

TEST_P(PipeMesh, EveryVertexIsOnTheInnerCircle) {
  for (const auto& m : meshes_) {
    for (const auto& v : m.vertices_W) {
      EXPECT_NEAR((v - foot_on_axis(v)).norm(), R_, 1e-12 * R_);
      const double s = s_of(v);
      EXPECT_GE(s, -1e-12);
      EXPECT_LE(s, 2.3 + 1e-12);
    }
  }
}

TEST_P(PipeMesh, EveryNormalPointsTowardTheAxis) {
  // The triangle's centroid is at most a third of a segment (2 pi / 3N) in angle from the quad's
  // mid-angle, where the normal points, so the angle to the axis direction is < pi/N.
  const double min_cos = std::cos(M_PI / N);
  for (const auto& m : meshes_) {
    for (int i = 0; i < int(m.triangles.size()); ++i) {
      const auto& t = m.triangles[i];
      const Eigen::Vector3d centroid =
          (m.vertices_W[t[0]] + m.vertices_W[t[1]] + m.vertices_W[t[2]]) / 3.0;
      const Eigen::Vector3d toward_axis = (foot_on_axis(centroid) - centroid).normalized();
      const Eigen::Vector3d n = triangle_normal(m, i);
      EXPECT_NEAR(n.norm(), 1.0, 1e-12);
      EXPECT_GT(n.dot(toward_axis), min_cos) << "triangle " << i;
    }
  }
}

TEST_P(PipeMesh, ChunkBoundaryRingsAreBitwiseIdentical) {
  for (size_t c = 0; c + 1 < meshes_.size(); ++c) {
    const auto& a = meshes_[c].vertices_W;
    const auto& b = meshes_[c + 1].vertices_W;
    for (int j = 0; j < N; ++j) {
      const Eigen::Vector3d& last = a[a.size() - N + j];
      EXPECT_EQ(last, b[j]) << "chunk " << c << " j " << j;  // exact, no tolerance
    }
  }
}

// Merges the chunks into one vertex set (by exact position, which the previous test
// shows is how the chunks share their boundary rings) and checks the tube's topology.
TEST_P(PipeMesh, TubeIsClosedAroundAndOpenOnlyAtItsEnds) {
  std::map<std::tuple<double, double, double>, int> id_of;
  std::vector<Eigen::Vector3d> pos;
  auto global_id = [&](const Eigen::Vector3d& v) {
    const auto key = std::make_tuple(v.x(), v.y(), v.z());
    const auto [it, inserted] = id_of.emplace(key, int(pos.size()));
    if (inserted) pos.push_back(v);
    return it->second;
  };
  std::map<std::pair<int, int>, int> undirected;
  std::set<std::pair<int, int>> directed;
  size_t n_triangles = 0;
  for (const auto& m : meshes_) {
    for (const auto& t : m.triangles) {
      ++n_triangles;
      const int g[3] = {global_id(m.vertices_W[t[0]]), global_id(m.vertices_W[t[1]]),
                        global_id(m.vertices_W[t[2]])};
      for (int e = 0; e < 3; ++e) {
        const int u = g[e], w = g[(e + 1) % 3];
        ASSERT_NE(u, w);
        // Consistent winding: each directed edge is used once at most.
        EXPECT_TRUE(directed.emplace(u, w).second) << "directed edge twice";
        ++undirected[{std::min(u, w), std::max(u, w)}];
      }
    }
  }
  EXPECT_EQ(pos.size(), size_t(47 * N));  // every ring once

  auto on_end_ring = [&](int id) {
    const double s = s_of(pos[id]);
    return std::abs(s) < 1e-9 ? 0 : std::abs(s - 2.3) < 1e-9 ? 1 : -1;
  };
  std::map<int, std::vector<int>> boundary_neighbours;
  int n_boundary = 0;
  for (const auto& [edge, count] : undirected) {
    const int ru = on_end_ring(edge.first), rw = on_end_ring(edge.second);
    const bool end_ring_edge = ru >= 0 && ru == rw;
    EXPECT_EQ(count, end_ring_edge ? 1 : 2) << edge.first << "-" << edge.second;
    if (count == 1) {
      ++n_boundary;
      boundary_neighbours[edge.first].push_back(edge.second);
      boundary_neighbours[edge.second].push_back(edge.first);
    }
  }
  EXPECT_EQ(n_boundary, 2 * N);
  // Euler characteristic of an open tube (annulus): V - E + F = 0.
  EXPECT_EQ(long(pos.size()) - long(undirected.size()) + long(n_triangles), 0);

  // Each end ring is one closed loop of N vertices: walk it and come back to the start.
  for (int ring = 0; ring < 2; ++ring) {
    int start = -1;
    for (const auto& [id, nbrs] : boundary_neighbours) {
      EXPECT_EQ(nbrs.size(), 2u);
      if (on_end_ring(id) == ring && start < 0) start = id;
    }
    ASSERT_GE(start, 0);
    int prev = start, cur = boundary_neighbours[start][0], steps = 1;
    while (cur != start && steps <= N) {
      const auto& nb = boundary_neighbours[cur];
      const int next = nb[0] == prev ? nb[1] : nb[0];
      EXPECT_EQ(on_end_ring(cur), ring);
      prev = cur;
      cur = next;
      ++steps;
    }
    EXPECT_EQ(cur, start);
    EXPECT_EQ(steps, N);
  }
}

TEST_P(PipeMesh, TotalAreaIsThePrismOfTheInscribedPolygon) {
  // Each ring interval of length ds holds N flat rectangles of width = chord 2 R sin(pi/N), so the
  // area is N * 2 R sin(pi/N) * L = 2 pi R L * (sin(pi/N) / (pi/N)), slightly less than 2 pi R L.
  double area = 0.0;
  for (const auto& m : meshes_) {
    for (const auto& t : m.triangles) {
      area += 0.5 * (m.vertices_W[t[1]] - m.vertices_W[t[0]])
                        .cross(m.vertices_W[t[2]] - m.vertices_W[t[0]])
                        .norm();
    }
  }
  const double x = M_PI / N;
  EXPECT_NEAR(area, 2 * M_PI * R_ * 2.3 * std::sin(x) / x, 1e-9 * area);
}

INSTANTIATE_TEST_SUITE_P(Pipes, PipeMesh,
                         ::testing::Values(Case{9, 0}, Case{9, 30}, Case{9, 90}, Case{14, 0},
                                           Case{14, 30}, Case{14, 90}, Case{22, 0}, Case{22, 30},
                                           Case{22, 90}),
                         [](const auto& info) {
                           return std::to_string(int(info.param.diameter_in)) + "in_" +
                                  std::to_string(int(info.param.inclination_deg)) + "deg";
                         });

}  // namespace
}  // namespace inpipe::network
