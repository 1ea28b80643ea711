// The text helpers: CSV fields and records against hand-written CSV, shell words checked by
// /bin/sh itself, FNV-1a 64 against the published test vectors, printf formatting.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "inpipe/core/text.hpp"

namespace {

using namespace inpipe;

TEST(Csv, FieldsAreQuotedOnlyWhenTheyMustBe) {
  EXPECT_EQ(csv_field("plain_text 1.5"), "plain_text 1.5");
  EXPECT_EQ(csv_field(""), "");
  EXPECT_EQ(csv_field("a,b"), "\"a,b\"");
  EXPECT_EQ(csv_field("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(csv_field("two\nlines"), "\"two\nlines\"");
}

TEST(Csv, FieldsReadBackWhatWasWritten) {
  EXPECT_EQ(csv_fields("1,abc,,\"x,y\",\"q\"\"q\""), (std::vector<std::string>{"1", "abc", "", "x,y", "q\"q"}));
  const std::vector<std::string> in{"0", "a \"b\", c", "line\nbreak", ""};
  std::string record;
  for (std::size_t i = 0; i < in.size(); ++i) record += (i ? "," : "") + csv_field(in[i]);
  EXPECT_EQ(csv_fields(record), in);
}

TEST(Csv, RecordsEndAtLineBreaksOutsideQuotes) {
  std::size_t complete = 0;
  const std::string text = "0,a\n1,\"two\nlines\"\n2,\"cut off";
  EXPECT_EQ(csv_records(text, &complete), (std::vector<std::string>{"0,a", "1,\"two\nlines\""}));
  EXPECT_EQ(complete, std::string("0,a\n1,\"two\nlines\"\n").size());
  EXPECT_EQ(csv_records("0,a\n1,b", &complete), std::vector<std::string>{"0,a"});
  EXPECT_EQ(complete, 4u);
  EXPECT_TRUE(csv_records("", &complete).empty());
  EXPECT_EQ(complete, 0u);
}

// What /bin/sh makes of a word: `printf %s WORD` prints the argument it received.
std::string through_sh(const std::string& word) {
  const std::string cmd = "printf %s " + word;
  std::FILE* p = ::popen(cmd.c_str(), "r");
  std::string out;
  char buf[256];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) out.append(buf, n);
  ::pclose(p);
  return out;
}

TEST(ShWord, PlainWordsStayAndOthersAreQuotedSoTheShellReadsThemBack) {
  EXPECT_EQ(sh_word("out/trials/0001.yaml"), "out/trials/0001.yaml");
  EXPECT_EQ(sh_word("a b"), "'a b'");
  EXPECT_EQ(sh_word(""), "''");
  EXPECT_EQ(sh_word("it's"), "'it'\\''s'");
  for (const std::string s : {"plain-1.5", "with space", "it's $HOME `x` \"q\"", "semi;colon&", "*"})
    EXPECT_EQ(through_sh(sh_word(s)), s) << s;
}

TEST(Fnv1a64, PublishedTestVectors) {
  // FNV-1a 64: offset basis for "", and the reference values for "a" and "foobar".
  EXPECT_EQ(fnv1a64_hex(""), "cbf29ce484222325");
  EXPECT_EQ(fnv1a64_hex("a"), "af63dc4c8601ec8c");
  EXPECT_EQ(fnv1a64_hex("foobar"), "85944171f73967e8");
}

TEST(Format, PrintfStyle) {
  EXPECT_EQ(format("%.4f", 0.20654), "0.2065");
  EXPECT_EQ(format("%06zu", static_cast<std::size_t>(42)), "000042");
  EXPECT_EQ(format("%s = %d", "n", 3), "n = 3");
  EXPECT_EQ(format("%s", std::string(300, 'x').c_str()).size(), 300u);
}

}  // namespace
