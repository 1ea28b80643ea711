// Sediment octree files: round trip, and every way a file can be wrong (missing, truncated, text,
// random bytes, wrong resolution, other contents, empty) refused with the path and the values.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <octomap/OcTree.h>

#include "inpipe/core/error.hpp"
#include "inpipe/core/rng.hpp"
#include "fixtures.hpp"
#include "inpipe/obstacles/sediment.hpp"

namespace inpipe::obstacles {
namespace {

using testing::scratch_path;

const char* const kYaml = "scenarios/mound.yaml";
const char* const kKey = "sediment.octree_file";

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// Loading `path` for `recipe` throws an InputError naming the YAML file, the key and the path,
// whose message contains every one of `parts`.
void expect_refused(const std::string& path, const SedimentRecipe& recipe, const std::vector<std::string>& parts) {
  try {
    load_sediment_octree(path, recipe, kYaml, kKey);
    ADD_FAILURE() << "loaded " << path;
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), kYaml);
    EXPECT_EQ(e.key_path(), kKey);
    const std::string what = e.what();
    EXPECT_NE(what.find(path), std::string::npos) << what;
    for (const auto& part : parts) EXPECT_NE(what.find(part), std::string::npos) << "'" << part << "' not in: " << what;
  }
}

TEST(SedimentFile, RoundTrip) {
  const SedimentRecipe r = testing::mound_30mm();
  const auto tree = build_sediment_octree(r);
  const std::string path = scratch_path("round_trip.bt");
  write_sediment_octree(*tree, path);
  const auto loaded = load_sediment_octree(path, r, kYaml, kKey);
  EXPECT_EQ(loaded->getResolution(), r.resolution_m);
  EXPECT_EQ(loaded->size(), tree->size());
  EXPECT_EQ(loaded->getNumLeafNodes(), tree->getNumLeafNodes());
  EXPECT_EQ(occupied_voxels(*loaded), occupied_voxels(*tree));
  EXPECT_EQ(occupied_voxels(*loaded), sediment_voxels(r));
  // And the file written from the loaded tree is byte for byte the same.
  const std::string again = scratch_path("round_trip_again.bt");
  write_sediment_octree(*loaded, again);
  EXPECT_EQ(read_bytes(again), read_bytes(path));
}

// What counts is the set of occupied voxels, not the node layout: an unpruned tree of the same
// voxels loads.
TEST(SedimentFile, UnprunedTreeOfTheSameVoxelsLoads) {
  const SedimentRecipe r = testing::bed(0.04, 0.05);
  octomap::OcTree tree(r.resolution_m);
  // Lazy updates and no prune(): OctoMap prunes on the fly only in non-lazy updates.
  for (const VoxelIndex& v : sediment_voxels(r)) tree.updateNode(octree_key(v), true, true);
  tree.updateInnerOccupancy();
  const std::string path = scratch_path("unpruned.bt");
  write_sediment_octree(tree, path);
  EXPECT_GT(tree.size(), build_sediment_octree(r)->size());
  EXPECT_EQ(occupied_voxels(*load_sediment_octree(path, r, kYaml, kKey)), sediment_voxels(r));
}

TEST(SedimentFile, MissingFile) {
  const std::string path = scratch_path("no_such_file.bt");
  std::filesystem::remove(path);
  expect_refused(path, testing::mound_30mm(), {"does not exist"});
  expect_refused(std::string(INPIPE_TEST_SCRATCH_DIR), testing::mound_30mm(), {"not a regular file"});
}

TEST(SedimentFile, TruncatedFiles) {
  const SedimentRecipe r = testing::mound_30mm();
  const std::string good = scratch_path("good.bt");
  write_sediment_octree(*build_sediment_octree(r), good);
  const std::string bytes = read_bytes(good);
  const std::size_t data = bytes.find("data\n") + 5;
  ASSERT_LT(data, bytes.size());
  const std::string path = scratch_path("truncated.bt");
  // In the node data (half way, and one byte short), and in the header.
  for (std::size_t keep : {data + (bytes.size() - data) / 2, bytes.size() - 1, data + 1}) {
    write_bytes(path, bytes.substr(0, keep));
    expect_refused(path, r, {"not a valid OctoMap binary octree", "truncated"});
  }
  write_bytes(path, bytes.substr(0, data - 3));
  expect_refused(path, r, {"not a valid OctoMap binary octree", "no \"data\" line"});
  write_bytes(path, "");
  expect_refused(path, r, {"not a valid OctoMap binary octree"});
  // Trailing bytes are refused as well.
  write_bytes(path, bytes + "xx");
  expect_refused(path, r, {"not a valid OctoMap binary octree", "2 bytes follow"});
}

TEST(SedimentFile, TextFile) {
  const std::string path = scratch_path("text.bt");
  write_bytes(path, "pipe:\n  inner_diameter_m: 0.3556\n");
  expect_refused(path, testing::mound_30mm(), {"not a valid OctoMap binary octree", "does not start with"});
  // A text-format (.ot) OctoMap header is not a binary one either.
  write_bytes(path, "# Octomap OcTree file\nid OcTree\nsize 1\nres 0.005\ndata\n");
  expect_refused(path, testing::mound_30mm(), {"does not start with"});
}

TEST(SedimentFile, RandomBytesNeverCrash) {
  const SedimentRecipe r = testing::mound_30mm();
  const std::string good = scratch_path("good_for_random.bt");
  write_sediment_octree(*build_sediment_octree(r), good);
  const std::string bytes = read_bytes(good);
  const std::string header = bytes.substr(0, bytes.find("data\n") + 5);
  const std::string path = scratch_path("random.bt");
  Rng rng(99);
  for (int trial = 0; trial < 200; ++trial) {
    std::string noise(1 + rng.next_u64() % 4000, '\0');
    for (char& c : noise) c = static_cast<char>(rng.next_u64() & 0xFF);
    // Pure noise, and noise behind a valid header (OctoMap's own reader would trust it).
    write_bytes(path, trial % 2 == 0 ? noise : header + noise);
    EXPECT_THROW(load_sediment_octree(path, r, kYaml, kKey), InputError);
  }
  // Flipped bytes inside a good file's node data: refused or, if still well formed, different.
  for (int trial = 0; trial < 200; ++trial) {
    std::string flipped = bytes;
    const std::size_t at = header.size() + rng.next_u64() % (bytes.size() - header.size());
    flipped[at] = static_cast<char>(flipped[at] ^ (1 + rng.next_u64() % 255));
    write_bytes(path, flipped);
    EXPECT_THROW(load_sediment_octree(path, r, kYaml, kKey), InputError);
  }
  // Hand-made trees: a node below the deepest level, an empty inner node, a root leaf covering
  // 2^45 voxels (refused by the count, without expanding it).
  auto tree_file = [&](unsigned long long size, const std::string& data) {
    write_bytes(path, "# Octomap OcTree binary file\nid OcTree\nsize " + std::to_string(size) + "\nres 0.005\ndata\n" + data);
  };
  std::string deep;
  for (int d = 0; d < 17; ++d) deep += std::string("\x03\x00", 2);  // child 0 has children, 17 levels
  tree_file(18, deep);
  expect_refused(path, r, {"deepest level"});
  tree_file(2, std::string("\x03\x00\x00\x00", 4));
  expect_refused(path, r, {"has none"});
  tree_file(2, std::string("\x02\x00", 2));
  expect_refused(path, r, {"contents differ", "regenerate"});
}

TEST(SedimentFile, WrongResolution) {
  SedimentRecipe r4 = testing::mound_30mm();
  r4.resolution_m = 0.004;
  const std::string path = scratch_path("res4.bt");
  write_sediment_octree(*build_sediment_octree(r4), path);
  expect_refused(path, testing::mound_30mm(), {"resolution 0.004 m", "recipe's is 0.005 m"});
}

TEST(SedimentFile, DifferentContents) {
  SedimentRecipe taller = testing::mound_30mm();
  taller.height_m = 0.032;
  const std::string path = scratch_path("taller.bt");
  write_sediment_octree(*build_sediment_octree(taller), path);
  const std::size_t n_recipe = sediment_voxels(testing::mound_30mm()).size();
  const std::size_t n_file = sediment_voxels(taller).size();
  ASSERT_NE(n_file, n_recipe);
  expect_refused(path, testing::mound_30mm(),
                 {"contents differ from the recipe", std::to_string(n_file), std::to_string(n_recipe), "regenerate"});

  // Same count, different voxels: a bed shifted by one voxel along x (bed with ramps 0 has the
  // same cross-section everywhere, so moving its last column to the front keeps the count).
  const SedimentRecipe bed = testing::bed(0.04, 0.0);
  std::vector<VoxelIndex> shifted = sediment_voxels(bed);
  for (VoxelIndex& v : shifted) v.i += 1;
  octomap::OcTree tree(bed.resolution_m);
  for (const VoxelIndex& v : shifted) tree.setNodeValue(octree_key(v), tree.getClampingThresMaxLog(), true);
  tree.updateInnerOccupancy();
  const std::string shifted_path = scratch_path("shifted.bt");
  write_sediment_octree(tree, shifted_path);
  const std::size_t column = sediment_voxels(bed).size() / 80;  // 80 equal x slices
  expect_refused(shifted_path, bed, {std::to_string(column) + " voxels are occupied only in the file",
                                     std::to_string(column) + " only in the recipe", "regenerate"});
}

TEST(SedimentFile, EmptyTree) {
  const std::string path = scratch_path("empty.bt");
  write_sediment_octree(octomap::OcTree(0.005), path);
  expect_refused(path, testing::mound_30mm(), {"empty octree", std::to_string(sediment_voxels(testing::mound_30mm()).size())});
}

TEST(SedimentFile, UnwritablePath) {
  const std::string path = scratch_path("no_such_dir/x.bt");
  EXPECT_THROW(write_sediment_octree(octomap::OcTree(0.005), path), InputError);
}

}  // namespace
}  // namespace inpipe::obstacles
