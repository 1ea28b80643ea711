#pragma once
// Text helpers shared by the modules and the executables: numbers in messages, printf-style
// formatting, CSV fields and records, words for /bin/sh, a content hash.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace inpipe {

// Numbers in input-error messages: 10 significant digits, so that the value the user wrote is
// recognisable ("0.3556", "1e-07") without the noise of a full round trip.
std::string message_number(double value);

// printf-style formatting into a std::string ("%.4f" of a value, a table cell).
std::string format(const char* fmt, ...) __attribute__((format(printf, 1, 2)));

// A CSV field: quoted when it holds a comma, quote or line break ("" doubles a quote).
std::string csv_field(const std::string& s);
// The fields of one CSV record written with csv_field (quoted fields, doubled quotes; a quoted
// field may hold line breaks).
std::vector<std::string> csv_fields(const std::string& record);
// The complete records of CSV text, each without its line break: a record ends at a line break
// outside quotes. `complete_bytes` receives the length of the text up to and including the last
// complete record's line break (text after it, a record cut off mid-write, is not returned).
std::vector<std::string> csv_records(const std::string& text, std::size_t* complete_bytes = nullptr);

// A word for /bin/sh: as is when it is made only of letters, digits and _-./+:=, single-quoted
// otherwise (a quote inside becomes '\'').
std::string sh_word(const std::string& s);

// FNV-1a 64 of the bytes, as 16 hex digits: a content fingerprint (not a cryptographic hash).
std::string fnv1a64_hex(const std::string& bytes);

}  // namespace inpipe
