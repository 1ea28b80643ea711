#include "inpipe/study/store.hpp"

#include <cstdlib>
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

}  // namespace

bool StudyIdentity::same_study(const StudyIdentity& o) const {
  return hash == o.hash && trials == o.trials && columns == o.columns && extra == o.extra;
}

std::string meta_text(const ShardMeta& m) {
  std::ostringstream o;
  o << m.study.format << "\nstudy_name: " << m.study.name << "\nstudy_file: " << m.study.file
    << "\nstudy_hash: " << m.study.hash;
  for (const auto& [key, value] : m.study.extra) o << "\n" << key << ": " << value;
  o << "\ntrials: " << m.study.trials << "\nshard: " << m.shard.text()
    << "\nsharding: round_robin (trial k belongs to shard k mod N)\ncolumns: " << m.study.columns << "\n";
  return o.str();
}

ShardMeta read_meta(const fs::path& dir, const StudyIdentity& expect) {
  const fs::path p = dir / kMetaName;
  std::error_code ec;
  if (!fs::exists(p, ec)) throw InputError(p.string(), "", "missing: not a directory written by " + expect.program);
  std::istringstream in(read_file(p));
  std::string line;
  std::getline(in, line);
  if (line != expect.format)
    throw InputError(p.string(), "", "not a " + expect.program + " shard file (first line \"" + line + "\")");
  std::map<std::string, std::string> kv;
  while (std::getline(in, line)) {
    const std::size_t c = line.find(": ");
    if (c != std::string::npos) kv[line.substr(0, c)] = line.substr(c + 2);
  }
  std::vector<std::string> keys{"study_name", "study_file", "study_hash", "trials", "shard", "columns"};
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
  m.shard = meta_shard(p, kv["shard"]);
  return m;
}

Rows read_journal(const fs::path& dir, const ShardMeta& m, bool repair) {
  Rows rows;
  const fs::path p = dir / kRowsName;
  std::error_code ec;
  if (!fs::exists(p, ec)) return rows;
  const std::string text = read_file(p);
  std::size_t complete = 0;
  const std::vector<std::string> records = csv_records(text, &complete);
  if (repair && complete != text.size()) fs::resize_file(p, complete);
  for (std::size_t n = 0; n < records.size(); ++n) {
    const std::string& record = records[n];
    const std::string first = record.substr(0, record.find(','));
    char* e = nullptr;
    const unsigned long long k = std::strtoull(first.c_str(), &e, 10);
    const std::string where = "record " + std::to_string(n + 1);
    if (first.empty() || *e != '\0' || k >= m.study.trials || !m.shard.owns(static_cast<std::size_t>(k)))
      throw InputError(p.string(), where,
                       "trial index \"" + first + "\" does not belong to shard " + m.shard.text() + " of " +
                           std::to_string(m.study.trials) + " trials");
    if (!rows.emplace(static_cast<std::size_t>(k), record).second)
      throw InputError(p.string(), where, "trial " + first + " recorded twice");
  }
  return rows;
}

std::string rows_text(const Rows& rows) {
  std::string s;
  for (const auto& kv : rows) s += kv.second + "\n";
  return s;
}

Merged merge_shards(const std::vector<fs::path>& dirs, const fs::path& out, const StudyIdentity& expect) {
  check(!dirs.empty(), "merge_shards: at least one directory");
  Merged m;
  std::error_code ec;
  for (std::size_t d = 0; d < dirs.size(); ++d) {
    if (fs::exists(out, ec) && fs::equivalent(out, dirs[d], ec))
      throw InputError("<command line>", "--out", "is one of the shard directories (" + dirs[d].string() + "); give a new directory");
    const ShardMeta s = read_meta(dirs[d], expect);
    if (d == 0) {
      m.meta = s;
    } else if (!s.study.same_study(m.meta.study)) {
      throw InputError((dirs[d] / kMetaName).string(), "study_hash",
                       "shard of study " + s.study.name + " (hash " + s.study.hash + ", " + std::to_string(s.study.trials) +
                           " trials), but " + dirs[0].string() + " holds study " + m.meta.study.name + " (hash " +
                           m.meta.study.hash + ", " + std::to_string(m.meta.study.trials) + " trials): not the same study");
    }
    for (auto& kv : read_journal(dirs[d], s, false)) {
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
  write_file(out / kMetaName, meta_text(meta));
  write_file(out / kRowsName, rows_text(rows));
}

void remove_store(const fs::path& out) {
  std::error_code ec;
  fs::remove(out / kMetaName, ec);
  fs::remove(out / kRowsName, ec);
}

}  // namespace inpipe::study
