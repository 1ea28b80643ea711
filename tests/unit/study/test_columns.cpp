// Column tables: the header, the types and a row come from one list (quoted where CSV needs it)
// and read back into the same fields by name; a row short of fields never becomes a table row.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "inpipe/study/columns.hpp"

namespace {

using namespace inpipe::study;

struct Item {
  int index;
  double value;
  std::string note;
};

TEST(Columns, HeaderAndRowsFromOneListReadBackByName) {
  const std::vector<Column<Item>> cols{
      {"trial", FieldType::integer, [](const Item& t) { return std::to_string(t.index); }},
      {"value, m", FieldType::number, [](const Item& t) { return inpipe::format("%.3f", t.value); }},
      {"note", FieldType::text, [](const Item& t) { return one_line(t.note); }},
  };
  EXPECT_EQ(header_text(cols), "trial,\"value, m\",note");
  EXPECT_EQ(column_types(cols), (std::vector<FieldType>{FieldType::integer, FieldType::number, FieldType::text}));
  EXPECT_EQ(row_text(cols, Item{2, 1.0, "two\nlines\r"}), "2,1.000,two lines ");
  EXPECT_EQ(row_text(cols, Item{3, 0.25, "said \"stop\", twice"}), "3,0.250,\"said \"\"stop\"\", twice\"");
  const Rows rows{{3, row_text(cols, Item{3, 0.25, "a,b"})}, {1, row_text(cols, Item{1, -1.0, ""})}};
  const Table t = make_table(header_text(cols), rows);
  ASSERT_EQ(t.rows.size(), 2u);
  EXPECT_EQ(t.col("note"), 2u);
  EXPECT_EQ(t.rows[0][t.col("trial")], "1");  // by index
  EXPECT_EQ(t.rows[1][t.col("value, m")], "0.250");
  EXPECT_EQ(t.rows[1][t.col("note")], "a,b");
  EXPECT_THROW(t.col("missing"), std::logic_error);
  EXPECT_THROW(make_table(header_text(cols), Rows{{0, "0,1.5"}}), std::logic_error);
}

}  // namespace
