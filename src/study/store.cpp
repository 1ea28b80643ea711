#include "inpipe/study/store.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <sstream>
#include <system_error>

#include "files.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/text.hpp"

namespace inpipe::study {
namespace {

// An unsigned integer in [lo, hi] read from a metadata file.
std::size_t meta_number(const fs::path& file, const std::string& key, const std::string& v, std::size_t lo,
                        std::size_t hi) {
  char* end = nullptr;
  const unsigned long long n = std::strtoull(v.c_str(), &end, 10);
  if (v.empty() || v[0] == '-' || *end != '\0' || n < lo || n > hi)
    throw InputError(file.string(), key,
                     "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got \"" + v + "\"");
  return static_cast<std::size_t>(n);
}

Shard meta_shard(const fs::path& file, const std::string& v) {
  const std::size_t slash = v.find('/');
  if (slash == std::string::npos) throw InputError(file.string(), "shard", "expected i/N, got \"" + v + "\"");
  Shard s;
  s.count = static_cast<int>(meta_number(file, "shard", v.substr(slash + 1), 1, 100000));
  s.index = static_cast<int>(meta_number(file, "shard", v.substr(0, slash), 0, static_cast<std::size_t>(s.count - 1)));
  return s;
}

const std::vector<std::pair<FieldType, const char*>> kTypeNames{
    {FieldType::integer, "integer"}, {FieldType::number, "number"}, {FieldType::word, "word"}, {FieldType::text, "text"}};

std::string types_text(const std::vector<FieldType>& types) {
  std::string s;
  for (std::size_t i = 0; i < types.size(); ++i) s += (i ? "," : "") + to_string(types[i]);
  return s;
}

std::vector<FieldType> parse_types(const fs::path& file, const std::string& v) {
  std::vector<FieldType> types;
  std::stringstream in(v);
  for (std::string t; std::getline(in, t, ',');) {
    bool found = false;
    for (const auto& [type, name] : kTypeNames)
      if (t == name) types.push_back(type), found = true;
    if (!found) throw InputError(file.string(), "column_types", "\"" + t + "\" is not one of integer, number, word, text");
  }
  return types;
}

bool all_digits(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

// Why field f is not of type t ("" when it is).
std::string type_problem(const std::string& f, FieldType t) {
  switch (t) {
    case FieldType::integer:
      if (!all_digits(f) || f.size() > 20) return "not an integer";
      return "";
    case FieldType::number: {
      char* end = nullptr;
      std::strtod(f.c_str(), &end);
      if (f.empty() || *end != '\0' || std::isspace(static_cast<unsigned char>(f[0]))) return "not a number";
      return "";
    }
    case FieldType::word:
      if (f.empty() || f.find_first_of(" ,\"\n\r\t") != std::string::npos) return "not a word";
      return "";
    case FieldType::text:
      return "";
  }
  return "of no type";
}

// A journal line split into its row and its two trailing fields; "" when it has them right.
std::string split_line(const std::string& line, std::string& row) {
  const std::size_t c2 = line.rfind(',');
  if (c2 == std::string::npos || c2 == 0) return "it has no field count and checksum";
  const std::size_t c1 = line.rfind(',', c2 - 1);
  if (c1 == std::string::npos) return "it has no field count and checksum";
  const std::string count = line.substr(c1 + 1, c2 - c1 - 1), hash = line.substr(c2 + 1);
  row = line.substr(0, c1);
  if (hash.size() != 16 || hash.find_first_not_of("0123456789abcdef") != std::string::npos || !all_digits(count))
    return "its last two fields are not a field count and a 16-digit checksum (torn?)";
  if (fnv1a64_hex(row) != hash) return "torn: its checksum does not match its text";
  if (std::to_string(csv_fields(row).size()) != count)
    return "its field count says " + count + ", it has " + std::to_string(csv_fields(row).size());
  return "";
}

// The warning of a lock that cannot be taken for want of support (not because it is held).
void no_lock_warning(const std::string& program, const fs::path& file, int err) {
  std::fprintf(stderr, "%s: warning: cannot lock %s (%s): a second run into this directory would not be noticed\n",
               program.c_str(), file.c_str(), std::strerror(err));
}

}  // namespace

std::string to_string(FieldType t) {
  for (const auto& [type, name] : kTypeNames)
    if (type == t) return name;
  return "?";
}

bool StudyIdentity::same_study(const StudyIdentity& o) const {
  return hash == o.hash && trials == o.trials && columns == o.columns && types == o.types && extra == o.extra;
}

std::string meta_text(const ShardMeta& m) {
  std::ostringstream o;
  o << m.study.format << "\nstudy_name: " << m.study.name << "\nstudy_file: " << m.study.file
    << "\nstudy_hash: " << m.study.hash;
  for (const auto& [key, value] : m.study.extra) o << "\n" << key << ": " << value;
  o << "\ntrials: " << m.study.trials << "\nshard: " << m.shard.text()
    << "\nsharding: round_robin (trial k belongs to shard k mod N)\ncolumns: " << m.study.columns
    << "\ncolumn_types: " << types_text(m.study.types) << "\n";
  return o.str();
}

ShardMeta read_meta(const fs::path& dir, const StudyIdentity& expect) {
  const fs::path p = dir / kMetaName;
  std::error_code ec;
  if (!fs::exists(p, ec)) throw InputError(p.string(), "", "missing: not a directory written by " + expect.program);
  std::istringstream in(read_file(p));
  std::string line;
  std::getline(in, line);
  if (line != expect.format) {
    const std::string kind = expect.format.substr(0, expect.format.rfind(' ') + 1);
    if (!kind.empty() && line.rfind(kind, 0) == 0)
      throw InputError(p.string(), "", "written by another version of " + expect.program + " (format \"" + line +
                                           "\", this one reads \"" + expect.format + "\"): run the study into a new directory");
    throw InputError(p.string(), "", "not a " + expect.program + " shard file (first line \"" + line + "\")");
  }
  std::map<std::string, std::string> kv;
  while (std::getline(in, line)) {
    const std::size_t c = line.find(": ");
    if (c != std::string::npos) kv[line.substr(0, c)] = line.substr(c + 2);
  }
  std::vector<std::string> keys{"study_name", "study_file", "study_hash", "trials", "shard", "columns", "column_types"};
  for (const auto& e : expect.extra) keys.push_back(e.first);
  for (const std::string& k : keys)
    if (!kv.count(k)) throw InputError(p.string(), k, "missing");
  ShardMeta m;
  m.study.format = expect.format;
  m.study.program = expect.program;
  m.study.name = kv["study_name"];
  m.study.file = kv["study_file"];
  m.study.hash = kv["study_hash"];
  for (const auto& e : expect.extra) m.study.extra.emplace_back(e.first, kv[e.first]);
  m.study.trials = meta_number(p, "trials", kv["trials"], 1, 1000000);
  m.study.columns = kv["columns"];
  m.study.types = parse_types(p, kv["column_types"]);
  if (m.study.types.size() != csv_fields(m.study.columns).size())
    throw InputError(p.string(), "column_types",
                     std::to_string(m.study.types.size()) + " types for " +
                         std::to_string(csv_fields(m.study.columns).size()) + " columns");
  m.shard = meta_shard(p, kv["shard"]);
  return m;
}

std::string row_problem(const std::string& row, const StudyIdentity& id) {
  if (row.find_first_of("\n\r") != std::string::npos) return "it holds a line break";
  const std::vector<std::string> fields = csv_fields(row);
  if (fields.size() != id.types.size())
    return "it has " + std::to_string(fields.size()) + " fields, the columns need " + std::to_string(id.types.size());
  std::string canonical;
  for (std::size_t i = 0; i < fields.size(); ++i) canonical += (i ? "," : "") + csv_field(fields[i]);
  if (canonical != row) return "it is not CSV as the study writes it (quotes)";
  const std::vector<std::string> names = csv_fields(id.columns);
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string why = type_problem(fields[i], id.types[i]);
    if (!why.empty())
      return "field " + std::to_string(i + 1) + " (" + (i < names.size() ? names[i] : "?") + ") is \"" + fields[i] +
             "\", " + why;
  }
  if (id.types.empty() || id.types[0] != FieldType::integer) return "its first column is not a trial index";
  if (std::strtoull(fields[0].c_str(), nullptr, 10) >= id.trials)
    return "trial index " + fields[0] + " is not below the study's " + std::to_string(id.trials) + " trials";
  return "";
}

std::string journal_line(const std::string& row) {
  return row + "," + std::to_string(csv_fields(row).size()) + "," + fnv1a64_hex(row) + "\n";
}

Journal read_journal(const fs::path& dir, const ShardMeta& m, JournalMode mode) {
  Journal j;
  const fs::path p = dir / kRowsName;
  std::error_code ec;
  if (!fs::exists(p, ec)) return j;
  const std::string text = read_file(p);
  std::string kept;  // the good lines, in their order (resume: the file rewritten)
  std::size_t pos = 0, line = 0;
  while (pos < text.size()) {
    ++line;
    const std::size_t nl = text.find('\n', pos);
    const std::size_t end = nl == std::string::npos ? text.size() : nl + 1;
    const std::string full = text.substr(pos, end - pos);
    const std::string where = "line " + std::to_string(line);
    std::string row, why;
    if (nl == std::string::npos) {
      why = "cut off: it does not end with a line break";
    } else {
      why = split_line(full.substr(0, full.size() - 1), row);
      if (why.empty()) why = row_problem(row, m.study);
    }
    if (why.empty()) {
      const std::size_t k = std::strtoull(row.c_str(), nullptr, 10);
      if (!m.shard.owns(k))
        throw InputError(p.string(), where,
                         "trial " + std::to_string(k) + " does not belong to shard " + m.shard.text() + " of " +
                             std::to_string(m.study.trials) + " trials: this directory holds rows of another shard");
      const auto [it, fresh] = j.rows.emplace(k, row);
      if (!fresh && it->second != row)
        throw InputError(p.string(), where,
                         "trial " + std::to_string(k) + " recorded twice, with different rows: not rows of one study");
      if (!fresh) why = "trial " + std::to_string(k) + " recorded twice (the same row)";
    }
    if (why.empty()) {
      kept += full;
    } else if (mode == JournalMode::strict) {
      throw InputError(p.string(), where,
                       why + "; resume this shard (rerun its command with the same --out) to mend it before merging");
    } else {
      j.discarded.push_back(BadLine{line, pos, end, why});
    }
    pos = end;
  }
  if (!j.discarded.empty()) write_file(p, kept, true);
  return j;
}

std::string journal_text(const Rows& rows) {
  std::string s;
  for (const auto& kv : rows) s += journal_line(kv.second);
  return s;
}

std::string rows_text(const Rows& rows) {
  std::string s;
  for (const auto& kv : rows) s += kv.second + "\n";
  return s;
}

DirLock::DirLock(const fs::path& dir, Mode mode, const std::string& key, const std::string& program) {
  const fs::path file = dir / kLockName;
  const bool exclusive = mode == Mode::exclusive;
  fd_ = exclusive ? ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644) : ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd_ < 0) {
    // A directory only read (a merge's input) that no run of ours ever wrote has no lock file.
    if (!exclusive && errno == ENOENT) return;
    throw InputError(file.string(), key, std::string("cannot open the directory's lock file: ") + std::strerror(errno));
  }
  if (::flock(fd_, (exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB) == 0) return;
  const int err = errno;
  ::close(fd_);
  fd_ = -1;
  if (err == EWOULDBLOCK)
    throw InputError(file.string(), key,
                     "the directory " + dir.string() + " is in use by another run (it holds this lock); wait for it " +
                         "to finish or give another directory");
  no_lock_warning(program, file, err);
}

DirLock::~DirLock() {
  if (fd_ >= 0) ::close(fd_);
}

Merged merge_shards(const std::vector<fs::path>& dirs, const fs::path& out, const StudyIdentity& expect) {
  check(!dirs.empty(), "merge_shards: at least one directory");
  Merged m;
  std::error_code ec;
  for (const fs::path& d : dirs)
    if (fs::exists(out, ec) && fs::equivalent(out, d, ec))
      throw InputError("<command line>", "--out", "is one of the shard directories (" + d.string() + "); give a new directory");
  make_directory(out);
  m.locks.push_back(std::make_shared<DirLock>(out, DirLock::Mode::exclusive, "--out", expect.program));
  for (std::size_t d = 0; d < dirs.size(); ++d) {
    m.locks.push_back(std::make_shared<DirLock>(dirs[d], DirLock::Mode::shared, "merge", expect.program));
    const ShardMeta s = read_meta(dirs[d], expect);
    if (d == 0) {
      m.meta = s;
    } else if (!s.study.same_study(m.meta.study)) {
      throw InputError((dirs[d] / kMetaName).string(), "study_hash",
                       "shard of study " + s.study.name + " (hash " + s.study.hash + ", " + std::to_string(s.study.trials) +
                           " trials), but " + dirs[0].string() + " holds study " + m.meta.study.name + " (hash " +
                           m.meta.study.hash + ", " + std::to_string(m.meta.study.trials) + " trials): not the same study");
    }
    for (auto& kv : read_journal(dirs[d], s, JournalMode::strict).rows) {
      if (m.from.count(kv.first))
        throw InputError(dirs[d].string(), "trial " + std::to_string(kv.first),
                         "also in " + m.from[kv.first].string() + ": a trial index given twice");
      m.from[kv.first] = dirs[d];
      m.rows.emplace(kv.first, kv.second);
    }
  }
  m.meta.shard = Shard{};
  std::vector<std::size_t> missing;
  for (std::size_t k = 0; k < m.meta.study.trials; ++k)
    if (!m.rows.count(k)) missing.push_back(k);
  if (!missing.empty()) {
    std::string list;
    for (std::size_t j = 0; j < std::min<std::size_t>(missing.size(), 10); ++j) list += (j ? ", " : "") + std::to_string(missing[j]);
    if (missing.size() > 10) list += ", ...";
    throw InputError("<command line>", "merge",
                     std::to_string(missing.size()) + " of " + std::to_string(m.meta.study.trials) +
                         " trial indices are missing (" + list + "): a shard not given, or not finished (rerun it to resume)");
  }
  return m;
}

void copy_scenarios(const Merged& m, const fs::path& out, const std::function<std::string(std::size_t)>& scenario_file) {
  std::error_code ec;
  for (const auto& [index, dir] : m.from) {
    const std::string rel = scenario_file(index);
    const fs::path src = dir / rel, dst = out / rel;
    if (!fs::exists(src, ec)) throw InputError(src.string(), "", "missing: the trial's scenario file");
    make_directory(dst.parent_path());
    fs::copy_file(src, dst, fs::copy_options::overwrite_existing, ec);
    if (ec) throw InputError(dst.string(), "--out", "cannot write: " + ec.message());
  }
}

void write_store(const fs::path& out, const ShardMeta& meta, const Rows& rows) {
  write_file(out / kMetaName, meta_text(meta), true);
  write_file(out / kRowsName, journal_text(rows), true);
}

void remove_store(const fs::path& out) {
  std::error_code ec;
  fs::remove(out / kMetaName, ec);
  fs::remove(out / kRowsName, ec);
}

}  // namespace inpipe::study
