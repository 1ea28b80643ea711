#pragma once
// The row store of a study's output directory:
//   shard.meta  what the directory holds: the study (kind, name, file, hash, trial count, row
//               columns and their types) and the shard (i/N, round robin: trial k belongs to
//               shard k mod N)
//   rows.csv    the journal: one line per finished trial, appended as the trial finishes (in
//               completion order) with one write() and synced. A line is the row's CSV fields,
//               then two more: the row's field count and the FNV-1a 64 checksum of the row's text
//               (16 hex digits). A line that is cut off (no line break), torn (its checksum does
//               not match) or malformed (field count, a field's type, not canonical CSV) is never
//               trusted (JournalMode says what happens to it).
//   .lock       flock'ed by the run or merge that writes the directory (released when that
//               process ends, however it ends), so two runs cannot share one directory.
// Merging shards checks that their metadata names the same study and that together they hold
// every trial index exactly once.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace inpipe::study {

namespace fs = std::filesystem;

// Rows by trial index; a row is one CSV record on one line whose first field is the index.
using Rows = std::map<std::size_t, std::string>;

// What a row's field must be, checked on every saved row before it is trusted.
enum class FieldType {
  integer,  // decimal digits only (indices, seeds, counts)
  number,   // a whole strtod number ("%.4f" and "%.6g" of a double; nan and inf included)
  word,     // non-empty, no space, comma, quote or line break (outcome and mode names)
  text,     // anything on one line
};
std::string to_string(FieldType t);

// What identifies a study across processes: two directories of one study agree on all of it.
struct StudyIdentity {
  std::string format;    // first line of shard.meta: the kind and its version, e.g. "inpipe-monte-carlo-shard 2"
  std::string program;   // the executable that writes it, for messages ("monte_carlo")
  std::string name, file, hash;
  // Further keys of the kind (written after study_hash, in this order), e.g. the sweep's "quick".
  std::vector<std::pair<std::string, std::string>> extra;
  std::size_t trials = 0;
  std::string columns;            // the header of the rows (the journal has none)
  std::vector<FieldType> types;   // one per column
  bool same_study(const StudyIdentity& o) const;  // hash, trials, columns, types and extra agree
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
constexpr const char* kLockName = ".lock";

std::string meta_text(const ShardMeta& m);
// Reads dir/shard.meta; `expect` gives the format line and the program name (the other fields
// are read). InputError when it is missing, of another kind or version, or incomplete.
ShardMeta read_meta(const fs::path& dir, const StudyIdentity& expect);

// Why `row` cannot be a row of `id` ("" when it can): one line, canonical CSV (each field as
// csv_field writes it), one field per column, each of its column's type, the first an index below
// the trial count.
std::string row_problem(const std::string& row, const StudyIdentity& id);

// The journal line of a row: the row, its field count, its checksum and a line break.
std::string journal_line(const std::string& row);

// A journal line that is not trusted: where it is (1-based line, byte range) and why.
struct BadLine {
  std::size_t line = 0, begin = 0, end = 0;
  std::string why;
};

enum class JournalMode {
  strict,  // any cut-off, torn or malformed line is an InputError naming the file and line (merge)
  resume,  // such lines are discarded (and identical repeats of a row), the file rewritten
           // without them; they are returned so the run can say so and run their trials again
};

struct Journal {
  Rows rows;
  std::vector<BadLine> discarded;  // resume mode only
};

// The rows of dir/rows.csv (none when there is no file). A well-formed row (its checksum right)
// of a trial that is not of `m`'s shard, or two different rows of one trial, are InputErrors in
// either mode: the directory holds another study's rows, and running again would not mend it.
Journal read_journal(const fs::path& dir, const ShardMeta& m, JournalMode mode);

// The text of rows.csv for `rows` (journal lines in index order).
std::string journal_text(const Rows& rows);
// The text of a table's body: every row and a line break, in index order.
std::string rows_text(const Rows& rows);

// A lock on a study directory (flock on dir/.lock): exclusive for the run or merge that writes
// it, shared for a merge that reads it. Held until destroyed or the process ends. Another holder
// is an InputError (dir/.lock, key) that says the directory is in use. A file system without
// locks gets a warning on stderr (from `program`) and no lock.
class DirLock {
 public:
  enum class Mode { exclusive, shared };
  DirLock(const fs::path& dir, Mode mode, const std::string& key, const std::string& program);
  ~DirLock();
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

// The shards of one study, merged: their metadata (checked to agree, format and program from
// `expect`), every row, and the directory each row came from. InputError when `out` is one of the
// inputs, a shard is in use by a run, a shard's journal has a bad line, a shard is of another
// study, a trial index is given twice, or any index is missing. `out` is created and locked.
struct Merged {
  ShardMeta meta;  // the first shard's, as shard 0/1
  Rows rows;
  std::map<std::size_t, fs::path> from;
  std::vector<std::shared_ptr<DirLock>> locks;  // out's and the shards', held while the merge writes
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
