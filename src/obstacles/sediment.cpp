#include "inpipe/obstacles/sediment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include <octomap/OcTree.h>

#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/core/rng.hpp"
#include "inpipe/network/straight_pipe.hpp"
#include "sediment_profile.hpp"

namespace inpipe::obstacles {

namespace {

// Stream id for the dunes' random numbers (derive_seed), so that the same seed used elsewhere
// (e.g. for nodules) gives unrelated numbers here. Any fixed constant would do.
constexpr std::uint64_t kDuneStream = 0x5ED1;
// Shortest dune spacing, in voxels: a ridge sampled by fewer columns is not a ridge any more.
constexpr double kMinDuneVoxels = 4.0;

// Numbers in messages.
std::string num(double value) { return message_number(value); }

struct Problem {
  const char* field;
  std::string what_is_allowed;
};

// Area of the circular segment of depth h in a circle of radius R, m^2.
double segment_area_m2(double R, double h) {
  const double c = std::clamp((R - h) / R, -1.0, 1.0);
  return R * R * std::acos(c) - (R - h) * std::sqrt(std::max(0.0, 2.0 * R * h - h * h));
}

// The first bad field of recipe, if any. Comparisons are written so that NaN fails them.
std::optional<Problem> first_problem(const SedimentRecipe& r) {
  const double d = r.pipe_inner_diameter_m;
  if (!(d >= network::kMinInnerDiameter_m && d <= network::kMaxInnerDiameter_m)) {
    return Problem{"pipe_inner_diameter_m", "pipe inner diameter must be in [9, 22] in = [0.2286, 0.5588] m, got " +
                                                num(d) + " m = " + num(d / network::kInch_m) + " in"};
  }
  const double R = d / 2.0;
  const double res = r.resolution_m;
  if (!(res >= 1e-3 && res <= 50e-3)) {
    return Problem{"resolution_m", "octree resolution must be in [1, 50] mm, got " + num(res * 1e3) + " mm"};
  }
  if (!(r.length_m > 0.0 && r.length_m <= kMaxSedimentLength_m)) {
    return Problem{"length_m", "deposit length must be in (0, 20] m, got " + num(r.length_m) + " m"};
  }
  if (r.kind != SedimentKind::mound && r.kind != SedimentKind::bed && r.kind != SedimentKind::dunes) {
    return Problem{"kind", "sediment kind must be mound, bed or dunes"};
  }
  if (!(r.height_m > 0.0 && r.height_m < R)) {
    return Problem{"height_m", "deposit height must be in (0, R) = (0, " + num(R) +
                                   ") m (a deposit reaching the axis leaves no bore for a centred robot), got " +
                                   num(r.height_m) + " m"};
  }
  if (!(r.height_m >= 2.0 * res)) {
    return Problem{"height_m", "deposit height must be at least 2 x the resolution = " + num(2.0 * res) +
                                   " m (a thinner deposit may hold no voxel centre), got " + num(r.height_m) + " m"};
  }
  if (r.kind == SedimentKind::mound) {
    // Wider than the bore is allowed: the wall clips the mound, which then rises across the whole
    // floor (a hump). 4 D keeps it a mound rather than a bed (whose surface is flat).
    if (!(r.width_m > 0.0 && r.width_m <= 4.0 * d)) {
      return Problem{"width_m", "mound width must be in (0, 4 D] = (0, " + num(4.0 * d) + "] m, got " + num(r.width_m) + " m"};
    }
  } else {
    if (!(r.ramp_m >= 0.0 && 2.0 * r.ramp_m < r.length_m)) {
      return Problem{"ramp_m", "ramp length must be >= 0 and less than half the deposit length (" +
                                   num(r.length_m / 2.0) + " m), got " + num(r.ramp_m) + " m"};
    }
  }
  double peak_m = r.height_m;
  if (r.kind == SedimentKind::dunes) {
    if (!(r.base_m >= 0.0)) {
      return Problem{"base_m", "dune base depth must be >= 0, got " + num(r.base_m) + " m"};
    }
    if (!(r.base_m + r.height_m < R)) {
      return Problem{"height_m", "dune base + height must be < R = " + num(R) + " m, got " + num(r.base_m) + " + " +
                                     num(r.height_m) + " = " + num(r.base_m + r.height_m) + " m"};
    }
    const double max_count = std::floor(r.length_m / (kMinDuneVoxels * res));
    if (!(r.count >= 1 && r.count <= max_count)) {
      return Problem{"count", "dune count must be in [1, length / (4 x resolution)] = [1, " + num(max_count) +
                                  "] (a dune spans at least 4 voxels), got " + std::to_string(r.count)};
    }
    peak_m = r.base_m + r.height_m;
  }
  const double voxels = r.length_m * segment_area_m2(R, peak_m) / (res * res * res);
  if (!(voxels <= kMaxSedimentVoxels)) {
    return Problem{"resolution_m", "this deposit needs up to " + num(std::round(voxels)) + " voxels at " +
                                       num(res * 1e3) + " mm; at most 1e7 are allowed (memory, build time): "
                                       "use a coarser resolution"};
  }
  return std::nullopt;
}

}  // namespace

void validate(const SedimentRecipe& recipe, const std::string& file, const std::string& key_prefix) {
  if (const auto problem = first_problem(recipe)) {
    const std::string key = key_prefix.empty() ? problem->field : key_prefix + "." + problem->field;
    throw InputError(file, key, problem->what_is_allowed);
  }
}

namespace detail {

SedimentProfile::SedimentProfile(const SedimentRecipe& recipe)
    : recipe_(recipe), radius_m_(recipe.pipe_inner_diameter_m / 2.0) {
  check(!first_problem(recipe).has_value(), "SedimentProfile: recipe was not validated");
  if (recipe.kind != SedimentKind::dunes) return;
  Rng rng(derive_seed(recipe.seed, kDuneStream));
  const double s = recipe.length_m / recipe.count;
  dunes_.reserve(recipe.count);
  for (int i = 0; i < recipe.count; ++i) {
    // Draw order fixed (centre, height, length) so the dunes never change for a given seed.
    const double u_c = rng.uniform01(), u_a = rng.uniform01(), u_l = rng.uniform01();
    dunes_.push_back(Dune{(i + 0.5) * s + s * (u_c - 0.5) / 2.0, recipe.height_m * (0.5 + 0.5 * u_a),
                          s * (0.8 + 0.4 * u_l)});
  }
}

double SedimentProfile::end_ramp(double x) const {
  const double ramp = recipe_.ramp_m;
  if (ramp <= 0.0) return 1.0;
  return std::clamp(std::min(x, recipe_.length_m - x) / ramp, 0.0, 1.0);
}

double SedimentProfile::height_m(double x, double z) const {
  const SedimentRecipe& r = recipe_;
  if (!(x >= 0.0 && x <= r.length_m)) return 0.0;
  switch (r.kind) {
    case SedimentKind::mound: {
      if (!(std::abs(z) < r.width_m / 2.0)) return 0.0;
      const double cx = std::cos(M_PI * (x - r.length_m / 2.0) / r.length_m);
      const double cz = std::cos(M_PI * z / r.width_m);
      return r.height_m * cx * cx * cz * cz;
    }
    case SedimentKind::bed:
      return r.height_m * end_ramp(x);
    case SedimentKind::dunes: {
      double ridge = 0.0;
      for (const Dune& dune : dunes_) {
        const double dx = x - dune.centre_m;
        if (std::abs(dx) < dune.length_m / 2.0) {
          const double c = std::cos(M_PI * dx / dune.length_m);
          ridge = std::max(ridge, dune.height_m * c * c);
        }
      }
      return end_ramp(x) * (r.base_m + ridge);
    }
  }
  check(false, "SedimentProfile: unknown kind");
  return 0.0;
}

bool SedimentProfile::occupied(double x, double y, double z, double h) const {
  const double R = radius_m_;
  return h > 0.0 && x >= 0.0 && x <= recipe_.length_m && y * y + z * z <= R * R && y <= -R + h;
}

}  // namespace detail

double sediment_height_m(const SedimentRecipe& recipe, double x_D, double z_D) {
  return detail::SedimentProfile(recipe).height_m(x_D, z_D);
}

bool sediment_occupied(const SedimentRecipe& recipe, const Eigen::Vector3d& p_D) {
  const detail::SedimentProfile profile(recipe);
  return profile.occupied(p_D.x(), p_D.y(), p_D.z(), profile.height_m(p_D.x(), p_D.z()));
}

std::vector<VoxelIndex> sediment_voxels(const SedimentRecipe& recipe) {
  const detail::SedimentProfile profile(recipe);
  const double res = recipe.resolution_m;
  const double R = profile.radius_m();
  const bool depends_on_z = recipe.kind == SedimentKind::mound;
  std::vector<VoxelIndex> out;
  // Columns: every centre with 0 <= x <= L and |z| <= R; in each, the candidate rows run from the
  // cell holding the wall to the cell holding the surface, one more either way; the membership
  // test itself decides, so rounding in these bounds cannot change the result.
  for (int i = 0; voxel_centre_m(i, res) <= recipe.length_m; ++i) {
    const double x = voxel_centre_m(i, res);
    const double h_x = depends_on_z ? 0.0 : profile.height_m(x, 0.0);
    for (int k = voxel_index_of(-R, res) - 1; k <= voxel_index_of(R, res) + 1; ++k) {
      const double z = voxel_centre_m(k, res);
      if (!(std::abs(z) <= R)) continue;
      const double h = depends_on_z ? profile.height_m(x, z) : h_x;
      if (!(h > 0.0)) continue;
      const int j_lo = voxel_index_of(-std::sqrt(R * R - z * z), res) - 1;
      const int j_hi = voxel_index_of(-R + h, res) + 1;
      for (int j = j_lo; j <= j_hi; ++j) {
        if (profile.occupied(x, voxel_centre_m(j, res), z, h)) out.push_back(VoxelIndex{i, j, k});
      }
    }
  }
  // Generated in (i, k, j) order already, which is operator<'s order.
  return out;
}

std::shared_ptr<octomap::OcTree> build_sediment_octree(const SedimentRecipe& recipe) {
  auto tree = std::make_shared<octomap::OcTree>(recipe.resolution_m);
  // Occupied = the clamping maximum, the value OctoMap itself gives occupied leaves it reads from a
  // .bt file, so a tree and its file round trip node for node. Lazy: inner nodes once, below.
  const float occupied = tree->getClampingThresMaxLog();
  for (const VoxelIndex& v : sediment_voxels(recipe)) tree->setNodeValue(octree_key(v), occupied, true);
  tree->updateInnerOccupancy();
  tree->prune();
  return tree;
}

namespace {

// Highest occupied y key in the column (key_x, key_z) under `node` (depth `depth`, lowest y key
// y_lo), or nothing. Upper children first, so the first occupied leaf found is the top.
std::optional<unsigned> column_top_key(const octomap::OcTree& tree, const octomap::OcTreeNode* node, unsigned depth,
                                       unsigned y_lo, unsigned key_x, unsigned key_z) {
  const unsigned depth_max = tree.getTreeDepth();
  if (!tree.nodeHasChildren(node)) {
    if (!tree.isNodeOccupied(node)) return std::nullopt;
    return y_lo + (1u << (depth_max - depth)) - 1u;
  }
  const unsigned bit = depth_max - 1u - depth;  // the key bit that picks the child at this depth
  const unsigned cx = (key_x >> bit) & 1u, cz = (key_z >> bit) & 1u;
  for (unsigned cy : {1u, 0u}) {
    const unsigned child = cx + 2u * cy + 4u * cz;  // OctoMap's computeChildIdx order
    if (!tree.nodeChildExists(node, child)) continue;
    if (auto top = column_top_key(tree, tree.getNodeChild(node, child), depth + 1u, y_lo + (cy << bit), key_x, key_z)) {
      return top;
    }
  }
  return std::nullopt;
}

}  // namespace

double sediment_top_from_octree(const octomap::OcTree& tree, double x_D, double z_D) {
  constexpr double kNone = -std::numeric_limits<double>::infinity();
  const double res = tree.getResolution();
  const int i = voxel_index_of(x_D, res), k = voxel_index_of(z_D, res);
  if (tree.getRoot() == nullptr || i < -kOctreeKeyOffset || i >= kOctreeKeyOffset || k < -kOctreeKeyOffset ||
      k >= kOctreeKeyOffset) {
    return kNone;
  }
  const auto top = column_top_key(tree, tree.getRoot(), 0, 0, static_cast<unsigned>(i + kOctreeKeyOffset),
                                  static_cast<unsigned>(k + kOctreeKeyOffset));
  if (!top) return kNone;
  return static_cast<double>(static_cast<int>(*top) - kOctreeKeyOffset + 1) * res;  // upper face
}

}  // namespace inpipe::obstacles
