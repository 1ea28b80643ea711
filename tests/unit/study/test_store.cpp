// The row store against hand-written files: the metadata format as documented (and read back), a
// journal cut off mid-record repaired, rows of another shard or given twice refused, and merges
// refused when a shard is missing, repeated, of another study, or the output is an input.
#include <gtest/gtest.h>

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
  return id;
}

// Writes a store by hand: shard.meta of `shard` and the given journal text.
void hand_store(const fs::path& dir, const Shard& shard, const std::string& journal, const std::string& hash = "00ff00ff00ff00ff") {
  fs::create_directories(dir);
  write_text(dir / kMetaName, meta_text(ShardMeta{identity(hash), shard}));
  write_text(dir / kRowsName, journal);
}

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
            "columns: trial,value\n");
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
  fs::remove_all(dir);
}

TEST(Journal, ACutOffLastRecordIsRemovedFromTheFile) {
  const fs::path dir = fresh_dir();
  hand_store(dir, Shard{}, "0,a\n3,\"two\nlines\"\n1,hal");
  const ShardMeta m{identity(), Shard{}};
  const Rows peek = read_journal(dir, m, false);
  EXPECT_EQ(read_text(dir / kRowsName), "0,a\n3,\"two\nlines\"\n1,hal");  // not repaired
  const Rows rows = read_journal(dir, m, true);
  EXPECT_EQ(rows, peek);
  EXPECT_EQ(rows, (Rows{{0, "0,a"}, {3, "3,\"two\nlines\""}}));
  EXPECT_EQ(read_text(dir / kRowsName), "0,a\n3,\"two\nlines\"\n");
  EXPECT_EQ(rows_text(rows), "0,a\n3,\"two\nlines\"\n");
  fs::remove_all(dir);
}

TEST(Journal, RowsOfAnotherShardOrGivenTwiceAreRefused) {
  const fs::path dir = fresh_dir();
  const ShardMeta m{identity(), Shard{1, 2}};
  hand_store(dir, m.shard, "1,a\n3,b\n");
  EXPECT_EQ(read_journal(dir, m, false).size(), 2u);
  hand_store(dir, m.shard, "1,a\n2,b\n");
  EXPECT_NE(input_error([&] { read_journal(dir, m, false); }).find("rows.csv: record 2: trial index \"2\" does not belong to shard 1/2"),
            std::string::npos);
  hand_store(dir, m.shard, "1,a\n7,b\n");
  EXPECT_NE(input_error([&] { read_journal(dir, m, false); }).find("does not belong"), std::string::npos);
  hand_store(dir, m.shard, "x,a\n");
  EXPECT_NE(input_error([&] { read_journal(dir, m, false); }).find("trial index \"x\""), std::string::npos);
  hand_store(dir, m.shard, "1,a\n3,b\n1,a\n");
  EXPECT_NE(input_error([&] { read_journal(dir, m, false); }).find("record 3: trial 1 recorded twice"), std::string::npos);
  fs::remove_all(dir);
}

TEST(Merge, ShardsTogetherGiveEveryRowOnce) {
  const fs::path dir = fresh_dir();
  hand_store(dir / "s0", Shard{0, 2}, "4,e\n0,a\n2,c\n");
  hand_store(dir / "s1", Shard{1, 2}, "3,d\n1,b\n");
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
  EXPECT_EQ(read_text(dir / "merged" / kRowsName), "0,a\n1,b\n2,c\n3,d\n4,e\n");
  EXPECT_EQ(read_meta(dir / "merged", identity()).shard.count, 1);
  fs::remove_all(dir);
}

TEST(Merge, MissingRepeatedForeignShardsAndAnInputAsOutputAreRefused) {
  const fs::path dir = fresh_dir();
  hand_store(dir / "s0", Shard{0, 2}, "0,a\n2,c\n4,e\n");
  hand_store(dir / "s1", Shard{1, 2}, "1,b\n");  // trial 3 not finished
  EXPECT_NE(input_error([&] { merge_shards({dir / "s0", dir / "s1"}, dir / "m", identity()); })
                .find("merge: 1 of 5 trial indices are missing (3)"),
            std::string::npos);
  fs::copy(dir / "s0", dir / "s0copy", fs::copy_options::recursive);
  EXPECT_NE(input_error([&] { merge_shards({dir / "s0", dir / "s0copy"}, dir / "m", identity()); }).find("twice"),
            std::string::npos);
  hand_store(dir / "other", Shard{1, 2}, "1,b\n3,d\n", "1111111111111111");
  EXPECT_NE(input_error([&] { merge_shards({dir / "s0", dir / "other"}, dir / "m", identity()); }).find("not the same study"),
            std::string::npos);
  EXPECT_NE(input_error([&] { merge_shards({dir / "s0", dir / "s1"}, dir / "s1", identity()); }).find("--out: is one of the shard"),
            std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
