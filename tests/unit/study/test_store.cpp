// The row store against hand-written files: the metadata format as documented (and read back); the
// journal line format (field count, FNV-1a 64 checksum of the row, as written by hand here); cut,
// torn and malformed lines discarded on resume and refused by a merge (naming file and line); rows
// of another shard or two different rows of a trial refused; the directory lock; merges refused
// when a shard is missing, repeated, in use, of another study, or the output is an input.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "fixtures.hpp"
#include "inpipe/core/error.hpp"
#include "inpipe/study/store.hpp"

namespace {

using namespace inpipe_test;
using namespace inpipe::study;
using inpipe::InputError;

StudyIdentity identity(const std::string& hash = "00ff00ff00ff00ff") {
  StudyIdentity id;
  id.format = "inpipe-test-shard 1";
  id.program = "test_study";
  id.name = "tiny";
  id.file = "studies/tiny.yaml";
  id.hash = hash;
  id.extra = {{"quick", "true"}};
  id.trials = 5;
  id.columns = "trial,value";
  id.types = {FieldType::integer, FieldType::text};
  return id;
}

// The journal line of a row as store.hpp documents it, by hand: the row, its field count, the
// FNV-1a 64 of the row's bytes (computed here, not with the store's helper), a line break.
std::string line(const std::string& row, int fields) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : row) h = (h ^ c) * 1099511628211ull;
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return row + "," + std::to_string(fields) + "," + hex + "\n";
}
std::string line(const std::string& row) { return line(row, 2); }

// Writes a store by hand: shard.meta of `shard` and the given journal text.
void hand_store(const fs::path& dir, const Shard& shard, const std::string& journal, const std::string& hash = "00ff00ff00ff00ff") {
  fs::create_directories(dir);
  write_text(dir / kMetaName, meta_text(ShardMeta{identity(hash), shard}));
  write_text(dir / kRowsName, journal);
}

// The rows of a hand-written journal, read as a merge reads it.
Rows strict_rows(const fs::path& dir, const ShardMeta& m) { return read_journal(dir, m, JournalMode::strict).rows; }

// The message of the InputError that f throws ("" when it throws none).
template <class F>
std::string input_error(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Meta, TextIsTheDocumentedFormatAndReadsBack) {
  const ShardMeta m{identity(), Shard{1, 2}};
  EXPECT_EQ(meta_text(m),
            "inpipe-test-shard 1\nstudy_name: tiny\nstudy_file: studies/tiny.yaml\nstudy_hash: 00ff00ff00ff00ff\n"
            "quick: true\ntrials: 5\nshard: 1/2\nsharding: round_robin (trial k belongs to shard k mod N)\n"
            "columns: trial,value\ncolumn_types: integer,text\n");
  const fs::path dir = fresh_dir();
  write_text(dir / kMetaName, meta_text(m));
  StudyIdentity expect = identity();
  expect.extra = {{"quick", ""}};
  const ShardMeta back = read_meta(dir, expect);
  EXPECT_TRUE(back.study.same_study(m.study));
  EXPECT_EQ(back.study.name, "tiny");
  EXPECT_EQ(back.study.file, "studies/tiny.yaml");
  EXPECT_EQ(back.shard.index, 1);
  EXPECT_EQ(back.shard.count, 2);
  EXPECT_EQ(back.study.types, identity().types);
  fs::remove_all(dir);
}

TEST(Meta, MissingForeignOrIncompleteFilesAreInputErrors) {
  const fs::path dir = fresh_dir();
  EXPECT_NE(input_error([&] { read_meta(dir, identity()); }).find("missing: not a directory written by test_study"),
            std::string::npos);
  write_text(dir / kMetaName, "inpipe-monte-carlo-shard 1\n");
  EXPECT_NE(input_error([&] { read_meta(dir, identity()); }).find("not a test_study shard file"), std::string::npos);
  std::string text = meta_text(ShardMeta{identity(), Shard{}});
  write_text(dir / kMetaName, text.substr(0, text.find("columns:")));
  EXPECT_NE(input_error([&] { read_meta(dir, identity()); }).find("shard.meta: columns: missing"), std::string::npos);
  text.replace(text.find("shard: 0/1"), 10, "shard: 3/2");
  write_text(dir / kMetaName, text);
  EXPECT_NE(input_error([&] { read_meta(dir, identity()); }).find("shard.meta: shard: must be an integer in [0, 1]"),
            std::string::npos);
  // An older version of the format is named as such.
  write_text(dir / kMetaName, "inpipe-test-shard 0\n");
  EXPECT_NE(input_error([&] { read_meta(dir, identity()); }).find("written by another version of test_study"),
            std::string::npos);
  // Types that do not fit the columns.
  text = meta_text(ShardMeta{identity(), Shard{}});
  text.replace(text.find("integer,text"), 12, "integer");
  write_text(dir / kMetaName, text);
  EXPECT_NE(input_error([&] { read_meta(dir, identity()); }).find("column_types: 1 types for 2 columns"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Rows, AreCheckedWholeAgainstTheirColumns) {
  StudyIdentity id = identity();
  id.columns = "trial,n,x,mode,note";
  id.types = {FieldType::integer, FieldType::integer, FieldType::number, FieldType::word, FieldType::text};
  EXPECT_EQ(row_problem("3,12,-0.25,passed,\"a, b\"", id), "");
  EXPECT_EQ(row_problem("3,12,nan,passed,", id), "");  // a NaN a run may give is a number
  EXPECT_EQ(row_problem("3,12,1e-3,passed,x", id), "");
  EXPECT_EQ(row_problem("3,12,-0.25,passed", id), "it has 4 fields, the columns need 5");
  EXPECT_EQ(row_problem("3,12,-0.25,passed,x,y", id), "it has 6 fields, the columns need 5");
  EXPECT_EQ(row_problem("3,1.5,-0.25,passed,x", id), "field 2 (n) is \"1.5\", not an integer");
  EXPECT_EQ(row_problem("3,-1,-0.25,passed,x", id), "field 2 (n) is \"-1\", not an integer");
  EXPECT_EQ(row_problem("3,12,239.,passed,x", id), "");  // strtod reads "239." whole
  EXPECT_EQ(row_problem("3,12,2.3x,passed,x", id), "field 3 (x) is \"2.3x\", not a number");
  EXPECT_EQ(row_problem("3,12,,passed,x", id), "field 3 (x) is \"\", not a number");
  EXPECT_EQ(row_problem("3,12,1,pass ed,x", id), "field 4 (mode) is \"pass ed\", not a word");
  EXPECT_EQ(row_problem("3,12,1,passed,\"x\"", id), "it is not CSV as the study writes it (quotes)");
  EXPECT_EQ(row_problem("3,12,1,passed,\"x\ny\"", id), "it holds a line break");
  EXPECT_EQ(row_problem("5,12,1,passed,x", id), "trial index 5 is not below the study's 5 trials");
}

TEST(Journal, LinesCarryTheFieldCountAndTheChecksumOfTheRow) {
  EXPECT_EQ(journal_line("0,a"), line("0,a"));
  EXPECT_EQ(journal_line("3,\"b, c\""), line("3,\"b, c\""));
  // The published FNV-1a 64 of "a" (0xaf63dc4c8601ec8c) closes the line of the row "a".
  EXPECT_EQ(journal_line("a"), "a,1,af63dc4c8601ec8c\n");
  EXPECT_EQ(journal_text(Rows{{1, "1,b"}, {0, "0,a"}}), line("0,a") + line("1,b"));
}

TEST(Journal, CutTornAndMalformedLinesAreDiscardedOnResumeAndTheFileMended) {
  const fs::path dir = fresh_dir();
  const ShardMeta m{identity(), Shard{}};
  const std::string good0 = line("0,a"), good3 = line("3,\"b, c\""), good4 = line("4,e");
  std::string torn = line("1,hal");
  torn = torn.substr(0, torn.size() - 6) + "\n";                      // checksum cut short
  const std::string wrong_sum = "2,x,2,0123456789abcdef\n";            // not its checksum
  const std::string three_fields = line("2,x,y", 3);                   // checksum right, 3 fields
  const std::string cut = line("2,half").substr(0, 9);                 // no line break
  hand_store(dir, Shard{}, good0 + torn + good3 + wrong_sum + three_fields + line("3,\"b, c\"") + good4 + cut);
  const Journal j = read_journal(dir, m, JournalMode::resume);
  EXPECT_EQ(j.rows, (Rows{{0, "0,a"}, {3, "3,\"b, c\""}, {4, "4,e"}}));
  ASSERT_EQ(j.discarded.size(), 5u);
  EXPECT_EQ(j.discarded[0].line, 2u);
  EXPECT_EQ(j.discarded[0].begin, good0.size());
  EXPECT_EQ(j.discarded[0].end, good0.size() + torn.size());
  EXPECT_NE(j.discarded[0].why.find("not a field count and a 16-digit checksum"), std::string::npos) << j.discarded[0].why;
  EXPECT_EQ(j.discarded[1].why, "torn: its checksum does not match its text");
  EXPECT_EQ(j.discarded[2].why, "it has 3 fields, the columns need 2");
  EXPECT_EQ(j.discarded[3].why, "trial 3 recorded twice (the same row)");
  EXPECT_EQ(j.discarded[4].line, 8u);
  EXPECT_EQ(j.discarded[4].why, "cut off: it does not end with a line break");
  // The file now holds the good lines only, in their order; reading it again discards nothing.
  EXPECT_EQ(read_text(dir / kRowsName), good0 + good3 + good4);
  EXPECT_TRUE(read_journal(dir, m, JournalMode::resume).discarded.empty());
  EXPECT_EQ(strict_rows(dir, m), j.rows);
  fs::remove_all(dir);
}

TEST(Journal, AMergeRefusesABadLineNamingFileAndLine) {
  const fs::path dir = fresh_dir();
  const ShardMeta m{identity(), Shard{}};
  const std::string text = line("0,alpha beta") + line("1,b");
  hand_store(dir, Shard{}, text.substr(0, 3) + text.substr(6));  // bytes cut from the first row
  EXPECT_NE(input_error([&] { strict_rows(dir, m); })
                .find("rows.csv: line 1: torn: its checksum does not match its text; resume this shard"),
            std::string::npos)
      << input_error([&] { strict_rows(dir, m); });
  hand_store(dir, Shard{}, text + "2,c");
  EXPECT_NE(input_error([&] { strict_rows(dir, m); }).find("rows.csv: line 3: cut off"), std::string::npos);
  EXPECT_EQ(read_text(dir / kRowsName), text + "2,c");  // a merge never changes its inputs
  fs::remove_all(dir);
}

TEST(Journal, RowsOfAnotherShardOrTwoDifferentRowsOfATrialAreRefused) {
  const fs::path dir = fresh_dir();
  const ShardMeta m{identity(), Shard{1, 2}};
  hand_store(dir, m.shard, line("1,a") + line("3,b"));
  EXPECT_EQ(strict_rows(dir, m).size(), 2u);
  for (JournalMode mode : {JournalMode::strict, JournalMode::resume}) {
    hand_store(dir, m.shard, line("1,a") + line("2,b"));
    EXPECT_NE(input_error([&] { read_journal(dir, m, mode); })
                  .find("rows.csv: line 2: trial 2 does not belong to shard 1/2 of 5 trials"),
              std::string::npos);
    hand_store(dir, m.shard, line("1,a") + line("3,b") + line("1,z"));
    EXPECT_NE(input_error([&] { read_journal(dir, m, mode); }).find("line 3: trial 1 recorded twice, with different rows"),
              std::string::npos);
  }
  // An index past the trial count or not an index is a malformed line.
  hand_store(dir, m.shard, line("7,b") + line("x,a"));
  const Journal j = read_journal(dir, m, JournalMode::resume);
  ASSERT_EQ(j.discarded.size(), 2u);
  EXPECT_EQ(j.discarded[0].why, "trial index 7 is not below the study's 5 trials");
  EXPECT_EQ(j.discarded[1].why, "field 1 (trial) is \"x\", not an integer");
  fs::remove_all(dir);
}

TEST(Lock, ADirectoryInUseIsRefusedAndFreedWithItsHolder) {
  const fs::path dir = fresh_dir();
  {
    const DirLock held(dir, DirLock::Mode::exclusive, "--out", "test_study");
    EXPECT_NE(input_error([&] { DirLock(dir, DirLock::Mode::exclusive, "--out", "test_study"); })
                  .find(".lock: --out: the directory " + dir.string() + " is in use by another run"),
              std::string::npos);
    EXPECT_NE(input_error([&] { DirLock(dir, DirLock::Mode::shared, "merge", "test_study"); }).find("in use"),
              std::string::npos);
    // The lock is flock(2) on dir/.lock, so another process's flock sees it.
    const int fd = ::open((dir / kLockName).c_str(), O_RDONLY);
    ASSERT_GE(fd, 0);
    EXPECT_NE(::flock(fd, LOCK_SH | LOCK_NB), 0);
    ::close(fd);
  }
  const DirLock again(dir, DirLock::Mode::exclusive, "--out", "test_study");  // released with its holder
  fs::remove_all(dir);
}

TEST(Merge, ShardsTogetherGiveEveryRowOnce) {
  const fs::path dir = fresh_dir();
  hand_store(dir / "s0", Shard{0, 2}, line("4,e") + line("0,a") + line("2,c"));
  hand_store(dir / "s1", Shard{1, 2}, line("3,d") + line("1,b"));
  for (int d = 0; d < 5; ++d) {
    const fs::path from = dir / (d % 2 ? "s1" : "s0") / "trials";
    fs::create_directories(from);
    write_text(from / (std::to_string(d) + ".yaml"), "trial " + std::to_string(d) + "\n");
  }
  const Merged m = merge_shards({dir / "s1", dir / "s0"}, dir / "merged", identity());
  EXPECT_EQ(m.rows, (Rows{{0, "0,a"}, {1, "1,b"}, {2, "2,c"}, {3, "3,d"}, {4, "4,e"}}));
  EXPECT_EQ(m.meta.shard.count, 1);
  EXPECT_EQ(m.from.at(3), dir / "s1");
  copy_scenarios(m, dir / "merged", [](std::size_t i) { return "trials/" + std::to_string(i) + ".yaml"; });
  for (int d = 0; d < 5; ++d)
    EXPECT_EQ(read_text(dir / "merged/trials" / (std::to_string(d) + ".yaml")), "trial " + std::to_string(d) + "\n");
  write_store(dir / "merged", m.meta, m.rows);
  EXPECT_EQ(read_text(dir / "merged" / kRowsName), line("0,a") + line("1,b") + line("2,c") + line("3,d") + line("4,e"));
  EXPECT_EQ(read_meta(dir / "merged", identity()).shard.count, 1);
  fs::remove_all(dir);
}

TEST(Merge, MissingRepeatedForeignShardsAndAnInputAsOutputAreRefused) {
  const fs::path dir = fresh_dir();
  hand_store(dir / "s0", Shard{0, 2}, line("0,a") + line("2,c") + line("4,e"));
  hand_store(dir / "s1", Shard{1, 2}, line("1,b"));  // trial 3 not finished
  EXPECT_NE(input_error([&] { merge_shards({dir / "s0", dir / "s1"}, dir / "m", identity()); })
                .find("merge: 1 of 5 trial indices are missing (3)"),
            std::string::npos);
  fs::copy(dir / "s0", dir / "s0copy", fs::copy_options::recursive);
  EXPECT_NE(input_error([&] { merge_shards({dir / "s0", dir / "s0copy"}, dir / "m", identity()); }).find("twice"),
            std::string::npos);
  hand_store(dir / "other", Shard{1, 2}, line("1,b") + line("3,d"), "1111111111111111");
  EXPECT_NE(input_error([&] { merge_shards({dir / "s0", dir / "other"}, dir / "m", identity()); }).find("not the same study"),
            std::string::npos);
  EXPECT_NE(input_error([&] { merge_shards({dir / "s0", dir / "s1"}, dir / "s1", identity()); }).find("--out: is one of the shard"),
            std::string::npos);
  // A shard in use by a run, and an output in use.
  hand_store(dir / "s1", Shard{1, 2}, line("1,b") + line("3,d"));
  {
    const DirLock running(dir / "s1", DirLock::Mode::exclusive, "--out", "test_study");
    EXPECT_NE(input_error([&] { merge_shards({dir / "s0", dir / "s1"}, dir / "m", identity()); }).find("s1/.lock: merge: the directory"),
              std::string::npos);
  }
  fs::create_directories(dir / "m");
  {
    const DirLock other(dir / "m", DirLock::Mode::exclusive, "--out", "test_study");
    EXPECT_NE(input_error([&] { merge_shards({dir / "s0", dir / "s1"}, dir / "m", identity()); }).find("m/.lock: --out: the directory"),
              std::string::npos);
  }
  EXPECT_EQ(merge_shards({dir / "s0", dir / "s1"}, dir / "m", identity()).rows.size(), 5u);
  fs::remove_all(dir);
}

}  // namespace
