#include "run_info.hpp"

#include <unistd.h>

#include <ctime>
#include <nlohmann/json.hpp>

#include "files.hpp"

namespace inpipe::study {

void write_run_info(const std::filesystem::path& out, const RunInfo& info) {
  nlohmann::ordered_json j;
  j["program"] = info.program;
  j["command"] = info.run ? "run" : "merge";
  j["shard"] = info.shard;
  j["rows"] = info.trials;
  if (info.run) {
    const RunSummary& s = *info.run;
    j["threads"] = s.threads;
    j["trials_run"] = s.ran;
    j["trials_resumed"] = s.resumed;
    j["journal_lines_discarded"] = s.discarded.size();
    j["wall_s"] = s.wall_s;
    j["trials_per_min"] = s.wall_s > 0 ? s.ran / s.wall_s * 60.0 : 0.0;
  } else {
    j["merged_from"] = info.merged_from;
  }
  char host[256] = {};
  if (::gethostname(host, sizeof host - 1) == 0) j["host"] = host;
  const std::time_t now = std::time(nullptr);
  char when[32] = {};
  std::tm utc{};
  if (::gmtime_r(&now, &utc) && std::strftime(when, sizeof when, "%Y-%m-%dT%H:%M:%SZ", &utc)) j["finished_utc"] = when;
  write_file(out / "run-info.json", j.dump(2) + "\n");
}

}  // namespace inpipe::study
