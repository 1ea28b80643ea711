#include "inpipe/export/mesh_files.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>

#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/network/network_mesh.hpp"
#include "inpipe/obstacles/sediment.hpp"

namespace inpipe::exporter {

namespace fs = std::filesystem;

std::vector<SceneMesh> scene_meshes(const sim::Assets& a) {
  const config::Scenario& s = a.scenario;
  // The wall as sim::build_assets meshes it (the same options, so the same triangles).
  network::MeshOptions mo;
  mo.segments_around = s.pipe.segments_around;
  mo.ring_spacing_m = s.pipe.ring_spacing_m;
  mo.bend_ring_spacing_m = s.pipe.bend_ring_spacing_m;
  mo.chunk_length_m = s.pipe.chunk_length_m;
  std::vector<SceneMesh> out;
  int k = 0;
  for (network::TriangleMesh& m : network::mesh_network(*a.network, mo))
    out.push_back({format("wall_%03d", k++), "wall", std::move(m)});
  for (std::size_t i = 0; i < a.obstacles.size(); ++i)
    out.push_back({format("obstacle_%zu_%s", i, obstacles::to_string(a.obstacles[i].spec.kind).c_str()), "obstacle",
                   a.obstacles[i].mesh_W});
  for (std::size_t i = 0; i < a.sediment.size(); ++i) {
    const sim::PlacedSediment& d = a.sediment[i];
    const double R = a.route.radius_at(s.sediment.at(i).at_s_m);
    out.push_back({format("sediment_%zu_%s", i, obstacles::to_string(d.recipe.kind).c_str()), "sediment",
                   network::transformed(obstacles::sediment_surface_mesh(*d.octree, R), d.X_WD)});
  }
  return out;
}

namespace {

void put_u32(std::string& b, std::uint32_t u) {
  for (int k = 0; k < 4; ++k) b.push_back(static_cast<char>(u >> (8 * k) & 0xff));
}
void put_f32(std::string& b, double d) {
  const float f = static_cast<float>(d);
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  put_u32(b, u);
}
std::uint32_t get_u32(const std::string& b, std::size_t at) {
  std::uint32_t u = 0;
  for (int k = 0; k < 4; ++k) u |= static_cast<std::uint32_t>(static_cast<unsigned char>(b[at + k])) << (8 * k);
  return u;
}
float get_f32(const std::string& b, std::size_t at) {
  const std::uint32_t u = get_u32(b, at);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

}  // namespace

void write_binary_stl(const network::TriangleMesh& m, const fs::path& file, const std::string& header) {
  std::string h = header.substr(0, 79);
  if (h.rfind("solid", 0) == 0) h = "inpipe " + h.substr(0, 72);
  h.resize(80, ' ');
  std::string b = h;
  b.reserve(84 + 50 * m.triangles.size());
  put_u32(b, static_cast<std::uint32_t>(m.triangles.size()));
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d& p0 = m.vertices_W.at(t[0]);
    const Eigen::Vector3d& p1 = m.vertices_W.at(t[1]);
    const Eigen::Vector3d& p2 = m.vertices_W.at(t[2]);
    Eigen::Vector3d n = (p1 - p0).cross(p2 - p0);
    n = n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d* v : std::array<const Eigen::Vector3d*, 4>{&n, &p0, &p1, &p2})
      for (int c = 0; c < 3; ++c) put_f32(b, (*v)[c]);
    b.push_back('\0');
    b.push_back('\0');
  }
  std::ofstream f(file, std::ios::binary);
  f << b;
  f.close();
  if (!f) throw InputError(file.string(), "--out", "cannot write the mesh file");
}

network::TriangleMesh read_binary_stl(const fs::path& file) {
  std::ifstream f(file, std::ios::binary);
  std::ostringstream o;
  o << f.rdbuf();
  const std::string b = o.str();
  if (!f && !f.eof()) throw InputError(file.string(), "", "cannot read the file");
  if (b.size() < 84) throw InputError(file.string(), "", "not a binary STL: shorter than its 84-byte header");
  const std::uint32_t n = get_u32(b, 80);
  if (b.size() != 84 + 50ull * n)
    throw InputError(file.string(), "", format("not a binary STL: %u triangles need %llu bytes, the file has %zu", n,
                                               84 + 50ull * n, b.size()));
  network::TriangleMesh m;
  for (std::uint32_t t = 0; t < n; ++t) {
    const std::size_t at = 84 + 50ull * t + 12;
    std::array<int, 3> tri{};
    for (int v = 0; v < 3; ++v) {
      tri[v] = static_cast<int>(m.vertices_W.size());
      m.vertices_W.emplace_back(get_f32(b, at + 12 * v), get_f32(b, at + 12 * v + 4), get_f32(b, at + 12 * v + 8));
    }
    m.triangles.push_back(tri);
  }
  return m;
}

std::vector<WallBox> straight_wall_boxes(const sim::Assets& a, double thickness_m) {
  const int N = a.scenario.pipe.segments_around;
  std::vector<WallBox> out;
  for (const network::CompiledSegment& seg : a.network->segments()) {
    if (seg.kind != network::SegmentKind::straight) continue;
    const network::CentrelineLeg& leg = seg.leg;
    const double R = leg.radius_begin_m;
    const double apothem = R * std::cos(M_PI / N), half_chord = R * std::sin(M_PI / N);
    for (int j = 0; j < N; ++j) {
      const double phi = 2.0 * M_PI * (j + 0.5) / N;
      const Eigen::Vector3d radial(0.0, std::cos(phi), std::sin(phi));
      Eigen::Matrix3d R_PX;  // box axes in P: along the pipe, along the facet, radial outward
      R_PX.col(0) = Eigen::Vector3d::UnitX();
      R_PX.col(2) = radial;
      R_PX.col(1) = radial.cross(Eigen::Vector3d::UnitX());
      Eigen::Isometry3d X_PX = Eigen::Isometry3d::Identity();
      X_PX.linear() = R_PX;
      X_PX.translation() = 0.5 * leg.length_m * Eigen::Vector3d::UnitX() + (apothem + 0.5 * thickness_m) * radial;
      WallBox b;
      b.X_W = leg.X_W_begin * X_PX;
      b.half_extents_m = Eigen::Vector3d(0.5 * leg.length_m, 1.01 * half_chord, 0.5 * thickness_m);
      b.segment = seg.id;
      out.push_back(b);
    }
  }
  return out;
}

}  // namespace inpipe::exporter
