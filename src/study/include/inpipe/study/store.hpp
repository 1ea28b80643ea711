#pragma once
// The row store of a study's output directory:
//   shard.meta  what the directory holds: the study (kind, name, file, hash, trial count, row
//               columns) and the shard (i/N, round robin: trial k belongs to shard k mod N)
//   rows.csv    the journal: one CSV record per finished trial, appended and synced as the trial
//               finishes (in completion order). A run killed mid-write leaves a cut-off last
//               record, which reading removes; the complete records are the trials to skip.
// Merging shards checks that their metadata names the same study and that together they hold
// every trial index exactly once.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace inpipe::study {

namespace fs = std::filesystem;

// Rows by trial index; a row is one CSV record (no line break) whose first field is the index.
using Rows = std::map<std::size_t, std::string>;

// What identifies a study across processes: two directories of one study agree on all of it.
struct StudyIdentity {
  std::string format;    // first line of shard.meta: the kind and its version, e.g. "inpipe-monte-carlo-shard 1"
  std::string program;   // the executable that writes it, for messages ("monte_carlo")
  std::string name, file, hash;
  // Further keys of the kind (written after study_hash, in this order), e.g. the sweep's "quick".
  std::vector<std::pair<std::string, std::string>> extra;
  std::size_t trials = 0;
  std::string columns;   // the header of the rows (the journal has none)
  bool same_study(const StudyIdentity& o) const;  // hash, trials, columns and extra agree
};

struct Shard {
  int index = 0, count = 1;
  bool owns(std::size_t trial) const { return static_cast<int>(trial % static_cast<std::size_t>(count)) == index; }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};

struct ShardMeta {
  StudyIdentity study;
  Shard shard;
};

constexpr const char* kMetaName = "shard.meta";
constexpr const char* kRowsName = "rows.csv";

std::string meta_text(const ShardMeta& m);
// Reads dir/shard.meta; `expect` gives the format line and the program name (the other fields
// are read). InputError when it is missing, of another kind, or incomplete.
ShardMeta read_meta(const fs::path& dir, const StudyIdentity& expect);

// The rows of dir/rows.csv (empty when there is none). Every row must belong to `m` (an index
// below the trial count, of its shard) and appear once, else InputError naming the file and line.
// repair: cut a cut-off last record off the file itself.
Rows read_journal(const fs::path& dir, const ShardMeta& m, bool repair);

// The text of rows.csv (or of a table's body): every row and a line break, in index order.
std::string rows_text(const Rows& rows);

// The shards of one study, merged: their metadata (checked to agree, format and program from
// `expect`), every row, and the directory each row came from. InputError when `out` is one of the
// inputs, a shard is of another study, a trial index is given twice, or any index is missing.
struct Merged {
  ShardMeta meta;  // the first shard's, as shard 0/1
  Rows rows;
  std::map<std::size_t, fs::path> from;
};
Merged merge_shards(const std::vector<fs::path>& dirs, const fs::path& out, const StudyIdentity& expect);

// Copies each merged trial's scenario file (scenario_file(i), relative to a shard directory) into out.
void copy_scenarios(const Merged& m, const fs::path& out, const std::function<std::string(std::size_t)>& scenario_file);

// Writes out/shard.meta and out/rows.csv for `meta` and `rows` (a merged directory that can be
// merged or resumed again).
void write_store(const fs::path& out, const ShardMeta& meta, const Rows& rows);
// Removes out/shard.meta and out/rows.csv (a kind that keeps no journal once a run is complete).
void remove_store(const fs::path& out);

}  // namespace inpipe::study
