#include "inpipe/study/runner.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <cstdio>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "files.hpp"
#include "inpipe/config/write.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/core/parallel.hpp"
#include "inpipe/core/text.hpp"
#include "inpipe/sim/assets.hpp"

namespace inpipe::study {
namespace {

// The store of opt.out for this study and shard: its metadata written when new, checked when not.
ShardMeta open_store(const TrialList& list, const RunOptions& opt) {
  ShardMeta meta{list.identity(), opt.shard};
  std::error_code ec;
  if (!fs::exists(opt.out / kMetaName, ec)) {
    write_file(opt.out / kMetaName, meta_text(meta), true);
    return meta;
  }
  const ShardMeta old = read_meta(opt.out, meta.study);
  if (!old.study.same_study(meta.study) || old.shard.index != meta.shard.index || old.shard.count != meta.shard.count) {
    const auto text = [](const ShardMeta& m) {
      return "shard " + m.shard.text() + " of " + std::to_string(m.study.trials) + " trials of study " + m.study.name +
             " (hash " + m.study.hash + ")";
    };
    throw InputError((opt.out / kMetaName).string(), "--out",
                     "this directory holds " + text(old) + ", not " + text(meta) + "; give another --out or remove it");
  }
  return meta;
}

// One trial: its scenario written resolved, then its run; the row.
std::string run_one(const TrialList& list, std::size_t i, const fs::path& out) {
  const config::Scenario sc = list.scenario(i);
  write_file(out / list.scenario_file(i), config::write_resolved_yaml(sc));
  std::optional<sim::RunResult> result;
  std::optional<sim::Assets> assets;
  TrialRun run;
  try {
    assets.emplace(sim::build_assets(sc));
    result = sim::run(*assets);
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    if (!list.records_run_errors()) throw;
    run.error = std::string("exception: ") + e.what();
  } catch (...) {
    if (!list.records_run_errors()) throw;
    run.error = "exception of unknown type";
  }
  run.result = result ? &*result : nullptr;
  run.assets = assets ? &*assets : nullptr;
  if (list.checks_artefacts(i) && result && result->outcome != sim::Outcome::passed) run.reruns = artefact_reruns(sc);
  return list.row(i, sc, run);
}

// The progress line on stderr: done of this shard's trials, the rate of this call, time left.
ParallelProgress progress_line(const RunOptions& opt, const std::string& program, std::size_t resumed,
                               std::size_t todo, std::chrono::steady_clock::time_point t0) {
  ParallelProgress p;
  if (opt.on_progress && !opt.progress) {
    p.report = [=](std::size_t d) { opt.on_progress(resumed + d, resumed + todo); };
    return p;
  }
  if (!opt.progress) return p;
  p.report = [=](std::size_t d) {
    if (opt.on_progress) opt.on_progress(resumed + d, resumed + todo);
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double rate = el > 0 ? d / el : 0.0;
    std::fprintf(stderr, "\r%s: %zu/%zu trials, %.2f trials/s, %s left   ", program.c_str(), resumed + d,
                 resumed + todo, rate, d > 0 ? format("%.0f s", (todo - d) / rate).c_str() : "?");
    std::fflush(stderr);
  };
  return p;
}

// Appends one journal line with one write() (continued only if the system writes less) and syncs
// it, so that a line is either whole on disk or detectably not (store.hpp).
void append_line(int fd, const fs::path& file, const std::string& line) {
  std::size_t done = 0;
  while (done < line.size()) {
    const ssize_t n = ::write(fd, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw InputError(file.string(), "--out", std::string("cannot append a row: ") + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  if (::fdatasync(fd) != 0) throw InputError(file.string(), "--out", std::string("cannot sync: ") + std::strerror(errno));
}

// Says on stderr which journal lines were not trusted.
void report_discarded(const std::string& program, const fs::path& file, const std::vector<BadLine>& bad) {
  for (const BadLine& b : bad)
    std::fprintf(stderr, "%s: %s: line %zu (bytes %zu-%zu) discarded, %s; its trial runs again\n", program.c_str(),
                 file.c_str(), b.line, b.begin, b.end, b.why.c_str());
}

}  // namespace

RunSummary run_shard(const TrialList& list, const RunOptions& opt) {
  const StudyIdentity& id = list.identity();
  check(opt.threads >= 1 && opt.shard.count >= 1 && opt.shard.index >= 0 && opt.shard.index < opt.shard.count,
        "run_shard: threads and shard in range");
  if (static_cast<std::size_t>(opt.shard.count) > id.trials)
    throw InputError("<command line>", "--shard",
                     "N = " + std::to_string(opt.shard.count) + " shards for " + std::to_string(id.trials) +
                         " trials: N must be <= the trials");
  make_directory(opt.out / "trials");
  RunSummary s;
  std::optional<DirLock> own_lock;
  if (!opt.lock) own_lock.emplace(opt.out, DirLock::Mode::exclusive, "--out", id.program);
  const ShardMeta meta = open_store(list, opt);
  Journal journal = read_journal(opt.out, meta, JournalMode::resume);
  report_discarded(id.program, opt.out / kRowsName, journal.discarded);
  s.rows = std::move(journal.rows);
  s.discarded = std::move(journal.discarded);
  s.resumed = s.rows.size();
  std::vector<std::size_t> todo;
  for (std::size_t k = static_cast<std::size_t>(opt.shard.index); k < id.trials; k += static_cast<std::size_t>(opt.shard.count))
    if (!s.rows.count(k)) todo.push_back(k);

  const fs::path rows_file = opt.out / kRowsName;
  const int fd = ::open(rows_file.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(rows_file.string(), "--out", std::string("cannot open for appending: ") + std::strerror(errno));
  std::mutex mu;
  const auto body = [&](std::size_t j) {
    const std::size_t i = todo[j];
    const std::string row = run_one(list, i, opt.out);
    const std::string problem = row_problem(row, id);
    if (!problem.empty() || row.compare(0, std::to_string(i).size() + 1, std::to_string(i) + ",") != 0)
      throw std::logic_error("run_shard: the row of trial " + std::to_string(i) + " does not fit its columns: " +
                             (problem.empty() ? "its first field is not its index" : problem));
    const std::string line = journal_line(row);
    const std::lock_guard<std::mutex> lock(mu);
    append_line(fd, rows_file, line);
    s.rows.emplace(i, row);
  };
  const auto t0 = std::chrono::steady_clock::now();
  try {
    s.threads = parallel_for(todo.size(), opt.threads, body, progress_line(opt, id.program, s.resumed, todo.size(), t0));
  } catch (...) {
    ::close(fd);
    if (opt.progress) std::fprintf(stderr, "\n");
    throw;
  }
  ::close(fd);
  if (opt.progress) std::fprintf(stderr, "\n");
  if (opt.on_progress) opt.on_progress(s.rows.size(), s.rows.size());
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  s.ran = todo.size();
  return s;
}

std::string table_text(const std::string& header, const Rows& rows) { return header + "\n" + rows_text(rows); }

}  // namespace inpipe::study
