#include "inpipe/study/columns.hpp"

#include <algorithm>

#include "inpipe/core/error.hpp"

namespace inpipe::study {

std::size_t Table::col(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  check(it != header.end(), "study table: the column is in the header");
  return static_cast<std::size_t>(it - header.begin());
}

Table make_table(const std::string& header, const Rows& rows) {
  Table t;
  t.header = csv_fields(header);
  for (const auto& kv : rows) {
    t.rows.push_back(csv_fields(kv.second));
    check(t.rows.back().size() == t.header.size(), "study table: every row has the header's field count");
  }
  return t;
}

std::string one_line(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace inpipe::study
