#pragma once
// Rows as tables of columns. A study kind lists its columns once, each a name, the type of its
// field (checked on every saved row: store.hpp) and how its text is made from the kind's view of
// one trial (T); the header, the types and every row come from that one list, so a new column is
// one entry. Table reads rows back (reports are made from rows, never the other way round: DESIGN
// habit 10).
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "inpipe/core/text.hpp"
#include "inpipe/study/store.hpp"

namespace inpipe::study {

template <class T>
struct Column {
  std::string name;                            // the header field
  FieldType type;                              // what the field must be
  std::function<std::string(const T&)> text;   // the row field, before CSV quoting
};

template <class T>
std::vector<FieldType> column_types(const std::vector<Column<T>>& columns) {
  std::vector<FieldType> t;
  for (const Column<T>& c : columns) t.push_back(c.type);
  return t;
}

// The text with its line breaks made spaces (a row is one line).
std::string one_line(std::string s);

template <class T>
std::string header_text(const std::vector<Column<T>>& columns) {
  std::string s;
  for (std::size_t c = 0; c < columns.size(); ++c) s += (c ? "," : "") + csv_field(columns[c].name);
  return s;
}

template <class T>
std::string row_text(const std::vector<Column<T>>& columns, const T& trial) {
  std::string s;
  for (std::size_t c = 0; c < columns.size(); ++c) s += (c ? "," : "") + csv_field(columns[c].text(trial));
  return s;
}

// Rows parsed into fields, in index order, with columns found by name. Every row has the header's
// field count (the store checked them; one that has not is our bug, std::logic_error).
struct Table {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // The column's position; a missing column is a bug of the caller (std::logic_error).
  std::size_t col(const std::string& name) const;
};
Table make_table(const std::string& header, const Rows& rows);

}  // namespace inpipe::study
