#include "units.hpp"

#include <charconv>
#include <cstdio>

#include "inpipe/core/error.hpp"

namespace inpipe::config::detail {
namespace {

std::string short_number(double v) {  // for messages: 6 significant digits
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string with_unit(const std::string& number, const Unit& u) {
  return u.name.empty() || u.name == "1" ? number : number + " " + u.name;
}

Range make(double lo, bool lo_open, double hi, bool hi_open, const Unit& u) {
  Range r;
  r.lo = u.to_si(lo);
  r.hi = u.to_si(hi);
  r.lo_open = lo_open;
  r.hi_open = hi_open;
  r.stated = u;
  return r;
}

}  // namespace

Unit si_unit(const std::string& name) { return Unit{name, 1.0, 1.0, name}; }

bool Range::contains(double si) const {
  return (lo_open ? si > lo : si >= lo) && (hi_open ? si < hi : si <= hi);
}

std::string Range::describe(const Unit& shown) const {
  const bool has_lo = lo > -kInf, has_hi = hi < kInf;
  if (has_lo && has_hi) {
    const auto interval = [&](const Unit& u) {
      return with_unit(std::string(lo_open ? "(" : "[") + short_number(u.from_si(lo)) + ", " +
                           short_number(u.from_si(hi)) + (hi_open ? ")" : "]"),
                       u);
    };
    std::string s = "in " + interval(shown);
    if (!shown.is_si()) s += " (= " + interval(si_unit(shown.si_name)) + ")";
    return s;
  }
  if (has_lo) return with_unit((lo_open ? "> " : ">= ") + short_number(shown.from_si(lo)), shown);
  if (has_hi) return with_unit((hi_open ? "< " : "<= ") + short_number(shown.from_si(hi)), shown);
  return "any number";
}

Range any_value() { return Range{}; }
Range positive(const Unit& u) { return make(0, true, Range::kInf, false, u); }
Range non_negative(const Unit& u) { return make(0, false, Range::kInf, false, u); }
Range closed(double lo, double hi, const Unit& u) { return make(lo, false, hi, false, u); }
Range open_closed(double lo, double hi, const Unit& u) { return make(lo, true, hi, false, u); }
Range open(double lo, double hi, const Unit& u) { return make(lo, true, hi, true, u); }

std::string exact_number(double v) {
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  check(ec == std::errc(), "to_chars of a double fits 64 characters");
  return std::string(buf, end);
}

}  // namespace inpipe::config::detail
