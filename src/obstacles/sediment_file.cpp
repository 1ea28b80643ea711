// Sediment octree files (.bt): write, and load with every check of sediment.hpp.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>

#include <octomap/OcTree.h>

#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/obstacles/sediment.hpp"

namespace inpipe::obstacles {

namespace {

// The first line OctoMap writes in a binary OcTree file (AbstractOccupancyOcTree::binaryFileHeader).
const char* const kBinaryHeader = "# Octomap OcTree binary file";
// OctoMap's header is a few short lines; anything longer before "data" is not an octree file.
constexpr std::size_t kMaxHeaderBytes = 4096;
// OctoMap writes "res" with the stream's default 6 significant digits: relative error <= 5e-6.
constexpr double kResolutionRelTol = 1e-5;
constexpr unsigned kTreeDepth = 16;

// Numbers in messages.
std::string num(double value) { return message_number(value); }

struct Header {
  std::string id;
  std::optional<unsigned long long> size;
  std::optional<double> res;
  std::size_t data_offset = 0;  // first byte of the node data
};

// Parses OctoMap's text header. Returns the reason when it is not one.
std::optional<std::string> parse_header(const std::string& bytes, Header& header) {
  std::size_t pos = 0;
  auto next_line = [&](std::string& line) {
    if (pos >= bytes.size() || pos > kMaxHeaderBytes) return false;
    const std::size_t end = bytes.find('\n', pos);
    if (end == std::string::npos || end > kMaxHeaderBytes) return false;
    line = bytes.substr(pos, end - pos);
    pos = end + 1;
    return true;
  };
  std::string line;
  if (!next_line(line) || line.compare(0, std::string(kBinaryHeader).size(), kBinaryHeader) != 0) {
    return std::string("it does not start with the line \"") + kBinaryHeader + "\"";
  }
  while (next_line(line)) {
    std::istringstream in(line);
    std::string token;
    if (!(in >> token) || token[0] == '#') continue;  // blank or comment line
    if (token == "data") {
      header.data_offset = pos;
      return std::nullopt;
    }
    std::string value, extra;
    if (!(in >> value) || (in >> extra)) return "header line \"" + line + "\" is not \"KEY VALUE\"";
    try {
      std::size_t used = 0;
      if (token == "id") {
        header.id = value;
      } else if (token == "size") {
        if (value[0] == '-') return "header size \"" + value + "\" is negative";
        header.size = std::stoull(value, &used);
      } else if (token == "res") {
        header.res = std::stod(value, &used);
      } else {
        return "unknown header keyword \"" + token + "\"";
      }
      if (token != "id" && used != value.size()) return "header value \"" + value + "\" is not a number";
    } catch (const std::exception&) {
      return "header value \"" + value + "\" is not a number";
    }
  }
  return std::string("its header has no \"data\" line");
}

// Walks OctoMap's node encoding (OccupancyOcTreeBase::readBinaryNode: 2 bytes per inner node,
// children 0-3 then 4-7, child c in bits 2c and 2c+1 of its byte, read as the value
// (byte >> 2c) & 3: 1 free leaf, 2 occupied leaf, 3 has children (its 2 bytes follow, depth
// first), 0 no child) without building anything, so a broken file is refused before OctoMap's
// reader, which trusts its input (no depth or length checks), sees it.
struct NodeWalk {
  const std::string& bytes;
  std::size_t pos;
  unsigned long long max_nodes;
  unsigned long long nodes = 1;  // the root
  std::string error;

  bool node(unsigned depth) {
    if (pos + 2 > bytes.size()) {
      error = "it ends in the middle of its node data (truncated?)";
      return false;
    }
    const unsigned char lo = static_cast<unsigned char>(bytes[pos]), hi = static_cast<unsigned char>(bytes[pos + 1]);
    pos += 2;
    unsigned code[8];
    for (unsigned c = 0; c < 8; ++c) code[c] = ((c < 4 ? lo : hi) >> (2 * (c % 4))) & 3u;
    bool any_child = false;
    for (unsigned c = 0; c < 8; ++c) {
      if (code[c] == 0) continue;
      any_child = true;
      if (++nodes > max_nodes) {
        error = "it has more nodes than an octree of the recipe's voxels can need";
        return false;
      }
      if (code[c] == 3 && depth + 1 >= kTreeDepth) {
        error = "a node below the deepest level (16) is marked as having children";
        return false;
      }
    }
    if (!any_child && depth > 0) {
      error = "an inner node is marked as having children but has none";
      return false;
    }
    for (unsigned c = 0; c < 8; ++c) {
      if (code[c] == 3 && !node(depth + 1)) return false;
    }
    return true;
  }
};

}  // namespace

std::size_t octree_leaf_count(const octomap::OcTree& tree) { return tree.getNumLeafNodes(); }

void write_sediment_octree(const octomap::OcTree& tree, const std::string& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InputError(path, "", "cannot open the sediment octree file for writing");
  // OctoMap's writeBinaryConst(ostream) writes these header lines and then the data, but also
  // prints " done." on stderr; the same bytes, written here without it (the files in obstacles/
  // rebuild byte for byte).
  out << kBinaryHeader << "\n"
      << "# (feel free to add / change comments, but leave the first line as it is!)\n#\n"
      << "id " << tree.getTreeType() << "\n"
      << "size " << tree.size() << "\n"
      << "res " << tree.getResolution() << "\n"
      << "data\n";
  tree.writeBinaryData(out);
  out.close();
  if (!out) throw InputError(path, "", "writing the sediment octree file failed");
}

std::shared_ptr<const octomap::OcTree> load_sediment_octree(const std::string& path, const SedimentRecipe& recipe,
                                                            const std::string& file_for_errors,
                                                            const std::string& key_path) {
  auto fail = [&](const std::string& message) { throw InputError(file_for_errors, key_path, message); };
  const std::string what = "sediment octree file \"" + path + "\"";
  // What mends a file that does not match its recipe: the command that writes it from the recipe.
  const std::string regenerate = "; regenerate it from the recipe: inpipe sediment build " + sh_word(file_for_errors);

  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail(what + " does not exist");
  if (!std::filesystem::is_regular_file(path, ec)) fail(what + " is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(what + " cannot be opened for reading");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) fail(what + " cannot be read");

  const std::string corrupt = what + " is not a valid OctoMap binary octree (.bt): ";
  Header header;
  if (const auto reason = parse_header(bytes, header)) fail(corrupt + *reason);
  if (header.id != "OcTree") fail(corrupt + "its id is \"" + header.id + "\", not \"OcTree\"");
  if (!header.size) fail(corrupt + "its header has no size");
  if (!header.res || !(*header.res > 0.0) || !std::isfinite(*header.res)) {
    fail(corrupt + "its header has no positive resolution");
  }

  // The recipe's voxels bound the nodes a matching tree can have: each occupied leaf has at most
  // 16 ancestors, each with at most 7 other children (free leaves): <= 129 nodes per voxel.
  const std::vector<VoxelIndex> expected = sediment_voxels(recipe);
  const unsigned long long max_nodes = 129ull * (expected.size() + 1);
  if (*header.size > 0) {
    NodeWalk walk{bytes, header.data_offset, max_nodes, 1, {}};
    if (*header.size > max_nodes) {
      fail(what + " contents differ from the recipe: it has " + std::to_string(*header.size) +
           " nodes, more than an octree of the recipe's " + std::to_string(expected.size()) +
           " voxels can need" + regenerate);
    }
    if (!walk.node(0)) fail(corrupt + walk.error);
    if (walk.pos != bytes.size()) {
      fail(corrupt + std::to_string(bytes.size() - walk.pos) + " bytes follow the node data");
    }
    if (walk.nodes != *header.size) {
      fail(corrupt + "its header says " + std::to_string(*header.size) + " nodes, its data holds " +
           std::to_string(walk.nodes));
    }
  } else if (header.data_offset != bytes.size()) {
    fail(corrupt + "its header says 0 nodes but node data follows");
  }

  const double res = *header.res;
  if (!(std::abs(res - recipe.resolution_m) <= kResolutionRelTol * recipe.resolution_m)) {
    fail(what + " has resolution " + num(res) + " m, the recipe's is " + num(recipe.resolution_m) + " m" + regenerate);
  }

  // Well-formed: now OctoMap reads it, into a tree with the recipe's exact resolution.
  auto tree = std::make_shared<octomap::OcTree>(recipe.resolution_m);
  if (*header.size > 0) {
    std::istringstream data(bytes.substr(header.data_offset));
    tree->readBinaryData(data);
  }
  if (tree->size() != *header.size) fail(corrupt + "OctoMap read a different number of nodes than its header says");

  const std::uint64_t n_file = count_occupied_voxels(*tree);
  if (n_file == 0 && !expected.empty()) {
    fail(what + " holds an empty octree (no occupied voxels), the recipe gives " + std::to_string(expected.size()) +
         regenerate);
  }
  if (n_file != expected.size()) {
    fail(what + " contents differ from the recipe: it occupies " + std::to_string(n_file) +
         " voxels, the recipe " + std::to_string(expected.size()) + regenerate);
  }
  const std::vector<VoxelIndex> got = occupied_voxels(*tree);
  if (got != expected) {
    std::size_t only_file = 0, only_recipe = 0;
    auto a = got.begin(), b = expected.begin();
    while (a != got.end() || b != expected.end()) {
      if (b == expected.end() || (a != got.end() && *a < *b)) {
        ++only_file, ++a;
      } else if (a == got.end() || *b < *a) {
        ++only_recipe, ++b;
      } else {
        ++a, ++b;
      }
    }
    fail(what + " contents differ from the recipe: " + std::to_string(only_file) +
         " voxels are occupied only in the file and " + std::to_string(only_recipe) + " only in the recipe (of " +
         std::to_string(expected.size()) + ")" + regenerate);
  }
  return tree;
}

}  // namespace inpipe::obstacles
